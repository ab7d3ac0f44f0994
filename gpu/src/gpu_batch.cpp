// gpu_batch.cpp: see gpu_batch.hpp.
#include "arcbench/gpu/gpu_batch.hpp"

#include <chrono>
#include <cstring>
#include <functional>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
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

// One dispatch of a bound pipeline: (push constants, their size, items) -> kernel seconds.
using gpu_batch_dispatch = std::function<double(const void*, std::uint32_t, std::size_t)>;

// The push constants of every shader (the `Push` block of shaders/*.comp), from the one field
// list of batch_contract.h.
template <class Real>
struct push_constants {
    ARCBENCH_PUSH_CONSTANTS(std::uint32_t, std::int32_t, Real)
};
static_assert(sizeof(push_constants<double>) == 40 && offsetof(push_constants<double>, rel) == 16, "std430 Push (double)");
static_assert(sizeof(push_constants<float>) == 28 && offsetof(push_constants<float>, rel) == 16, "std430 Push (float)");

// One per curve of an inversion batch, the `inverse_info` of shaders/inverse.comp (std430).
template <class Real>
struct alignas(4 * sizeof(Real)) inverse_info {
    Real t[4];           // T, piece tolerance, L, table bound (all rescaled)
    std::int32_t i[4];   // scale, first node, M, max iterations
    std::int32_t j[4];   // out of range is an error?
};
static_assert(sizeof(inverse_info<double>) == 64 && sizeof(inverse_info<float>) == 48, "std430 inverse_info");

// The `speed_zeros` of shaders/quadrature.glsl (std430): the factored speed of
// speed_error_bound.hpp as (x0, y0, x1, y1), (scale, count, squared, residual 4), (residual 0..3).
template <class Real>
struct alignas(4 * sizeof(Real)) speed_zeros_record {
    Real d[3][4];
    static speed_zeros_record of(const speed_zeros<Real>& z) {
        return {{{z.re[0], z.im[0], z.re[1], z.im[1]},
                 {z.scale, Real(z.count), Real(z.squared ? 1 : 0), z.residual[4]},
                 {z.residual[0], z.residual[1], z.residual[2], z.residual[3]}}};
    }
};
static_assert(sizeof(speed_zeros_record<double>) == 96 && sizeof(speed_zeros_record<float>) == 48, "std430 speed_zeros");

// What segment_arclength integrates for a record: its form rescaled by 2^-e with p0 dropped, and
// that form's factored speed (none for a record that is not finite, which the shader flags).
template <class Real>
speed_zeros_record<Real> speed_zeros_of(const curve_record<Real>& record) {
    cubic<Real, 3> c = record.to_cubic();
    int e = 0;
    try {
        e = scale_exponent(c);
    } catch (const std::domain_error&) {
        return speed_zeros_record<Real>::of(speed_zeros<Real>{});
    }
    c = c.times_power_of_two(-e);
    c.p[0] = vec<Real, 3>{};
    return speed_zeros_record<Real>::of(speed_function<Real, 3>(c).zeros);
}

// One per segment of an inversion batch, the `piece_info` of shaders/inverse.comp (std430): the
// piece integrals' rescaled segment, (minimum 0, minimum 1, count, e) and its factored speed.
template <class Real>
struct alignas(4 * sizeof(Real)) piece_info {
    curve_record<Real> s;
    Real m[4];
    speed_zeros_record<Real> z;
};
static_assert(sizeof(piece_info<double>) == 256 && sizeof(piece_info<float>) == 128, "std430 piece_info");

constexpr std::uint32_t binding_count = ARCBENCH_BINDING_COUNT;
constexpr std::uint32_t workgroup = ARCBENCH_WORKGROUP_SIZE;

enum class shader { evaluate, arclength, inverse };

const shaders::spirv& code_of(shader s, bool dbl) {
    switch (s) {
        case shader::evaluate: return dbl ? shaders::evaluate_f64 : shaders::evaluate_f32;
        case shader::arclength: return dbl ? shaders::arclength_f64 : shaders::arclength_f32;
        default: return dbl ? shaders::inverse_f64 : shaders::inverse_f32;
    }
}

