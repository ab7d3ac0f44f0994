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

}  // namespace arcbench::test
