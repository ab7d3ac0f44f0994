// arclength.hpp: the length of a cubic segment and of a spline, by every method arcbench studies.
//
//   s(u) = int_{u0}^{u} |Q'(v)| dv = int_{u0}^{u} sqrt(A v^4 + B v^3 + C v^2 + D v + E) dv
//                                                          (seed, "Arclength computation")
// Methods:
//   simpson           composite Simpson on |Q'(u)| from the derivative (simpson.hpp)
//   simpson_quartic   composite Simpson on the seed's sqrt(quartic), clamped at 0 (the expanded
//                     quartic can round below zero near a cusp; sqrt of that would be NaN)
//   gauss             adaptive Gauss-Kronrod (pairs from (7, 15) to (30, 61)), split at the speed minima
//                     (adaptive_gauss_kronrod.hpp, speed_minima.hpp)
//   chord             chord sum; chord_richardson, its extrapolation (chord_sum.hpp)
// The 50-digit reference is in reference.hpp.
//
// Scaling: before measuring, each segment is multiplied by 2^-e so that its largest coefficient
// is in [1/2, 1), and the length is multiplied back by 2^e.  Both are exact, so results are the
// same bits as without scaling whenever nothing over- or underflows, and curves near 1e300 or
// 1e-300 are measured as accurately as unit ones (|Q'|^2 would overflow or underflow otherwise).
// The constant term p0 is dropped first (length does not depend on position): the chord sum then
// works on differences of points near the origin, which are more accurate than those of a curve
// far from it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "arcbench/adaptive_gauss_kronrod.hpp"
#include "arcbench/batch_contract.h"
#include "arcbench/chord_sum.hpp"
#include "arcbench/estimated_gauss_legendre.hpp"
#include "arcbench/gauss_legendre.hpp"
#include "arcbench/romberg.hpp"
#include "arcbench/segment_sum.hpp"
#include "arcbench/simpson.hpp"
#include "arcbench/speed_minima.hpp"
#include "arcbench/spline.hpp"

