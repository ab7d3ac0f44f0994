// adaptive_gauss_kronrod.hpp: adaptive Gauss-Kronrod quadrature, with any of Boost's pairs from
// (7, 15) to (30, 61), and an error estimate that knows where it stops meaning anything.
//
// Rule.  On [a, b] with centre c and half-width h, the (2m + 1)-point Kronrod extension K of the
// m-point Gauss rule G shares G's nodes; the nodes and weights are Boost.Math's tables
// (boost/math/quadrature/gauss_kronrod.hpp and gauss.hpp, after Kronrod 1965 and QUADPACK's
// qk15 .. qk61), so the rule is available in every precision Boost supports.
//
// Error of one interval.  For the speed of a cubic (speed_function), a bound, not an estimate:
//   error = truncation + floor,
//   truncation = the a-priori bound of speed_error_bound.hpp for K, which is symmetric, whose
//                weights are positive (checked when the tables are built) and which integrates
//                polynomials of degree 3m + 1 exactly (Kronrod 1965; 3m + 2 for odd m, so
//                3m + 1 is safe);
//   floor      = the bound on the rounding of the computed K (speed_rounding_bound, same file),
//                which includes the rounding of each speed evaluation;
// and the interval is at its floor, where halving cannot help, when the truncation bound is at
// most the floor plus its own irreducible part (the bound on |f - f0|, which like the rounding
// bound is proportional to the width).
// So an accepted interval's error is proven, to within the rounding of the bound's own
// arithmetic (relative, a few ulps of the bound), and the sum of the intervals' errors bounds the
// error of the result: the status converged means the tolerance is met.
// For any other integrand (no truncation_bound), QUADPACK's estimate (Piessens, de
// Doncker-Kapenga, Ueberhuber and Kahaner, "QUADPACK", Springer 1983, routine qk15):
//   e = resasc min(1, (200 |K - G| h / resasc)^(3/2)),  resasc = h sum_k w_k |f_k - K/2|,
// raised to the floor 8 eps resabs; an estimate, not a bound.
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
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// The Gauss-Kronrod pair with `Points` Kronrod points: Points = 2m + 1 Kronrod nodes extend
// the m-point Gauss rule, whose nodes are the Kronrod nodes of odd index (m even) or of even
// index, the centre included (m odd), in Boost's ordering of the non-negative nodes.  Stored in
// the layout the rule evaluates: offset[0] = 0 (the centre), offset[j] = -node[j] and
// offset[half_count - 1 + j] = +node[j]; weights alike, the Gauss weight zero at Kronrod-only
// nodes, and everything padded with zeros to a multiple of `lanes` for the reductions.
template <class Real, int Points>
struct gauss_kronrod_pair {
    static constexpr int lanes = 4;
    static constexpr int half_count = (Points + 1) / 2;
    static constexpr int gauss_count = (Points - 1) / 2;
    static constexpr bool gauss_has_centre = gauss_count % 2 == 1;
    static constexpr int padded = (Points + lanes - 1) / lanes * lanes;
    std::array<Real, padded> offset{}, kronrod_weight{}, gauss_weight{};

    static const gauss_kronrod_pair& get() {
        static const gauss_kronrod_pair rule = [] {
            gauss_kronrod_pair r;
            const auto& x = boost::math::quadrature::gauss_kronrod<Real, Points>::abscissa();
            const auto& wk = boost::math::quadrature::gauss_kronrod<Real, Points>::weights();
            const auto& wg = boost::math::quadrature::gauss<Real, gauss_count>::weights();
            std::array<Real, half_count> g{};
            for (int i = gauss_has_centre ? 0 : 1, k = 0; i < half_count; i += 2, ++k) g[i] = wg[k];
            r.kronrod_weight[0] = wk[0];
            r.gauss_weight[0] = g[0];
            for (int j = 1; j < half_count; ++j) {
                r.offset[j] = -x[j];
                r.offset[half_count - 1 + j] = x[j];
                r.kronrod_weight[j] = r.kronrod_weight[half_count - 1 + j] = wk[j];
                r.gauss_weight[j] = r.gauss_weight[half_count - 1 + j] = g[j];
            }
            for (int j = 0; j < half_count; ++j)
                if (!(r.kronrod_weight[j] > Real(0))) throw std::logic_error("a Kronrod weight is not positive: the error bound needs positive weights");
            return r;
        }();
        return rule;
    }
};

// Calls f(std::integral_constant<int, P>{}) for the pair with P = `points` Kronrod points, the
// one place that maps a run-time choice to a compiled pair (arclength.hpp, gpu/).  Throws
// std::invalid_argument for a count Boost has no pair for.
template <class F>
decltype(auto) with_gauss_kronrod_pair(int points, F&& f) {
    switch (points) {
        case 15: return f(std::integral_constant<int, 15>{});
        case 21: return f(std::integral_constant<int, 21>{});
        case 31: return f(std::integral_constant<int, 31>{});
        case 41: return f(std::integral_constant<int, 41>{});
        case 51: return f(std::integral_constant<int, 51>{});
        case 61: return f(std::integral_constant<int, 61>{});
        default: throw std::invalid_argument("gauss rule_points must be 15, 21, 31, 41, 51 or 61");
    }
}

