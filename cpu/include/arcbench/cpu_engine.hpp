// cpu_engine.hpp: the CPU batch engine (batch.hpp) behind the engine interface (engine.hpp):
// the same scalar code for every item, in parallel over `threads` cores (0: all), results
// bitwise identical for any thread count.
#pragma once

#include <string>

#include "arcbench/engine.hpp"

namespace arcbench {

class cpu_engine final : public engine {
public:
    explicit cpu_engine(int threads = 0) : threads_(threads) {}

    std::string name() const override { return "cpu, " + std::to_string(batch_threads(threads_)) + " threads"; }

    void evaluate(std::span<const curve_record<float>> curves, std::span<const std::uint32_t> index, std::span<const float> u,
                  int order, std::span<point_record<float>> out) override {
        batch_evaluate<float>(curves, index, u, order, out, threads_);
    }
    void evaluate(std::span<const curve_record<double>> curves, std::span<const std::uint32_t> index, std::span<const double> u,
                  int order, std::span<point_record<double>> out) override {
        batch_evaluate<double>(curves, index, u, order, out, threads_);
    }

    void segment_lengths(std::span<const curve_record<float>> curves, const arclength_options<float>& opt,
                         std::span<quadrature_result<float>> out) override {
        lengths(curves, opt, out);
    }
    void segment_lengths(std::span<const curve_record<double>> curves, const arclength_options<double>& opt,
                         std::span<quadrature_result<double>> out) override {
        lengths(curves, opt, out);
    }

    void invert(std::span<const arclength_inverse<float, 3>* const> inverses, std::span<const std::uint32_t> index,
                std::span<const float> s, inversion_method method, std::span<inversion_result<float>> out) override {
        answers(inverses, index, s, method, out);
    }
    void invert(std::span<const arclength_inverse<double, 3>* const> inverses, std::span<const std::uint32_t> index,
                std::span<const double> s, inversion_method method, std::span<inversion_result<double>> out) override {
        answers(inverses, index, s, method, out);
    }

private:
    template <class Real>
    void lengths(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt, std::span<quadrature_result<Real>> out) {
        detail::for_each_length(curves, opt, threads_, [&](std::size_t i, const quadrature_result<Real>& r) { out[i] = r; });
    }
    template <class Real>
    void answers(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                 std::span<const Real> s, inversion_method method, std::span<inversion_result<Real>> out) {
        detail::for_each_inversion<Real>([&](std::uint32_t c) -> const arclength_inverse<Real, 3>& { return *inverses[c]; }, index, s,
                                         method, threads_, [&](std::size_t i, const inversion_result<Real>& r) { out[i] = r; });
    }
    int threads_;
};

}  // namespace arcbench
