// orientation.hpp: orientation as three rotations about given axes (seed, "Global
// parametrization: series of three rotations along given axes"), interpolated between keys.
//
// An axis order "ABC" (letters from X, Y, Z, neighbours different, e.g. "ZYX", "XYZ", "ZXZ")
// and angles (a1, a2, a3) give
//   R = R_A(a1) R_B(a2) R_C(a3),
// the rotation that applies R_C first (to column vectors).  R_X(a) = [[1,0,0],[0,c,-s],[0,s,c]],
// R_Y(a) = [[c,0,s],[0,1,0],[-s,0,c]], R_Z(a) = [[c,-s,0],[s,c,0],[0,0,1]].
//
// Interpolation:
//   euler  each angle by a Catmull-Rom spline over the keys (the spline machinery of
//          kochanek_bartels.hpp, one spline whose three coordinates are the three angles, at
//          U = k + (t - t_k)/(t_{k+1} - t_k)).  Simple,
//          but where the middle angle makes the first and third axes coincide (a2 = +-90 deg for
//          "ZYX") the angle form is in gimbal lock: one degree of freedom is lost, and small
//          changes of orientation need large changes of angles, so the interpolated motion swings.
//   slerp  spherical linear interpolation of the keys' quaternions (Shoemake, "Animating
//          rotation with quaternion curves", SIGGRAPH 1985), along the shorter arc: no gimbal
//          lock, constant angular speed within each interval.
// Quaternions are (w, x, y, z), from the matrix by Shepperd's method (S. W. Shepperd,
// "Quaternion from rotation matrix", J. Guidance and Control 1 (1978) 223-224).
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcbench/kochanek_bartels.hpp"

namespace arcbench {

using matrix3 = std::array<std::array<double, 3>, 3>;
using quaternion = std::array<double, 4>;  // w, x, y, z

inline bool valid_axis_order(const std::string& axes) {
    if (axes.size() != 3) return false;
    for (char c : axes)
        if (c != 'X' && c != 'Y' && c != 'Z') return false;
    return axes[0] != axes[1] && axes[1] != axes[2];
}

inline matrix3 axis_rotation(char axis, double a) {
    const double c = std::cos(a), s = std::sin(a);
    switch (axis) {
        case 'X': return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
        case 'Y': return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
        default: return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
    }
}

inline matrix3 multiply(const matrix3& a, const matrix3& b) {
    matrix3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}

// R = R_A(a1) R_B(a2) R_C(a3) for axes "ABC"; angles in radians.
inline matrix3 rotation_from_angles(const std::string& axes, const std::array<double, 3>& a) {
    if (!valid_axis_order(axes)) throw std::invalid_argument("unknown axis order '" + axes + "'");
    return multiply(multiply(axis_rotation(axes[0], a[0]), axis_rotation(axes[1], a[1])), axis_rotation(axes[2], a[2]));
}

inline quaternion quaternion_from_matrix(const matrix3& m) {
    const double tr = m[0][0] + m[1][1] + m[2][2];
    quaternion q;
    if (tr >= m[0][0] && tr >= m[1][1] && tr >= m[2][2]) {
        const double r = std::sqrt(1 + tr) * 2;
        q = {r / 4, (m[2][1] - m[1][2]) / r, (m[0][2] - m[2][0]) / r, (m[1][0] - m[0][1]) / r};
    } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
        const double r = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
        q = {(m[2][1] - m[1][2]) / r, r / 4, (m[0][1] + m[1][0]) / r, (m[0][2] + m[2][0]) / r};
    } else if (m[1][1] >= m[2][2]) {
        const double r = std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
        q = {(m[0][2] - m[2][0]) / r, (m[0][1] + m[1][0]) / r, r / 4, (m[1][2] + m[2][1]) / r};
    } else {
        const double r = std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
        q = {(m[1][0] - m[0][1]) / r, (m[0][2] + m[2][0]) / r, (m[1][2] + m[2][1]) / r, r / 4};
    }
    if (q[0] < 0)
        for (auto& x : q) x = -x;  // canonical sign: w >= 0
    return q;
}

inline matrix3 matrix_from_quaternion(const quaternion& q) {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

inline quaternion slerp(quaternion a, const quaternion& b, double x) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {
        for (auto& c : a) c = -c;
        d = -d;
    }
    quaternion r;
    if (d > 1 - 1e-12) {  // nearly equal: linear interpolation, then normalise
        for (int i = 0; i < 4; ++i) r[i] = a[i] + x * (b[i] - a[i]);
    } else {
        const double theta = std::acos(d), s = std::sin(theta);
        const double wa = std::sin((1 - x) * theta) / s, wb = std::sin(x * theta) / s;
        for (int i = 0; i < 4; ++i) r[i] = wa * a[i] + wb * b[i];
    }
    const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    for (auto& c : r) c /= n;
    return r;
}

