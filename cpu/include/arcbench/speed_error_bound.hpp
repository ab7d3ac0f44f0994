// speed_error_bound.hpp: a proven bound on the error of a positive-weight quadrature rule applied
// to the speed f(u) = |Q'(u)| of a cubic on one panel, from the zeros of P(u) = |Q'(u)|^2.
//
// Why a bound.  A Gauss-Kronrod estimate compares two rules on the same nodes; when the speed's
// complex singularity sits closer to the panel than the outermost node, both rules see the same
// smooth function and agree while the true integral differs (a hairpin with legs 1e-4 apart: the
// estimate 18 times below the true error).  The zeros of P say in advance how close the nearest
// singularity is, so the error can be bounded instead of estimated.
//
// Factored speed.  P is real and >= 0 on the real line, so its zeros come in conjugate pairs
// z_k, conj z_k (k < 2), and for real u, (u - z)(u - conj z) = |u - z|^2 gives
//   f(u) = a |u - z_1| |u - z_2|,   a = sqrt(lead coefficient of P),
// with the zeros approximate (any accuracy) and the difference |f - f0| of f from
// f0 = a prod |u - z_k| bounded rigorously on the real panel:
//   planar curves: f = |F| with the complex quadratic F(u) = (d1x + i d1y) + (d2x + i d2y) u +
//     (d3x + i d3y) u^2, whose coefficients are the curve's own (no rounding); with F's computed
//     zeros w_1, w_2 and the residual e = F - a' (u - w_1)(u - w_2) (a' F's leading coefficient,
//     z_k = w_k or its conjugate, whichever has Im >= 0), |f - f0| <= |e(u)|;
//   other curves: with the residual E = P - a^2 prod (u - z_k)(u - conj z_k),
//     |f - f0| = |E| / (f + f0) <= min(sqrt|E|, |E| / min f0).
// The residuals are computed in long double from the rounded zeros, as majorants with
// nonnegative coefficients that include their own rounding (16 ulps of long double of the sizes
// of the terms involved); 2 eps f0 covers the rounding of a.
//
// The bound on a panel [a, b], centre c, half-width h.  For a rule with positive weights summing
// to 2 on [-1, 1] that integrates polynomials of degree n exactly, any g, and the sup norm on the
// panel,
//   |I(f) - Q(f)| <= 4 h ||f - g|| + |I(g) - Q(g)|,
// and for g analytic in the open Bernstein ellipse E_rho (foci c -+ h, semi-major axis
// A h = (rho + 1/rho) h / 2) with |g| <= M there,
//   |I(g) - Q(g)| <= 8 M h rho^-n / (rho - 1),
// since the Chebyshev truncation p_n has ||g - p_n|| <= 2 M rho^-n / (rho - 1) (L. N. Trefethen,
// "Approximation Theory and Approximation Practice", SIAM 2013, Theorem 8.2) and both I and Q
// of g - p_n are at most 2 h ||g - p_n|| in size.  The g tried, the smallest bound taken:
//   f0 itself, or f0 with some factors |u - z_k| replaced by |u - x_k| (x_k = Re z_k; a
//     polynomial on the panel when x_k is not inside it, within Im z_k of |u - z_k|): g is
//     analytic wherever the kept factors' zeros z_k, conj z_k are not, so rho is that of the
//     nearest kept zero (A = its (|w - 1| + |w + 1|) / 2, w = (z_k - c) / h, the exact ellipse
//     through it); |u - z| continues as sqrt((u - z)(u - conj z)), at most |c - z| + h A on
//     E_rho, so M = a prod (|c - z_k| + h A).  With no factor kept, g is a quadratic, integrated
//     exactly.  A cusp on the panel's end is a projected factor with Im z_k = 0 (up to rounding).
//   a |u - m|^2 with m = (z_1 + z_2) / 2: (u - z_1)(u - z_2) = (u - m)^2 - delta^2 with
//     delta = (z_1 - z_2) / 2, so |f0 - g| <= a |delta|^2; a polynomial, integrated exactly.
//     This is what makes double zeros (a straight line, a Pythagorean-hodograph cubic) cost
//     nothing: they are no singularity of f.
//   and, whatever the singularities: f >= 0, so I and Q both lie in [0, 2 h sup f]:
//     |I - Q| <= 2 h sup f,  sup f <= |Q'(c)| + h |Q''(c)| + h^2 |d3|.
//
// Rounding (speed_rounding_bound).  The computed rule differs from the exact rule on the exact
// speed by at most, with the unit roundoff u = eps / 2 and r = max(|a|, |b|):
//   nodes      c + h x_k is off by at most u (|c| + 3 h + r), which moves f by at most that times
//              sup |Q''| <= |d2| + 2 r |d3|;
//   Q'(x)      by Horner, at most gamma_4 = 4u times the sizes of its terms, |d1| + r |d2| + r^2 |d3|
//              (what cancels near a cusp), plus u r^2 |d3| from d3 = 3 p3: under 2.5 eps times
//              the sizes, 3 eps with margin;
//   |Q'|       the squares, their sum and the square root: under 1.25 eps relative;
//   the sum    the rounded weights, the products, the compensated sum and the scaling by h:
//              under 2.5 eps of resabs = h sum_k w_k |f_k|;
// so the rounding error is at most
//   eps (4 resabs + (b - a) (3 (|d1| + r |d2| + r^2 |d3|) + (|c| + 3 h + r) (|d2| + 2 r |d3|) / 2)).
// (A GPU need not round sqrt and division correctly; its twin takes larger multiples.)
//
// The bound is computed in the working precision; its own rounding is a few ulps of the bound
// (relative), far inside the slack of the inequalities above.  rho is capped so that rho^n stays
// finite (the cap only loosens the bound).  The GLSL twin is speed_error_bound in
// shaders/quadrature.glsl, with the zeros and the residual majorant uploaded from this file.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "arcbench/speed_singularities.hpp"

