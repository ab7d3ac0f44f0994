// vulkan_context.hpp: the first layer of the Vulkan backend: instance, device selection, queue.
//
// Selection prefers a discrete GPU, then an integrated one, then a virtual one, then a CPU
// device (Mesa's lavapipe), unless `--device INDEX|NAME` or ARCBENCH_VULKAN_DEVICE names one.
// Set-up failures throw gpu_error with a sentence a user understands; the program maps it to
// exit code 2.  Non-copyable RAII owner (STYLE.md, principle 9).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace arcbench::gpu {

class gpu_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct device_info {
    std::uint32_t index = 0;
    std::string name, type, driver;
    bool float64 = false;
    std::uint64_t max_storage_buffer_range = 0;
    std::uint32_t max_workgroup_count_x = 0;
    double timestamp_period_ns = 0;
};

// The Vulkan devices of this machine, in the loader's order.  Throws gpu_error when there is no
// Vulkan loader or no device.
std::vector<device_info> list_devices();

class vulkan_context {
public:
    // `selector`: "" (automatic, or ARCBENCH_VULKAN_DEVICE), a device index, or a substring of
    // a device name.  `validation`: enable VK_LAYER_KHRONOS_validation when it is installed
    // (also by ARCBENCH_VULKAN_VALIDATION=1); its messages are counted and printed to stderr.
    explicit vulkan_context(const std::string& selector = "", bool validation = false);
    ~vulkan_context();
    vulkan_context(const vulkan_context&) = delete;
    vulkan_context& operator=(const vulkan_context&) = delete;

    const device_info& info() const { return info_; }
    VkDevice device() const { return device_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queue_family() const { return family_; }
    // Validation messages of warning or error severity seen so far.
    std::uint32_t validation_messages() const { return messages_; }

    std::uint32_t memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;

private:
    void create_messenger();
    void create_device();
    void release();
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t family_ = 0;
    device_info info_;
    std::uint32_t messages_ = 0;
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT*, void*);
};

// Throws gpu_error naming `what` when r is not VK_SUCCESS.
void check(VkResult r, const char* what);

}  // namespace arcbench::gpu
