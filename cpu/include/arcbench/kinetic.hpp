// kinetic.hpp: kinetic control by the double interpolant method (seed, "Kinetic control").
//
// Two curves: the position spline Q(U) gives the path; the kinetic spline s(t) gives the
// distance travelled along it at time t.  At each time step: compute s(t), find U with
// s(U) = s(t) by inversion (inversion.hpp), evaluate Q(U)  (seed, "The double interpolant method").
//
// Distance keys (t_k, s_k) are interpolated by a monotone cubic: Hermite pieces whose tangents
// are Fritsch and Carlson's, so the distance never decreases between keys that do not
// (F. N. Fritsch and R. E. Carlson, "Monotone Piecewise Cubic Interpolation", SIAM J. Numer.
// Anal. 17 (1980) 238-246):
//   d_k = (s_{k+1} - s_k) / (t_{k+1} - t_k);  m_k = (d_{k-1} + d_k)/2 inside (0 where the
//   secants change sign or one is 0), m_0 = d_0, m_n = d_{n-1};  then per interval, with
//   a = m_k/d_k, b = m_{k+1}/d_k: if a^2 + b^2 > 9, scale both by 3 / sqrt(a^2 + b^2).
// Also: linear interpolation, and ease_in_out (every key tangent 0: each piece starts and ends
// at rest, s = s_k + (s_{k+1} - s_k)(3x^2 - 2x^3)).
//
// Velocity keys (t_k, v_k) are interpolated linearly and integrated exactly, so s(t) is
// piecewise quadratic with s(t_0) = 0.
//
// Along the path, with T = Q'/|Q'| the unit tangent:
//   velocity = T ds/dt,  acceleration = T d2s/dt2 + (dT/ds) (ds/dt)^2,
//   dT/ds = (Q'' - (Q''.T) T) / |Q'|^2.
// At a zero-speed point (a cusp) T is the limit direction Q''/|Q''| and the curvature term is
// dropped (it is not defined there); where Q' and Q'' both vanish, T = 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "arcbench/inversion.hpp"

namespace arcbench {

enum class kinetic_interpolation { monotone, linear, ease_in_out };

// s(t) and its first two derivatives.
struct distance_sample {
    double s = 0, ds = 0, d2s = 0;
};

class distance_profile {
public:
    // From distance keys.  Precondition: at least 2 keys, strictly increasing times.
    static distance_profile from_distance_keys(std::vector<double> t, std::vector<double> s, kinetic_interpolation mode) {
        check(t, s);
        distance_profile p;
        p.t_ = std::move(t);
        p.s_ = std::move(s);
        p.velocity_ = false;
        const std::size_t n = p.t_.size() - 1;
        std::vector<double> d(n);
        for (std::size_t k = 0; k < n; ++k) d[k] = (p.s_[k + 1] - p.s_[k]) / (p.t_[k + 1] - p.t_[k]);
        p.m_.assign(n + 1, 0.0);
        if (mode == kinetic_interpolation::monotone) {
            p.m_[0] = d[0];
            p.m_[n] = d[n - 1];
            for (std::size_t k = 1; k < n; ++k) p.m_[k] = (d[k - 1] * d[k] <= 0) ? 0.0 : (d[k - 1] + d[k]) / 2;
            for (std::size_t k = 0; k < n; ++k) {
                if (d[k] == 0) {
                    p.m_[k] = p.m_[k + 1] = 0;
                    continue;
                }
                const double a = p.m_[k] / d[k], b = p.m_[k + 1] / d[k];
                if (a * a + b * b > 9) {
                    const double tau = 3 / std::sqrt(a * a + b * b);
                    p.m_[k] = tau * a * d[k];
                    p.m_[k + 1] = tau * b * d[k];
                }
            }
        }
        p.mode_ = mode;
        p.secant_ = std::move(d);
        return p;
    }

    // From velocity keys, integrated from s = 0 at the first time.
    static distance_profile from_velocity_keys(std::vector<double> t, std::vector<double> v) {
        check(t, v);
        distance_profile p;
        p.velocity_ = true;
        p.t_ = std::move(t);
        p.m_ = std::move(v);  // the velocities
        p.s_.assign(p.t_.size(), 0.0);
        for (std::size_t k = 0; k + 1 < p.t_.size(); ++k)
            p.s_[k + 1] = p.s_[k] + (p.t_[k + 1] - p.t_[k]) * (p.m_[k] + p.m_[k + 1]) / 2;
        return p;
    }

    double start_time() const { return t_.front(); }
    double end_time() const { return t_.back(); }
    const std::vector<double>& key_times() const { return t_; }
    const std::vector<double>& key_distances() const { return s_; }

