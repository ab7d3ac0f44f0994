// bases_test: the power, Bezier and Hermite forms of one cubic, and the seed's matrices.
#include <gtest/gtest.h>

#include <random>

#include "arcbench/bases.hpp"
#include "test_support.hpp"

using namespace arcbench;

// M M^-1 = I for both bases (the inverses are exact up to the rounding of 1/3).
TEST(bases_test, matrices_times_inverses_are_identity) {
    for (auto [m, inv] : {std::pair{bezier_matrix<double>(), inverse_bezier_matrix<double>()},
                          std::pair{hermite_matrix<double>(), inverse_hermite_matrix<double>()}}) {
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                double s = 0;
                for (int k = 0; k < 4; ++k) s += m[i][k] * inv[k][j];
                EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 4 * std::numeric_limits<double>::epsilon()) << i << "," << j;
            }
    }
}

// The three forms of one curve evaluate to the same points: each conversion and each
// evaluation costs a few roundings of the size of the control points, so the bound is
// 16 eps max|P| (16 covers the 3 to 4 operations per coordinate of each path, twice).
TEST(bases_test, bezier_hermite_and_power_forms_agree) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> coord(-10, 10);
    for (int trial = 0; trial < 200; ++trial) {
        bezier_form<double, 3> b;
        double scale = 0;
        for (auto& p : b.points)
            for (int d = 0; d < 3; ++d) scale = std::max(scale, std::fabs(p[d] = coord(rng)));
        const auto power = to_power(b);
        const auto hermite = to_hermite(power);
        const auto back = to_bezier(power);
        for (int k = 0; k <= 64; ++k) {
            const double u = k / 64.0;
            const auto pb = evaluate(b, u), pp = power.position(u), ph = evaluate(hermite, u), pb2 = evaluate(back, u);
            for (int d = 0; d < 3; ++d) {
                const double tol = 16 * std::numeric_limits<double>::epsilon() * scale;
                EXPECT_NEAR(pp[d], pb[d], tol);
                EXPECT_NEAR(ph[d], pb[d], tol);
                EXPECT_NEAR(pb2[d], pb[d], tol);
            }
        }
        // Hermite tangents of a Bezier are 3 (P1 - P0) and 3 (P3 - P2).  D1 = p1 + 2 p2 + 3 p3 sums
        // power coefficients of size up to 12 max|P| (the row sums of |M_B|), four roundings
        // each: 64 eps max|P|.
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(hermite.d0[d], 3 * (b.points[1][d] - b.points[0][d]), 64 * std::numeric_limits<double>::epsilon() * scale);
            EXPECT_NEAR(hermite.d1[d], 3 * (b.points[3][d] - b.points[2][d]), 64 * std::numeric_limits<double>::epsilon() * scale);
        }
    }
}

// The seed's quartic A..E reproduces |Q'(u)|^2 computed from the derivative, to a few ulps of
// the size of its terms (sum of |coefficients| times u^k).
TEST(bases_test, quartic_reproduces_speed_squared) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(-3, 3);
    for (int trial = 0; trial < 200; ++trial) {
        cubic<double, 3> c;
        for (auto& p : c.p)
            for (int d = 0; d < 3; ++d) p[d] = coord(rng);
        const auto q = c.quartic();
        for (int k = 0; k <= 32; ++k) {
            const double u = k / 32.0;
            const auto v = c.velocity(u);
            const double direct = dot(v, v);
            const double size = std::fabs(q.A) + std::fabs(q.B) + std::fabs(q.C) + std::fabs(q.D) + std::fabs(q.E);
            EXPECT_NEAR(q(u), direct, 32 * std::numeric_limits<double>::epsilon() * size);
        }
    }
}

// Position and derivatives in one call match the separate evaluations, and the derivatives
// match central differences of the position.
TEST(bases_test, evaluate_returns_position_and_derivatives) {
    const auto c = test::smooth_curve();
    for (double u : {0.0, 0.3, 0.7, 1.0}) {
        const auto j = c.evaluate(u, 3);
        EXPECT_EQ(j.position, c.position(u));
        EXPECT_EQ(j.first, c.velocity(u));
        EXPECT_EQ(j.second, c.acceleration(u));
        EXPECT_EQ(j.third, 6.0 * c.p[3]);
        const double h = 1e-5;
        const auto diff = (c.position(u + h) - c.position(u - h)) * (1 / (2 * h));
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(diff[d], j.first[d], 1e-8);
    }
}