// See the file comment; the constants are part of the method's definition.
inline constexpr int roundoff_floor_ulps = 8;  // the QUADPACK estimate's floor (generic integrands)
inline constexpr int quadpack_scale = 200;
inline constexpr int default_max_depth = 30;
inline constexpr int gauss_kronrod_stack_size = ARCBENCH_GAUSS_KRONROD_STACK_SIZE;  // batch_contract.h
// At most this many subdivisions per call: where nothing can be certified (a singularity on the
// interval itself, say) bisection would otherwise visit up to 2^max_depth intervals; past the
// cap, intervals are accepted with their bounds and the result says max_depth.  A mesh graded
// toward k singular points to depth 30 takes about 60 k subdivisions.
inline constexpr int gauss_kronrod_max_subdivisions = ARCBENCH_GAUSS_KRONROD_MAX_SUBDIVISIONS;  // batch_contract.h

// No default member initializers: the fixed-size stack of these is not zeroed on every call.
template <class Real>
struct gauss_kronrod_interval {
    Real a, b;
    Real value, error, floor, truncation;  // error = truncation + floor (bound) or max of them
    int depth;
};

// s + e = a + b exactly (Knuth's branch-free two-sum; Knuth, TAOCP vol. 2, 4.2.2).
template <class Real>
inline void two_sum(Real& s, Real& e, const Real& b) {
    const Real a = s;
    s = a + b;
    const Real bp = s - a;
    e += (a - (s - bp)) + (b - bp);
}

// The sums of one rule application, each over `L` independent accumulators in a fixed order, so
// that the result does not depend on how the compiler vectorizes.  For float and double the
// accumulators are GCC/Clang vector types (one SIMD register), otherwise plain arrays.
template <class Real, int L>
struct lane_sums {
    Real kronrod, gauss, resabs;
};

template <class Real, int L>
struct lanes_of {
    Real v[L];
    lanes_of() { for (int l = 0; l < L; ++l) v[l] = Real(0); }
    static lanes_of load(const Real* p) { lanes_of r; for (int l = 0; l < L; ++l) r.v[l] = p[l]; return r; }
    friend lanes_of operator+(lanes_of a, const lanes_of& b) { for (int l = 0; l < L; ++l) a.v[l] += b.v[l]; return a; }
    friend lanes_of operator-(lanes_of a, const lanes_of& b) { for (int l = 0; l < L; ++l) a.v[l] -= b.v[l]; return a; }
    friend lanes_of operator*(lanes_of a, const lanes_of& b) { for (int l = 0; l < L; ++l) a.v[l] *= b.v[l]; return a; }
    friend lanes_of abs(lanes_of a) { using std::abs; for (int l = 0; l < L; ++l) a.v[l] = abs(a.v[l]); return a; }
    Real operator[](int l) const { return v[l]; }
};

#if defined(__GNUC__)
template <class Real, int L>
    requires std::is_floating_point_v<Real>
struct lanes_of<Real, L> {
    typedef Real type __attribute__((vector_size(L * sizeof(Real))));
    type v{};
    static lanes_of load(const Real* p) { lanes_of r; std::memcpy(&r.v, p, sizeof r.v); return r; }
    // Operands by reference: a vector type passed by value draws GCC's -Wpsabi note in a
    // consumer built without the vector unit (-march=native off).
    friend lanes_of operator+(const lanes_of& a, const lanes_of& b) { lanes_of r; r.v = a.v + b.v; return r; }
    friend lanes_of operator-(const lanes_of& a, const lanes_of& b) { lanes_of r; r.v = a.v - b.v; return r; }
    friend lanes_of operator*(const lanes_of& a, const lanes_of& b) { lanes_of r; r.v = a.v * b.v; return r; }
    friend lanes_of abs(const lanes_of& a) { lanes_of r; r.v = a.v < 0 ? -a.v : a.v; return r; }
    Real operator[](int l) const { return v[l]; }
};
#endif

template <class Real, int L, class Rule>
lane_sums<Real, L> lane_reduce(const Rule& rule, const Real* fv, int n) {
    using V = lanes_of<Real, L>;
    V ks, kc, gs, ra;
    for (int i = 0; i < n; i += L) {
        const V f = V::load(fv + i);
        const V t = V::load(rule.kronrod_weight.data() + i) * f;
        // two-sum per lane: ks + (error accumulated in kc) = the exact running sum
        const V s = ks + t, bp = s - ks;
        kc = kc + ((ks - (s - bp)) + (t - bp));
        ks = s;
        gs = gs + V::load(rule.gauss_weight.data() + i) * f;
        ra = ra + V::load(rule.kronrod_weight.data() + i) * abs(f);
    }
    Real ksum = ks[0], kcomp = kc[0], gauss = gs[0], resabs = ra[0];
    for (int l = 1; l < L; ++l) {
        kcomp += kc[l];
        two_sum(ksum, kcomp, ks[l]);
        gauss += gs[l];
        resabs += ra[l];
    }
    return {ksum + kcomp, gauss, resabs};
}

