// extremes_test: numerical extremes.  A finite result wherever the mathematics has one, a flag
// or an error otherwise; never a silent NaN or infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arcbench/batch.hpp"
#include "arcbench/curve_file.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {
const std::vector<arclength_method> all_methods = {arclength_method::simpson, arclength_method::simpson_quartic,
                                                   arclength_method::gauss, arclength_method::gauss_legendre_bounded,
                                                   arclength_method::chord, arclength_method::chord_richardson,
                                                   arclength_method::gauss_legendre, arclength_method::gauss_legendre_estimated,
                                                   arclength_method::romberg, arclength_method::chord_wang};
arclength_options<double> with(arclength_method m) {
    arclength_options<double> o;
    o.method = m;
    o.n = m == arclength_method::romberg ? 8 : 32;
    return o;
}
}  // namespace

// Near 1e300 and 1e-300 every method gives the scaled length of the unit curve, exactly
// (the rescaling by powers of two is exact), where |Q'|^2 alone would overflow or underflow.
TEST(extremes_test, huge_and_tiny_coordinates) {
    const auto c = test::smooth_curve();
    for (auto m : all_methods) {
        const double base = segment_arclength(c, with(m)).value;
        for (int e : {996, -996}) {
            const double r = segment_arclength(c.scaled(std::ldexp(1.0, e)), with(m)).value;
            EXPECT_TRUE(std::isfinite(r)) << to_string(m) << " 2^" << e;
            EXPECT_EQ(r, std::ldexp(base, e)) << to_string(m) << " 2^" << e;
        }
    }
    // Inversion too: the same U for the scaled distance, by Newton and on the interpolants.
    for (auto m : {inversion_method::newton, inversion_method::chebyshev}) {
        inversion_options<double> o;
        o.method = m;
        o.tol = {1e-12, 0};
        const arclength_inverse<double, 3> unit(spline<double, 3>{{c}}, o);
        for (int e : {996, -996}) {
            const arclength_inverse<double, 3> scaled(spline<double, 3>{{c.scaled(std::ldexp(1.0, e))}}, o);
            for (double f : {0.1, 0.5, 0.9}) {
                const auto a = unit(f * unit.length()), b = scaled(f * scaled.length());
                EXPECT_EQ(a.U, b.U) << to_string(m) << " 2^" << e;
                EXPECT_TRUE(b.met_tolerance) << to_string(m) << " 2^" << e;
                EXPECT_LE(b.iterations, 8);  // Newton, not a fallback to bisection from overflowing speeds
            }
        }
    }
}

// Subnormal coefficients: a finite, non-negative length, accurate to the few bits subnormals
// carry (the curve 2^-1060 times a unit curve has coefficients with about 14 bits).
TEST(extremes_test, subnormal_coefficients) {
    const auto c = test::smooth_curve().times_power_of_two(-1060);
    const auto back = c.times_power_of_two(1060);  // exact: the values are representable
    for (auto m : all_methods) {
        const double r = segment_arclength(c, with(m)).value;
        const double expected = std::ldexp(segment_arclength(back, with(m)).value, -1060);
        EXPECT_TRUE(std::isfinite(r) && r >= 0) << to_string(m);
        EXPECT_NEAR(r, expected, 1e-4 * expected) << to_string(m);
    }
}

// Mixed scales (x around 1e6, y around 1e-6): adaptive Gauss still meets 1e-12 against the
// reference.
TEST(extremes_test, mixed_scales) {
    const auto c = test::bezier({0, 0, 0}, {1e6, 2e-6, 0}, {2e6, -1e-6, 0}, {3e6, 3e-6, 0});
    const double ref = double(reference_arclength(c).value);
    for (auto m : {arclength_method::gauss, arclength_method::gauss_legendre_bounded}) {
        const auto r = segment_arclength(c, with(m));
        EXPECT_NEAR(r.value, ref, 1e-12 * ref) << to_string(m);
    }
}

// NaN or infinity in a coefficient: the scalar API throws, the batch engine flags the item
// (status 2) and leaves the others untouched.
TEST(extremes_test, non_finite_coefficients_are_flagged) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
        auto c = test::smooth_curve();
        c.p[2][1] = bad;
        for (auto m : {arclength_method::gauss, arclength_method::gauss_legendre_bounded}) {
            EXPECT_THROW(segment_arclength(c, with(m)), std::domain_error);
            const auto records = to_records(std::vector<cubic<double, 3>>{test::smooth_curve(), c});
            std::vector<scalar_result<double>> out(2);
            batch_arclength<double>(records, with(m), out, 2);
            EXPECT_EQ(out[0].status, 0.0);
            EXPECT_TRUE(std::isfinite(out[0].value));
            EXPECT_EQ(out[1].status, 2.0);
        }
        const spline<double, 3> bad_spline{{c}};
        EXPECT_THROW((arclength_inverse<double, 3>{bad_spline, inversion_options<double>{}}), std::domain_error);
    }
}

// Extreme tension, continuity and bias (+-1 and far beyond): finite coefficients give finite
// lengths by every method; tangents too large for doubles are rejected by the curve file.
TEST(extremes_test, extreme_tension_continuity_bias) {
    const std::vector<vec<double, 3>> keys = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}};
    for (double x : {-1.0, 1.0, -5.0, 5.0, 1e6, -1e6, 1e100}) {
        for (int which = 0; which < 3; ++which) {
            std::vector<tcb<double>> p(keys.size());
            for (auto& k : p) (which == 0 ? k.tension : which == 1 ? k.continuity : k.bias) = x;
            const auto s = kochanek_bartels_spline(keys, p);
            for (auto m : all_methods) {
                const auto t = spline_arclength(s, with(m));
                EXPECT_TRUE(std::isfinite(t.total) && t.total >= 0) << x << " " << which << " " << to_string(m);
            }
        }
    }
    try {
        parse_curve_text(R"({"curves": [{"name": "a", "kochanek_bartels": {"keys": [[0,0],[1,1],[2,0]], "tension": -1e308, "continuity": 1e308}}]})", "x.json");
        ADD_FAILURE() << "accepted overflowing tangents";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
    }
}

// times_two_to(x, e) is ldexp(x, e) bit for bit: normal and subnormal results (one rounding in
// both), overflow to infinity, and exponents whose 2^e is not a double (the ldexp fallback).
TEST(extremes_test, times_two_to_is_ldexp) {
    auto check = [](auto x, int e) {
        const auto want = std::ldexp(x, e), got = times_two_to(x, e);
        EXPECT_TRUE(want == got || (std::isnan(want) && std::isnan(got))) << x << " * 2^" << e << ": " << got << " vs " << want;
        EXPECT_EQ(std::signbit(want), std::signbit(got));
    };
    const double xs[] = {0.0, -0.0, 1.0, -1.5, 0.7071067811865476, 3.0e-310, 1.0e308, 4.9e-324, 1.0 + 0x1p-52};
    const float fs[] = {0.0f, -0.0f, 1.0f, -1.5f, 0.70710677f, 1.0e-40f, 3.0e38f, 1.0f + 0x1p-23f};
    for (int e = -1100; e <= 1100; e += 7)
        for (double x : xs) check(x, e);
    for (int e : {-1075, -1074, -1023, -1022, -1021, 1022, 1023, 1024})
        for (double x : xs) check(x, e);
    for (int e = -160; e <= 160; ++e)
        for (float x : fs) check(x, e);
}
