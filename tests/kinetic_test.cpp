// kinetic_test: the double interpolant method (kinetic.hpp) and orientation keys (orientation.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "arcbench/kinetic.hpp"
#include "arcbench/kochanek_bartels.hpp"
#include "arcbench/orientation.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;
using arcbench::test::reference_distance;

namespace {
spline<double, 3> path() {
    return catmull_rom_spline(std::vector<vec<double, 3>>{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {6, 0, 1}});
}


inversion_options<double> newton(double tol) {
    inversion_options<double> o;
    o.tol = {tol, 0};
    return o;
}
}  // namespace

// A kinetic spline of constant speed gives equal distances per time step along the curve,
// checked against the reference arclength, to the inversion tolerance (twice: both ends).
TEST(kinetic_test, constant_speed_gives_equal_steps) {
    const auto s = path();
    const double tol = 1e-11;
    const arclength_inverse<double, 3> inv(s, newton(tol));
    const double L = inv.length();
    const auto profile = distance_profile::from_distance_keys({0, 2}, {0, L}, kinetic_interpolation::monotone);
    const int N = 16;
    reference_real previous = 0;
    std::size_t hint = 0;
    for (int k = 1; k <= N; ++k) {
        const auto m = sample_motion(inv, profile, 2.0 * k / N, inversion_method::newton, &hint);
        // The hint changes nothing but the search.
        EXPECT_EQ(m.U, sample_motion(inv, profile, 2.0 * k / N, inversion_method::newton).U);
        const reference_real here = reference_distance(s, m.U);
        EXPECT_NEAR(double(here - previous), L / N, 2 * tol * L) << "step " << k;
        EXPECT_NEAR(m.speed, L / 2, 1e-12 * L);
        previous = here;
    }
}

// The motion passes every distance key at its time; with monotone keys the distance never
// decreases (dense sampling, including flat stretches where a plain cubic would overshoot).
TEST(kinetic_test, passes_keys_and_is_monotone) {
    const std::vector<double> t = {0, 1, 2, 3, 5, 6}, s = {0, 0.1, 0.1, 3.0, 3.2, 9.0};
    const auto p = distance_profile::from_distance_keys(t, s, kinetic_interpolation::monotone);
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(p.evaluate(t[k]).s, s[k], 1e-15 * 9) << k;
    double last = -1;
    for (int i = 0; i <= 6000; ++i) {
        const auto d = p.evaluate(i / 1000.0);
        EXPECT_GE(d.s, last - 1e-15) << i / 1000.0;
        EXPECT_GE(d.ds, -1e-12);
        last = d.s;
    }
    // Between equal keys the distance stays put (Fritsch-Carlson sets both tangents to 0).
    EXPECT_NEAR(p.evaluate(1.5).s, 0.1, 1e-15);
}

// The speed along the path equals ds/dt, and the velocity vector is tangent with that length;
// ds/dt matches a central difference of s(t).
TEST(kinetic_test, speed_along_the_path_is_ds_dt) {
    const auto s = path();
    const arclength_inverse<double, 3> inv(s, newton(1e-12));
    const auto p = distance_profile::from_distance_keys({0, 1, 3}, {0, 0.3 * inv.length(), inv.length()}, kinetic_interpolation::ease_in_out);
    for (double t : {0.2, 0.7, 1.4, 2.5}) {
        const auto m = sample_motion(inv, p, t, inversion_method::newton);
        const double h = 1e-6;
        const double numeric = (p.evaluate(t + h).s - p.evaluate(t - h).s) / (2 * h);
        EXPECT_NEAR(m.speed, std::fabs(numeric), 1e-6);
        EXPECT_NEAR(norm(m.velocity), m.speed, 1e-12 * (1 + m.speed));
        const auto tangent = s.evaluate(m.U, 1).first;
        EXPECT_NEAR(dot(m.velocity, tangent), m.speed * norm(tangent), 1e-10 * (1 + m.speed * norm(tangent)));
        // Position from the motion equals Q(U).
        EXPECT_EQ(m.position, s.evaluate(m.U, 0).position);
    }
}

// Velocity keys integrate exactly: constant v gives s = v t; a linear ramp gives a parabola.
TEST(kinetic_test, velocity_keys_integrate_exactly) {
    const auto c = distance_profile::from_velocity_keys({0, 4}, {2, 2});
    EXPECT_DOUBLE_EQ(c.evaluate(1.5).s, 3.0);
    const auto r = distance_profile::from_velocity_keys({0, 2}, {0, 4});  // v = 2t, s = t^2
    EXPECT_DOUBLE_EQ(r.evaluate(1.5).s, 2.25);
    EXPECT_DOUBLE_EQ(r.evaluate(1.5).ds, 3.0);
    EXPECT_DOUBLE_EQ(r.evaluate(1.5).d2s, 2.0);
    EXPECT_THROW(distance_profile::from_velocity_keys({0, 0}, {1, 1}), std::invalid_argument);
}

