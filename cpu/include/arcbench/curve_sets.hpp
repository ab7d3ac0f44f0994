// curve_sets.hpp: the generated curve families that tests, benchmarks and experiments share.
//
//   random_beziers(seed, count, box)   cubic Beziers with control points uniform in [-box, box]^3
//   random_paths(seed, count, keys)    Catmull-Rom / Kochanek-Bartels paths through random keys
//   hard_curves()                      the hard set: cusps, coincident control points,
//                                      backtracking, loops, hairpins, extreme scales and the
//                                      Pythagorean-hodograph family (exact length 1/3 + d^2)
// Generators use std::mt19937_64 and take the value of each draw in a fixed order, so a seed
// gives the same curves on every platform.
#pragma once

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "arcbench/bases.hpp"
#include "arcbench/kochanek_bartels.hpp"

namespace arcbench {

struct named_spline {
    std::string name;
    spline<double, 3> curve;
};

inline cubic<double, 3> bezier(vec<double, 3> p0, vec<double, 3> p1, vec<double, 3> p2, vec<double, 3> p3) {
    return to_power(bezier_form<double, 3>{{p0, p1, p2, p3}});
}

// The Pythagorean-hodograph cubic with control points (0,0), ((1-d^2)/3, -2d/3), (-2d^2/3, -2d/3),
// ((1-3d^2)/3, 0).  Its speed is (2t-1)^2 + d^2, so its length is exactly 1/3 + d^2, its
// arclength function s(t) = ((2t-1)^3 + 1)/6 + d^2 t, and its minimum speed d^2 is at t = 1/2
// (R. T. Farouki, "Pythagorean-Hodograph Curves", Springer 2008, ch. 17, for the family).
inline cubic<double, 3> pythagorean_hodograph(double d) {
    return bezier({0, 0, 0}, {(1 - d * d) / 3, -2 * d / 3, 0}, {-2 * d * d / 3, -2 * d / 3, 0}, {(1 - 3 * d * d) / 3, 0, 0});
}

inline std::vector<double> pythagorean_hodograph_parameters() { return {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 0.0}; }

inline std::vector<named_spline> hard_curves() {
    std::vector<named_spline> out;
    auto one = [&](std::string name, cubic<double, 3> c) { out.push_back({std::move(name), spline<double, 3>{{c}}}); };
    cubic<double, 3> cusp;  // x = t^2, y = t^3: zero speed at t = 0
    cusp.p[2] = {1, 0, 0};
    cusp.p[3] = {0, 1, 0};
    one("exact_cusp", cusp);
    one("coincident_control_points", bezier({0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {1, 1, 0}));
    one("collinear_backtrack", bezier({0, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {1, 0, 0}));
    one("self_intersecting_loop", bezier({0, 0, 0}, {1.5, 1, 0}, {-0.5, 1, 0}, {1, 0, 0}));
    one("hairpin", bezier({0, 0, 0}, {1, 0, 0}, {1, 0.01, 0}, {0, 0.01, 0}));
    // x = (t - 0.3)^2, y = (t - 0.3)^3: a cusp inside, off every dyadic node.  (At t = 1/3
    // Simpson would happen to be exact on the kink: |x - 2/3| on [0, 2] is integrated exactly.)
    cubic<double, 3> inner;
    inner.p[0] = {0.09, -0.027, 0};
    inner.p[1] = {-0.6, 0.27, 0};
    inner.p[2] = {1, -0.9, 0};
    inner.p[3] = {0, 1, 0};
    one("interior_cusp", inner);
    const double k = 0.5522847498307936;  // quarter-circle handle, 4(sqrt 2 - 1)/3
    one("tiny_1e-9", bezier({1e-9, 0, 0}, {1e-9, k * 1e-9, 0}, {k * 1e-9, 1e-9, 0}, {0, 1e-9, 0}));
    one("huge_1e6", bezier({0, 0, 0}, {1e6, 3e6, 1e6}, {4e6, -2e6, 0}, {5e6, 1e6, -1e6}));
    for (double d : pythagorean_hodograph_parameters()) {
        char name[32];
        std::snprintf(name, sizeof name, "ph_d=%g", d);
        one(name, pythagorean_hodograph(d));
    }
    return out;
}

inline std::vector<cubic<double, 3>> random_beziers(std::uint64_t seed, std::size_t count, double box = 1.0) {
    std::mt19937_64 rng(seed);
    std::vector<cubic<double, 3>> out;
    out.reserve(count);
    auto draw = [&] { return box * (2.0 * double(rng() >> 11) * 0x1.0p-53 - 1.0); };
    for (std::size_t i = 0; i < count; ++i) {
        bezier_form<double, 3> b;
        for (auto& p : b.points)
            for (int d = 0; d < 3; ++d) p[d] = draw();
        out.push_back(to_power(b));
    }
    return out;
}

// Random paths through `keys` keys in [-1, 1]^3; with kochanek_bartels, per-key t, c, b drawn
// from [-0.5, 0.5].
inline std::vector<named_spline> random_paths(std::uint64_t seed, std::size_t count, std::size_t keys, bool kochanek_bartels) {
    std::mt19937_64 rng(seed);
    auto draw = [&](double lo, double hi) { return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53; };
    std::vector<named_spline> out;
    for (std::size_t i = 0; i < count; ++i) {
        std::vector<vec<double, 3>> k(keys);
        for (auto& p : k)
            for (int d = 0; d < 3; ++d) p[d] = draw(-1, 1);
        std::vector<tcb<double>> params(keys);
        if (kochanek_bartels)
            for (auto& q : params) q = {draw(-0.5, 0.5), draw(-0.5, 0.5), draw(-0.5, 0.5)};
        out.push_back({(kochanek_bartels ? "kb_" : "cr_") + std::to_string(i), kochanek_bartels_spline(k, params)});
    }
    return out;
}

}  // namespace arcbench
