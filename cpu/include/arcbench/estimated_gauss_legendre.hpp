// estimated_gauss_legendre.hpp: arclength by Gauss-Legendre with the order chosen from an
// a-priori estimate, and bisection where no order suffices: the strategy of the kurbo library
// (`CubicBez::arclen` in src/cubicbez.rs, https://github.com/linebender/kurbo, described in its
// source comments), written here from that description in the power basis.
//
// For the piece [a, b] of the curve, x in [-1, 1] with u = c + h x, the derivative in x is the
// quadratic D(x) = e0 + e1 x + e2 x^2, e0 = h Q'(c), e1 = h^2 Q''(c), e2 = h^3 Q'''(c) / 2, and
// the length is the integral of |D| over [-1, 1].  The strategy:
//   est   = sum_i w_i |D'(x_i)|^2 / |D(x_i)|^2 over the 8-point Gauss-Legendre rule (an integral of
//           |Q''|^2 / |Q'|^2, large where the speed nearly vanishes);
//   lp_lc = the piece's Bezier control polygon length minus its chord (bezier_piece; 0 for a
//           straight piece);
//   the estimated errors of the 8-, 16- and 24-point rules are kurbo's fitted formulas
//           min(2.5e-6 est^3, 3e-2) lp_lc,  min(1.5e-11 est^6, 9e-3) lp_lc,  min(3.5e-16 est^9, 3.5e-3) lp_lc;
//   the first rule whose estimate is below the accuracy is applied; when none is, the piece is
//   split in half, each half with half the accuracy, to depth 20, where the 24-point rule is
//   applied whatever its estimate.
// The accuracy is absolute, as in kurbo: a relative tolerance is turned into one with the
// length's 8-point estimate, from the speeds at the estimate's nodes.  The returned error estimate is the sum of the
// chosen rules' fitted estimates: not a bound (the report's calibration table shows how often it
// is below the true error), so the status is not_adaptive; max_depth when depth 20 was reached.
#pragma once

#include <cmath>
#include <cstddef>

#include "arcbench/bases.hpp"
#include "arcbench/cubic.hpp"
#include "arcbench/gauss_legendre.hpp"
#include "arcbench/quadrature_result.hpp"

namespace arcbench {

inline constexpr int estimated_gauss_legendre_max_depth = 20;

namespace detail {

template <class Real, int Dim>
struct piece_derivative {
    vec<Real, Dim> e0, e1, e2;
    vec<Real, Dim> at(const Real& x) const { return e0 + (e1 + e2 * x) * x; }
    vec<Real, Dim> slope(const Real& x) const { return e1 + e2 * (Real(2) * x); }
};

template <class Real, int Dim>
piece_derivative<Real, Dim> piece_derivative_of(const cubic<Real, Dim>& q, const Real& a, const Real& b) {
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    const vec<Real, Dim> half_q3 = q.p[3] * Real(3);  // Q''' / 2
    return {q.velocity(c) * h, q.acceleration(c) * (h * h), half_q3 * (h * h * h)};
}

template <class Real, int Dim>
Real rule_length(const piece_derivative<Real, Dim>& d, int n) {
    const auto& rule = gauss_legendre_rule_of<Real>(n);
    compensated_sum<Real> s;
    for (int i = 0; i < rule.n; ++i) s.add(rule.w[i] * norm(d.at(rule.x[i])));
    return s.value();
}

// One piece to `accuracy`; at depth 0 with relative > 0 the accuracy is first raised to relative
// times the 8-point length, from the speeds the estimate evaluates anyway.
template <class Real, int Dim>
void estimated_gauss_legendre_piece(const cubic<Real, Dim>& q, const Real& a, const Real& b, Real accuracy, const Real& relative,
                                    int depth, compensated_sum<Real>& value, compensated_sum<Real>& estimate, quadrature_result<Real>& r) {
    using std::sqrt;
    const auto d = piece_derivative_of(q, a, b);
    const auto& rule8 = gauss_legendre_rule_of<Real>(8);
    const bool raise = depth == 0 && relative > Real(0);
    Real est(0), length8(0);
    for (int i = 0; i < rule8.n; ++i) {
        const vec<Real, Dim> v = d.at(rule8.x[i]), s = d.slope(rule8.x[i]);
        const Real v2 = dot(v, v);
        est += rule8.w[i] * (dot(s, s) / v2);
        if (raise) length8 += rule8.w[i] * sqrt(v2);
    }
    r.evaluations += 8;
    if (raise && relative * length8 > accuracy) accuracy = relative * length8;
    const auto polygon = bezier_piece(q, a, b);
    const Real lp_lc = control_polygon_length(polygon) - norm(polygon.points[3] - polygon.points[0]);
    auto fitted = [&](Real k, int power, Real cap) {
        Real p(1);
        for (int i = 0; i < power; ++i) p *= est;
        const Real e = p * k;
        return (e < cap ? e : cap) * lp_lc;  // a NaN est (0 / 0) takes the cap
    };
    const Real e8 = fitted(Real(2.5e-6), 3, Real(3e-2)), e16 = fitted(Real(1.5e-11), 6, Real(9e-3)),
               e24 = fitted(Real(3.5e-16), 9, Real(3.5e-3));
    int n = 0;
    Real chosen(0);
    if (e8 < accuracy) n = 8, chosen = e8;
    else if (e16 < accuracy) n = 16, chosen = e16;
    else if (e24 < accuracy || depth >= estimated_gauss_legendre_max_depth) n = 24, chosen = e24;
    if (n > 0) {
        value.add(rule_length(d, n));
        estimate.add(chosen);
        r.evaluations += std::size_t(n);
        if (!(e24 < accuracy) && n == 24) r.status = quadrature_status::max_depth;
        return;
    }
    ++r.subdivisions;
    const Real mid = (a + b) / Real(2);
    estimated_gauss_legendre_piece(q, a, mid, accuracy / Real(2), relative, depth + 1, value, estimate, r);
    estimated_gauss_legendre_piece(q, mid, b, accuracy / Real(2), relative, depth + 1, value, estimate, r);
}

}  // namespace detail

// The length of q over [a, b] to max(tol.absolute, tol.relative times the 8-point estimate).
template <class Real, int Dim>
quadrature_result<Real> estimated_gauss_legendre(const cubic<Real, Dim>& q, const Real& a, const Real& b, const tolerance<Real>& tol) {
    quadrature_result<Real> r;
    r.status = quadrature_status::not_adaptive;
    if (!(b > a)) return r;
    compensated_sum<Real> value, estimate;
    detail::estimated_gauss_legendre_piece(q, a, b, tol.absolute, tol.relative, 0, value, estimate, r);
    r.value = value.value();
    r.error_estimate = estimate.value();
    return r;
}

}  // namespace arcbench
