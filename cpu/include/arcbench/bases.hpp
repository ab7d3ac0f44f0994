// bases.hpp: the Bezier and Hermite bases in the seed's matrix form, and conversions between
// the power, Bezier and Hermite forms of one cubic.
//
//   Q(u) = U M P,   U = [u^3 u^2 u 1]                                         (seed, "Cubic bases")
//
//          | -1  3 -3  1 |                | 2 -2  1  1 |
//   M_B =  |  3 -6  3  0 |,  P = P0..P3;  M_H = |-3  3 -2 -1 |,  P = (P0, P1, D0, D1).
//          | -3  3  0  0 |                | 0  0  1  0 |
//          |  1  0  0  0 |                | 1  0  0  0 |
//
// M P is the column of power coefficients (p3, p2, p1, p0).  The inverse matrices, which take
// power coefficients back to control points, are
//
//   M_B^-1 = [[0,0,0,1],[0,0,1/3,1],[0,1/3,2/3,1],[1,1,1,1]],
//   M_H^-1 = [[0,0,0,1],[1,1,1,1],[0,0,1,0],[3,2,1,0]]
//
// (so P1 = p0 + p1/3, P2 = p0 + 2p1/3 + p2/3 for Bezier; D1 = p1 + 2p2 + 3p3 for Hermite).
// bases_test checks M M^-1 = I and that the three forms evaluate to the same points.
#pragma once

#include <array>

#include "arcbench/cubic.hpp"

