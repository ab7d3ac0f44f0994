// gpu_batch.cpp: see gpu_batch.hpp.
#include "arcbench/gpu/gpu_batch.hpp"

#include <chrono>
#include <cstring>
#include <map>
#include <vector>

#include "shaders_embedded.hpp"

namespace arcbench::gpu {
namespace {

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

struct push_constants {
    std::uint32_t count, first;
};

}  // namespace

struct gpu_batch::impl {
    VkDevice device;
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkCommandPool command_pool = VK_NULL_HANDLE;
    VkCommandBuffer command = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkQueryPool queries = VK_NULL_HANDLE;
    std::map<std::pair<int, int>, VkPipeline> pipelines;  // (double?, order)
    std::map<int, VkShaderModule> modules;

    explicit impl(const vulkan_context& ctx) : device(ctx.device()) {
        VkDescriptorSetLayoutBinding b[4]{};
        for (std::uint32_t i = 0; i < 4; ++i) {
            b[i].binding = i;
            b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            b[i].descriptorCount = 1;
            b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        }
        VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        li.bindingCount = 4;
        li.pBindings = b;
        check(vkCreateDescriptorSetLayout(device, &li, nullptr, &set_layout), "creating a descriptor set layout");
        VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push_constants)};
        VkPipelineLayoutCreateInfo pi{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pi.setLayoutCount = 1;
        pi.pSetLayouts = &set_layout;
        pi.pushConstantRangeCount = 1;
        pi.pPushConstantRanges = &range;
        check(vkCreatePipelineLayout(device, &pi, nullptr, &layout), "creating a pipeline layout");
        VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4};
        VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        dp.maxSets = 1;
        dp.poolSizeCount = 1;
        dp.pPoolSizes = &ps;
        check(vkCreateDescriptorPool(device, &dp, nullptr, &pool), "creating a descriptor pool");
        VkDescriptorSetAllocateInfo da{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        da.descriptorPool = pool;
        da.descriptorSetCount = 1;
        da.pSetLayouts = &set_layout;
        check(vkAllocateDescriptorSets(device, &da, &set), "allocating a descriptor set");
        VkCommandPoolCreateInfo cp{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        cp.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        cp.queueFamilyIndex = ctx.queue_family();
        check(vkCreateCommandPool(device, &cp, nullptr, &command_pool), "creating a command pool");
        VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ca.commandPool = command_pool;
        ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        ca.commandBufferCount = 1;
        check(vkAllocateCommandBuffers(device, &ca, &command), "allocating a command buffer");
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device, &fi, nullptr, &fence), "creating a fence");
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2;
        check(vkCreateQueryPool(device, &qi, nullptr, &queries), "creating a timestamp query pool");
    }

    ~impl() {
        for (auto& [k, p] : pipelines) vkDestroyPipeline(device, p, nullptr);
        for (auto& [k, m] : modules) vkDestroyShaderModule(device, m, nullptr);
        if (queries) vkDestroyQueryPool(device, queries, nullptr);
        if (fence) vkDestroyFence(device, fence, nullptr);
        if (command_pool) vkDestroyCommandPool(device, command_pool, nullptr);
        if (pool) vkDestroyDescriptorPool(device, pool, nullptr);
        if (layout) vkDestroyPipelineLayout(device, layout, nullptr);
        if (set_layout) vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    }

    VkPipeline pipeline(bool dbl, int order) {
        const auto key = std::make_pair(int(dbl), order);
        if (auto it = pipelines.find(key); it != pipelines.end()) return it->second;
        VkShaderModule& module = modules[int(dbl)];
        if (!module) {
            const auto& spv = dbl ? shaders::evaluate_f64 : shaders::evaluate_f32;
            VkShaderModuleCreateInfo si{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
            si.codeSize = spv.size;
            si.pCode = reinterpret_cast<const std::uint32_t*>(spv.data);
            check(vkCreateShaderModule(device, &si, nullptr, &module), "creating the evaluate shader module");
        }
        const std::int32_t value = order;
        VkSpecializationMapEntry entry{0, 0, sizeof(value)};
        VkSpecializationInfo spec{1, &entry, sizeof(value), &value};
        VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", &spec};
        ci.layout = layout;
        VkPipeline p = VK_NULL_HANDLE;
        check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "creating the evaluate pipeline");
        pipelines[key] = p;
        return p;
    }
};

gpu_batch::gpu_batch(vulkan_context& context, std::size_t max_chunk_items)
    : impl_(std::make_unique<impl>(context)), context_(context), max_chunk_items_(max_chunk_items), float64_(context.info().float64) {}

gpu_batch::~gpu_batch() = default;

