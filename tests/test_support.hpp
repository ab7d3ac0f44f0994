// test_support.hpp: the one small helper of the test suites: ulp distances, and the curve sets
// that the arclength, inversion and batch tests share.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "arcbench/bases.hpp"
#include "arcbench/spline.hpp"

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

struct named_spline {
    std::string name;
    spline<double, 3> curve;
};

inline cubic<double, 3> bezier(vec<double, 3> p0, vec<double, 3> p1, vec<double, 3> p2, vec<double, 3> p3) {
    return to_power(bezier_form<double, 3>{{p0, p1, p2, p3}});
}

// The Pythagorean-hodograph cubic of issue 3: control points (0,0), ((1-d^2)/3, -2d/3),
// (-2d^2/3, -2d/3), ((1-3d^2)/3, 0).  Its speed is (2t-1)^2 + d^2, so its length is exactly
// 1/3 + d^2, s(t) = ((2t-1)^3 + 1)/6 + d^2 t, and its minimum speed d^2 is at t = 1/2.
inline cubic<double, 3> pythagorean_hodograph(double d) {
    return bezier({0, 0, 0}, {(1 - d * d) / 3, -2 * d / 3, 0}, {-2 * d * d / 3, -2 * d / 3, 0}, {(1 - 3 * d * d) / 3, 0, 0});
}

inline std::vector<double> pythagorean_hodograph_parameters() { return {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 0.0}; }

// The hard set of issue 3.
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
    for (double d : pythagorean_hodograph_parameters()) one("ph_d=" + std::to_string(d), pythagorean_hodograph(d));
    return out;
}

// Smooth curves with closed-form-free lengths, for convergence orders.
inline cubic<double, 3> smooth_curve() { return bezier({0, 0, 0}, {1, 2, 0.5}, {3, 2, -0.5}, {4, 0, 1}); }

}  // namespace arcbench::test
