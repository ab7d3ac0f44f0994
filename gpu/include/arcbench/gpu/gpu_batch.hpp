// gpu_batch.hpp: batch operations on the Vulkan device, in the layout of cpu/batch.hpp.
//
// Operations: evaluate (shaders/evaluate.comp), arclength by every method (arclength.comp) and
// inversion by bisection, Newton or table (inverse.comp), each the twin of the CPU batch
// operation of the same name, in the same order of operations.
//
// Layers, each in its own file: vulkan_context (instance, device selection, queue), then in
// gpu/src buffer.hpp (host-visible, coherent storage buffers: lavapipe has only such memory; on
// a discrete GPU this trades bandwidth for simplicity, a known limit), pipeline_cache.hpp (the
// shared descriptor set and layout, shader modules and pipelines from the SPIR-V embedded at
// build time), submission.hpp (record, submit, wait, timestamps) and records.hpp (the std430
// records and push constants); the operations below sit on top, with the bindings, codes and
// limits of batch_contract.h.  Batches larger than a storage-buffer binding
// (maxStorageBufferRange; 128 MiB on lavapipe) or than the workgroup-count limit are split into
// chunks transparently; `max_chunk_items` lowers the chunk size for tests.  Timing: kernel time
// from timestamp queries and wall-clock time with the transfers, reported separately.  The
// engine interface over these operations is vulkan_engine.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "arcbench/batch.hpp"
#include "arcbench/gpu/vulkan_context.hpp"

namespace arcbench::gpu {

struct gpu_timing {
    double kernel_seconds = 0;  // sum of the dispatches, from timestamps
    double wall_seconds = 0;    // including uploads and downloads
    std::size_t chunks = 0;
};

class gpu_batch {
public:
    explicit gpu_batch(vulkan_context& context, std::size_t max_chunk_items = 0);
    ~gpu_batch();
    gpu_batch(const gpu_batch&) = delete;
    gpu_batch& operator=(const gpu_batch&) = delete;

    // out[i] = derivative `order` of curves[index[i]] at u[i]; the GPU twin of batch_evaluate.
    // double needs shaderFloat64 (gpu_error otherwise); order is 0..3 (std::invalid_argument).
    template <class Real>
    gpu_timing evaluate(std::span<const curve_record<Real>> curves, std::span<const std::uint32_t> index,
                        std::span<const Real> u, int order, std::span<point_record<Real>> out);

    // The device's streaming-write roofline for evaluate: out[i] = (j, j, j, 0), j = i minus the
    // first item of i's chunk, written by the evaluation pipeline with nothing read or computed
    // (ORDER -1 of shaders/evaluate.comp).  For the benchmarks.
    template <class Real>
    gpu_timing stream_write(std::span<point_record<Real>> out);

    // out[i] = the length of curves[i] by the method of `opt`; the GPU twin of batch_arclength.
    // Throws std::invalid_argument for options the CPU rejects (odd Simpson n, ...).
    template <class Real>
    gpu_timing arclength(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                         std::span<scalar_result<Real>> out);

    // out[i] = U with s(U) = s[i] on curve index[i] of `inverse` (whose tables the CPU built);
    // the GPU twin of batch_inverse::invert.  A NaN s, or one out of range under the error
    // policy, gets status 2 and a NaN U.
    template <class Real>
    gpu_timing invert(const batch_inverse<Real>& inverse, std::span<const std::uint32_t> index, std::span<const Real> s,
                      inversion_method method, std::span<scalar_result<Real>> out);
    // The same for splines of any number of segments (U is then global, 0..n), as
    // arclength_inverse::invert.
    template <class Real>
    gpu_timing invert(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                      std::span<const Real> s, inversion_method method, std::span<scalar_result<Real>> out);

    // For tests: behave as if the device had no float64 support.
    void pretend_no_float64() { float64_ = false; }
    // For tests: the next submissions fail with `r` (VK_ERROR_DEVICE_LOST, ...), as a lost or
    // exhausted device would make them.
    void inject_failure(VkResult r);

private:
    struct impl;
    std::unique_ptr<impl> impl_;
    vulkan_context& context_;
    std::size_t max_chunk_items_;
    bool float64_;

    template <class Real>
    void require_precision() const;
    template <class Real>
    gpu_timing gauss_legendre_lengths(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                                      std::span<scalar_result<Real>> out);
    std::size_t chunk_items(std::size_t n, std::size_t largest_item_bytes) const;
};

}  // namespace arcbench::gpu