// Orientation: proper rotations (orthonormal, determinant 1), the keys are interpolated, and a
// single-axis rotation is reproduced: Z from 0 to 90 degrees passes 45 degrees halfway.
TEST(kinetic_test, orientation_interpolates_proper_rotations) {
    const double deg = M_PI / 180;
    for (auto mode : {orientation_interpolation::euler, orientation_interpolation::slerp}) {
        const std::vector<double> times = {0, 1, 2, 4};
        const std::vector<std::array<double, 3>> angles = {{0, 0, 0}, {30 * deg, 20 * deg, -10 * deg}, {90 * deg, -40 * deg, 15 * deg}, {180 * deg, 0, 0}};
        const orientation_track track("ZYX", times, angles, mode);
        for (std::size_t k = 0; k < times.size(); ++k) {
            const auto R = track.rotation(times[k]), K = rotation_from_angles("ZYX", angles[k]);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) EXPECT_NEAR(R[i][j], K[i][j], 1e-12);
        }
        for (double t = 0; t <= 4; t += 0.05) {
            const auto R = track.rotation(t);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    double d = 0;
                    for (int k = 0; k < 3; ++k) d += R[k][i] * R[k][j];
                    EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-12);
                }
            const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) - R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                               R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
            EXPECT_NEAR(det, 1.0, 1e-12);
            const auto q = quaternion_from_matrix(R);
            const auto back = matrix_from_quaternion(q);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[i][j], R[i][j], 1e-12);
        }
        const orientation_track z("ZYX", {0, 1}, {{0, 0, 0}, {90 * deg, 0, 0}}, mode);
        const auto R = z.rotation(0.5), expected = axis_rotation('Z', 45 * deg);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(R[i][j], expected[i][j], 1e-12);
        const auto q = quaternion_from_matrix(R);
        EXPECT_NEAR(q[0], std::cos(22.5 * deg), 1e-12);
        EXPECT_NEAR(q[3], std::sin(22.5 * deg), 1e-12);
    }
    EXPECT_THROW(orientation_track("ZZY", {0, 1}, {{0, 0, 0}, {0, 0, 0}}, orientation_interpolation::euler), std::invalid_argument);
}

// Angles from a rotation (Bernardes and Viollet's direct method): for every one of the 12 axis
// orders, angles drawn at random, at zero and in gimbal lock (a2 = 0 or pi for the proper orders,
// +-pi/2 for Tait-Bryan) give back the same rotation to 1e-12, with a2 in its range; away from
// lock the angles themselves come back; and a slerp track's angles rebuild its rotation.
TEST(kinetic_test, angles_from_quaternion_rebuild_the_rotation) {
    const double pi = std::acos(-1.0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> any(-pi, pi), middle(0.1, pi - 0.1);
    int checked = 0;
    for (const char* axes : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}) {
        const bool proper = axes[0] == axes[2];
        std::vector<std::array<double, 3>> cases = {{0, 0, 0}, {0.3, proper ? 0.0 : pi / 2, -0.4}, {0.3, proper ? pi : -pi / 2, 0.7}};
        for (int k = 0; k < 200; ++k) {
            const double a2 = proper ? middle(rng) : middle(rng) - pi / 2;
            cases.push_back({any(rng), a2, any(rng)});
        }
        for (std::size_t c = 0; c < cases.size(); ++c) {
            const auto R = rotation_from_angles(axes, cases[c]);
            const auto a = angles_from_quaternion(axes, quaternion_from_matrix(R));
            const auto back = rotation_from_angles(axes, a);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) ASSERT_NEAR(back[i][j], R[i][j], 1e-12) << axes << " case " << c;
            if (proper) {
                EXPECT_TRUE(a[1] >= 0 && a[1] <= pi) << axes;
            } else {
                EXPECT_TRUE(a[1] >= -pi / 2 - 1e-12 && a[1] <= pi / 2 + 1e-12) << axes;
            }
            if (c >= 3) {
                for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], cases[c][i], 1e-9) << axes << " case " << c;
            }
            ++checked;
        }
    }
    const orientation_track track("ZYX", {0, 1, 2}, {{0, 0, 0}, {1, 0.5, -0.3}, {2.5, -0.2, 0.4}}, orientation_interpolation::slerp);
    for (double t = 0; t <= 2; t += 0.1) {
        const auto R = track.rotation(t), back = rotation_from_angles("ZYX", track.angles(t));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[i][j], R[i][j], 1e-12);
    }
    const orientation_track euler("ZYX", {0, 1}, {{0, 0, 0}, {1, 0.5, -0.3}}, orientation_interpolation::euler);
    EXPECT_NEAR(euler.angles(1)[0], 1.0, 1e-15);
    EXPECT_NEAR(euler.angles(1)[2], -0.3, 1e-15);
    std::printf("%d rotations decomposed\n", checked);
}
