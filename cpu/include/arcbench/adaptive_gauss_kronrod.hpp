// adaptive_gauss_kronrod.hpp: adaptive Gauss-Kronrod (7, 15) quadrature with an error estimate
// that knows where it stops meaning anything.
//
// Rule.  On [a, b] with centre c and half-width h, the 15-point Kronrod extension K of the
// 7-point Gauss rule G shares G's nodes; the nodes and weights are Boost.Math's tables
// (boost/math/quadrature/gauss_kronrod.hpp and gauss.hpp, after Kronrod 1965 and QUADPACK's
// qk15), so the rule is available in every precision Boost supports.
//
// Error estimate of one interval (QUADPACK, Piessens, de Doncker-Kapenga, Ueberhuber and Kahaner,
// "QUADPACK: A Subroutine Package for Automatic Integration", Springer 1983, routine qk15):
//   e      = |K - G| h,
//   resasc = h sum_k w_k |f_k - K/2|     (an L1 measure of the variation of f),
//   e      = resasc min(1, (200 e / resasc)^(3/2)),
// which models the true error of K, far below |K - G| for smooth f (K is exact to degree 22, G
// to degree 13).  Then the roundoff floor: the computed K carries a relative error of a few ulps
// of resabs = h sum_k w_k |f_k| (each speed evaluation is a dot product and a square root, a
// couple of ulps; the 15-term weighted sum adds at most 15 ulps and typically about 4), so an
// estimate below
//   floor = roundoff_floor_ulps * eps * resabs,   roundoff_floor_ulps = 8,
// is meaningless: the estimate is raised to it.  (QUADPACK uses 50 eps, which would make 1e-14
// relative unreachable in double; with 8, arclength_test finds no estimate below the true error
// on its hard-curve set, 56 cases from 1e-6 to 1e-14.  Smaller multiples have not been studied.)
//
// Adaptivity.  Depth-first bisection with a fixed-size stack (so that the same algorithm runs in
// a shader) and an error budget: the absolute tolerance T = max(abs, rel |L0|), with L0 the
// first estimate, is spent left to right; an interval of width w is accepted when its estimate is
// at most the unspent budget times w / (unvisited width), so budget that early intervals did not
// need passes on to later ones.  An interval is also accepted, and the result flagged, when its
// estimate is at the roundoff floor (halving it cannot help: the halves' floors add up to the
// same) or when it is at the maximum depth.  Boost's recursive gauss_kronrod, by contrast, tests
// |K - G| against the tolerance and so, below about 1e-14 relative in double, recurses to its
// maximum depth chasing an estimate that roundoff keeps above the tolerance.
//
// Contract: f is finite on [a, b]; breakpoints (strictly increasing, inside [a, b]) are split at
// before anything else, so that kinks sitting there cost nothing.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// Nodes (non-negative half, node 0 is the centre) and weights of the (7, 15) pair.
template <class Real>
struct gauss_kronrod_15 {
    std::array<Real, 8> node{};
    std::array<Real, 8> kronrod_weight{};
    std::array<Real, 4> gauss_weight{};  // for node[0], node[2], node[4], node[6]

    static const gauss_kronrod_15& get() {
        static const gauss_kronrod_15 rule = [] {
            gauss_kronrod_15 r;
            const auto& x = boost::math::quadrature::gauss_kronrod<Real, 15>::abscissa();
            const auto& wk = boost::math::quadrature::gauss_kronrod<Real, 15>::weights();
            const auto& wg = boost::math::quadrature::gauss<Real, 7>::weights();
            for (int i = 0; i < 8; ++i) r.node[i] = x[i], r.kronrod_weight[i] = wk[i];
            for (int i = 0; i < 4; ++i) r.gauss_weight[i] = wg[i];
            return r;
        }();
        return rule;
    }
};

// See the file comment; the constants are part of the method's definition.
inline constexpr int roundoff_floor_ulps = 8;
inline constexpr int quadpack_scale = 200;
inline constexpr int default_max_depth = 30;
inline constexpr int gauss_kronrod_stack_size = 64;

// No default member initializers: the fixed-size stack of these is not zeroed on every call.
template <class Real>
struct gauss_kronrod_interval {
    Real a, b;
    Real value, error, floor;
    int depth;
};

