// vulkan_engine.cpp: see vulkan_engine.hpp.
#include "arcbench/gpu/vulkan_engine.hpp"

#include <stdexcept>
#include <vector>

namespace arcbench::gpu {

vulkan_engine::vulkan_engine(const std::string& selector)
    : context_(std::make_unique<vulkan_context>(selector)), batch_(std::make_unique<gpu_batch>(*context_)) {}

void vulkan_engine::evaluate(std::span<const curve_record<float>> curves, std::span<const std::uint32_t> index,
                             std::span<const float> u, int order, std::span<point_record<float>> out) {
    timing_ = batch_->evaluate<float>(curves, index, u, order, out);
}
void vulkan_engine::evaluate(std::span<const curve_record<double>> curves, std::span<const std::uint32_t> index,
                             std::span<const double> u, int order, std::span<point_record<double>> out) {
    timing_ = batch_->evaluate<double>(curves, index, u, order, out);
}

template <class Real>
void vulkan_engine::lengths(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                            std::span<quadrature_result<Real>> out) {
    std::vector<scalar_result<Real>> records(curves.size());
    timing_ = batch_->arclength<Real>(curves, opt, records);
    const bool adaptive = is_adaptive(opt.method);
    for (std::size_t i = 0; i < records.size(); ++i) out[i] = length_of_record(records[i], adaptive);
}
void vulkan_engine::segment_lengths(std::span<const curve_record<float>> curves, const arclength_options<float>& opt,
                                    std::span<quadrature_result<float>> out) {
    lengths(curves, opt, out);
}
void vulkan_engine::segment_lengths(std::span<const curve_record<double>> curves, const arclength_options<double>& opt,
                                    std::span<quadrature_result<double>> out) {
    lengths(curves, opt, out);
}

template <class Real>
void vulkan_engine::answers(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                            std::span<const Real> s, inversion_method method, std::span<inversion_result<Real>> out) {
    // inverse.comp integrates its pieces by adaptive Gauss (solve_bisection, solve_newton); an
    // inversion set up for bounded Gauss-Legendre pieces runs on the CPU engine.
    if (!has_gpu_twin(method))
        throw std::invalid_argument(std::string(to_string(method)) + " has no GPU twin (it runs on the cpu engine only)");
    for (const auto* inv : inverses)
        if (inv->options().quadrature != arclength_method::gauss)
            throw std::invalid_argument("the Vulkan engine's inversion integrates its pieces by gauss, not " +
                                        std::string(to_string(inv->options().quadrature)) + " (use the cpu backend)");
    std::vector<scalar_result<Real>> records(s.size());
    timing_ = batch_->invert<Real>(inverses, index, s, method, records);
    for (std::size_t i = 0; i < records.size(); ++i) out[i] = inversion_of_record(records[i], s[i], inverses[index[i]]->length());
}
void vulkan_engine::invert(std::span<const arclength_inverse<float, 3>* const> inverses, std::span<const std::uint32_t> index,
                           std::span<const float> s, inversion_method method, std::span<inversion_result<float>> out) {
    answers(inverses, index, s, method, out);
}
void vulkan_engine::invert(std::span<const arclength_inverse<double, 3>* const> inverses, std::span<const std::uint32_t> index,
                           std::span<const double> s, inversion_method method, std::span<inversion_result<double>> out) {
    answers(inverses, index, s, method, out);
}

std::unique_ptr<engine> open_engine(backend b, const std::string& device, int threads) {
    if (b == backend::gpu) return std::make_unique<vulkan_engine>(device);
    return std::make_unique<cpu_engine>(threads);
}

}  // namespace arcbench::gpu