    // Smallest and largest distance reached (at keys, or where a linear velocity crosses 0).
    std::pair<double, double> range() const {
        double lo = *std::min_element(s_.begin(), s_.end()), hi = *std::max_element(s_.begin(), s_.end());
        if (velocity_)
            for (std::size_t k = 0; k + 1 < t_.size(); ++k)
                if (m_[k] * m_[k + 1] < 0) {
                    const double x = m_[k] / (m_[k] - m_[k + 1]) * (t_[k + 1] - t_[k]);
                    const double s = evaluate(t_[k] + x).s;
                    lo = std::min(lo, s), hi = std::max(hi, s);
                }
        return {lo, hi};
    }

    // s(t) on [t_0, t_n] (the derivatives at the ends are one-sided); outside, the first or last
    // key's distance, at rest.
    distance_sample evaluate(double t) const {
        if (t < t_.front()) return {s_.front(), 0, 0};
        if (t > t_.back()) return {s_.back(), 0, 0};
        const std::size_t k = std::min(
            static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1, t_.size() - 2);
        const double h = t_[k + 1] - t_[k], x = (t - t_[k]) / h;
        if (velocity_) {
            const double v0 = m_[k], v1 = m_[k + 1];
            const double dt = t - t_[k];
            return {s_[k] + dt * v0 + dt * dt * (v1 - v0) / (2 * h), v0 + x * (v1 - v0), (v1 - v0) / h};
        }
        if (mode_ == kinetic_interpolation::linear) return {s_[k] + x * (s_[k + 1] - s_[k]), secant_[k], 0};
        // Cubic Hermite on [t_k, t_k+1] with values s_k, s_k+1 and slopes m_k, m_k+1.
        const double x2 = x * x, x3 = x2 * x;
        const double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x, h01 = -2 * x3 + 3 * x2, h11 = x3 - x2;
        const double d00 = 6 * x2 - 6 * x, d10 = 3 * x2 - 4 * x + 1, d01 = -6 * x2 + 6 * x, d11 = 3 * x2 - 2 * x;
        const double e00 = 12 * x - 6, e10 = 6 * x - 4, e01 = -12 * x + 6, e11 = 6 * x - 2;
        const double a = s_[k], b = s_[k + 1], ma = m_[k] * h, mb = m_[k + 1] * h;
        return {h00 * a + h10 * ma + h01 * b + h11 * mb, (d00 * a + d10 * ma + d01 * b + d11 * mb) / h,
                (e00 * a + e10 * ma + e01 * b + e11 * mb) / (h * h)};
    }

private:
    static void check(const std::vector<double>& t, const std::vector<double>& y) {
        if (t.size() < 2 || t.size() != y.size()) throw std::invalid_argument("a kinetic spline needs at least 2 keys");
        for (std::size_t k = 0; k + 1 < t.size(); ++k)
            if (!(t[k + 1] > t[k])) throw std::invalid_argument("key times must be strictly increasing");
    }

    std::vector<double> t_, s_, m_, secant_;
    kinetic_interpolation mode_ = kinetic_interpolation::monotone;
    bool velocity_ = false;
};

struct motion_sample {
    double t = 0, s = 0, U = 0;
    vec<double, 3> position, velocity, acceleration;
    double speed = 0;  // |ds/dt|
    bool met_tolerance = true;
};

// Samples the motion at time t: distance, parameter (by `inv`), position, velocity, acceleration.
// `hint` carries the previous step's place in the inversion table from frame to frame.
inline motion_sample sample_motion(const arclength_inverse<double, 3>& inv, const distance_profile& profile, double t,
                                   inversion_method method, std::size_t* hint = nullptr) {
    motion_sample m;
    m.t = t;
    const auto d = profile.evaluate(t);
    const auto r = inv.invert(std::clamp(d.s, 0.0, inv.length()), method, hint);
    m.s = r.s;
    m.U = r.U;
    m.met_tolerance = r.met_tolerance;
    const auto j = inv.curve().evaluate(r.U, 2);
    m.position = j.position;
    const double speed = norm(j.first);
    vec<double, 3> T{}, curvature{};
    if (speed > 0) {
        T = j.first * (1 / speed);
        curvature = (j.second - dot(j.second, T) * T) * (1 / (speed * speed));
    } else if (const double a = norm(j.second); a > 0) {
        T = j.second * (1 / a);
    }
    m.velocity = d.ds * T;
    m.acceleration = d.d2s * T + (d.ds * d.ds) * curvature;
    m.speed = std::fabs(d.ds);
    return m;
}

}  // namespace arcbench