// The angles (a1, a2, a3) with R_A(a1) R_B(a2) R_C(a3) = the rotation of q, for axes "ABC", in
// radians: the direct method of Bernardes and Viollet ("Quaternion to Euler angles conversion: a
// direct, general and computationally efficient method", PLoS ONE 17(11), 2022), which covers
// the proper (A = C) and the Tait-Bryan orders alike.  a1 and a3 lie in [-pi, pi]; a2 in [0, pi]
// (proper) or [-pi/2, pi/2] (Tait-Bryan).  In gimbal lock (a2 at an end of its range) only a1 + a3
// or a1 - a3 is determined: a1 is then 0.
inline std::array<double, 3> angles_from_quaternion(const std::string& axes, const quaternion& q) {
    if (!valid_axis_order(axes)) throw std::invalid_argument("unknown axis order '" + axes + "'");
    // The paper's sequence (i, j, k) is extrinsic: R = R_k(t3) R_j(t2) R_i(t1), which is ours
    // read backwards: i = C, j = B, k = A, (t1, t2, t3) = (a3, a2, a1).
    int i = axes[2] - 'X' + 1, j = axes[1] - 'X' + 1, k = axes[0] - 'X' + 1;
    const bool proper = i == k;
    if (proper) k = 6 - i - j;
    const double eps = double((i - j) * (j - k) * (k - i)) / 2;
    double a, b, c, d;
    if (proper) {
        a = q[0], b = q[i], c = q[j], d = q[k] * eps;
    } else {
        a = q[0] - q[j], b = q[i] + q[k] * eps, c = q[j] + q[0], d = q[k] * eps - q[i];
    }
    const double pi = std::acos(-1.0);
    double t2 = 2 * std::atan2(std::hypot(c, d), std::hypot(a, b));
    const double plus = std::atan2(b, a), minus = std::atan2(d, c);
    double t1, t3;
    const double lock = 1e-12;
    if (std::fabs(t2) < lock) {
        t1 = 0, t3 = 2 * plus;
    } else if (std::fabs(t2 - pi) < lock) {
        t1 = 0, t3 = 2 * minus;
    } else {
        t1 = plus - minus, t3 = plus + minus;
    }
    if (!proper) {
        t3 *= eps;
        t2 -= pi / 2;
    }
    auto wrap = [&](double x) { return x > pi ? x - 2 * pi : x < -pi ? x + 2 * pi : x; };
    return {wrap(t3), t2, wrap(t1)};
}

// Radians to degrees, as animate reports its angles.
inline double radians_to_degrees(double radians) { return radians * 180 / std::acos(-1.0); }

enum class orientation_interpolation { euler, slerp };

class orientation_track {
public:
    // times strictly increasing (at least 2), angles in radians.
    orientation_track(std::string axes, std::vector<double> times, std::vector<std::array<double, 3>> angles,
                      orientation_interpolation mode)
        : axes_(std::move(axes)), times_(std::move(times)), angles_(std::move(angles)), mode_(mode) {
        if (!valid_axis_order(axes_)) throw std::invalid_argument("unknown axis order '" + axes_ + "'");
        if (times_.size() < 2 || times_.size() != angles_.size()) throw std::invalid_argument("orientation needs at least 2 keys");
        for (std::size_t k = 0; k + 1 < times_.size(); ++k)
            if (!(times_[k + 1] > times_[k])) throw std::invalid_argument("orientation key times must be strictly increasing");
        std::vector<vec<double, 3>> keys;
        for (const auto& a : angles_) keys.push_back({a[0], a[1], a[2]});
        angle_spline_ = catmull_rom_spline(keys);
        for (const auto& a : angles_) quaternions_.push_back(quaternion_from_matrix(rotation_from_angles(axes_, a)));
    }

    matrix3 rotation(double t) const {
        if (mode_ == orientation_interpolation::slerp) {
            const auto [k, x] = locate_time(t);
            return matrix_from_quaternion(slerp(quaternions_[k], quaternions_[k + 1], x));
        }
        return rotation_from_angles(axes_, angles(t));
    }

    // The three angles at t, in radians: the interpolated angles (euler), or those of the
    // interpolated rotation (slerp, by angles_from_quaternion).
    std::array<double, 3> angles(double t) const {
        const auto [k, x] = locate_time(t);
        if (mode_ == orientation_interpolation::slerp) return angles_from_quaternion(axes_, slerp(quaternions_[k], quaternions_[k + 1], x));
        const auto a = angle_spline_.evaluate(double(k) + x, 0).position;
        return {a[0], a[1], a[2]};
    }

private:
    std::pair<std::size_t, double> locate_time(double t) const {
        if (t <= times_.front()) return {0, 0.0};
        if (t >= times_.back()) return {times_.size() - 2, 1.0};
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
        return {k, (t - times_[k]) / (times_[k + 1] - times_[k])};
    }

    std::string axes_;
    std::vector<double> times_;
    std::vector<std::array<double, 3>> angles_;
    orientation_interpolation mode_;
    spline<double, 3> angle_spline_;
    std::vector<quaternion> quaternions_;
};

}  // namespace arcbench