// The Gauss-Kronrod pair as quadrature.glsl reads it: offsets, Kronrod weights, Gauss weights.
template <class Real, int Points>
std::vector<Real> rule_table() {
    const auto& r = gauss_kronrod_pair<Real, Points>::get();
    const std::size_t n = r.offset.size();
    std::vector<Real> t(3 * n);
    for (std::size_t i = 0; i < n; ++i) t[i] = r.offset[i], t[n + i] = r.kronrod_weight[i], t[2 * n + i] = r.gauss_weight[i];
    return t;
}

template <class Real>
std::vector<Real> rule_table(int points) {
    return with_gauss_kronrod_pair(points, [](auto pair) { return rule_table<Real, decltype(pair)::value>(); });
}

}  // namespace

struct gpu_batch::impl {
    const vulkan_context& ctx;
    VkDevice device;
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkCommandPool command_pool = VK_NULL_HANDLE;
    VkCommandBuffer command = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkQueryPool queries = VK_NULL_HANDLE;
    std::map<std::pair<int, std::vector<std::int32_t>>, VkPipeline> pipelines;  // (shader, precision; constants)
    std::map<int, VkShaderModule> modules;
    std::unique_ptr<buffer> dummy;
    // One buffer per binding, kept between calls and grown when too small: allocating fresh
    // memory per call made every call pay the first-touch page faults of its output (on
    // lavapipe, most of the evaluation kernel's time).
    std::array<std::unique_ptr<buffer>, binding_count> slots;
    VkResult injected = VK_SUCCESS;

    buffer& slot(std::uint32_t binding, std::size_t bytes) {
        auto& b = slots[binding];
        if (!b || b->size < bytes) {
            b.reset();
            b = std::make_unique<buffer>(ctx, bytes);
        }
        return *b;
    }