namespace arcbench {

enum class arclength_method {
    simpson = ARCBENCH_METHOD_SIMPSON,
    simpson_quartic = ARCBENCH_METHOD_SIMPSON_QUARTIC,
    gauss = ARCBENCH_METHOD_GAUSS,
    chord = ARCBENCH_METHOD_CHORD,
    chord_richardson = ARCBENCH_METHOD_CHORD_RICHARDSON,
    gauss_legendre_bounded = ARCBENCH_METHOD_GAUSS_LEGENDRE_BOUNDED,  // bounded_gauss_legendre (gauss_legendre.hpp)
    gauss_legendre = ARCBENCH_METHOD_GAUSS_LEGENDRE,                  // fixed_gauss_legendre, n points
    // The strategies of other libraries, from their published descriptions (CPU only):
    gauss_legendre_estimated = ARCBENCH_METHOD_GAUSS_LEGENDRE_ESTIMATED,  // kurbo's: estimated_gauss_legendre.hpp
    romberg = ARCBENCH_METHOD_ROMBERG,                                    // Geometric Tools': romberg.hpp, order n
    chord_wang = ARCBENCH_METHOD_CHORD_WANG,                              // Skia's: chord_sum_wang, flatness tol
};

// What the rest of the program needs to know of a method, in one row per method:
//   name           its name in the CLI, experiments and results;
//   by_tolerance   sized by a tolerance (tol) rather than by n;
//   adaptive       its results say converged, or why not (the others say not_adaptive, or
//                  max_depth where a cap bound them): it claims convergence only with an error
//                  estimate that bounds the true error;
//   proven_bound   its error estimate is a proven bound on the true error (speed_error_bound.hpp),
//                  which the report's calibration table checks against the reference;
//   gpu_twin       the Vulkan backend has its GLSL twin.
struct arclength_method_traits {
    arclength_method method;
    std::string_view name;
    bool by_tolerance, adaptive, proven_bound, gpu_twin;
};

inline constexpr std::array<arclength_method_traits, 10> arclength_methods = {{
    {arclength_method::simpson, "simpson", false, false, false, true},
    {arclength_method::simpson_quartic, "simpson-quartic", false, false, false, true},
    {arclength_method::gauss, "gauss", true, true, true, true},
    {arclength_method::gauss_legendre_bounded, "gauss-legendre-bounded", true, true, true, true},
    {arclength_method::gauss_legendre, "gauss-legendre", false, false, true, true},
    {arclength_method::chord, "chord", false, false, false, true},
    {arclength_method::chord_richardson, "chord-richardson", false, false, false, true},
    {arclength_method::gauss_legendre_estimated, "gauss-legendre-estimated", true, false, false, false},
    {arclength_method::romberg, "romberg", false, false, false, false},
    {arclength_method::chord_wang, "chord-wang", true, false, false, false},
}};

constexpr const arclength_method_traits& traits_of(arclength_method m) {
    for (const auto& t : arclength_methods)
        if (t.method == m) return t;
    return arclength_methods.front();  // unreachable: every enumerator has a row
}

inline bool is_adaptive(arclength_method m) { return traits_of(m).adaptive; }
inline bool takes_tolerance(arclength_method m) { return traits_of(m).by_tolerance; }
inline bool has_gpu_twin(arclength_method m) { return traits_of(m).gpu_twin; }
inline bool returns_error_bound(arclength_method m) { return traits_of(m).proven_bound; }
inline std::string_view to_string(arclength_method m) { return traits_of(m).name; }

// Throws std::invalid_argument naming the unknown method and the known ones.
inline arclength_method parse_arclength_method(std::string_view s) {
    std::string known;
    for (std::size_t i = 0; i < arclength_methods.size(); ++i) {
        if (s == arclength_methods[i].name) return arclength_methods[i].method;
        known += std::string(i == 0 ? "" : i + 1 == arclength_methods.size() ? " or " : ", ") + std::string(arclength_methods[i].name);
    }
    throw std::invalid_argument("unknown arclength method '" + std::string(s) + "' (expected " + known + ")");
}

// Defaults: n = 64 intervals, the middle of the sweeps, not an accuracy promise (Simpson at
// n = 64 has a worst relative error of 8.9e-5 on the random benchmark set and 3.8e-4 on the hard
// set: arcbench_benchmarks, arclength/method:simpson/n:64; choose n from the report's
// cost_at_accuracy table); relative tolerance 1e-12 for gauss.
template <class Real>
struct arclength_options {
    arclength_method method = arclength_method::gauss;
    int n = 64;
    tolerance<Real> tol{Real(1e-12), Real(0)};
    int max_depth = default_max_depth;
    // gauss: the Kronrod point count of the pair (15, 21, 31, 41, 51 or 61).  61 by default, the
    // fastest pair at 1e-12 (arcbench_benchmarks, arclength/method:gauss/rule rows; the figures
    // are in docs/performance.md, "The measurements behind the defaults").
    int rule_points = 61;
    // gauss: split at an interior speed minimum u0 only when its nearest complex singularity,
    // at distance |Q'(u0)| / |Q''(u0)| from the real axis, is closer than split_ratio times the
    // interval's width; farther ones cost the Gauss rule little, and splitting would cost a rule
    // application.  See the split-ratio study in experiments/split_ratio.cpp.
    Real split_ratio = Real(0.05);
};

// Throws std::invalid_argument, by the method's own precondition check, for options no
// curve can be measured with (an odd or non-positive Simpson n, a non-positive chord count, an
// odd extrapolated one, an unknown Kronrod pair, no tolerance for a method sized by one).  The batch engines call it before their
// parallel loops, which an exception must not leave.
template <class Real>
void check_options(const arclength_options<Real>& opt) {
    using m = arclength_method;
    if (opt.method == m::simpson || opt.method == m::simpson_quartic) check_simpson_intervals(opt.n);
    if (opt.method == m::chord || opt.method == m::chord_richardson) check_chord_count(opt.n, opt.method == m::chord_richardson);
    if (opt.method == m::gauss) with_gauss_kronrod_pair(opt.rule_points, [](auto) {});
    if (opt.method == m::gauss_legendre) gauss_legendre_rule_of<Real>(opt.n);
    if (opt.method == m::romberg) check_romberg_order(opt.n);
    if (takes_tolerance(opt.method) && !(opt.tol.relative > Real(0) || opt.tol.absolute > Real(0)))
        throw std::invalid_argument(std::string(to_string(opt.method)) + " needs a positive tolerance");
}

// The power of two 2^e with the largest coefficient of c in [2^(e-1), 2^e); 0 for a point.
// Throws std::domain_error when a coefficient that the length depends on (p1, p2, p3) is NaN
// or infinite: there is no length to give, and a NaN result would be silent.
template <class Real, int Dim>
int scale_exponent(const cubic<Real, Dim>& c) {
    using std::abs;
    using std::frexp;
    Real m(0);
    bool finite = true;
    for (int k = 1; k < 4; ++k)
        for (int i = 0; i < Dim; ++i) {
            const Real a = abs(c.p[k][i]);
            finite = finite && a <= std::numeric_limits<Real>::max();
            m = std::max(m, a);
        }
    if (!finite) throw std::domain_error("a curve coefficient is NaN or infinite");
    if (m == Real(0)) return 0;
    int e = 0;
    frexp(m, &e);
    return e;
}

// The form every length integrates (segment_arclength, its batch and GPU twins, the inversion's
// pieces): s = c times 2^-e with e = scale_exponent(c), exact, so that speeds neither overflow nor
// underflow, and p0 dropped (no length depends on it); lengths in that form are scaled back by
// 2^e, tolerances brought to it by scaled().  Throws std::domain_error as scale_exponent.
template <class Real, int Dim>
struct scaled_segment {
    cubic<Real, Dim> s;
    int e = 0;

