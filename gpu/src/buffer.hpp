// buffer.hpp: the first layer of gpu_batch: a storage buffer in host-visible, coherent memory,
// mapped for its lifetime (lavapipe has only such memory; on a discrete GPU this trades bandwidth
// for simplicity, a known limit).  Non-copyable RAII owner.
#pragma once

#include "arcbench/gpu/vulkan_context.hpp"

namespace arcbench::gpu {

struct buffer {
    VkDevice device = VK_NULL_HANDLE;
    VkBuffer handle = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;

    buffer(const vulkan_context& ctx, VkDeviceSize bytes) : device(ctx.device()), size(bytes ? bytes : 16) {
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = size;
        bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        check(vkCreateBuffer(device, &bi, nullptr, &handle), "creating a storage buffer");
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device, handle, &req);
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        check(vkAllocateMemory(device, &ai, nullptr, &memory), "allocating device memory");
        check(vkBindBufferMemory(device, handle, memory, 0), "binding device memory");
        check(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped), "mapping device memory");
    }
    ~buffer() {
        if (mapped) vkUnmapMemory(device, memory);
        if (handle) vkDestroyBuffer(device, handle, nullptr);
        if (memory) vkFreeMemory(device, memory, nullptr);
    }
    buffer(const buffer&) = delete;
    buffer& operator=(const buffer&) = delete;
};

}  // namespace arcbench::gpu