    explicit impl(const vulkan_context& c) : ctx(c), device(c.device()) {
        VkDescriptorSetLayoutBinding b[binding_count]{};
        for (std::uint32_t i = 0; i < binding_count; ++i) {
            b[i].binding = i;
            b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            b[i].descriptorCount = 1;
            b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        }
        VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        li.bindingCount = binding_count;
        li.pBindings = b;
        check(vkCreateDescriptorSetLayout(device, &li, nullptr, &set_layout), "creating a descriptor set layout");
        VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push_constants<double>)};
        VkPipelineLayoutCreateInfo pi{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pi.setLayoutCount = 1;
        pi.pSetLayouts = &set_layout;
        pi.pushConstantRangeCount = 1;
        pi.pPushConstantRanges = &range;
        check(vkCreatePipelineLayout(device, &pi, nullptr, &layout), "creating a pipeline layout");
        VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, binding_count};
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
        cp.queueFamilyIndex = c.queue_family();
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
        dummy = std::make_unique<buffer>(c, 16);
    }

    ~impl() {
        for (auto& b : slots) b.reset();
        dummy.reset();
        for (auto& [k, p] : pipelines) vkDestroyPipeline(device, p, nullptr);
        for (auto& [k, m] : modules) vkDestroyShaderModule(device, m, nullptr);
        if (queries) vkDestroyQueryPool(device, queries, nullptr);
        if (fence) vkDestroyFence(device, fence, nullptr);
        if (command_pool) vkDestroyCommandPool(device, command_pool, nullptr);
        if (pool) vkDestroyDescriptorPool(device, pool, nullptr);
        if (layout) vkDestroyPipelineLayout(device, layout, nullptr);
        if (set_layout) vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    }

    // The pipeline of `s` in the given precision, with specialization constants 0, 1, ... = values
    // (ARCBENCH_SPEC_VARIANT, ARCBENCH_SPEC_RULE_POINTS, ARCBENCH_SPEC_RULE_PADDED).
    VkPipeline pipeline(shader s, bool dbl, const std::vector<std::int32_t>& values) {
        const int id = int(s) * 2 + int(dbl);
        const auto key = std::make_pair(id, values);
        if (auto it = pipelines.find(key); it != pipelines.end()) return it->second;
        VkShaderModule& module = modules[id];
        if (!module) {
            const auto& spv = code_of(s, dbl);
            VkShaderModuleCreateInfo si{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
            si.codeSize = spv.size;
            si.pCode = reinterpret_cast<const std::uint32_t*>(spv.data);
            check(vkCreateShaderModule(device, &si, nullptr, &module), "creating a shader module");
        }
        std::vector<VkSpecializationMapEntry> entries;
        for (std::uint32_t i = 0; i < values.size(); ++i)
            entries.push_back({i, std::uint32_t(i * sizeof(std::int32_t)), sizeof(std::int32_t)});
        VkSpecializationInfo spec{std::uint32_t(entries.size()), entries.data(), values.size() * sizeof(std::int32_t), values.data()};
        VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", &spec};
        ci.layout = layout;
        VkPipeline p = VK_NULL_HANDLE;
        check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "creating a compute pipeline");
        pipelines[key] = p;
        return p;
    }

    // Points the bindings named at these buffers, and every other binding at a dummy buffer.
    void bind(std::initializer_list<std::pair<std::uint32_t, const buffer*>> named) {
        std::array<const buffer*, binding_count> buffers{};
        for (const auto& [binding, b] : named) buffers[binding] = b;
        VkDescriptorBufferInfo bi[binding_count];
        VkWriteDescriptorSet w[binding_count]{};
        for (std::uint32_t i = 0; i < binding_count; ++i) {
            bi[i] = {(buffers[i] ? buffers[i] : dummy.get())->handle, 0, VK_WHOLE_SIZE};
            w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w[i].dstSet = set;
            w[i].dstBinding = i;
            w[i].descriptorCount = 1;
            w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w[i].pBufferInfo = &bi[i];
        }
        vkUpdateDescriptorSets(device, binding_count, w, 0, nullptr);
    }

    // Workgroups for `items` items: one invocation per item.  (The shaders' grid-stride loops
    // would allow fewer; capping lavapipe at 8 workgroups per hardware thread was measured to
    // halve evaluation throughput, 56 M against 102 M double points/s, so there is no cap.)
    std::uint32_t workgroups(std::size_t items) const {
        return std::uint32_t(std::max<std::size_t>(1, (items + workgroup - 1) / workgroup));
    }

    // dispatch() bound to one pipeline, for run_chunks.
    gpu_batch_dispatch dispatcher(VkPipeline pipe) {
        return [this, pipe](const void* push, std::uint32_t size, std::size_t items) { return dispatch(pipe, push, size, items); };
    }

    // Records, submits and waits for one dispatch of `items` items; returns its kernel time.
    double dispatch(VkPipeline pipe, const void* push, std::uint32_t push_size, std::size_t items) {
        VkCommandBuffer cb = command;
        check(vkResetCommandBuffer(cb, 0), "resetting a command buffer");
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(vkBeginCommandBuffer(cb, &begin), "recording commands");
        vkCmdResetQueryPool(cb, queries, 0, 2);
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cb, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_size, push);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
        vkCmdDispatch(cb, workgroups(items), 1, 1);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
        VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
        check(vkEndCommandBuffer(cb), "recording commands");
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cb;
        check(vkResetFences(device, 1, &fence), "resetting a fence");
        check(injected != VK_SUCCESS ? injected : vkQueueSubmit(ctx.queue(), 1, &si, fence), "submitting work");
        // A bounded wait (60 s), so that a hung device becomes an error, not a hang.
        check(vkWaitForFences(device, 1, &fence, VK_TRUE, 60ull * 1000 * 1000 * 1000), "waiting for the device");
        std::uint64_t stamps[2] = {0, 0};
        if (vkGetQueryPoolResults(device, queries, 0, 2, sizeof stamps, stamps, sizeof(std::uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS)
            return double(stamps[1] - stamps[0]) * ctx.info().timestamp_period_ns * 1e-9;
        return 0;
    }
};

gpu_batch::gpu_batch(vulkan_context& context, std::size_t max_chunk_items)
    : impl_(std::make_unique<impl>(context)), context_(context), max_chunk_items_(max_chunk_items), float64_(context.info().float64) {}

gpu_batch::~gpu_batch() = default;

void gpu_batch::inject_failure(VkResult r) { impl_->injected = r; }

template <class Real>
void gpu_batch::require_precision() const {
    if (std::is_same_v<Real, double> && !float64_)
        throw gpu_error(context_.info().name + ": the device has no float64 support (shaderFloat64); double precision needs it, float precision does not");
}

// Items per chunk: every per-item binding within maxStorageBufferRange, the workgroup count
// within its limit, and within max_chunk_items (tests).
std::size_t gpu_batch::chunk_items(std::size_t n, std::size_t largest_item_bytes) const {
    const auto& info = context_.info();
    std::size_t chunk = std::min<std::size_t>(info.max_storage_buffer_range / largest_item_bytes,
                                              std::size_t(info.max_workgroup_count_x) * workgroup);
    if (max_chunk_items_) chunk = std::min(chunk, max_chunk_items_);
    return std::max<std::size_t>(1, std::min(chunk, n));
}

