// test_support.hpp: the one small helper of the test suites: ulp distances, and the curve sets
// that the arclength, inversion and batch tests share.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/bases.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/reference.hpp"

namespace arcbench::test {

// Distance in units in the last place between two doubles (0 when equal).
inline double ulp_distance(double a, double b) {
    if (a == b) return 0;
    if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
    auto key = [](double x) {
        std::int64_t i;
        std::memcpy(&i, &x, sizeof i);
        return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
    };
    return std::fabs(double(key(a)) - double(key(b)));
}

using arcbench::bezier;
using arcbench::hard_curves;
using arcbench::named_spline;
using arcbench::pythagorean_hodograph;
using arcbench::pythagorean_hodograph_parameters;

// The reference distance s(0, U) of a global U on a spline.
inline reference_real reference_distance(const spline<double, 3>& s, double U) {
    const auto at = locate(U, s.size());
    reference_real before = 0;
    for (std::size_t i = 0; i < at.segment; ++i) before += reference_arclength(s.segments[i]).value;
    return before + reference_arclength_between(s.segments[at.segment], 0, reference_real(at.u));
}

// Smooth curves with closed-form-free lengths, for convergence orders.
inline cubic<double, 3> smooth_curve() { return bezier({0, 0, 0}, {1, 2, 0.5}, {3, 2, -0.5}, {4, 0, 1}); }

// A curve with a name, for the adversarial set below.
struct named_cubic {
    std::string name;
    cubic<double, 3> c;
};

// x = (t - t0)^2 + eps t, y = (t - t0)^3: x' vanishes at t0 - eps / 2, where the speed is y' =
// 3 eps^2 / 4 (a cusp for eps = 0, up to the rounding of the coefficients).
inline cubic<double, 3> near_cusp(double t0, double eps) {
    cubic<double, 3> c;
    c.p[0] = {t0 * t0, -t0 * t0 * t0, 0};
    c.p[1] = {-2 * t0 + eps, 3 * t0 * t0, 0};
    c.p[2] = {1, -3 * t0, 0};
    c.p[3] = {0, 1, 0};
    return c;
}

// The quadratic Bezier q0, q1, q2 raised to a cubic (its cubic term rounding to about 1e-16 of
// the rest, or to 0).
inline cubic<double, 3> raised_quadratic(const vec<double, 3>& q0, const vec<double, 3>& q1, const vec<double, 3>& q2) {
    return bezier(q0, q0 + (2.0 / 3.0) * (q1 - q0), q2 + (2.0 / 3.0) * (q1 - q2), q2);
}

// c rotated by z(a) x(b) z(c) with angles drawn by rng (the tilt b in [0.2, 1.3], so that c
// leaves the xy-plane); *normal, if given, is the rotated z-axis.
inline cubic<double, 3> tilted(const cubic<double, 3>& c, std::mt19937_64& rng, vec<double, 3>* normal = nullptr) {
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const double a = U(0, 6.283), b = U(0.2, 1.3), g = U(0, 6.283);
    const auto turn = [](const vec<double, 3>& p, double t, int i, int j) {
        vec<double, 3> q = p;
        q[i] = std::cos(t) * p[i] - std::sin(t) * p[j], q[j] = std::sin(t) * p[i] + std::cos(t) * p[j];
        return q;
    };
    const auto rotated = [&](const vec<double, 3>& p) { return turn(turn(turn(p, g, 0, 1), b, 1, 2), a, 0, 1); };
    cubic<double, 3> out;
    for (int k = 0; k < 4; ++k) out.p[k] = rotated(c.p[k]);
    if (normal) *normal = rotated(vec<double, 3>{0, 0, 1});
    return out;
}

// Curves with a stop, in the xy-plane and rotated out of it (their derivatives then lie in a
// tilted plane): Beziers with a repeated control point (P1 = P0 or P2 = P3), exact cusps at a
// random parameter, and lines that stop twice, in turn.
struct planar_pair {
    cubic<double, 3> flat, tilted;
    vec<double, 3> normal;  // of the tilted plane (rounded)
};
inline std::vector<planar_pair> stops_in_tilted_planes(unsigned seed, int n) {
    std::mt19937_64 rng(seed);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto point = [&] { return vec<double, 3>{U(-1, 1), U(-1, 1), 0}; };
    std::vector<planar_pair> out;
    for (int i = 0; i < n; ++i) {
        cubic<double, 3> c;
        const double t0 = U(0.05, 0.45), t1 = U(0.55, 0.95);
        const vec<double, 3> al = point(), be = point();
        switch (i % 4) {
            case 0: c = bezier(al, al, be, point()); break;
            case 1: c = bezier(point(), al, be, be); break;
            case 2: c.p[1] = -t0 * al, c.p[2] = 0.5 * (al - t0 * be), c.p[3] = (1.0 / 3.0) * be; break;  // Q' = (u - t0)(al + be u)
            default: c.p[1] = (t0 * t1) * al, c.p[2] = (-(t0 + t1) / 2) * al, c.p[3] = (1.0 / 3.0) * al;  // al (u - t0)(u - t1)
        }
        vec<double, 3> normal;
        const cubic<double, 3> t = tilted(c, rng, &normal);
        out.push_back({c, t, normal});
    }
    return out;
}

// The curves chosen to defeat error estimates, for the error-bound suites: the hard set,
// hairpins with legs 1e-2 to 1e-8 apart and one out of the plane, exact cusps at non-dyadic
// parameters, near-cusps (one out of the plane), and 24 random cubics (seed `seed`) in 3D and
// flattened to 2D.
inline std::vector<named_cubic> adversarial_curves(std::uint64_t seed) {
    std::vector<named_cubic> out;
    for (const auto& h : hard_curves()) out.push_back({h.name, h.curve.segments[0]});
    for (double gap : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8})
        out.push_back({"hairpin_" + std::to_string(gap), bezier({0, 0, 0}, {1, 0, 0}, {1, gap, 0}, {0, gap, 0})});
    // A hairpin out of the plane: the quartic's zeros from Ferrari, not the closed form.
    out.push_back({"hairpin_3d_1e-4", bezier({0, 0, 0}, {1, 0, 0.3}, {1, 1e-4, 0.3}, {0, 1e-4, 0})});
    // Nearly quadratic curves in space, whose |Q'|^2 has a tiny leading coefficient and a second
    // pair of zeros far out: a quadratic Bezier raised to a cubic in a tilted plane (d3 about
    // 1e-16 of the rest, from the raise's rounding), the same with a twist out of the plane of
    // 1e-10, and a hairpin in a tilted plane with a gap of 1e-5 (in float, its resolvent's terms
    // pass float's range).
    {
        const vec<double, 3> q0{0.1, -0.3, 0.7}, q1{0.9, 0.4, -0.2}, q2{-0.5, 0.8, 0.3};
        const cubic<double, 3> raised = raised_quadratic(q0, q1, q2);
        out.push_back({"raised_quadratic_3d", raised});
        cubic<double, 3> twisted = raised;
        twisted.p[3] = twisted.p[3] + 1e-10 * vec<double, 3>{0.3, -0.5, 0.8};
        out.push_back({"nearly_quadratic_3d_1e-10", twisted});
        const double gap = 1e-5, c = std::cos(0.3), s = std::sin(0.3);
        out.push_back({"hairpin_tilted_1e-5", bezier({0, 0, 0}, {1, 0, 0}, {1, gap * c, gap * s}, {0, gap * c, gap * s})});
    }
    for (double t0 : {0.3, 1.0 / 3.0, 0.7123}) out.push_back({"cusp_at_" + std::to_string(t0), near_cusp(t0, 0)});
    for (double eps : {1e-3, 1e-6, 1e-9}) out.push_back({"near_cusp_" + std::to_string(eps), near_cusp(0.41, eps)});
    // A near-cusp whose offset is across the cusp's direction, x = (t - t0)^2, y = (t - t0)^3 +
    // 1e-9 t (minimum speed about 1e-9, a conjugate pair of |Q'|^2 about 5e-10 from the real
    // axis; near_cusp's offset along x leaves a speed of about eps^2), tilted out of the xy-plane
    // about the x-axis, so that the quartic factors it.
    {
        cubic<double, 3> tilted = near_cusp(0.41, 0);
        tilted.p[1] = tilted.p[1] + vec<double, 3>{0, 1e-9, 0};
        for (auto& p : tilted.p) p = {p[0], std::cos(0.7) * p[1], std::sin(0.7) * p[1]};
        out.push_back({"near_cusp_3d_1e-9", tilted});
    }
    const auto r3 = random_beziers(seed, 24);
    for (std::size_t i = 0; i < r3.size(); ++i) {
        out.push_back({"random3_" + std::to_string(i), r3[i]});
        cubic<double, 3> flat = r3[i];
        for (auto& p : flat.p) p[2] = 0;
        out.push_back({"random2_" + std::to_string(i), flat});
    }
    return out;
}