namespace arcbench {

// The factored speed of the file comment: f0(u) = scale prod_{k < count} |u - z_k| (Im z_k >= 0)
// and |f - f0| <= R(|u|) (planar) or min(sqrt(R), R / min f0) (squared), where
// R(r) = sum_j residual[j] r^j.
template <class Real>
struct speed_zeros {
    int count = 0;  // 0, 1 or 2 conjugate pairs
    bool squared = false;
    Real scale{0};
    std::array<Real, 2> re{}, im{};
    std::array<Real, 5> residual{};
};

namespace detail {

// The Aberth-Ehrlich iteration of quartic_zeros without Smith's radii, started the same way; it
// stops when no zero moves by more than a few ulps.  Any accuracy would do (the residual accounts
// for it); this one is for the bound's sharpness.
template <class Real>
void quartic_zeros_only(const std::array<Real, 5>& c, cplx<Real>* z) {
    using std::abs;
    using std::sqrt;
    const Real centre = -c[3] / (Real(4) * c[4]);
    Real pc = c[4];
    for (int k = 3; k >= 0; --k) pc = pc * centre + c[k];
    Real radius = sqrt(sqrt(abs(pc) / c[4]));
    if (!(radius > Real(0))) radius = Real(1);
    const Real angle_cos[4] = {Real(0.8253356149096783), Real(-0.5646424733950354), Real(-0.8253356149096783), Real(0.5646424733950354)};
    const Real angle_sin[4] = {Real(0.5646424733950354), Real(0.8253356149096783), Real(-0.5646424733950354), Real(-0.8253356149096783)};
    for (int k = 0; k < 4; ++k) z[k] = {centre + radius * angle_cos[k], radius * angle_sin[k]};
    for (int iteration = 0; iteration < 60; ++iteration) {
        bool moved = false;
        for (int k = 0; k < 4; ++k) {
            cplx<Real> p{c[4], Real(0)}, dp{Real(0), Real(0)};
            for (int j = 3; j >= 0; --j) {
                dp = dp * z[k] + p;
                p = p * z[k] + cplx<Real>{c[j], Real(0)};
            }
            if (p.x == Real(0) && p.y == Real(0)) continue;
            const cplx<Real> w = p / dp;
            cplx<Real> sum{Real(0), Real(0)};
            for (int j = 0; j < 4; ++j)
                if (j != k) sum = sum + cplx<Real>{Real(1), Real(0)} / (z[k] - z[j]);
            const cplx<Real> step = w / (cplx<Real>{Real(1), Real(0)} - w * sum);
            if (!(std::isfinite(double(step.x)) && std::isfinite(double(step.y)))) continue;
            z[k] = z[k] - step;
            moved = moved || modulus(step) > Real(4) * std::numeric_limits<Real>::epsilon() * (modulus(z[k]) + Real(1));
        }
        if (!moved) break;
    }
}

}  // namespace detail

namespace detail {

// x rounded to Real, upwards (for majorants).
template <class Real, class W>
Real round_up(const W& x) {
    Real r = Real(x);
    if (W(r) < x) r = std::nextafter(r, std::numeric_limits<Real>::infinity());
    return r;
}

// The factored speed computed in W (wider than Real where possible), stored in Real.
template <class Real, class W, int Dim>
speed_zeros<Real> find_speed_zeros_in(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    using std::abs;
    using std::sqrt;
    speed_zeros<Real> out;
    const W ulp16 = W(16) * std::numeric_limits<W>::epsilon();
    bool planar = true;
    for (int i = 2; i < Dim; ++i) planar = planar && d1[i] == Real(0) && d2[i] == Real(0) && d3[i] == Real(0);
    auto store = [&](int k, const cplx<W>& z) {
        out.re[k] = Real(z.x);
        out.im[k] = Real(abs(z.y));
    };
    if (planar) {
        const cplx<W> f0{W(d1[0]), Dim > 1 ? W(d1[1]) : W(0)}, f1{W(d2[0]), Dim > 1 ? W(d2[1]) : W(0)},
            f2{W(d3[0]), Dim > 1 ? W(d3[1]) : W(0)};
        if (f2.x != W(0) || f2.y != W(0)) {
            cplx<W> w[2];
            W r[2];
            quadratic_zeros<W>(f0, f1, f2, {W(0), W(0), W(0)}, w, r);
            const cplx<W> w0{W(Real(w[0].x)), W(Real(w[0].y))}, w1{W(Real(w[1].x)), W(Real(w[1].y))};
            const cplx<W> e0 = f0 - f2 * (w0 * w1), e1 = f1 + f2 * (w0 + w1);
            const W a = modulus(f2);
            out.residual[0] = round_up<Real>(modulus(e0) + ulp16 * (modulus(f0) + a * modulus(w0) * modulus(w1)));
            out.residual[1] = round_up<Real>(modulus(e1) + ulp16 * (modulus(f1) + a * (modulus(w0) + modulus(w1))));
            out.count = 2;
            out.scale = Real(a);
            store(0, w0);
            store(1, w1);
        } else if (f1.x != W(0) || f1.y != W(0)) {
            const cplx<W> w = cplx<W>{-f0.x, -f0.y} / f1;
            const cplx<W> w0{W(Real(w.x)), W(Real(w.y))};
            const cplx<W> e0 = f0 + f1 * w0;
            out.residual[0] = round_up<Real>(modulus(e0) + ulp16 * (modulus(f0) + modulus(f1) * modulus(w0)));
            out.count = 1;
            out.scale = Real(modulus(f1));
            store(0, w0);
        } else {
            out.scale = Real(modulus(f0));
        }
        return out;
    }
    out.squared = true;
    std::array<W, 5> c{}, m{};
    for (int i = 0; i < Dim; ++i) {
        const W e1 = d1[i], e2 = d2[i], e3 = d3[i];
        c[4] += e3 * e3;
        c[3] += W(2) * e3 * e2;
        c[2] += e2 * e2 + W(2) * e3 * e1;
        c[1] += W(2) * e2 * e1;
        c[0] += e1 * e1;
        m[4] += e3 * e3;
        m[3] += W(2) * abs(e3 * e2);
        m[2] += e2 * e2 + W(2) * abs(e3 * e1);
        m[1] += W(2) * abs(e2 * e1);
        m[0] += e1 * e1;
    }
    // prod of the quadratic factors (u - z)(u - conj z) = u^2 - 2 x u + |z|^2, with sizes.
    std::array<W, 5> q{W(1)}, qm{W(1)};
    int degree = 0;
    auto multiply = [&](const cplx<W>& z) {
        const W t1 = W(-2) * z.x, t0 = z.x * z.x + z.y * z.y;
        std::array<W, 5> r{}, rm{};
        for (int j = 0; j <= degree; ++j) {
            r[j] += q[j] * t0, rm[j] += qm[j] * abs(t0);
            r[j + 1] += q[j] * t1, rm[j + 1] += qm[j] * abs(t1);
            r[j + 2] += q[j], rm[j + 2] += qm[j];
        }
        q = r, qm = rm, degree += 2;
    };
    W lead = c[0];
    if (c[4] > W(0)) {
        cplx<W> z[4];
        quartic_zeros_only<W>(c, z);
        // The two zeros farthest from the real axis' lower half: one of each conjugate pair.
        std::sort(z, z + 4, [](const cplx<W>& x, const cplx<W>& y) { return x.y > y.y; });
        for (int k = 0; k < 2; ++k) {
            const cplx<W> r{W(Real(z[k].x)), W(Real(abs(z[k].y)))};
            store(k, r);
            multiply(r);
        }
        out.count = 2;
        lead = c[4];
    } else if (c[2] > W(0)) {
        // d3 = 0: P = c2 u^2 + c1 u + c0 with c1^2 <= 4 c0 c2 (Cauchy-Schwarz).
        const W disc = W(4) * c[0] * c[2] - c[1] * c[1];
        const cplx<W> z{-c[1] / (W(2) * c[2]), sqrt(disc > W(0) ? disc : W(0)) / (W(2) * c[2])};
        const cplx<W> r{W(Real(z.x)), W(Real(z.y))};
        store(0, r);
        multiply(r);
        out.count = 1;
        lead = c[2];
    }
    for (int j = 0; j <= 4; ++j) {
        const W e = c[j] - lead * q[j];
        out.residual[j] = round_up<Real>(abs(e) + ulp16 * (m[j] + lead * qm[j]));
    }
    out.scale = Real(sqrt(lead));
    return out;
}

}  // namespace detail

// The factored speed of the cubic with derivative coefficients d1, d2, d3 (file comment).
template <class Real, int Dim>
speed_zeros<Real> find_speed_zeros(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    if constexpr (std::is_floating_point_v<Real> && sizeof(Real) <= sizeof(double))
        return detail::find_speed_zeros_in<Real, long double, Dim>(d1, d2, d3);
    else
        return detail::find_speed_zeros_in<Real, Real, Dim>(d1, d2, d3);
}

// rho^n by repeated squaring (the same multiplications as the GLSL twin).
template <class Real>
Real power_of(Real rho, int n) {
    Real result(1), base = rho;
    for (int e = n; e > 0; e >>= 1) {
        if (e & 1) result = result * base;
        base = base * base;
    }
    return result;
}

// The largest rho used for a rule exact to degree n: 2^floor((max_exponent - 16) / n), so that
// rho^n and the bound's other factors stay finite.
template <class Real>
constexpr Real rho_cap(int n) {
    const int e = (std::numeric_limits<Real>::max_exponent - 16) / n;
    Real cap(1);
    for (int i = 0; i < e; ++i) cap = cap * Real(2);
    return cap;
}

namespace detail {

// The Chebyshev-truncation bound 8 M h rho^-n / (rho - 1) for the ellipse of semi-major axis A.
template <class Real>
Real ellipse_bound(const Real& A, const Real& M, const Real& h, int degree) {
    using std::sqrt;
    const Real rho = A + sqrt((A - Real(1)) * (A + Real(1)));
    return Real(8) * M * h / (power_of(rho, degree) * (rho - Real(1)));
}

}  // namespace detail

// The bound of the file comment, for a rule with positive weights exact to degree `degree`, on
// [a, b], for the speed with derivative coefficients d1, d2, d3 and factored speed z;
// cap = rho_cap(degree).
template <class Real, int Dim>
Real speed_error_bound(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], const speed_zeros<Real>& z,
                       const Real& a, const Real& b, int degree, const Real& cap) {
    using std::abs;
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    const Real cap_axis = (cap + Real(1) / cap) / Real(2);
    Real v0(0), v1(0), v2(0);
    for (int i = 0; i < Dim; ++i) {
        const Real q1 = d1[i] + c * (d2[i] + c * d3[i]);
        const Real q2 = d2[i] + Real(2) * c * d3[i];
        v0 += q1 * q1;
        v1 += q2 * q2;
        v2 += d3[i] * d3[i];
    }
    Real bound = Real(2) * h * (sqrt(v0) + h * (sqrt(v1) + h * sqrt(v2)));  // 2 h sup f
    // Per zero: distance from c, sup of |u - z_k| on the panel, its ellipse's semi-major axis,
    // and whether |u - x_k| is a polynomial on the panel.
    Real dist[2], sup[2], axis[2], low[2];
    bool projectable[2];
    Real sup_f0 = z.scale, min_f0 = z.scale;
    for (int k = 0; k < z.count; ++k) {
        const Real x = z.re[k], y = z.im[k];
        dist[k] = sqrt((c - x) * (c - x) + y * y);
        sup[k] = dist[k] + h;
        const Real wx = (x - c) / h, wy = y / h;
        axis[k] = (sqrt((wx - Real(1)) * (wx - Real(1)) + wy * wy) + sqrt((wx + Real(1)) * (wx + Real(1)) + wy * wy)) / Real(2);
        projectable[k] = !(x > a && x < b);
        const Real gap = x < a ? a - x : (x > b ? x - b : Real(0));
        low[k] = sqrt(gap * gap + y * y);
        sup_f0 *= sup[k];
        min_f0 *= low[k];
    }
    // ||f - f0|| on the panel.
    const Real r = abs(c) + h;
    const Real R = (((z.residual[4] * r + z.residual[3]) * r + z.residual[2]) * r + z.residual[1]) * r + z.residual[0];
    Real residual = R;
    if (z.squared) {
        residual = sqrt(R);
        if (min_f0 > Real(0) && R / min_f0 < residual) residual = R / min_f0;
    }
    residual += Real(2) * eps * sup_f0;
    // f0 with the factors in `keep` kept, the others projected onto the real axis.
    for (int keep = 0; keep < (1 << z.count); ++keep) {
        Real projection(0), A = cap_axis;
        bool usable = true;
        for (int k = 0; k < z.count; ++k) {
            if (keep & (1 << k)) {
                A = axis[k] < A ? axis[k] : A;
            } else {
                usable = usable && projectable[k];
                Real others = z.scale;
                for (int j = 0; j < z.count; ++j)
                    if (j != k) others *= sup[j];
                projection += others * z.im[k];
            }
        }
        if (!usable) continue;
        Real analytic(0);
        if (keep != 0) {
            if (!(A > Real(1))) continue;
            Real M = z.scale;
            for (int k = 0; k < z.count; ++k) M *= (keep & (1 << k)) ? dist[k] + h * A : abs(c - z.re[k]) + h * A;
            analytic = detail::ellipse_bound(A, M, h, degree);
        }
        const Real candidate = Real(4) * h * (residual + projection) + analytic;
        bound = candidate < bound ? candidate : bound;
    }
    if (z.count == 2) {
        const Real dx = (z.re[0] - z.re[1]) / Real(2), dy = (z.im[0] - z.im[1]) / Real(2);
        const Real candidate = Real(4) * h * (residual + z.scale * (dx * dx + dy * dy));
        bound = candidate < bound ? candidate : bound;
    }
    return bound;
}

// The rounding bound of the file comment; norms[k] = |d_(k+1)| (Euclidean).
template <class Real>
Real speed_rounding_bound(const Real (&norms)[3], const Real& a, const Real& b, const Real& resabs) {
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real r = abs(a) > abs(b) ? abs(a) : abs(b);
    const Real c = abs((a + b) / Real(2)), h = (b - a) / Real(2);
    const Real terms = norms[0] + r * (norms[1] + r * norms[2]);
    const Real curvature = norms[1] + Real(2) * r * norms[2];
    return eps * (Real(4) * resabs + (b - a) * (Real(3) * terms + (c + Real(3) * h + r) * curvature / Real(2)));
}

}  // namespace arcbench