namespace {
void require_one_binding(std::size_t bytes, const device_info& info, const char* what) {
    if (bytes > info.max_storage_buffer_range)
        throw gpu_error(std::string(what) + " (" + std::to_string(bytes) + " bytes) exceeds one storage-buffer binding (" +
                        std::to_string(info.max_storage_buffer_range) + " bytes)");
}
}  // namespace

namespace {
// The chunk loop of every operation: for each chunk of at most `chunk` items, upload(first, m)
// fills the per-item inputs, one dispatch runs with the push constants pc(m), and the m outputs
// are copied back from out_buf into out[first ..]; the kernel times and chunks add up in timing.
template <class Out, class Upload, class Push>
void run_chunks(gpu_batch_dispatch dispatch, std::size_t n, std::size_t chunk, Upload upload, Push pc, const buffer& out_buf,
                std::span<Out> out, gpu_timing& timing) {
    for (std::size_t first = 0; first < n; first += chunk) {
        const std::size_t m = std::min(chunk, n - first);
        upload(first, m);
        const auto push = pc(m);
        timing.kernel_seconds += dispatch(&push, sizeof push, m);
        std::memcpy(out.data() + first, out_buf.mapped, m * sizeof(Out));
        ++timing.chunks;
    }
}
}  // namespace

template <class Real>
gpu_timing gpu_batch::evaluate(std::span<const curve_record<Real>> curves, std::span<const std::uint32_t> index,
                               std::span<const Real> u, int order, std::span<point_record<Real>> out) {
    require_precision<Real>();
    if (order < 0 || order > 3) throw std::invalid_argument("the derivative order must be 0, 1, 2 or 3");
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    const std::size_t n = u.size();
    if (n == 0) return timing;
    require_one_binding(curves.size_bytes(), context_.info(), "the curve table");
    const std::size_t chunk = chunk_items(n, sizeof(point_record<Real>));
    buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, curves.size_bytes()),
           &index_buf = impl_->slot(ARCBENCH_BINDING_INDICES, chunk * sizeof(std::uint32_t)),
           &param_buf = impl_->slot(ARCBENCH_BINDING_PARAMS, chunk * sizeof(Real)),
           &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(point_record<Real>));
    std::memcpy(curve_buf.mapped, curves.data(), curves.size_bytes());
    impl_->bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_INDICES, &index_buf}, {ARCBENCH_BINDING_PARAMS, &param_buf},
                 {ARCBENCH_BINDING_OUT, &out_buf}});
    const VkPipeline pipe = impl_->pipeline(shader::evaluate, std::is_same_v<Real, double>, {order});
    run_chunks(impl_->dispatcher(pipe), n, chunk,
               [&](std::size_t first, std::size_t m) {
                   std::memcpy(index_buf.mapped, index.data() + first, m * sizeof(std::uint32_t));
                   std::memcpy(param_buf.mapped, u.data() + first, m * sizeof(Real));
               },
               [](std::size_t m) { return push_constants<Real>{std::uint32_t(m), 0, 0, 0, Real(0), Real(0), Real(0)}; },
               out_buf, out, timing);
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

template <class Real>
gpu_timing gpu_batch::stream_write(std::span<point_record<Real>> out) {
    require_precision<Real>();
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    const std::size_t n = out.size();
    if (n == 0) return timing;
    const std::size_t chunk = chunk_items(n, sizeof(point_record<Real>));
    buffer& out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(point_record<Real>));
    impl_->bind({{ARCBENCH_BINDING_OUT, &out_buf}});
    const VkPipeline pipe = impl_->pipeline(shader::evaluate, std::is_same_v<Real, double>, {-1});
    run_chunks(impl_->dispatcher(pipe), n, chunk, [](std::size_t, std::size_t) {},
               [](std::size_t m) { return push_constants<Real>{std::uint32_t(m), 0, 0, 0, Real(0), Real(0), Real(0)}; },
               out_buf, out, timing);
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

