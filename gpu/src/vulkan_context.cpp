// vulkan_context.cpp: see vulkan_context.hpp.
#include "arcbench/gpu/vulkan_context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace arcbench::gpu {
namespace {

std::string type_name(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

int preference(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

VkInstance make_instance(bool validation, bool* with_debug) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "arcbench";
    app.apiVersion = VK_API_VERSION_1_1;
    std::vector<const char*> layers, extensions;
    *with_debug = false;
    if (validation) {
        std::uint32_t n = 0;
        vkEnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> props(n);
        vkEnumerateInstanceLayerProperties(&n, props.data());
        for (const auto& p : props)
            if (std::strcmp(p.layerName, "VK_LAYER_KHRONOS_validation") == 0) {
                layers.push_back("VK_LAYER_KHRONOS_validation");
                extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
                *with_debug = true;
            }
        if (!*with_debug) throw gpu_error("the Vulkan validation layer is not installed (apt-get install vulkan-validationlayers)");
    }
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = std::uint32_t(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = std::uint32_t(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    const VkResult r = vkCreateInstance(&ci, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
        throw gpu_error("no Vulkan driver found; install mesa-vulkan-drivers (lavapipe runs on the CPU)");
    check(r, "creating the Vulkan instance");
    return instance;
}

device_info describe(VkPhysicalDevice d, std::uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(d, &props);
    VkPhysicalDeviceFeatures features{};
    vkGetPhysicalDeviceFeatures(d, &features);
    device_info info;
    info.index = index;
    info.name = props.properties.deviceName;
    info.type = type_name(props.properties.deviceType);
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    info.float64 = features.shaderFloat64 == VK_TRUE;
    info.max_storage_buffer_range = props.properties.limits.maxStorageBufferRange;
    info.max_workgroup_count_x = props.properties.limits.maxComputeWorkGroupCount[0];
    info.timestamp_period_ns = props.properties.limits.timestampPeriod;
    return info;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
    std::uint32_t n = 0;
    check(vkEnumeratePhysicalDevices(instance, &n, nullptr), "enumerating Vulkan devices");
    std::vector<VkPhysicalDevice> devices(n);
    if (n) check(vkEnumeratePhysicalDevices(instance, &n, devices.data()), "enumerating Vulkan devices");
    if (devices.empty()) throw gpu_error("no Vulkan device found; install mesa-vulkan-drivers (lavapipe runs on the CPU)");
    return devices;
}

// Phase 2: the index of the device `selector` names among `infos` ("" or the environment's
// ARCBENCH_VULKAN_DEVICE: the most preferred type; digits: an index; else a name substring).
std::uint32_t select_device(const std::vector<VkPhysicalDevice>& devices, const std::vector<device_info>& infos,
                            std::string selector) {
    if (selector.empty())
        if (const char* env = std::getenv("ARCBENCH_VULKAN_DEVICE")) selector = env;
    if (selector.empty())
        return std::min_element(infos.begin(), infos.end(), [&](const device_info& a, const device_info& b) {
                   VkPhysicalDeviceProperties pa, pb;
                   vkGetPhysicalDeviceProperties(devices[a.index], &pa);
                   vkGetPhysicalDeviceProperties(devices[b.index], &pb);
                   return preference(pa.deviceType) < preference(pb.deviceType);
               })->index;
    if (std::all_of(selector.begin(), selector.end(), ::isdigit)) {
        const auto chosen = std::uint32_t(std::stoul(selector));
        if (chosen >= devices.size())
            throw gpu_error("Vulkan device " + selector + ": there are only " + std::to_string(devices.size()) + " Vulkan devices (numbered from 0)");
        return chosen;
    }
    auto it = std::find_if(infos.begin(), infos.end(), [&](const device_info& d) { return d.name.find(selector) != std::string::npos; });
    if (it == infos.end()) throw gpu_error("Vulkan device '" + selector + "': no Vulkan device has a name containing it");
    return it->index;
}

// Phase 3: the first queue family with compute.
std::uint32_t compute_queue_family(VkPhysicalDevice physical, const device_info& info) {
    std::uint32_t nq = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &nq, nullptr);
    std::vector<VkQueueFamilyProperties> qf(nq);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &nq, qf.data());
    for (std::uint32_t i = 0; i < nq; ++i)
        if (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return i;
    throw gpu_error(info.name + ": the device has no compute queue");
}

}  // namespace

void check(VkResult r, const char* what) {
    if (r == VK_SUCCESS) return;
    std::string reason = "Vulkan error " + std::to_string(int(r));
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) reason = "out of memory";
    if (r == VK_ERROR_DEVICE_LOST) reason = "the device was lost";
    throw gpu_error(std::string(what) + ": " + reason);
}

std::vector<device_info> list_devices() {
    bool debug = false;
    VkInstance instance = make_instance(false, &debug);
    std::vector<device_info> out;
    try {
        const auto devices = physical_devices(instance);
        for (std::uint32_t i = 0; i < devices.size(); ++i) out.push_back(describe(devices[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

VKAPI_ATTR VkBool32 VKAPI_CALL vulkan_context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                         VkDebugUtilsMessageTypeFlagsEXT,
                                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        ++static_cast<vulkan_context*>(self)->messages_;
        std::fprintf(stderr, "vulkan validation: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

// The context is built in phases: the instance (with the validation messenger when asked for),
// the device's selection, then the logical device and its compute queue.
vulkan_context::vulkan_context(const std::string& selector, bool validation) {
    const char* env_validation = std::getenv("ARCBENCH_VULKAN_VALIDATION");
    validation = validation || (env_validation && std::string(env_validation) == "1");
    bool debug = false;
    instance_ = make_instance(validation, &debug);
    try {
        if (debug) create_messenger();
        const auto devices = physical_devices(instance_);
        std::vector<device_info> infos;
        for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
        const std::uint32_t chosen = select_device(devices, infos, selector);
        physical_ = devices[chosen];
        info_ = infos[chosen];
        family_ = compute_queue_family(physical_, info_);
        create_device();
    } catch (...) {
        release();
        throw;
    }
}

void vulkan_context::create_messenger() {
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    mi.pfnUserCallback = &vulkan_context::on_message;
    mi.pUserData = this;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) check(create(instance_, &mi, nullptr, &messenger_), "creating the validation messenger");
}

void vulkan_context::create_device() {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = family_;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;
    VkPhysicalDeviceFeatures features{};
    features.shaderFloat64 = info_.float64 ? VK_TRUE : VK_FALSE;
    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    di.pEnabledFeatures = &features;
    check(vkCreateDevice(physical_, &di, nullptr, &device_), "creating the Vulkan device");
    vkGetDeviceQueue(device_, family_, 0, &queue_);
}

vulkan_context::~vulkan_context() { release(); }

void vulkan_context::release() {
    if (device_) vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

std::uint32_t vulkan_context::memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(physical_, &mp);
    for (std::uint32_t i = 0; i < mp.memoryTypeCount; ++i)
        if ((type_bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw gpu_error(info_.name + ": no host-visible memory type for storage buffers");
}

}  // namespace arcbench::gpu
