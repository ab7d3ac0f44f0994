// speed_singularities.hpp: where the speed |Q'(u)| = sqrt(P(u)) stops being analytic.
//
//   Q'(u) = d1 + d2 u + d3 u^2  (d1 = p1, d2 = 2 p2, d3 = 3 p3),   P(u) = Q'(u) . Q'(u),
// a polynomial of degree at most 4 that is >= 0 on the real line.  sqrt(P) is analytic in any
// simply connected region free of zeros of P, so the zeros of P (complex, in conjugate pairs,
// real only at a cusp) are the speed's singularities: a quadrature rule converges slowly on an
// interval that passes close to one, and fast when the nearest one is far (Trefethen,
// "Approximation Theory and Approximation Practice", SIAM 2013, ch. 8 and 19).  The reference
// (reference.cpp) splits its intervals at the real parts of those near the real axis.
//
// Zeros, each with a radius inside which a zero is certified to lie:
//   planar curves (d1, d2, d3 with no z part): P = q(u) conj-q(u) with the complex quadratic
//     q(u) = (d1x + i d1y) + (d2x + i d2y) u + (d3x + i d3y) u^2, whose roots have the closed form
//     (the stable one: t = -(c1 + sign sqrt(c1^2 - 4 c2 c0)) / 2, roots t / c2 and c0 / t); the
//     zeros of P are those roots and their conjugates;
//   other curves: the real quartic P by the Aberth-Ehrlich simultaneous iteration (O. Aberth,
//     "Iteration methods for finding all zeros of a polynomial simultaneously", Math. Comp. 27
//     (1973) 339-344), or the closed form when d3 = 0 (P quadratic).
//   Radii: by B. T. Smith's theorem ("Error bounds for zeros of a polynomial based upon
//     Gerschgorin's theorems", J. ACM 17 (1970) 661-674): for approximations z_1..z_n of the zeros
//     of a degree-n polynomial p with leading coefficient c_n, every zero lies in the union of
//     the disks |z - z_i| <= n |p(z_i)| / |c_n prod_{j != i} (z_i - z_j)|.  |p(z_i)| is taken as
//     its computed value plus a bound on that evaluation's rounding, 16 n eps sum_k |c|_k |z_i|^k,
//     with |c|_k the sum of the magnitudes of the products that make up c_k.  Near-double zeros
//     (p small, z_i - z_j small; a Pythagorean-hodograph cubic has two exact double zeros) get
//     large or infinite radii: the disks stay true, only less informative.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