// The claim of the error-bound suites for one method in float, on the adversarial set: for each
// curve and relative tolerance 1e-2 to 1e-6, with the options options(tol) gives, the returned
// estimate is at least the true error against the reference and `converged` means the tolerance
// is met.  Fails the test with the first offending cases; returns the share of results that
// converged (so that a method that gave up everywhere does not pass the caller's check).
template <class Options>
double check_float_bounds(std::uint64_t seed, Options&& options) {
    int below = 0, unmet = 0, cases = 0, converged = 0;
    for (const auto& nc : adversarial_curves(seed)) {
        const cubic<float, 3> cf = nc.c.cast<float>();
        const reference_real ref = checked_reference_arclength(cf.cast<double>());
        const double L = double(ref);
        for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
            const arclength_options<float> o = options(float(tol));
            const auto r = segment_arclength(cf, o);
            const double err = std::fabs(double(reference_real(double(r.value)) - ref));
            ++cases;
            converged += r.status == quadrature_status::converged;
            if (!(double(r.error_estimate) >= err) && below++ < 10)
                ADD_FAILURE() << nc.name << " float " << to_string(o.method) << " tol " << tol << ": error " << err << " above "
                              << r.error_estimate;
            if (r.status == quadrature_status::converged && !(err <= tol * L) && unmet++ < 10)
                ADD_FAILURE() << nc.name << " float " << to_string(o.method) << " tol " << tol << ": converged with error " << err;
        }
    }
    std::printf("float: %d cases, %d converged\n", cases, converged);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
    return double(converged) / double(cases);
}

}  // namespace arcbench::test
