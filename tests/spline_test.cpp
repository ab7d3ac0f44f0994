// spline_test: Kochanek-Bartels, Catmull-Rom and cardinal splines, end conditions and the
// global parameter.
#include <gtest/gtest.h>

#include "arcbench/kochanek_bartels.hpp"

using namespace arcbench;
using v3 = vec<double, 3>;

namespace {
const std::vector<v3> keys = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {6, 0, 1}};
constexpr double eps = std::numeric_limits<double>::epsilon();

void expect_near(const v3& a, const v3& b, double tol) {
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a[d], b[d], tol) << "component " << d;
}
}  // namespace

// Every segment starts and ends at its keys (to a few ulps of the key size, from the Hermite
// to power conversion).
TEST(spline_test, splines_interpolate_their_keys) {
    std::vector<tcb<double>> p(keys.size(), tcb<double>{0.3, -0.4, 0.2});
    for (bool closed : {false, true}) {
        const auto s = kochanek_bartels_spline(keys, p, {}, closed);
        ASSERT_EQ(s.size(), closed ? keys.size() : keys.size() - 1);
        for (std::size_t i = 0; i < s.size(); ++i) {
            expect_near(s.segments[i].position(0.0), keys[i], 16 * eps * 6);
            expect_near(s.segments[i].position(1.0), keys[(i + 1) % keys.size()], 16 * eps * 6);
        }
    }
}

// Catmull-Rom: DS_i = DD_i = (P_{i+1} - P_{i-1}) / 2 at the interior keys, and C1 there.
TEST(spline_test, catmull_rom_tangents_are_half_the_neighbour_chord) {
    const auto s = catmull_rom_spline(keys);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const v3 expected = 0.5 * (keys[i + 1] - keys[i - 1]);
        expect_near(s.segments[i].velocity(0.0), expected, 32 * eps * 6);     // DD_i
        expect_near(s.segments[i - 1].velocity(1.0), expected, 32 * eps * 6);  // DS_i
    }
}

// c = 0 gives DS_i = DD_i exactly (the formulas then coincide term by term).
TEST(spline_test, zero_continuity_gives_equal_tangents) {
    const v3 dm{1, 2, 3}, dp{-2, 0.5, 4};
    for (double t : {-0.5, 0.0, 0.7})
        for (double b : {-1.0, 0.0, 0.3}) {
            const auto k = kochanek_bartels_tangents(dm, dp, tcb<double>{t, 0.0, b});
            EXPECT_EQ(k.arriving, k.leaving);
        }
}

// t = 1 gives zero tangents whatever c and b.
TEST(spline_test, unit_tension_gives_zero_tangents) {
    const auto k = kochanek_bartels_tangents(v3{1, 2, 3}, v3{-2, 0.5, 4}, tcb<double>{1.0, 0.4, -0.6});
    EXPECT_EQ(k.arriving, v3{});
    EXPECT_EQ(k.leaving, v3{});
}

// Each of t, c and b alone reproduces the seed's single-parameter formula.
TEST(spline_test, single_parameters_reproduce_the_seed_formulas) {
    const v3 dm{1, 2, 3}, dp{-2, 0.5, 4};
    const double x = 0.37;
    const double tol = 8 * eps * 4;
    auto t = kochanek_bartels_tangents(dm, dp, tcb<double>{x, 0, 0});
    expect_near(t.arriving, (1 - x) / 2 * (dp + dm), tol);  // seed, "Tension"
    expect_near(t.leaving, (1 - x) / 2 * (dp + dm), tol);
    auto b = kochanek_bartels_tangents(dm, dp, tcb<double>{0, 0, x});
    expect_near(b.arriving, (1 - x) / 2 * dp + (1 + x) / 2 * dm, tol);  // seed, "Bias"
    expect_near(b.leaving, (1 - x) / 2 * dp + (1 + x) / 2 * dm, tol);
    auto c = kochanek_bartels_tangents(dm, dp, tcb<double>{0, x, 0});
    expect_near(c.arriving, (1 + x) / 2 * dp + (1 - x) / 2 * dm, tol);  // seed, "Discontinuity"
    expect_near(c.leaving, (1 - x) / 2 * dp + (1 + x) / 2 * dm, tol);
}

