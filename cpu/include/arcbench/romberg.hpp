// romberg.hpp: arclength by Romberg integration of the speed, the strategy of Geometric Tools'
// curve length (Eberly, "Moving Along a Curve with Specified Speed", geometrictools.com, and
// GTE's Integration::Romberg, which its parametric curves call with order 8).
//
// With T_i the composite trapezoid rule on 2^i equal intervals of [a, b] (T_i reuses every node
// of T_(i-1) and adds the 2^(i-1) midpoints), Richardson's extrapolation
//   R(i, 0) = T_i,   R(i, j) = R(i, j-1) + (R(i, j-1) - R(i-1, j-1)) / (4^j - 1),
// removes the h^2, h^4, ... terms of the trapezoid's Euler-Maclaurin expansion (Romberg 1955;
// e.g. Davis and Rabinowitz, "Methods of Numerical Integration", 2nd ed., 1984, section 6.3).
// Order k takes the rows i = 0..k-1: 2^(k-1) intervals, 2^(k-1) + 1 speed evaluations, and the
// value R(k-1, k-1).  The error estimate is |R(k-1, k-1) - R(k-2, k-2)|, an estimate, not a
// bound (the expansion needs a smooth speed, which a cusp does not have); the status is
// not_adaptive.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "arcbench/quadrature_result.hpp"

namespace arcbench {

inline constexpr int romberg_max_order = 20;

inline void check_romberg_order(int k) {
    if (k < 1 || k > romberg_max_order)
        throw std::invalid_argument("romberg needs an order 1 <= n <= " + std::to_string(romberg_max_order) + ", got " + std::to_string(k));
}

template <class Real, class F>
quadrature_result<Real> romberg(F&& f, const Real& a, const Real& b, int order) {
    using std::abs;
    check_romberg_order(order);
    Real previous[romberg_max_order], row[romberg_max_order];
    const Real width = b - a;
    previous[0] = width / Real(2) * (f(a) + f(b));
    std::size_t evaluations = 2;
    Real estimate(0);
    for (int i = 1; i < order; ++i) {
        // T_i from T_(i-1) and the 2^(i-1) new midpoints.
        const long long added = 1LL << (i - 1);
        const Real h = width / Real(2 * added);
        compensated_sum<Real> mid;
        for (long long k = 0; k < added; ++k) mid.add(f(a + h * Real(2 * k + 1)));
        evaluations += std::size_t(added);
        row[0] = previous[0] / Real(2) + h * mid.value();
        Real power(4);
        for (int j = 1; j <= i; ++j, power *= Real(4)) row[j] = row[j - 1] + (row[j - 1] - previous[j - 1]) / (power - Real(1));
        estimate = abs(row[i] - previous[i - 1]);
        for (int j = 0; j <= i; ++j) previous[j] = row[j];
    }
    quadrature_result<Real> r;
    r.value = previous[order - 1];
    r.error_estimate = estimate;
    r.evaluations = evaluations;
    r.status = quadrature_status::not_adaptive;
    return r;
}

}  // namespace arcbench