template <class Real>
gpu_timing gpu_batch::arclength(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                                std::span<scalar_result<Real>> out) {
    require_precision<Real>();
    using m = arclength_method;
    check_options(opt);
    const int points = opt.method == m::gauss ? opt.rule_points : 15;
    const std::vector<Real> rule = rule_table<Real>(points);
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    const std::size_t n = curves.size();
    if (n == 0) return timing;
    const std::size_t chunk = chunk_items(n, std::max(sizeof(curve_record<Real>), sizeof(speed_zeros_record<Real>)));
    buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, chunk * sizeof(curve_record<Real>)),
           &rule_buf = impl_->slot(ARCBENCH_BINDING_RULE, rule.size() * sizeof(Real)),
           &zeros_buf = impl_->slot(ARCBENCH_BINDING_ZEROS, chunk * sizeof(speed_zeros_record<Real>)),
           &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(scalar_result<Real>));
    std::memcpy(rule_buf.mapped, rule.data(), rule.size() * sizeof(Real));
    impl_->bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_RULE, &rule_buf}, {ARCBENCH_BINDING_ZEROS, &zeros_buf},
                 {ARCBENCH_BINDING_OUT, &out_buf}});
    const VkPipeline pipe = impl_->pipeline(shader::arclength, std::is_same_v<Real, double>,
                                            {int(opt.method), points, int(rule.size() / 3)});
    run_chunks(impl_->dispatcher(pipe), n, chunk,
               [&](std::size_t first, std::size_t k) {
                   std::memcpy(curve_buf.mapped, curves.data() + first, k * sizeof(curve_record<Real>));
                   // The factored speed of each rescaled curve, for the error bound (adaptive Gauss).
                   auto* zeros = static_cast<speed_zeros_record<Real>*>(zeros_buf.mapped);
                   if (opt.method == m::gauss)
                       for (std::size_t q = 0; q < k; ++q) zeros[q] = speed_zeros_of(curves[first + q]);
               },
               [&](std::size_t k) {
                   return push_constants<Real>{std::uint32_t(k), 0, opt.n, opt.max_depth, opt.tol.relative, opt.tol.absolute, opt.split_ratio};
               },
               out_buf, out, timing);
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

template <class Real>
gpu_timing gpu_batch::invert(const batch_inverse<Real>& inverse, std::span<const std::uint32_t> index, std::span<const Real> s,
                             inversion_method method, std::span<scalar_result<Real>> out) {
    std::vector<const arclength_inverse<Real, 3>*> inverses;
    for (std::size_t i = 0; i < inverse.size(); ++i) inverses.push_back(&inverse.curve(i));
    return invert<Real>(std::span<const arclength_inverse<Real, 3>* const>(inverses), index, s, method, out);
}

