// vulkan_engine.hpp: the Vulkan backend behind the engine interface (engine.hpp), and the one
// place where the harness turns a backend name into an engine.
//
// It owns the device (vulkan_context) and its batch operations (gpu_batch), and decodes their
// records into the library's result types by batch.hpp's length_of_record and
// inversion_of_record, the inverses of what the CPU batch engine writes.  The kernel and wall
// times of the last operation are kept for the benchmarks (last_timing).
#pragma once

#include <memory>
#include <string>

#include "arcbench/cpu_engine.hpp"
#include "arcbench/engine.hpp"
#include "arcbench/gpu/gpu_batch.hpp"
#include "arcbench/gpu/vulkan_context.hpp"

namespace arcbench::gpu {

class vulkan_engine final : public engine {
public:
    // `selector` as vulkan_context's: "" (automatic, or ARCBENCH_VULKAN_DEVICE), an index, or a
    // substring of a device name.  Throws gpu_error when no such device can be opened.
    explicit vulkan_engine(const std::string& selector = "");

    std::string name() const override { return context_->info().name; }
    vulkan_context& context() { return *context_; }
    gpu_batch& batch() { return *batch_; }
    const gpu_timing& last_timing() const { return timing_; }

    void evaluate(std::span<const curve_record<float>> curves, std::span<const std::uint32_t> index, std::span<const float> u,
                  int order, std::span<point_record<float>> out) override;
    void evaluate(std::span<const curve_record<double>> curves, std::span<const std::uint32_t> index, std::span<const double> u,
                  int order, std::span<point_record<double>> out) override;
    void segment_lengths(std::span<const curve_record<float>> curves, const arclength_options<float>& opt,
                         std::span<quadrature_result<float>> out) override;
    void segment_lengths(std::span<const curve_record<double>> curves, const arclength_options<double>& opt,
                         std::span<quadrature_result<double>> out) override;
    void invert(std::span<const arclength_inverse<float, 3>* const> inverses, std::span<const std::uint32_t> index,
                std::span<const float> s, inversion_method method, std::span<inversion_result<float>> out) override;
    void invert(std::span<const arclength_inverse<double, 3>* const> inverses, std::span<const std::uint32_t> index,
                std::span<const double> s, inversion_method method, std::span<inversion_result<double>> out) override;

private:
    template <class Real>
    void lengths(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt, std::span<quadrature_result<Real>> out);
    template <class Real>
    void answers(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                 std::span<const Real> s, inversion_method method, std::span<inversion_result<Real>> out);
    std::unique_ptr<vulkan_context> context_;
    std::unique_ptr<gpu_batch> batch_;
    gpu_timing timing_;
};

// The engine of a backend: cpu_engine(threads), or vulkan_engine(device) (gpu_error when no
// Vulkan device can be opened).
std::unique_ptr<engine> open_engine(backend b, const std::string& device = "", int threads = 0);

}  // namespace arcbench::gpu