template <class Real, int L, class Rule>
Real lane_resasc(const Rule& rule, const Real* fv, int n, const Real& mean) {
    using V = lanes_of<Real, L>;
    V rs, m;
    for (int l = 0; l < L; ++l) { Real mm[L]; for (int k = 0; k < L; ++k) mm[k] = mean; m = V::load(mm); }
    for (int i = 0; i < n; i += L) rs = rs + V::load(rule.kronrod_weight.data() + i) * abs(V::load(fv + i) - m);
    Real r = rs[0];
    for (int l = 1; l < L; ++l) r += rs[l];
    return r;
}

// One application of the pair on [a, b], with QUADPACK's estimate and the roundoff floor.
// Every loop runs over plain arrays in `lanes` independent accumulators (a fixed order, so the
// result does not depend on the compiler's vectorization); the Kronrod sum is compensated
// (two_sum per lane, then across lanes), so that its rounding error stays near one ulp.
template <int Points, class Real, class F>
gauss_kronrod_interval<Real> gauss_kronrod_rule(F& f, const Real& a, const Real& b) {
    using std::abs;
    using std::sqrt;
    using pair_rule = gauss_kronrod_pair<Real, Points>;
    constexpr int L = pair_rule::lanes, N = pair_rule::padded;
    const auto& rule = pair_rule::get();
    const Real centre = (a + b) / Real(2), half = (b - a) / Real(2);
    Real x[N], fv[N];
    for (int i = 0; i < N; ++i) x[i] = centre + half * rule.offset[i];
    if constexpr (requires { f(x, fv, Points); })
        f(x, fv, Points);  // many at once: one vectorized loop (speed_function)
    else
        for (int i = 0; i < Points; ++i) fv[i] = f(x[i]);
    for (int i = Points; i < N; ++i) fv[i] = Real(0);

    lane_sums<Real, L> sums = lane_reduce<Real, L>(rule, fv, N);
    const Real kronrod = sums.kronrod, gauss = sums.gauss;
    Real resabs = sums.resabs;

    const Real width = abs(half);
    gauss_kronrod_interval<Real> r;
    r.depth = 0;
    r.a = a;
    r.b = b;
    r.value = kronrod * half;
    resabs *= width;
    if constexpr (requires(Real& out) { f.template truncation_bound<1>(a, b, out); }) {
        constexpr int degree = 3 * pair_rule::gauss_count + 1;
        Real irreducible(0);
        r.truncation = f.template truncation_bound<degree>(a, b, irreducible);
        const Real rounding = f.rounding_bound(a, b, resabs);
        r.floor = rounding + irreducible;
        r.error = r.truncation + rounding;
    } else {
        const Real resasc = lane_resasc<Real, L>(rule, fv, N, kronrod / Real(2)) * width;
        Real err = abs((kronrod - gauss) * half);
        if (resasc != Real(0) && err != Real(0)) {
            const Real t = Real(quadpack_scale) * err / resasc;
            err = t < Real(1) ? resasc * t * sqrt(t) : resasc;
        }
        r.floor = Real(roundoff_floor_ulps) * std::numeric_limits<Real>::epsilon() * resabs;
        r.truncation = err;
        r.error = err > r.floor ? err : r.floor;
    }
    return r;
}

// Adaptive integration of f over [a, b], split first at `breakpoints` (count entries).
template <int Points = 15, class Real, class F>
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
        stack[top] = gauss_kronrod_rule<Points>(f, lo, hi);
        first_estimate += stack[top].value;
        ++top;
        result.evaluations += Points;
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
        const bool at_floor = iv.truncation <= iv.floor;
        const bool too_deep = iv.depth >= max_depth || result.subdivisions >= std::size_t(gauss_kronrod_max_subdivisions) ||
                              !(mid > iv.a && mid < iv.b);
        if (iv.error <= allowance || at_floor || too_deep) {
            if (iv.error > allowance) (at_floor ? hit_floor : hit_depth) = true;
            sum.add(iv.value);
            error.add(iv.error);
            budget = std::max(Real(0), budget - iv.error);
            unvisited -= width;
            continue;
        }
        auto left = gauss_kronrod_rule<Points>(f, iv.a, mid);
        auto right = gauss_kronrod_rule<Points>(f, mid, iv.b);
        left.depth = right.depth = iv.depth + 1;
        stack[top++] = right;
        stack[top++] = left;
        result.evaluations += 2 * Points;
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