namespace arcbench {

// Up to four certified disks (centre re + i im, radius); unused ones have radius < 0.
template <class Real>
struct speed_singularities {
    std::array<Real, 4> re{}, im{}, radius{Real(-1), Real(-1), Real(-1), Real(-1)};
};

namespace detail {

template <class Real>
struct cplx {
    Real x, y;
};
template <class Real>
inline cplx<Real> operator+(cplx<Real> a, cplx<Real> b) { return {a.x + b.x, a.y + b.y}; }
template <class Real>
inline cplx<Real> operator-(cplx<Real> a, cplx<Real> b) { return {a.x - b.x, a.y - b.y}; }
template <class Real>
inline cplx<Real> operator*(cplx<Real> a, cplx<Real> b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }
template <class Real>
inline cplx<Real> operator/(cplx<Real> a, cplx<Real> b) {
    const Real d = b.x * b.x + b.y * b.y;
    return {(a.x * b.x + a.y * b.y) / d, (a.y * b.x - a.x * b.y) / d};
}
template <class Real>
inline Real modulus(cplx<Real> a) {
    using std::sqrt;
    return sqrt(a.x * a.x + a.y * a.y);
}
// The principal square root.  Branch-free (every arm computed, then selected), like the
// functions below, so that speed_factorization.hpp's SIMD lanes can use them as they are.
template <class Real>
[[gnu::always_inline]] inline cplx<Real> complex_sqrt(cplx<Real> a) {
    using std::abs;
    using std::sqrt;
    const Real r = modulus(a);
    const Real t = sqrt((r + abs(a.x)) / Real(2));
    const Real ay = abs(a.y) / (Real(2) * t), y = a.y / (Real(2) * t);
    const Real other = t == Real(0) ? Real(0) : ay, y_right = t == Real(0) ? Real(0) : y;
    const Real minus_t = -t;
    const Real y_left = a.y < Real(0) ? minus_t : t;
    const bool right = a.x >= Real(0);
    return {right ? t : other, right ? y_right : y_left};
}

// Smith's radius of approximation z[i] of a zero of sum_k c[k] z^k (degree n, c[n] != 0), with
// magnitudes m[k] for the rounding term.  Infinite when two approximations coincide.
template <class Real, int N>
[[gnu::always_inline]] inline Real smith_radius(const std::array<cplx<Real>, N + 1>& c, const std::array<Real, N + 1>& m,
                                                const cplx<Real>* z, int i) {
    cplx<Real> p = c[N];
    Real size = m[N];
    const Real az = modulus(z[i]);
#pragma GCC unroll 8
    for (int k = N - 1; k >= 0; --k) {
        p = p * z[i] + c[k];
        size = size * az + m[k];
    }
    cplx<Real> prod = c[N];
#pragma GCC unroll 8
    for (int j = 0; j < N; ++j)
        if (j != i) prod = prod * (z[i] - z[j]);
    const Real denominator = modulus(prod);
    const Real numerator = Real(N) * (modulus(p) + Real(16 * N) * std::numeric_limits<Real>::epsilon() * size);
    const Real radius = numerator / denominator * (Real(1) + Real(64) * std::numeric_limits<Real>::epsilon());
    return denominator > Real(0) ? radius : std::numeric_limits<Real>::infinity();
}

// The zeros of c0 + c1 z + c2 z^2 (complex coefficients, c2 != 0), in the stable form
// t = -(c1 + sign sqrt(c1^2 - 4 c2 c0)) / 2, zeros t / c2 and c0 / t.
template <class Real>
[[gnu::always_inline]] inline void complex_quadratic_zeros(cplx<Real> c0, cplx<Real> c1, cplx<Real> c2, cplx<Real>* z) {
    using std::abs;
    const cplx<Real> sq = complex_sqrt(c1 * c1 - cplx<Real>{Real(4), Real(0)} * c2 * c0);
    const bool plus = c1.x * sq.x + c1.y * sq.y >= Real(0);
    const cplx<Real> sum = c1 + sq, difference = c1 - sq;
    const cplx<Real> t{-(plus ? sum.x : difference.x) / Real(2), -(plus ? sum.y : difference.y) / Real(2)};
    // (one comparison: a combination of two masks in a select would not vectorize)
    const bool t_zero = abs(t.x) + abs(t.y) == Real(0);
    const cplx<Real> q = c0 / t;
    z[0] = t / c2;
    z[1] = {t_zero ? Real(0) : q.x, t_zero ? Real(0) : q.y};
}

// The roots of c0 + c1 z + c2 z^2 (complex coefficients; c2 or c1 nonzero) and their radii.
template <class Real>
int quadratic_zeros(cplx<Real> c0, cplx<Real> c1, cplx<Real> c2, const std::array<Real, 3>& m, cplx<Real>* z, Real* r) {
    if (c2.x == Real(0) && c2.y == Real(0)) {
        if (c1.x == Real(0) && c1.y == Real(0)) return 0;
        z[0] = cplx<Real>{-c0.x, -c0.y} / c1;
        const std::array<cplx<Real>, 2> c{c0, c1};
        r[0] = smith_radius<Real, 1>(c, {m[0], m[1]}, z, 0);
        return 1;
    }
    complex_quadratic_zeros(c0, c1, c2, z);
    const std::array<cplx<Real>, 3> c{c0, c1, c2};
    r[0] = smith_radius<Real, 2>(c, m, z, 0);
    r[1] = smith_radius<Real, 2>(c, m, z, 1);
    return 2;
}

// The zeros of the real quartic sum_k c[k] z^k, c[4] > 0, by the Aberth-Ehrlich iteration.
template <class Real>
void quartic_zeros(const std::array<Real, 5>& c, const std::array<Real, 5>& m, cplx<Real>* z, Real* r) {
    using std::abs;
    using std::sqrt;
    std::array<cplx<Real>, 5> cc;
    for (int k = 0; k < 5; ++k) cc[k] = {c[k], Real(0)};
    // Start on a circle about the centroid -c3 / (4 c4) of radius (|P(centroid)| / c4)^(1/4)
    // (the geometric mean of the distances of the zeros from it), at angles off the axes.
    const Real centre = -c[3] / (Real(4) * c[4]);
    Real pc = c[4];
    for (int k = 3; k >= 0; --k) pc = pc * centre + c[k];
    Real radius = sqrt(sqrt(abs(pc) / c[4]));
    if (!(radius > Real(0))) radius = Real(1);
    const Real angle_cos[4] = {Real(0.8253356149096783), Real(-0.5646424733950354), Real(-0.8253356149096783), Real(0.5646424733950354)};
    const Real angle_sin[4] = {Real(0.5646424733950354), Real(0.8253356149096783), Real(-0.5646424733950354), Real(-0.8253356149096783)};
    for (int k = 0; k < 4; ++k) z[k] = {centre + radius * angle_cos[k], radius * angle_sin[k]};
    for (int iteration = 0; iteration < 80; ++iteration) {
        bool moved = false;
        for (int k = 0; k < 4; ++k) {
            cplx<Real> p = cc[4], dp{Real(0), Real(0)};
            for (int j = 3; j >= 0; --j) {
                dp = dp * z[k] + p;
                p = p * z[k] + cc[j];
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
    for (int k = 0; k < 4; ++k) r[k] = smith_radius<Real, 4>(cc, m, z, k);
}

}  // namespace detail

// The certified disks in the working precision W.
template <class Real, int Dim>
speed_singularities<Real> find_speed_singularities_in(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    using std::abs;
    using detail::cplx;
    speed_singularities<Real> out;
    cplx<Real> z[4];
    Real r[4];
    bool planar = true;
    for (int i = 2; i < Dim; ++i) planar = planar && d1[i] == Real(0) && d2[i] == Real(0) && d3[i] == Real(0);
    int n = 0;
    if (planar) {
        const Real ym[3] = {Dim > 1 ? d1[1] : Real(0), Dim > 1 ? d2[1] : Real(0), Dim > 1 ? d3[1] : Real(0)};
        const cplx<Real> c0{d1[0], ym[0]}, c1{d2[0], ym[1]}, c2{d3[0], ym[2]};
        const std::array<Real, 3> m{detail::modulus(c0), detail::modulus(c1), detail::modulus(c2)};
        n = detail::quadratic_zeros(c0, c1, c2, m, z, r);
        for (int k = 0; k < n; ++k) {
            z[n + k] = {z[k].x, -z[k].y};
            r[n + k] = r[k];
        }
        n *= 2;
    } else {
        std::array<Real, 5> c{}, m{};
        for (int i = 0; i < Dim; ++i) {
            c[4] += d3[i] * d3[i];
            c[3] += Real(2) * d3[i] * d2[i];
            c[2] += d2[i] * d2[i] + Real(2) * d3[i] * d1[i];
            c[1] += Real(2) * d2[i] * d1[i];
            c[0] += d1[i] * d1[i];
            m[4] += d3[i] * d3[i];
            m[3] += Real(2) * abs(d3[i] * d2[i]);
            m[2] += d2[i] * d2[i] + Real(2) * abs(d3[i] * d1[i]);
            m[1] += Real(2) * abs(d2[i] * d1[i]);
            m[0] += d1[i] * d1[i];
        }
        if (c[4] > Real(0)) {
            detail::quartic_zeros(c, m, z, r);
            n = 4;
        } else if (c[2] > Real(0)) {
            // d3 = 0: P = c2 u^2 + c1 u + c0 with c1^2 <= 4 c0 c2 (Cauchy-Schwarz), zeros
            // (-c1 +- i sqrt(4 c0 c2 - c1^2)) / (2 c2).
            const std::array<cplx<Real>, 3> cc{cplx<Real>{c[0], Real(0)}, cplx<Real>{c[1], Real(0)}, cplx<Real>{c[2], Real(0)}};
            n = detail::quadratic_zeros(cc[0], cc[1], cc[2], {m[0], m[1], m[2]}, z, r);
        }
    }
    for (int k = 0; k < n; ++k) {
        out.re[k] = z[k].x;
        out.im[k] = z[k].y;
        out.radius[k] = r[k];
    }
    return out;
}

// The certified disks holding every zero of P(u) = |Q'(u)|^2 for the derivative coefficients
// d1, d2, d3 of a cubic (see the file comment).  No disks for a constant speed.  For float and
// double the zeros are found in long double (whose coefficients hold float and double ones
// exactly), so that Smith's radii carry long double's rounding rather than the working
// precision's (they grow with it, and most for near-double zeros), and each disk is then rounded
// outwards: the centre to the nearest Real, the radius grown by that rounding and rounded up.
template <class Real, int Dim>
speed_singularities<Real> find_speed_singularities(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    if constexpr (std::is_floating_point_v<Real> && sizeof(Real) <= sizeof(double)) {
        using W = long double;
        W e1[Dim], e2[Dim], e3[Dim];
        for (int i = 0; i < Dim; ++i) e1[i] = d1[i], e2[i] = d2[i], e3[i] = d3[i];
        const auto w = find_speed_singularities_in<W, Dim>(e1, e2, e3);
        speed_singularities<Real> out;
        for (int k = 0; k < 4; ++k) {
            if (w.radius[k] < W(0)) continue;
            out.re[k] = Real(w.re[k]);
            out.im[k] = Real(w.im[k]);
            const W grown = w.radius[k] + std::fabs(w.re[k] - W(out.re[k])) + std::fabs(w.im[k] - W(out.im[k]));
            Real r = Real(grown);
            if (W(r) < grown) r = std::nextafter(r, std::numeric_limits<Real>::infinity());
            out.radius[k] = r;
        }
        return out;
    } else {
        return find_speed_singularities_in<Real, Dim>(d1, d2, d3);
    }
}

}  // namespace arcbench