// One application of the (7, 15) pair on [a, b], with QUADPACK's estimate and the roundoff floor.
template <class Real, class F>
gauss_kronrod_interval<Real> gauss_kronrod_15_rule(F& f, const Real& a, const Real& b) {
    using std::abs;
    using std::sqrt;
    const auto& rule = gauss_kronrod_15<Real>::get();
    const Real centre = (a + b) / Real(2), half = (b - a) / Real(2);
    // All abscissae first, then the integrand in one loop: independent evaluations that the
    // compiler can vectorize when f inlines (the speed of a cubic does).
    Real x[15], fv[15];
    x[0] = centre;
    for (int j = 1; j < 8; ++j) {
        const Real dx = half * rule.node[j];
        x[2 * j - 1] = centre - dx;
        x[2 * j] = centre + dx;
    }
    for (int i = 0; i < 15; ++i) fv[i] = f(x[i]);
    Real kronrod = rule.kronrod_weight[0] * fv[0];
    Real gauss = rule.gauss_weight[0] * fv[0];
    Real resabs = abs(kronrod);
    for (int j = 1; j < 8; ++j) {
        const Real pair = fv[2 * j - 1] + fv[2 * j];
        kronrod += rule.kronrod_weight[j] * pair;
        resabs += rule.kronrod_weight[j] * (abs(fv[2 * j - 1]) + abs(fv[2 * j]));
        if (j % 2 == 0) gauss += rule.gauss_weight[j / 2] * pair;
    }
    const Real mean = kronrod / Real(2);
    Real resasc = rule.kronrod_weight[0] * abs(fv[0] - mean);
    for (int j = 1; j < 8; ++j)
        resasc += rule.kronrod_weight[j] * (abs(fv[2 * j - 1] - mean) + abs(fv[2 * j] - mean));

    const Real width = abs(half);
    gauss_kronrod_interval<Real> r;
    r.depth = 0;
    r.a = a;
    r.b = b;
    r.value = kronrod * half;
    resabs *= width;
    resasc *= width;
    Real err = abs((kronrod - gauss) * half);
    if (resasc != Real(0) && err != Real(0)) {
        const Real t = Real(quadpack_scale) * err / resasc;
        err = t < Real(1) ? resasc * t * sqrt(t) : resasc;
    }
    r.floor = Real(roundoff_floor_ulps) * std::numeric_limits<Real>::epsilon() * resabs;
    r.error = err > r.floor ? err : r.floor;
    return r;
}

// Adaptive integration of f over [a, b], split first at `breakpoints` (count entries).
template <class Real, class F>
quadrature_result<Real> adaptive_gauss_kronrod(F&& f, const Real& a, const Real& b, const tolerance<Real>& tol,
                                               const Real* breakpoints = nullptr, int count = 0,
                                               int max_depth = default_max_depth) {
    using std::abs;
    quadrature_result<Real> result;
    result.status = quadrature_status::converged;
    if (!(b > a)) return result;  // empty interval: exactly zero
    max_depth = std::clamp(max_depth, 0, gauss_kronrod_stack_size - 8);

    gauss_kronrod_interval<Real> stack[gauss_kronrod_stack_size];
    int top = 0;
    Real first_estimate(0);
    // Pieces pushed right to left, so that they are visited left to right.
    for (int k = count; k >= 0; --k) {
        const Real lo = k == 0 ? a : breakpoints[k - 1];
        const Real hi = k == count ? b : breakpoints[k];
        if (!(hi > lo)) continue;
        stack[top] = gauss_kronrod_15_rule(f, lo, hi);
        first_estimate += stack[top].value;
        ++top;
        result.evaluations += 15;
    }

    const Real total_tol = std::max(tol.absolute, tol.relative * abs(first_estimate));
    Real budget = total_tol;
    Real unvisited = b - a;
    compensated_sum<Real> sum, error;
    bool hit_floor = false, hit_depth = false;
    while (top > 0) {
        const gauss_kronrod_interval<Real> iv = stack[--top];
        const Real width = iv.b - iv.a;
        const Real allowance = unvisited > Real(0) ? budget * (width / unvisited) : budget;
        const Real mid = (iv.a + iv.b) / Real(2);
        const bool at_floor = iv.error <= iv.floor;
        const bool too_deep = iv.depth >= max_depth || !(mid > iv.a && mid < iv.b);
        if (iv.error <= allowance || at_floor || too_deep) {
            if (iv.error > allowance) (at_floor ? hit_floor : hit_depth) = true;
            sum.add(iv.value);
            error.add(iv.error);
            budget = std::max(Real(0), budget - iv.error);
            unvisited -= width;
            continue;
        }
        auto left = gauss_kronrod_15_rule(f, iv.a, mid);
        auto right = gauss_kronrod_15_rule(f, mid, iv.b);
        left.depth = right.depth = iv.depth + 1;
        stack[top++] = right;
        stack[top++] = left;
        result.evaluations += 30;
        ++result.subdivisions;
    }
    result.value = sum.value();
    result.error_estimate = error.value();
    if (result.error_estimate > total_tol)
        result.status = hit_depth ? quadrature_status::max_depth
                                  : (hit_floor ? quadrature_status::roundoff_limited : quadrature_status::converged);
    return result;
}

}  // namespace arcbench