template <class Real>
gpu_timing gpu_batch::evaluate(std::span<const curve_record<Real>> curves, std::span<const std::uint32_t> index,
                               std::span<const Real> u, int order, std::span<point_record<Real>> out) {
    constexpr bool dbl = std::is_same_v<Real, double>;
    if (dbl && !float64_)
        throw gpu_error(context_.info().name + ": the device has no float64 support (shaderFloat64); use --precision float");
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    const std::size_t n = u.size();
    if (n == 0) return timing;
    const auto& info = context_.info();
    if (curves.size_bytes() > info.max_storage_buffer_range)
        throw gpu_error("the curve table (" + std::to_string(curves.size_bytes()) + " bytes) exceeds one storage-buffer binding");
    // Items per chunk: every binding within maxStorageBufferRange, the workgroup count within its limit.
    std::size_t chunk = std::min<std::size_t>(info.max_storage_buffer_range / sizeof(point_record<Real>),
                                              std::size_t(info.max_workgroup_count_x) * 64);
    if (max_chunk_items_) chunk = std::min(chunk, max_chunk_items_);
    chunk = std::min(chunk, n);

    buffer curve_buf(context_, curves.size_bytes()), index_buf(context_, chunk * sizeof(std::uint32_t)),
        param_buf(context_, chunk * sizeof(Real)), out_buf(context_, chunk * sizeof(point_record<Real>));
    std::memcpy(curve_buf.mapped, curves.data(), curves.size_bytes());
    VkDescriptorBufferInfo bi[4] = {{curve_buf.handle, 0, VK_WHOLE_SIZE}, {index_buf.handle, 0, VK_WHOLE_SIZE},
                                    {param_buf.handle, 0, VK_WHOLE_SIZE}, {out_buf.handle, 0, VK_WHOLE_SIZE}};
    VkWriteDescriptorSet w[4]{};
    for (std::uint32_t i = 0; i < 4; ++i) {
        w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w[i].dstSet = impl_->set;
        w[i].dstBinding = i;
        w[i].descriptorCount = 1;
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w[i].pBufferInfo = &bi[i];
    }
    vkUpdateDescriptorSets(impl_->device, 4, w, 0, nullptr);
    const VkPipeline pipe = impl_->pipeline(dbl, order);

    for (std::size_t first = 0; first < n; first += chunk) {
        const std::size_t m = std::min(chunk, n - first);
        std::memcpy(index_buf.mapped, index.data() + first, m * sizeof(std::uint32_t));
        std::memcpy(param_buf.mapped, u.data() + first, m * sizeof(Real));
        VkCommandBuffer cb = impl_->command;
        check(vkResetCommandBuffer(cb, 0), "resetting a command buffer");
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(vkBeginCommandBuffer(cb, &begin), "recording commands");
        vkCmdResetQueryPool(cb, impl_->queries, 0, 2);
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, impl_->layout, 0, 1, &impl_->set, 0, nullptr);
        const push_constants pc{std::uint32_t(m), 0};
        vkCmdPushConstants(cb, impl_->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, impl_->queries, 0);
        vkCmdDispatch(cb, std::uint32_t((m + 63) / 64), 1, 1);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, impl_->queries, 1);
        VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
        check(vkEndCommandBuffer(cb), "recording commands");
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cb;
        check(vkResetFences(impl_->device, 1, &impl_->fence), "resetting a fence");
        check(vkQueueSubmit(context_.queue(), 1, &si, impl_->fence), "submitting work");
        // A bounded wait (60 s), so that a hung device becomes an error, not a hang.
        check(vkWaitForFences(impl_->device, 1, &impl_->fence, VK_TRUE, 60ull * 1000 * 1000 * 1000), "waiting for the device");
        std::uint64_t stamps[2] = {0, 0};
        if (vkGetQueryPoolResults(impl_->device, impl_->queries, 0, 2, sizeof stamps, stamps, sizeof(std::uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS)
            timing.kernel_seconds += double(stamps[1] - stamps[0]) * info.timestamp_period_ns * 1e-9;
        std::memcpy(out.data() + first, out_buf.mapped, m * sizeof(point_record<Real>));
        ++timing.chunks;
    }
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

template gpu_timing gpu_batch::evaluate<float>(std::span<const curve_record<float>>, std::span<const std::uint32_t>,
                                               std::span<const float>, int, std::span<point_record<float>>);
template gpu_timing gpu_batch::evaluate<double>(std::span<const curve_record<double>>, std::span<const std::uint32_t>,
                                                std::span<const double>, int, std::span<point_record<double>>);

}  // namespace arcbench::gpu