template <class Real>
gpu_timing gpu_batch::invert(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                             std::span<const Real> s, inversion_method method, std::span<scalar_result<Real>> out) {
    require_precision<Real>();
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    const std::size_t n = s.size();
    if (n == 0) return timing;
    // The CPU's set-up, as it is: rescaled segments, tolerances and node tables.
    std::vector<curve_record<Real>> curves;
    std::vector<inverse_info<Real>> infos;
    std::vector<piece_info<Real>> pieces;
    std::vector<Real> nodes;
    for (const auto* inv : inverses) {
        const auto st = inv->scaled();
        inverse_info<Real> info{};
        info.t[0] = st.tolerance;
        info.t[1] = st.piece_tolerance;
        info.t[2] = st.length;
        info.t[3] = st.interpolation_bound;
        info.i[0] = st.scale;
        info.i[1] = std::int32_t(nodes.size());
        info.i[2] = st.table_size;
        info.i[3] = st.max_iterations;
        info.j[0] = st.out_of_range_is_error ? 1 : 0;
        info.j[1] = std::int32_t(st.curve.size());
        info.j[2] = std::int32_t(curves.size());
        if (nodes.size() + st.nodes.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
            throw gpu_error("the inversion tables are too large for one dispatch");
        for (const auto& seg : st.curve.segments) curves.push_back(curve_record<Real>::from(seg));
        for (const auto& p : st.pieces)
            pieces.push_back({curve_record<Real>::from(p.s), {p.minima[0], p.minima[1], Real(p.count), Real(p.e)},
                              speed_zeros_record<Real>::of(p.f.zeros)});
        nodes.insert(nodes.end(), st.nodes.begin(), st.nodes.end());
        infos.push_back(info);
    }
    const auto& dev = context_.info();
    require_one_binding(curves.size() * sizeof(curve_record<Real>), dev, "the curve table");
    require_one_binding(nodes.size() * sizeof(Real), dev, "the inversion node tables");
    require_one_binding(pieces.size() * sizeof(piece_info<Real>), dev, "the inversion piece set-up");
    const std::vector<Real> rule = rule_table<Real>(15);
    const std::size_t chunk = chunk_items(n, sizeof(scalar_result<Real>));
    buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, curves.size() * sizeof(curve_record<Real>)),
           &rule_buf = impl_->slot(ARCBENCH_BINDING_RULE, rule.size() * sizeof(Real)),
           &info_buf = impl_->slot(ARCBENCH_BINDING_INFO, infos.size() * sizeof(inverse_info<Real>)),
           &node_buf = impl_->slot(ARCBENCH_BINDING_NODES, nodes.size() * sizeof(Real)),
           &index_buf = impl_->slot(ARCBENCH_BINDING_INDICES, chunk * sizeof(std::uint32_t)),
           &s_buf = impl_->slot(ARCBENCH_BINDING_PARAMS, chunk * sizeof(Real)),
           &piece_buf = impl_->slot(ARCBENCH_BINDING_PIECES, pieces.size() * sizeof(piece_info<Real>)),
           &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(scalar_result<Real>));
    std::memcpy(curve_buf.mapped, curves.data(), curves.size() * sizeof(curve_record<Real>));
    std::memcpy(rule_buf.mapped, rule.data(), rule.size() * sizeof(Real));
    std::memcpy(info_buf.mapped, infos.data(), infos.size() * sizeof(inverse_info<Real>));
    std::memcpy(node_buf.mapped, nodes.data(), nodes.size() * sizeof(Real));
    std::memcpy(piece_buf.mapped, pieces.data(), pieces.size() * sizeof(piece_info<Real>));
    impl_->bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_RULE, &rule_buf}, {ARCBENCH_BINDING_INFO, &info_buf},
                 {ARCBENCH_BINDING_NODES, &node_buf}, {ARCBENCH_BINDING_INDICES, &index_buf}, {ARCBENCH_BINDING_PARAMS, &s_buf},
                 {ARCBENCH_BINDING_PIECES, &piece_buf}, {ARCBENCH_BINDING_OUT, &out_buf}});
    const VkPipeline pipe = impl_->pipeline(shader::inverse, std::is_same_v<Real, double>, {int(method), 15, int(rule.size() / 3)});
    const arclength_options<Real> piece_options;  // the pieces' depth and split ratio, as on the CPU
    run_chunks(impl_->dispatcher(pipe), n, chunk,
               [&](std::size_t first, std::size_t k) {
                   for (std::size_t q = 0; q < k; ++q)
                       if (index[first + q] >= inverses.size())
                           throw std::out_of_range("a query names curve " + std::to_string(index[first + q]) + " of " +
                                                   std::to_string(inverses.size()));
                   std::memcpy(index_buf.mapped, index.data() + first, k * sizeof(std::uint32_t));
                   std::memcpy(s_buf.mapped, s.data() + first, k * sizeof(Real));
               },
               [&](std::size_t k) {
                   return push_constants<Real>{std::uint32_t(k), 0, 0, piece_options.max_depth, Real(0), Real(0), piece_options.split_ratio};
               },
               out_buf, out, timing);
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

#define ARCBENCH_GPU_INSTANTIATE(Real)                                                                                     \
    template gpu_timing gpu_batch::evaluate<Real>(std::span<const curve_record<Real>>, std::span<const std::uint32_t>,     \
                                                  std::span<const Real>, int, std::span<point_record<Real>>);              \
    template gpu_timing gpu_batch::stream_write<Real>(std::span<point_record<Real>>);                                      \
    template gpu_timing gpu_batch::arclength<Real>(std::span<const curve_record<Real>>, const arclength_options<Real>&,    \
                                                   std::span<scalar_result<Real>>);                                        \
    template gpu_timing gpu_batch::invert<Real>(const batch_inverse<Real>&, std::span<const std::uint32_t>,                \
                                                std::span<const Real>, inversion_method, std::span<scalar_result<Real>>);  \
    template gpu_timing gpu_batch::invert<Real>(std::span<const arclength_inverse<Real, 3>* const>,                        \
                                                std::span<const std::uint32_t>, std::span<const Real>, inversion_method,   \
                                                std::span<scalar_result<Real>>);
ARCBENCH_GPU_INSTANTIATE(float)
ARCBENCH_GPU_INSTANTIATE(double)

}  // namespace arcbench::gpu