namespace arcbench {

template <class Real>
using matrix4 = std::array<std::array<Real, 4>, 4>;

template <class Real>
constexpr matrix4<Real> bezier_matrix() {
    return {{{Real(-1), Real(3), Real(-3), Real(1)},
             {Real(3), Real(-6), Real(3), Real(0)},
             {Real(-3), Real(3), Real(0), Real(0)},
             {Real(1), Real(0), Real(0), Real(0)}}};
}

template <class Real>
constexpr matrix4<Real> hermite_matrix() {
    return {{{Real(2), Real(-2), Real(1), Real(1)},
             {Real(-3), Real(3), Real(-2), Real(-1)},
             {Real(0), Real(0), Real(1), Real(0)},
             {Real(1), Real(0), Real(0), Real(0)}}};
}

template <class Real>
constexpr matrix4<Real> inverse_bezier_matrix() {
    const Real third = Real(1) / Real(3);
    return {{{Real(0), Real(0), Real(0), Real(1)},
             {Real(0), Real(0), third, Real(1)},
             {Real(0), third, Real(2) * third, Real(1)},
             {Real(1), Real(1), Real(1), Real(1)}}};
}

template <class Real>
constexpr matrix4<Real> inverse_hermite_matrix() {
    return {{{Real(0), Real(0), Real(0), Real(1)},
             {Real(1), Real(1), Real(1), Real(1)},
             {Real(0), Real(0), Real(1), Real(0)},
             {Real(3), Real(2), Real(1), Real(0)}}};
}

// Control points (P0, P1, P2, P3) of a Bezier cubic.
template <class Real, int Dim>
struct bezier_form {
    std::array<vec<Real, Dim>, 4> points{};
};

// End points and end tangents of a Hermite cubic.
template <class Real, int Dim>
struct hermite_form {
    vec<Real, Dim> p0{}, p1{}, d0{}, d1{};
};

namespace detail {
// rows = M * columns, for four vector-valued rows.
template <class Real, int Dim>
std::array<vec<Real, Dim>, 4> apply(const matrix4<Real>& m, const std::array<vec<Real, Dim>, 4>& x) {
    std::array<vec<Real, Dim>, 4> r{};
    for (int i = 0; i < 4; ++i) {
        vec<Real, Dim> s = m[i][0] * x[0];
        for (int j = 1; j < 4; ++j) s += m[i][j] * x[j];
        r[i] = s;
    }
    return r;
}

template <class Real, int Dim>
cubic<Real, Dim> from_matrix_rows(const std::array<vec<Real, Dim>, 4>& rows) {
    // rows hold (p3, p2, p1, p0), the order of U = [u^3 u^2 u 1].
    cubic<Real, Dim> c;
    for (int k = 0; k < 4; ++k) c.p[k] = rows[3 - k];
    return c;
}

template <class Real, int Dim>
std::array<vec<Real, Dim>, 4> matrix_rows(const cubic<Real, Dim>& c) {
    return {c.p[3], c.p[2], c.p[1], c.p[0]};
}
}  // namespace detail

// Power form of a Bezier cubic: (p3, p2, p1, p0) = M_B (P0, P1, P2, P3).
template <class Real, int Dim>
cubic<Real, Dim> to_power(const bezier_form<Real, Dim>& b) {
    return detail::from_matrix_rows(detail::apply(bezier_matrix<Real>(), b.points));
}

// Power form of a Hermite cubic: (p3, p2, p1, p0) = M_H (P0, P1, D0, D1).
template <class Real, int Dim>
cubic<Real, Dim> to_power(const hermite_form<Real, Dim>& h) {
    return detail::from_matrix_rows(detail::apply(hermite_matrix<Real>(), std::array<vec<Real, Dim>, 4>{h.p0, h.p1, h.d0, h.d1}));
}

template <class Real, int Dim>
bezier_form<Real, Dim> to_bezier(const cubic<Real, Dim>& c) {
    return {detail::apply(inverse_bezier_matrix<Real>(), detail::matrix_rows(c))};
}

// The control points of the piece of c over [a, b], as a Bezier cubic in t = (u - a) / (b - a):
// the ends Q(a), Q(b), and the inner points a third of the end tangents (b - a) Q' inward (the
// Hermite-to-Bezier relation P1 = P0 + D0 / 3, P2 = P3 - D1 / 3).
template <class Real, int Dim>
bezier_form<Real, Dim> bezier_piece(const cubic<Real, Dim>& c, const Real& a, const Real& b) {
    const Real third = (b - a) / Real(3);
    const auto p0 = c.position(a), p3 = c.position(b);
    return {{p0, p0 + c.velocity(a) * third, p3 - c.velocity(b) * third, p3}};
}

// The length of the control polygon, an upper bound of the arc's (the curve lies in the convex
// hull of every subdivision of its polygon, whose lengths decrease to the arc's).
template <class Real, int Dim>
Real control_polygon_length(const bezier_form<Real, Dim>& b) {
    return norm(b.points[1] - b.points[0]) + norm(b.points[2] - b.points[1]) + norm(b.points[3] - b.points[2]);
}

template <class Real, int Dim>
hermite_form<Real, Dim> to_hermite(const cubic<Real, Dim>& c) {
    auto r = detail::apply(inverse_hermite_matrix<Real>(), detail::matrix_rows(c));
    return {r[0], r[1], r[2], r[3]};
}

// Evaluation in each basis directly (not through the power form), used to check the
// conversions: Bezier by de Casteljau's algorithm, Hermite by its four basis polynomials.
template <class Real, int Dim>
vec<Real, Dim> evaluate(const bezier_form<Real, Dim>& b, const Real& u) {
    auto q = b.points;
    const Real v = Real(1) - u;
    for (int level = 3; level > 0; --level)
        for (int i = 0; i < level; ++i) q[i] = v * q[i] + u * q[i + 1];
    return q[0];
}

template <class Real, int Dim>
vec<Real, Dim> evaluate(const hermite_form<Real, Dim>& h, const Real& u) {
    const Real u2 = u * u, u3 = u2 * u;
    const Real h00 = Real(2) * u3 - Real(3) * u2 + Real(1);
    const Real h01 = Real(-2) * u3 + Real(3) * u2;
    const Real h10 = u3 - Real(2) * u2 + u;
    const Real h11 = u3 - u2;
    return h00 * h.p0 + h01 * h.p1 + h10 * h.d0 + h11 * h.d1;
}

}  // namespace arcbench
