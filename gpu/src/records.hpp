// records.hpp: the std430 records gpu_batch uploads besides batch.hpp's (the shaders' structs
// of the same names), the push constants from batch_contract.h's field list, and the rule
// tables, each checked for its std430 size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "arcbench/batch.hpp"
#include "arcbench/batch_contract.h"

namespace arcbench::gpu {

// The push constants of every shader (the `Push` block of shaders/*.comp), from the one field
// list of batch_contract.h.
template <class Real>
struct push_constants {
    ARCBENCH_PUSH_CONSTANTS(std::uint32_t, std::int32_t, Real)
};
static_assert(sizeof(push_constants<double>) == 40 && offsetof(push_constants<double>, rel) == 16, "std430 Push (double)");
static_assert(sizeof(push_constants<float>) == 28 && offsetof(push_constants<float>, rel) == 16, "std430 Push (float)");

// One per curve of an inversion batch, the `inverse_info` of shaders/inverse.comp (std430), from
// batch_contract.h's field list.
template <class Real>
struct alignas(4 * sizeof(Real)) inverse_info {
    ARCBENCH_INVERSE_INFO(Real, std::int32_t)
};
static_assert(sizeof(inverse_info<double>) == 64 && sizeof(inverse_info<float>) == 48, "std430 inverse_info");

// The `speed_zeros` of shaders/quadrature.glsl (std430): the factored speed of
// speed_error_bound.hpp as (x0, y0, x1, y1), (scale, count, squared, residual 4), (residual 0..3),
// (radius 0, radius 1, 0, 0), with -1 for a radius that is not finite (so that no shader depends on
// a device's infinities).
template <class Real>
struct alignas(4 * sizeof(Real)) speed_zeros_record {
    ARCBENCH_SPEED_ZEROS(lanes4<Real>)
    static speed_zeros_record of(const speed_zeros<Real>& f) {
        const auto radius = [](const Real& r) { return r < std::numeric_limits<Real>::infinity() ? r : Real(-1); };
        return {{{f.re[0], f.im[0], f.re[1], f.im[1]}},
                {{f.scale, Real(f.count), Real(f.squared ? 1 : 0), f.residual[4]}},
                {{f.residual[0], f.residual[1], f.residual[2], f.residual[3]}},
                {{radius(f.radius[0]), radius(f.radius[1]), Real(0), Real(0)}}};
    }
};
static_assert(sizeof(speed_zeros_record<double>) == 128 && sizeof(speed_zeros_record<float>) == 64, "std430 speed_zeros");

// What segment_arclength integrates for a record: its form rescaled by 2^-e with p0 dropped, and
// that form's factored speed (none for a record that is not finite, which the shader flags).
template <class Real>
speed_zeros_record<Real> speed_zeros_of(const curve_record<Real>& record) {
    try {
        return speed_zeros_record<Real>::of(speed_function<Real, 3>(scaled_segment<Real, 3>(record.to_cubic()).s).zeros);
    } catch (const std::domain_error&) {
        return speed_zeros_record<Real>::of(speed_zeros<Real>{});
    }
}

// One per segment of an inversion batch, the `piece_info` of shaders/inverse.comp (std430): the
// piece integrals' rescaled segment, (minimum 0, minimum 1, count, e) and its factored speed.
template <class Real>
struct alignas(4 * sizeof(Real)) piece_info {
    ARCBENCH_PIECE_INFO(curve_record<Real>, lanes4<Real>, speed_zeros_record<Real>)
};
static_assert(sizeof(piece_info<double>) == 288 && sizeof(piece_info<float>) == 144, "std430 piece_info");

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

// One panel of a bounded Gauss-Legendre plan, the `gauss_legendre_panel` of
// shaders/gauss_legendre.comp (std430): (a, b, 0, 0), (curve, rule offset, order, 0).
template <class Real>
struct alignas(4 * sizeof(Real)) gauss_legendre_panel_record {
    ARCBENCH_GAUSS_LEGENDRE_PANEL(lanes4<Real>, lanes4<std::int32_t>)
};
static_assert(sizeof(gauss_legendre_panel_record<double>) == 64 && sizeof(gauss_legendre_panel_record<float>) == 32,
              "std430 gauss_legendre_panel");

// The ladder of gauss_legendre.hpp as gauss_legendre.comp reads it: per order, its nodes then its
// weights; offsets[i] is where order i starts.
template <class Real>
std::vector<Real> gauss_legendre_table(std::vector<std::int32_t>& offsets) {
    std::vector<Real> t;
    offsets.clear();
    for (const auto& rule : gauss_legendre_ladder<Real>()) {
        offsets.push_back(std::int32_t(t.size()));
        t.insert(t.end(), rule.x, rule.x + rule.n);
        t.insert(t.end(), rule.w, rule.w + rule.n);
    }
    return t;
}

}  // namespace arcbench::gpu