// With c = 0 the spline is C1 at the keys; with c != 0 it is not.
TEST(spline_test, continuity_controls_the_tangent_jump) {
    std::vector<tcb<double>> smooth(keys.size(), tcb<double>{0.2, 0.0, -0.3});
    const auto s = kochanek_bartels_spline(keys, smooth);
    for (std::size_t i = 1; i < s.size(); ++i) expect_near(s.segments[i - 1].velocity(1.0), s.segments[i].velocity(0.0), 64 * eps * 6);
    std::vector<tcb<double>> kinked(keys.size(), tcb<double>{0.0, 0.5, 0.0});
    const auto k = kochanek_bartels_spline(keys, kinked);
    const v3 jump = k.segments[0].velocity(1.0) - k.segments[1].velocity(0.0);
    EXPECT_GT(norm(jump), 0.5);
}

// End conditions: chord, parabola (tangent of the parabola through the three outer keys) and
// explicit tangents; the cardinal spline is KB with c = b = 0.
TEST(spline_test, end_conditions) {
    const auto chord = catmull_rom_spline(keys);
    expect_near(chord.segments.front().velocity(0.0), keys[1] - keys[0], 32 * eps * 6);
    expect_near(chord.segments.back().velocity(1.0), keys[4] - keys[3], 32 * eps * 6);

    end_condition<double, 3> parabola{end_kind::parabola, {}, {}};
    const auto p = catmull_rom_spline(keys, parabola);
    // Parabola through P0, P1, P2 at 0, 1, 2: Q(u) = P0 + u (P1 - P0) + u(u-1)/2 (P2 - 2 P1 + P0);
    // Q'(0) = (P1 - P0) - (P2 - 2 P1 + P0) / 2.
    const v3 q0 = (keys[1] - keys[0]) - 0.5 * (keys[2] - 2.0 * keys[1] + keys[0]);
    expect_near(p.segments.front().velocity(0.0), q0, 32 * eps * 6);
    const v3 qn = (keys[4] - keys[3]) + 0.5 * (keys[4] - 2.0 * keys[3] + keys[2]);
    expect_near(p.segments.back().velocity(1.0), qn, 32 * eps * 6);

    end_condition<double, 3> given{end_kind::explicit_tangents, {1, 0, 0}, {0, -1, 0}};
    const auto e = catmull_rom_spline(keys, given);
    expect_near(e.segments.front().velocity(0.0), v3{1, 0, 0}, 32 * eps * 6);
    expect_near(e.segments.back().velocity(1.0), v3{0, -1, 0}, 32 * eps * 6);

    const auto card = cardinal_spline(keys, 0.25);
    const auto kb = kochanek_bartels_spline(keys, std::vector<tcb<double>>(keys.size(), tcb<double>{0.25, 0, 0}));
    for (std::size_t i = 0; i < card.size(); ++i) EXPECT_EQ(card.segments[i], kb.segments[i]);
}

TEST(spline_test, rejects_too_few_keys) {
    EXPECT_THROW(catmull_rom_spline(std::vector<v3>{{0, 0, 0}}), std::invalid_argument);
    EXPECT_THROW(catmull_rom_spline(std::vector<v3>{{0, 0, 0}, {1, 0, 0}}, {}, true), std::invalid_argument);
}

// U maps to the right segment at, just below and just above each integer, and at 0 and n; the
// local parameter is exact.
TEST(spline_test, global_parameter_maps_to_segments) {
    const std::size_t n = 4;
    auto at = locate(0.0, n);
    EXPECT_EQ(at.segment, 0u);
    EXPECT_EQ(at.u, 0.0);
    at = locate(double(n), n);
    EXPECT_EQ(at.segment, n - 1);
    EXPECT_EQ(at.u, 1.0);
    for (std::size_t i = 1; i < n; ++i) {
        const double I = double(i);
        at = locate(I, n);
        EXPECT_EQ(at.segment, i);
        EXPECT_EQ(at.u, 0.0);
        const double below = std::nextafter(I, 0.0), above = std::nextafter(I, 10.0);
        at = locate(below, n);
        EXPECT_EQ(at.segment, i - 1);
        EXPECT_EQ(at.u, below - double(i - 1));
        EXPECT_LT(at.u, 1.0);
        at = locate(above, n);
        EXPECT_EQ(at.segment, i);
        EXPECT_EQ(at.u, above - I);
        EXPECT_GT(at.u, 0.0);
    }
    EXPECT_THROW(locate(-1e-300, n), std::domain_error);
    EXPECT_THROW(locate(std::nextafter(4.0, 5.0), n), std::domain_error);
    EXPECT_THROW(locate(std::nan(""), n), std::domain_error);
}
