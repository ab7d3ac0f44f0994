// submission.hpp: the third layer of gpu_batch: one command buffer recorded, submitted and
// waited for per dispatch, with timestamp queries around the dispatch for the kernel time.  A
// test can make the next submissions fail with a given VkResult (inject_failure), as a lost or
// exhausted device would.  Non-copyable RAII owner.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "arcbench/batch_contract.h"
#include "arcbench/gpu/vulkan_context.hpp"

namespace arcbench::gpu {

constexpr std::uint32_t workgroup = ARCBENCH_WORKGROUP_SIZE;

class submission {
public:
    explicit submission(const vulkan_context& c) : ctx_(c), device_(c.device()) {
        VkCommandPoolCreateInfo cp{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        cp.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        cp.queueFamilyIndex = c.queue_family();
        check(vkCreateCommandPool(device_, &cp, nullptr, &command_pool_), "creating a command pool");
        VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ca.commandPool = command_pool_;
        ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        ca.commandBufferCount = 1;
        check(vkAllocateCommandBuffers(device_, &ca, &command_), "allocating a command buffer");
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device_, &fi, nullptr, &fence_), "creating a fence");
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2;
        check(vkCreateQueryPool(device_, &qi, nullptr, &queries_), "creating a timestamp query pool");
    }
    ~submission() {
        if (queries_) vkDestroyQueryPool(device_, queries_, nullptr);
        if (fence_) vkDestroyFence(device_, fence_, nullptr);
        if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
    }
    submission(const submission&) = delete;
    submission& operator=(const submission&) = delete;

    void inject_failure(VkResult r) { injected_ = r; }

    // Workgroups for `items` items: one invocation per item.  (The shaders' grid-stride loops
    // would allow fewer; a cap of 8 workgroups per hardware thread halves lavapipe's evaluation
    // throughput, gpu/evaluate rows, docs/performance.md, so there is no cap.)
    static std::uint32_t workgroups(std::size_t items) {
        return std::uint32_t(std::max<std::size_t>(1, (items + workgroup - 1) / workgroup));
    }

    // Records, submits and waits for one dispatch of `items` items of pipeline `pipe` with the
    // descriptor set `set` of `layout` and these push constants; returns its kernel time.
    double dispatch(VkPipeline pipe, VkPipelineLayout layout, VkDescriptorSet set, const void* push, std::uint32_t push_size,
                    std::size_t items) {
        VkCommandBuffer cb = command_;
        check(vkResetCommandBuffer(cb, 0), "resetting a command buffer");
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(vkBeginCommandBuffer(cb, &begin), "recording commands");
        vkCmdResetQueryPool(cb, queries_, 0, 2);
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cb, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_size, push);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries_, 0);
        vkCmdDispatch(cb, workgroups(items), 1, 1);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, 1);
        VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
        check(vkEndCommandBuffer(cb), "recording commands");
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cb;
        check(vkResetFences(device_, 1, &fence_), "resetting a fence");
        check(injected_ != VK_SUCCESS ? injected_ : vkQueueSubmit(ctx_.queue(), 1, &si, fence_), "submitting work");
        // A bounded wait (60 s), so that a hung device becomes an error, not a hang.
        check(vkWaitForFences(device_, 1, &fence_, VK_TRUE, 60ull * 1000 * 1000 * 1000), "waiting for the device");
        std::uint64_t stamps[2] = {0, 0};
        if (vkGetQueryPoolResults(device_, queries_, 0, 2, sizeof stamps, stamps, sizeof(std::uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS)
            return double(stamps[1] - stamps[0]) * ctx_.info().timestamp_period_ns * 1e-9;
        return 0;
    }

private:
    const vulkan_context& ctx_;
    VkDevice device_;
    VkCommandPool command_pool_ = VK_NULL_HANDLE;
    VkCommandBuffer command_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkQueryPool queries_ = VK_NULL_HANDLE;
    VkResult injected_ = VK_SUCCESS;
};

}  // namespace arcbench::gpu