    explicit scaled_segment(const cubic<Real, Dim>& c) : e(scale_exponent(c)) {
        s = c.times_power_of_two(-e);
        s.p[0] = vec<Real, Dim>{};
    }
    // (e = 0, most curves, skips the scaling: the same bits without the calls.)
    tolerance<Real> scaled(const tolerance<Real>& t) const { return {t.relative, e == 0 ? t.absolute : times_two_to(t.absolute, -e)}; }
    // A result of the form, in the scale of c.
    quadrature_result<Real> unscaled(quadrature_result<Real> r) const {
        if (e == 0) return r;
        r.value = times_two_to(r.value, e);
        r.error_estimate = times_two_to(r.error_estimate, e);
        return r;
    }
};

// Length of c between a and b (0 <= a <= b <= 1).
template <class Real, int Dim>
quadrature_result<Real> segment_arclength(const cubic<Real, Dim>& c, const Real& a, const Real& b,
                                          const arclength_options<Real>& opt) {
    using std::sqrt;
    quadrature_result<Real> r;
    if (is_adaptive(opt.method)) r.status = quadrature_status::converged;
    const scaled_segment<Real, Dim> form(c);
    if (c.is_point() || !(b > a)) {
        // Exactly zero, with the work a method would report on a general curve left at zero.
        return r;
    }
    const cubic<Real, Dim>& s = form.s;
    const tolerance<Real> t = form.scaled(opt.tol);
    switch (opt.method) {
        case arclength_method::simpson:
            r = simpson([&](const Real& u) { return s.speed(u); }, a, b, opt.n);
            break;
        case arclength_method::simpson_quartic: {
            const auto q = s.quartic();
            r = simpson(
                [&](const Real& u) {
                    const Real v = q(u);
                    return v > Real(0) ? Real(sqrt(v)) : Real(0);
                },
                a, b, opt.n);
            break;
        }
        case arclength_method::gauss: {
            std::array<Real, 2> breaks{};
            const int nb = speed_splits(s, a, b, opt.split_ratio, breaks);
            const speed_function<Real, Dim> f(s);
            r = with_gauss_kronrod_pair(opt.rule_points, [&](auto pair) {
                return adaptive_gauss_kronrod<decltype(pair)::value>(f, a, b, t, breaks.data(), nb, opt.max_depth);
            });
            break;
        }
        case arclength_method::gauss_legendre_bounded:
            r = bounded_gauss_legendre(speed_function<Real, Dim>(s), a, b, t);
            break;
        case arclength_method::gauss_legendre:
            r = fixed_gauss_legendre(speed_function<Real, Dim>(s), a, b, opt.n);
            break;
        case arclength_method::chord:
        case arclength_method::chord_richardson:
            r = chord_sum(s, a, b, opt.n, opt.method == arclength_method::chord_richardson);
            break;
        case arclength_method::gauss_legendre_estimated:
            r = estimated_gauss_legendre(s, a, b, t);
            break;
        case arclength_method::romberg:
            r = romberg([&](const Real& u) { return s.speed(u); }, a, b, opt.n);
            break;
        case arclength_method::chord_wang: {
            // The flatness: the absolute tolerance, or the relative one times the control
            // polygon's length (at least the arc's), whichever is larger.
            const Real relative = t.relative * control_polygon_length(bezier_piece(s, a, b));
            r = chord_sum_wang(s, a, b, t.absolute > relative ? t.absolute : relative);
            break;
        }
    }
    return form.unscaled(r);
}

template <class Real, int Dim>
quadrature_result<Real> segment_arclength(const cubic<Real, Dim>& c, const arclength_options<Real>& opt) {
    return segment_arclength(c, Real(0), Real(1), opt);
}

// The cumulative table of one segment at M + 1 uniform parameters, M = out.size() - 1 >= 1:
//   out[j] = s(j / M),  j = 0..M,  out[0] = 0,
// each of the M steps [j / M, (j + 1) / M] measured by the method of opt (Simpson and the chord
// sums with opt.n per step; adaptive Gauss to opt.tol per step: the relative part then bounds
// the table's error by rel * L, and the absolute part is shared equally among the steps), and
// the steps summed with compensation, so out is nondecreasing.  The result sums the steps'
// lengths (out[M]), error estimates and evaluations; its status is the worst step's.  Throws
// std::invalid_argument for fewer than 2 entries, std::domain_error for a NaN or infinite
// coefficient (as segment_arclength).
template <class Real, int Dim>
quadrature_result<Real> cumulative_lengths(const cubic<Real, Dim>& c, const arclength_options<Real>& options,
                                           std::span<Real> out) {
    if (out.size() < 2) throw std::invalid_argument("a cumulative table needs at least 2 entries");
    const std::size_t m = out.size() - 1;
    arclength_options<Real> opt = options;
    opt.tol.absolute /= Real(m);
    segment_sum<Real> total(is_adaptive(opt.method));
    out[0] = Real(0);
    for (std::size_t j = 0; j < m; ++j) {
        // u_j = j / M exactly rounded, and u_M = 1: the steps tile [0, 1].
        const Real a = Real(j) / Real(m), b = j + 1 == m ? Real(1) : Real(j + 1) / Real(m);
        total.add(segment_arclength(c, a, b, opt));
        out[j + 1] = total.value();
    }
    return total.result();
}

// Per-segment lengths and the cumulative table of a spline:
//   cumulative[0] = 0,  cumulative[i+1] = cumulative[i] + length of segment i,  total = cumulative[n].
template <class Real>
struct arclength_table {
    std::vector<quadrature_result<Real>> segments;
    std::vector<Real> cumulative;
    Real total{0};
    Real error_estimate{0};
    std::size_t evaluations = 0;
    std::size_t subdivisions = 0;
    quadrature_status status = quadrature_status::not_adaptive;
};

// A relative tolerance applies to each segment (the errors then add to at most rel * total); an
// absolute one is shared equally among the segments.
template <class Real, int Dim>
arclength_options<Real> per_segment_options(const spline<Real, Dim>& sp, arclength_options<Real> opt) {
    if (!sp.segments.empty()) opt.tol.absolute /= Real(sp.segments.size());
    return opt;
}

template <class Real, int Dim>
arclength_table<Real> spline_arclength(const spline<Real, Dim>& sp, const arclength_options<Real>& options) {
    const auto opt = per_segment_options(sp, options);
    arclength_table<Real> t;
    t.segments.reserve(sp.size());
    t.cumulative.reserve(sp.size() + 1);
    t.cumulative.push_back(Real(0));
    segment_sum<Real> total(is_adaptive(opt.method));
    for (const auto& seg : sp.segments) {
        t.segments.push_back(segment_arclength(seg, opt));
        total.add(t.segments.back());
        t.cumulative.push_back(total.value());
    }
    const auto r = total.result();
    t.total = r.value;
    t.error_estimate = r.error_estimate;
    t.evaluations = r.evaluations;
    t.subdivisions = r.subdivisions;
    t.status = r.status;
    return t;
}

// s(U0, U1), the length between two global parameters, 0 <= U0 <= U1 <= n: whole segments come
// from the table, the partial ends are integrated with the same method.
template <class Real, int Dim>
quadrature_result<Real> partial_arclength(const spline<Real, Dim>& sp, const arclength_table<Real>& table,
                                          const Real& U0, const Real& U1, const arclength_options<Real>& options) {
    if (!(U0 <= U1)) throw std::invalid_argument("partial arclength needs U0 <= U1");
    const auto opt = per_segment_options(sp, options);
    const auto p0 = locate(U0, sp.size()), p1 = locate(U1, sp.size());
    segment_sum<Real> r(is_adaptive(opt.method));
    if (p0.segment == p1.segment) {
        r.add(segment_arclength(sp.segments[p0.segment], p0.u, p1.u, opt));
        return r.result();
    }
    r.add(segment_arclength(sp.segments[p0.segment], p0.u, Real(1), opt));
    // The whole segments between: their length from the table (no new evaluations), their error
    // estimates and statuses passed on.
    r.add_value(table.cumulative[p1.segment] - table.cumulative[p0.segment + 1]);
    for (std::size_t i = p0.segment + 1; i < p1.segment; ++i) {
        r.add_error(table.segments[i].error_estimate);
        r.add_status(table.segments[i].status);
    }
    r.add(segment_arclength(sp.segments[p1.segment], Real(0), p1.u, opt));
    return r.result();
}

}  // namespace arcbench
