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
// The residuals are computed in a wider arithmetic than Real from the rounded zeros (double words
// or double in speed_factorization.hpp's SIMD lanes, long double in find_speed_zeros_in below), as
// majorants with nonnegative coefficients that include their own rounding (16 ulps of that
// arithmetic, twice, of the sizes of the terms involved); 2 eps f0 covers the rounding of a.
// Near a stop of a curve in space (a near-cusp), a pair lies very near the real axis, nearly a
// double zero of P, which P's rounded coefficients resolve only to about sqrt(eps): there the
// pair comes from Q' expanded about it (zero_near_stop) and its radius from P evaluated through
// Q''s components (component_smith_radius; refine_near_stops); where all four zeros lie close
// together (a near-double stop), the quartic is solved again about their mean
// (recentred_pair_zeros).  A curve in space whose
// derivative lies in a plane (every exact stop: Q' = (u - t0)(a + b u) there) takes the planar
// form in that plane where the parts out of it are within 16 eps of the coefficients' sizes
// (factor_in_plane; the scalar path), its residual widened by those parts, the frame's rounding
// and the scale's gap, so a cusp in a tilted plane costs what it costs in the xy-plane; not where
// that residual comes out above 64 times those parts' allowance (a nearly quadratic curve).
// find_speed_zeros and find_speed_zeros_of (speed_factorization.hpp) are the entries.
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
//   f0 itself, or f0 with some factors |u - z_k| replaced by s (u - x_k) (x_k = Re z_k, s = +-1
//     the sign of u - x_k on the larger side of x_k in the panel; a polynomial, within
//     Im z_k + 2 d_k of |u - z_k| on the panel, d_k the distance from x_k to the panel's nearer
//     end when x_k is inside it and 0 otherwise: so a real zero that the rounding of a split
//     leaves an ulp inside the panel costs an ulp, not the whole candidate): g is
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
// The variation bound (variation_term; speed_bound_terms, so bounded and fixed Gauss-Legendre,
// and speed_error_bound, so the Kronrod rules of adaptive Gauss, with the general |E(T_j)| below,
// symmetric_rule_variation_bound, where it applies in place of the kept factors' bounds above).
// For the Gauss-Legendre rules, on the speed f itself, no residual: f is analytic in the open
// Bernstein ellipse E_rho through the nearest certified disk (every zero of P lies in the disks
// of radius `radius` about z_k, conj z_k: B. T. Smith's theorem, as in speed_singularities.hpp),
// and continuous up to it.  With G(theta) = f on E_rho, the Chebyshev
// coefficient a_j = (1/pi) rho^-j int G(theta) e^(-i j theta) d theta is, after one integration
// by parts, at most V rho^-j / (pi j) with V the integral of |f'| along E_rho.  For the n-point
// Gauss-Legendre rule, E_n(T_j) = I(T_j) - Q_n(T_j) is 0 below j = 2n and for odd j, and
// gauss_legendre_chebyshev_errors (gauss_legendre_rule.hpp) bounds S_n(r) = sum over even
// j >= 2n of |E_n(T_j)| r^((j - 2n) / 2) / j by first + second r + (middle r^2 + tail r^n) /
// (1 - r), so with r = rho^-2
//   |I - Q| <= (h V / pi) rho^-2n S_n(r)
//           <= (lead (first + second r) + coef (middle r^2 + tail r^n)) rho^-2n,
// lead = h V / pi, coef = lead / (1 - r).  (With |E_n(T_j)| <= 2 + 2 / (j^2 - 1) for every even
// j, as in Trefethen's Theorem 4.5, it would be h V (2 + 2 / (4n^2 - 1)) rho^-2n / (2 pi n (1 - r)):
// 1.30 to 2.33 times larger for rho from 3 down to 1.2 and n from 4 to 30, and never smaller:
// gauss_legendre_test.chebyshev_errors_bound_each_rules_errors.)
// V: f' / f = (1/2) sum_j 1 / (u - zeta_j) over the four zeros, so |f'| <= (a/2) sum_j
// prod_(i != j) |u - zeta_i|^(1/2) |u - zeta_j|^(-1/2); on E_rho, |u - zeta_i| <= D_k =
// |c - z_k| + radius_k + h A for a zeta_i in pair k's disks, and the integral of
// |u - zeta|^(-1/2) along E_rho, for any zeta outside the open ellipse, is at most
//   sqrt(4 (pi + 2) L), L = pi h sqrt(2 (A^2 + B^2)) >= the perimeter (B = sqrt(A^2 - 1)):
//     the integral is that of (1/2) r^(-3/2) times the length l(r) of the ellipse within
//     distance r of zeta, and l(r) <= min((pi + 2) r, L), since the ellipse's region K lies on
//     one side of a line through zeta (zeta is not inside it), so the convex set K n D(zeta, r)
//     lies in a half-disk and its perimeter, which contains that part of the ellipse, is at
//     most the half-disk's, (pi + 2) r;
//   10.4882 A sqrt(h / (2 B)), since |u(theta) - u(theta0)| >= 2 h B |sin((theta - theta0) / 2)|
//     on the ellipse, |du / d theta| <= h A, the nearest point of the ellipse to zeta is at most
//     as far as any other, and the integral of |sin(t / 2)|^(-1/2) over a period is 10.4882;
//   L / sqrt(gap) where zeta is gap or more from the disk |u - c| <= h A.
// P is real and >= 0 on the real line, so its zeros are conjugate pairs zeta, conj zeta (Im zeta
// >= 0; a real zero is double), and grouping the four terms by pair,
//   |f'| <= a sum_k |q_o(u)|^(1/2) t_k(u),  t_k = (s + 1 / s) / 2,  s = (|u - conj zeta| / |u - zeta|)^(1/2),
// q_o = (u - zeta')(u - conj zeta') the other pair's factor.  Then, with eta >= Im zeta
// (Im z_k + radius_k), D_k >= sup |u - zeta| on E_rho for a zeta in pair k's disks, and J_k as
// above:
//   T_k >= the integral of t_k: t_k averages s and 1 / s, whose integrals are equal (E_rho and
//     the pair are symmetric under conjugation), so at most sqrt(D_k) J_k;
//   E_k >= the integral of t_k - 1: on the upper half of E_rho s >= 1 (there u is nearer zeta),
//     and the lower half mirrors it.  There, since s^2 <= 1 + 2 eta / r with r = |u - zeta|,
//     t_k - 1 <= psi(r) = (g - 1)^2 / (2 g), g = (1 + 2 eta / r)^(1/2), which decreases with r,
//     so its integral over the half is that of -psi'(r) times the half's length l(r) within r
//     of zeta, l(r) <= min(k r, L / 2) with k = pi + 2 as above, and l(r) = 0 below the gap G
//     (G > 0; else 0).  Near the zero it is less (the near bound): for r <= r1 = M eta, l(r) <=
//     k1 r with k1 = 2 / cos(tau / 2), tau the turning of the upper half (a concave graph over
//     [c - h A, c + h A]) over the x-range I = [Re z_k - radius_k - r1, Re z_k + radius_k + r1]:
//     the points of the half within r of zeta lie over I, so the arc of the half between the
//     least and the greatest x of them holds them all; its tangents lie within tau / 2 of one
//     direction e, so its length is at most (P+ - P-) . e / cos(tau / 2) for its ends P-, P+,
//     which both lie within r of zeta, at most 2 r / cos(tau / 2) (near_slope; M = 1, and k1 =
//     k where that is larger).  With the integral of psi from 0 to x, F(x) = 2 eta / (1 + g(x)),
//     and F(x) - x psi(x) = eta / g(x) (substitute g), integrating by parts with l(r) <= k1 r on
//     [G, r1'] and k r above it, r1' = r1 brought into [G, R], R = L / (2 k) (where k r reaches
//     L / 2), gives, with S = g(R) = (1 + 4 k eta / L)^(1/2), g_G = g(G) and 1 / g_G = 0 where no
//     gap is known, over the whole ellipse
//       4 k eta / (1 + S) - 2 k1 eta / g_G - 2 (k - k1) eta / g(r1')   for G < R,
//       L (g_G - 1)^2 / (2 g_G)   for G >= R
//     (g(r1') = (1 + 2 / M)^(1/2) where r1 is in [G, R]; without the near bound, k1 = k, the
//     first was 4 k eta / (1 + S) - 2 k eta / g_G);
//     and by t_k - 1 <= (s - 1) / 2 there, with the half's own J at most J_k / sqrt 2 (its length
//     is half; its angles a half period, 7.1646 of the 10.4882, where the square's ratio is 0.47)
//     and its length at least 2 h A, E_k <= (sqrt(D_k) J_k - sqrt(8) h A) / sqrt(2).  So
//     T_k <= L + E_k as well;
//   B_k >= the integral of |q_k|^(1/2) <= (|u - zeta| + |u - conj zeta|) / 2: by Cauchy-Schwarz,
//     and since E_rho is symmetric about c, the integral of |u - z_k| is at most
//     (L (I2 + |c - z_k|^2 L))^(1/2), plus radius_k L for the zero's own offset, with
//     I2 = (4/3) h^3 (A + B)(A^2 + A B + B^2) >= the integral of |u - c|^2 (|du / d theta| <=
//     h (A |sin| + B |cos|)); at most D_k L.
// So V <= a sum_k min(D_o T_k, B_o + D_o E_k), and a T_0 for one pair.  Where the two pairs' disks
// meet, a zero may be in either, and every D, T, E and B is their largest.  This bound
// carries the 1 / j that the sup-norm bound above lacks and needs no residual, so it is the
// sharper one wherever the disks are small; the others remain for double zeros (whose radii are
// infinite) and projections.
//
// Rounding (speed_rounding_bound).  The computed rule differs from the exact rule on the exact
// speed by at most, with the unit roundoff u = eps / 2, at a node x = c + h x_k:
//   nodes      x is off by at most u (|c| + 3 h + |x|), which moves f by at most that times
//              |Q''| <= |d2| + 2 |x| |d3| (to first order in u);
//   Q'(x)      by Horner, at most gamma_4 = 4u times the sizes of its terms, |d1| + |x| |d2| + x^2 |d3|
//              (what cancels near a cusp), plus u x^2 |d3| from d3 = 3 p3: under 2.5 eps times
//              the sizes, 3 eps with margin;
//   |Q'|       the squares and their sum: under 0.75 eps relative; the square root 0.5 eps
//              where it is correctly rounded, and at most 2.5 eps (5 ulps) on a Vulkan device,
//              which need not round it correctly (sqrt is specified as 1 / inversesqrt);
//   the sum    the rounded weights, the products, the compensated sum and the scaling by h:
//              under 2.5 eps of resabs = h sum_k w_k |f_k|;
// so the rounding error is at most h sum_k w_k (3 eps g(x_k) + eps s(x_k) / 2) + 6 eps resabs with
// g(x) = |d1| + |x| |d2| + x^2 |d3| and s(x) = (|c| + 3 h + |x|) (|d2| + 2 |x| |d3|).  Both are
// quadratics in |x| with nonnegative coefficients; where [a, b] holds no 0 (always, for 0 <= a),
// |x| is linear on it, so a rule exact to degree 2 gives their integrals over [a, b] exactly,
// and the midpoint rule (n = 1) no more, since they are convex.  So, with the means over [a, b]
// m1 of |x| ((|a| + |b|) / 2; where [a, b] holds 0, max(|a|, |b|), which bounds |x| there) and
// m2 = (a^2 + a b + b^2) / 3 of x^2, and k = |c| + 3 h, the rounding error is at most, on the CPU
// and on the GPU alike (the GLSL twin uses the same expression, so that both give the same bits
// where the device rounds like the CPU),
//   eps (6 resabs + (b - a) (3 (|d1| + m1 |d2| + m2 |d3|)
//                            + (k |d2| + m1 (|d2| + 2 k |d3|) + 2 m2 |d3|) / 2)).
// (With the sups over [a, b] in place of the means, r = max(|a|, |b|) for m1, r^2 for m2 and r
// for |x| in k, it would be larger wherever the panel is wide.)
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

#include "arcbench/gauss_legendre_rule.hpp"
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
    // Certified radii (B. T. Smith's theorem, speed_singularities.hpp): every zero of P lies in
    // the union of the disks of radius radius[k] about z_k and conj z_k; infinite when the
    // zeros could not be separated (a double zero).
    std::array<Real, 2> radius{std::numeric_limits<Real>::infinity(), std::numeric_limits<Real>::infinity()};
};

namespace detail {

// The relative margin variation_of_geometry adds to V for its own rounding (its comment says why).
template <class Real>
inline constexpr Real variation_margin = Real(256) * std::numeric_limits<Real>::epsilon();

// The largest real root of m^3 + a m^2 + b m + c (Cardano's formula, or the trigonometric form
// when all three roots are real), refined by two Newton steps.
template <class Real>
Real largest_cubic_root(const Real& a, const Real& b, const Real& c) {
    using std::abs;
    using std::acos;
    using std::cbrt;
    using std::cos;
    using std::sqrt;
    const Real P = b - a * a / Real(3), Q = Real(2) * a * a * a / Real(27) - a * b / Real(3) + c;
    const Real delta = Q * Q / Real(4) + P * P * P / Real(27);
    Real t;
    if (delta > Real(0)) {
        const Real A = cbrt(-Q / Real(2) - (Q < Real(0) ? -sqrt(delta) : sqrt(delta)));
        t = A == Real(0) ? Real(0) : A - P / (Real(3) * A);
    } else {
        const Real k = sqrt(-P / Real(3));
        Real arg = k == Real(0) ? Real(0) : -Q / (Real(2) * k * k * k);
        arg = arg > Real(1) ? Real(1) : (arg < Real(-1) ? Real(-1) : arg);
        t = Real(2) * k * cos(acos(arg) / Real(3));
    }
    Real m = t - a / Real(3);
    for (int i = 0; i < 2; ++i) {
        const Real f = ((m + a) * m + b) * m + c, df = (Real(3) * m + Real(2) * a) * m + b;
        if (!(df != Real(0))) break;
        const Real next = m - f / df;
        if (!(abs(((next + a) * next + b) * next + c) < abs(f))) break;
        m = next;
    }
    return m;
}

// Newton steps on the real quartic sum_k c[k] z^k from z, each kept only where it reduces |p|.
template <class Real>
cplx<Real> polish_zero(const std::array<Real, 5>& c, cplx<Real> z, int steps) {
    auto eval = [&](const cplx<Real>& x, cplx<Real>& dp) {
        cplx<Real> p{c[4], Real(0)};
        dp = {Real(0), Real(0)};
        for (int j = 3; j >= 0; --j) {
            dp = dp * x + p;
            p = p * x + cplx<Real>{c[j], Real(0)};
        }
        return p;
    };
    cplx<Real> dp;
    cplx<Real> p = eval(z, dp);
    for (int i = 0; i < steps; ++i) {
        if ((p.x == Real(0) && p.y == Real(0)) || (dp.x == Real(0) && dp.y == Real(0))) break;
        const cplx<Real> next = z - p / dp;
        cplx<Real> dn;
        const cplx<Real> pn = eval(next, dn);
        if (!(modulus(pn) < modulus(p))) break;
        z = next, p = pn, dp = dn;
    }
    return z;
}

// The quartic sum_k c[k] z^k, c[4] > 0, as y^4 + p y^2 + q y + r in y = z - shift (shift = -c3 / (4 c4)),
// divided by c4 (also speed_factorization.hpp's quartic_pair_lane).
template <class Real, class Coefficients>
[[gnu::always_inline]] inline void depressed_quartic(const Coefficients& c, Real& p, Real& q, Real& r, Real& shift) {
    const Real B = c[3] / c[4], C = c[2] / c[4], D = c[1] / c[4], E = c[0] / c[4];
    const Real B2 = B * B;
    p = C - Real(3) * B2 / Real(8), q = D - B * C / Real(2) + B2 * B / Real(8);
    r = E - B * D / Real(4) + B2 * C / Real(16) - Real(3) * B2 * B2 / Real(256);
    shift = -B / Real(4);
}

// Ferrari's two pairs z0, z1 (Im >= 0), where one lies far beyond the other: a curve in space
// that is nearly quadratic or nearly straight (a quadratic Bezier raised to a cubic has d3 of
// about 1e-16 of its other coefficients), whose c4 is tiny next to c3 and c2.  Ferrari's shift
// -c3 / (4 c4) is then of the far pair's size, and the near pair keeps only the digits that the
// shift leaves: none, on the raised quadratic.  The near pair is taken instead from the quadratic
// factor q2 u^2 + q1 u + q0 that remains when the far pair's u^2 + t1 u + t0 (t1 = -2 Re, t0 =
// its |z|^2) is divided out of the quartic from the constant term,
//   q0 = c0 / t0,  q1 = (c1 - t1 q0) / t0,  q2 = (c2 - t1 q1 - q0) / t0,
// in which each subtracted term is about |near| / |far| of the other, so nothing cancels
// (deflation from the constant term is the stable one when the roots divided out are the
// largest: G. Peters and J. H. Wilkinson, "Practical problems arising in the solution of
// polynomial equations", J. Inst. Maths Applics 8, 1971); its root with Im >= 0, or the midpoint
// of two real roots, as for Ferrari's factors.  Where |far| > 256 |near| and that root is finite;
// the far pair, of the size the shift resolves, is kept.  Branch-free (selects), for the lanes.
template <class Real, class Coefficients>
[[gnu::always_inline]] inline void separate_near_pair(const Coefficients& c, cplx<Real>& z0, cplx<Real>& z1) {
    using std::sqrt;
    const Real n0 = z0.x * z0.x + z0.y * z0.y, n1 = z1.x * z1.x + z1.y * z1.y;
    const bool first_far = n0 >= n1;
    const Real t0 = first_far ? n0 : n1, near_norm = first_far ? n1 : n0;
    const Real t1 = Real(-2) * (first_far ? z0.x : z1.x);
    const Real r = Real(1) / t0;
    const Real q0 = c[0] * r, q1 = (c[1] - t1 * q0) * r, q2 = (c[2] - t1 * q1 - q0) * r;
    const Real disc = Real(4) * q0 * q2 - q1 * q1, half = Real(1) / (Real(2) * q2);
    const Real x = -q1 * half, y = sqrt(disc > Real(0) ? disc : Real(0)) * half;
    // x - x is 0 for a finite x and NaN otherwise
    const bool use = (t0 > Real(65536) * near_norm) & (q2 > Real(0)) & ((x - x) + (y - y) == Real(0));
    const bool near0 = use & !first_far, near1 = use & first_far;
    z0 = {near0 ? x : z0.x, near0 ? y : z0.y};
    z1 = {near1 ? x : z1.x, near1 ? y : z1.y};
}

// One zero of each conjugate pair (Im >= 0) of the real quartic sum_k c[k] z^k, c[4] > 0, which
// is >= 0 on the real line: Ferrari's factorization into two real quadratics through the largest
// root of the resolvent cubic (M. Abramowitz and I. A. Stegun, "Handbook of Mathematical
// Functions", 1964, 3.8.3), the near pair from the far one where they lie far apart
// (separate_near_pair), then a Newton step on the quartic.  A quadratic factor with real roots
// (the two halves of a double real zero, a cusp, split by rounding) gives their midpoint.
template <class Real>
void quartic_pair_zeros(const std::array<Real, 5>& c, cplx<Real>* rep) {
    using std::abs;
    using std::sqrt;
    Real p, q, r, shift;
    depressed_quartic(c, p, q, r, shift);
    // y^2 + b y + k = 0: the root with Im >= 0, or the midpoint of two real roots.
    auto pair_of = [&](const Real& b, const Real& k) {
        const Real disc = b * b - Real(4) * k;
        return cplx<Real>{-b / Real(2) + shift, disc < Real(0) ? sqrt(-disc) / Real(2) : Real(0)};
    };
    Real m = largest_cubic_root(p, p * p / Real(4) - r, -q * q / Real(8));
    m = m > Real(0) ? m : Real(0);
    if (m <= Real(16) * std::numeric_limits<Real>::epsilon() * (abs(p) + sqrt(abs(r)))) {
        // q = 0 to rounding: y^4 + p y^2 + r, biquadratic; w = y^2 solves w^2 + p w + r = 0.
        cplx<Real> w[2];
        complex_quadratic_zeros(cplx<Real>{r, Real(0)}, cplx<Real>{p, Real(0)}, cplx<Real>{Real(1), Real(0)}, w);
        for (int k = 0; k < 2; ++k) {
            cplx<Real> y = complex_sqrt(w[k]);
            if (y.y < Real(0)) y = {-y.x, -y.y};
            rep[k] = {y.x + shift, y.y};
        }
    } else {
        const Real s = sqrt(Real(2) * m), h = p / Real(2) + m, g = q / (Real(2) * s);
        rep[0] = pair_of(-s, h + g);
        rep[1] = pair_of(s, h - g);
    }
    separate_near_pair(c, rep[0], rep[1]);
    for (int k = 0; k < 2; ++k) {
        rep[k] = polish_zero(c, rep[k], 1);
        rep[k].y = abs(rep[k].y);
    }
}

// x >= 0 rounded to Real, upwards (for majorants): rounded to nearest, then raised by 2 ulps,
// which is cheaper than nextafter and covers the rounding.
template <class Real, class W>
Real round_up(const W& x) {
    return Real(x) * (Real(1) + Real(2) * std::numeric_limits<Real>::epsilon()) + std::numeric_limits<Real>::denorm_min();
}

// The arithmetic of P's zeros and radii where P is squared (not planar): double for float
// curves.  Ferrari's resolvent holds terms up to the twelfth power of the zeros' size (its
// discriminant), past float's range once one pair lies about 1e3 beyond the other (a nearly
// quadratic curve: a hairpin in space with a gap of 1e-5).  And Smith's radius of a near-double
// pair (that hairpin's zeros 0.5 +- 2.5e-6 i) is its rounding term over the pair's distance:
// in float, larger than the curve's parameter range, so that no ellipse could be certified.  The
// zeros are rounded to Real, and the radii are computed at the rounded zeros in double, then
// rounded up (radius_in), so they certify the zeros actually stored.
template <class Real>
using quartic_zero_type = std::conditional_t<std::is_same_v<Real, float>, double, Real>;

// A radius computed in quartic_zero_type<Real>, as a Real no smaller.
template <class Real, class Z>
[[gnu::always_inline]] inline Real radius_in(const Z& r) {
    if constexpr (std::is_same_v<Real, Z>) return r;
    else return round_up<Real>(r);
}

// Smith's radius of each stored zero of the real polynomial sum_j coefficients[j] z^j (degree
// N = 2 out.count), among the approximations z_k, conj z_k (a real polynomial's conjugate
// approximations have the same radius), in Z = quartic_zero_type<Real>: the coefficients rounded
// to Z are off by at most eps of their sizes, which Smith's rounding term (16 N eps of the
// sizes) covers with the evaluation's own rounding.
template <class Real, class W, int N>
void pair_radii(const std::array<W, N + 1>& coefficients, const std::array<Real, N + 1>& sizes, speed_zeros<Real>& out) {
    using Z = quartic_zero_type<Real>;
    std::array<cplx<Z>, N + 1> cc;
    std::array<Z, N + 1> cm;
    for (int j = 0; j <= N; ++j) cc[std::size_t(j)] = {Z(coefficients[std::size_t(j)]), Z(0)}, cm[std::size_t(j)] = Z(sizes[std::size_t(j)]);
    cplx<Z> zs[N];
    for (int k = 0; k < N / 2; ++k) zs[2 * k] = {Z(out.re[k]), Z(out.im[k])}, zs[2 * k + 1] = {Z(out.re[k]), -Z(out.im[k])};
    for (int k = 0; k < N / 2; ++k) out.radius[std::size_t(k)] = radius_in<Real>(smith_radius<Z, N>(cc, cm, zs, 2 * k));
}

// P(z) = Q'(z) . Q'(z) from the components of Q'(z) = d1 + d2 z + d3 z^2 (d1, d2, d3 exact in Z),
// with P'(z), and a bound on the rounding of the computed P: each component X_i by Horner errs
// by at most 8 eps S_i, S_i = |d1_i| + |z| |d2_i| + |z|^2 |d3_i| (a real coefficient times a complex
// number rounds each part once, a complex product by at most 2 sqrt 2 u of |a| |b|, with u =
// eps / 2), so |x_i^2 - X_i^2| <= e_i (2 |X_i| + e_i), and the squares and their sum err by at
// most 8 eps sum |X_i|^2; |x| + |y| stands for |z| throughout (no smaller), and the bound is
// raised by 16 eps for its own rounding.  Near a stop of the curve the components are small, so
// this bound is small with them, where the one from P's coefficients (smith_radius's rounding
// term, 16 n eps of their sizes) is not: the coefficients' own rounding stays at eps of their
// sizes however small P is.
template <class Z>
struct component_value {
    cplx<Z> p, dp;
    Z rounding;
};
template <class Z, int Dim>
component_value<Z> speed_square_of_components(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], const cplx<Z>& z) {
    using std::abs;
    const Z eps = std::numeric_limits<Z>::epsilon();
    const Z az = abs(z.x) + abs(z.y);
    component_value<Z> out{{Z(0), Z(0)}, {Z(0), Z(0)}, Z(0)};
    Z cross(0), squares(0);
    for (int i = 0; i < Dim; ++i) {
        const cplx<Z> inner{d2[i] + z.x * d3[i], z.y * d3[i]};
        const cplx<Z> X = cplx<Z>{d1[i], Z(0)} + z * inner;
        const cplx<Z> dX{d2[i] + Z(2) * z.x * d3[i], Z(2) * z.y * d3[i]};
        out.p = out.p + X * X;
        out.dp = out.dp + cplx<Z>{Z(2), Z(0)} * X * dX;
        const Z size = abs(X.x) + abs(X.y);
        const Z e = Z(8) * eps * (abs(d1[i]) + az * (abs(d2[i]) + az * abs(d3[i])));
        cross += e * (Z(2) * size + e);
        squares += size * size;
    }
    out.rounding = (cross + Z(8) * eps * squares) * (Z(1) + Z(16) * eps);
    return out;
}

// Smith's radius (speed_singularities.hpp) of approximation zs[i] among zs[0 .. N), N = 2 count,
// of a zero of P (degree N: the lead coefficient is |d3|^2, or |d2|^2 where d3 = 0), with |P(zs[i])|
// bounded from the components (speed_square_of_components).  The lead coefficient's computed
// value errs by at most Dim u of it and the product of the differences by a few u: 64 eps covers
// both and the division.  Infinite where two approximations coincide.
template <class Z, int Dim, int N>
Z component_smith_radius(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], const cplx<Z> (&zs)[N], int i) {
    const Z eps = std::numeric_limits<Z>::epsilon();
    const auto v = speed_square_of_components<Z, Dim>(d1, d2, d3, zs[i]);
    Z lead(0);
    for (int k = 0; k < Dim; ++k) lead += N == 4 ? d3[k] * d3[k] : d2[k] * d2[k];
    cplx<Z> prod{lead, Z(0)};
    for (int j = 0; j < N; ++j)
        if (j != i) prod = prod * (zs[i] - zs[j]);
    const Z denominator = modulus(prod);
    const Z radius = Z(N) * (modulus(v.p) + v.rounding) / denominator * (Z(1) + Z(64) * eps);
    return denominator > Z(0) && radius == radius ? radius : std::numeric_limits<Z>::infinity();
}

// |v x w|^2 = sum over i < j of (v_i w_j - v_j w_i)^2 (Lagrange's identity: |v|^2 |w|^2 - (v . w)^2,
// without the cancellation).
template <class T, int Dim>
T squared_cross(const T (&v)[Dim], const T (&w)[Dim]) {
    T cross(0);
    for (int i = 0; i < Dim; ++i)
        for (int j = i + 1; j < Dim; ++j) {
            const T x = v[i] * w[j] - v[j] * w[i];
            cross += x * x;
        }
    return cross;
}

// The zero of P near the real point t0 (the one with Im >= 0), from Q' expanded about t0:
// Q'(t0 + s) = v + w s + d3 s^2 with v = Q'(t0), w = Q''(t0), so that P(t0 + s) = |v|^2 +
// 2 (v . w) s + (|w|^2 + 2 v . d3) s^2 + O(s^3), whose near zeros are
//   s = (-(v . w) +- i sqrt(|v x w|^2 + 2 |v|^2 (v . d3))) / (|w|^2 + 2 v . d3),
// by Lagrange's identity |v|^2 |w|^2 - (v . w)^2 = |v x w|^2, with nothing left to cancel: at a
// near-stop of a curve in space (a near-cusp, or a line that almost stops and turns back), the
// conjugate pair near t0 is as accurate as v (eps of the sizes of Q''s terms), where a solve of
// P's rounded coefficients resolves it only to about the square root of eps (a nearly double
// zero); then two Newton steps on P from its components (speed_square_of_components), each
// kept only where it lowers |P|, for the s^3 and s^4 terms.  Where the expansion has no such
// pair (its s^2 coefficient not positive), t0 + 0 i.
template <class Z, int Dim>
cplx<Z> zero_near_stop(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], const Z& t0) {
    using std::abs;
    using std::sqrt;
    Z v[Dim], w[Dim];
    Z vw(0), vv(0), ww(0), va(0);
    for (int i = 0; i < Dim; ++i) {
        v[i] = d1[i] + t0 * (d2[i] + t0 * d3[i]);
        w[i] = d2[i] + Z(2) * t0 * d3[i];
        vw += v[i] * w[i], vv += v[i] * v[i], ww += w[i] * w[i], va += v[i] * d3[i];
    }
    const Z second = ww + Z(2) * va, disc = squared_cross(v, w) + Z(2) * vv * va;
    cplx<Z> z{t0, Z(0)};
    if (!(second > Z(0))) return z;
    z = {t0 - vw / second, sqrt(disc > Z(0) ? disc : Z(0)) / second};
    auto at = speed_square_of_components<Z, Dim>(d1, d2, d3, z);
    for (int step = 0; step < 2; ++step) {
        if (!(abs(at.dp.x) + abs(at.dp.y) > Z(0))) break;
        const cplx<Z> next = z - at.p / at.dp;
        const auto there = speed_square_of_components<Z, Dim>(d1, d2, d3, next);
        if (!(modulus(there.p) < modulus(at.p))) break;
        z = next, at = there;
    }
    z.y = abs(z.y);
    return z;
}

// Each of the `count` pairs z[k] (Im >= 0) of P's zeros (count 2: P of degree 4; count 1: d3 = 0
// or F linear, P of degree 2) replaced by zero_near_stop from its real part where that gives it
// a smaller radius from the components (component_smith_radius, among the 2 count
// approximations) and, with two pairs, lies nearer it than the other pair (so that both pairs
// are not taken to the same zero).  A radius from P's coefficients cannot certify a pair nearer
// the real axis than about the square root of eps; this one can, down to a few eps of the sizes
// of Q''s terms.
template <class Z, int Dim>
void refine_near_stops(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], cplx<Z> (&z)[2], int count = 2) {
    const auto radius_of = [&](const cplx<Z>& a, const cplx<Z>& b) {
        if (count == 1) {
            const cplx<Z> zs[2] = {a, {a.x, -a.y}};
            return component_smith_radius<Z, Dim, 2>(d1, d2, d3, zs, 0);
        }
        const cplx<Z> zs[4] = {a, {a.x, -a.y}, b, {b.x, -b.y}};
        return component_smith_radius<Z, Dim, 4>(d1, d2, d3, zs, 0);
    };
    for (int k = 0; k < count; ++k) {
        const cplx<Z>& other = z[1 - k];
        const cplx<Z> refined = zero_near_stop<Z, Dim>(d1, d2, d3, z[k].x);
        const cplx<Z> other_conj{other.x, -other.y};
        const Z own = modulus(refined - z[k]);
        const bool nearer = count == 1 || (own < modulus(refined - other) && own < modulus(refined - other_conj));
        if (nearer && radius_of(refined, other) < radius_of(z[k], other)) z[k] = refined;
    }
}

// Each stored pair's radius lowered to component_smith_radius's at the stored zeros (N = 2 count)
// where that is smaller: both are true, so the smaller is.
template <class Real, class Z, int Dim, int N>
void take_component_radii(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], speed_zeros<Real>& out) {
    cplx<Z> zs[N];
    for (int k = 0; k < N / 2; ++k) zs[2 * k] = {Z(out.re[k]), Z(out.im[k])}, zs[2 * k + 1] = {Z(out.re[k]), -Z(out.im[k])};
    for (int k = 0; k < N / 2; ++k) {
        const Real r = radius_in<Real>(component_smith_radius<Z, Dim, N>(d1, d2, d3, zs, 2 * k));
        if (r < out.radius[std::size_t(k)]) out.radius[std::size_t(k)] = r;
    }
}

// The planar form's residual e = F - F2 (u - w0)(u - w1) (count 2) or F - F1 (u - w0) (count 1)
// of the complex quadratic F = f[0] + f[1] u + f[2] u^2 at the zeros w: the coefficients of a
// majorant of |e(u)| in |u|, in W, with their rounding (16 ulps of W of the terms' sizes; |x| + |y|
// >= |z|, a majorant without a square root).
template <class Real, class W>
std::array<W, 2> planar_residual(const cplx<Real> (&f)[3], const cplx<Real> (&w)[2], int count) {
    using std::abs;
    const W ulp16 = W(16) * std::numeric_limits<W>::epsilon();
    const auto widen = [](const cplx<Real>& z) { return cplx<W>{W(z.x), W(z.y)}; };
    const auto size = [](const cplx<W>& z) { return abs(z.x) + abs(z.y); };
    const cplx<W> F0 = widen(f[0]), F1 = widen(f[1]), w0 = widen(w[0]);
    if (count == 2) {
        const cplx<W> F2 = widen(f[2]), w1 = widen(w[1]);
        const cplx<W> e0 = F0 - F2 * (w0 * w1), e1 = F1 + F2 * (w0 + w1);
        const W a = size(F2);
        return {size(e0) + ulp16 * (size(F0) + a * size(w0) * size(w1)), size(e1) + ulp16 * (size(F1) + a * (size(w0) + size(w1)))};
    }
    const cplx<W> e0 = F0 + F1 * w0;
    return {size(e0) + ulp16 * (size(F0) + size(F1) * size(w0)), W(0)};
}

// The planar form of the complex quadratic F = f[0] + f[1] u + f[2] u^2 (file comment): its zeros
// w (Im of either sign; w[k] unset past the count), stored with Im >= 0, the count, the scale |F's
// lead coefficient|, the residual and Smith's radii from F's coefficients, which are exact.
template <class Real, class W>
void factor_complex_quadratic(const cplx<Real> (&f)[3], speed_zeros<Real>& out, cplx<Real> (&w)[2]) {
    using std::abs;
    const auto store = [&](int k, const cplx<Real>& z) {
        out.re[k] = z.x;
        out.im[k] = abs(z.y);
    };
    if (f[2].x != Real(0) || f[2].y != Real(0)) {
        complex_quadratic_zeros(f[0], f[1], f[2], w);
        out.count = 2;
        out.scale = modulus(f[2]);
        store(0, w[0]);
        store(1, w[1]);
        // The radii in Real: F's coefficients are exact, and Smith's rounding term covers the
        // working precision's evaluation (long double would cost as much as the rest).
        const std::array<cplx<Real>, 3> cc{f[0], f[1], f[2]};
        const std::array<Real, 3> cm{modulus(f[0]), modulus(f[1]), modulus(f[2])};
        for (int k = 0; k < 2; ++k) out.radius[k] = smith_radius<Real, 2>(cc, cm, w, k);
    } else if (f[1].x != Real(0) || f[1].y != Real(0)) {
        w[0] = cplx<Real>{-f[0].x, -f[0].y} / f[1];
        out.count = 1;
        out.scale = modulus(f[1]);
        store(0, w[0]);
        out.radius[0] = smith_radius<Real, 1>(std::array<cplx<Real>, 2>{f[0], f[1]}, std::array<Real, 2>{modulus(f[0]), modulus(f[1])}, w, 0);
    } else {
        out.scale = modulus(f[0]);
        return;
    }
    const std::array<W, 2> e = planar_residual<Real, W>(f, w, out.count);
    out.residual[0] = round_up<Real>(e[0]);
    out.residual[1] = round_up<Real>(e[1]);
}

// A pair's disk within an eighth of its height, so that the variation bound's ellipses pass
// between the disk and the real axis (the lanes' test, speed_factorization.hpp).
template <class Real>
bool pair_certified(const Real& radius, const Real& im) {
    return Real(8) * radius <= im;
}

// The planar form for a curve in space whose derivative lies in a plane to within a few units of
// rounding of its coefficients.  An exact cusp or stop makes it one (Q'(t0) = 0 gives Q'(u) =
// (u - t0)(w + d3 (u - t0)), in the plane of w and d3; a line is in every plane through it), and
// so does a Bezier curve with a repeated control point.  There P has a double zero, or a pair
// nearer the real axis than eps, where the squared form's residual is sqrt |E|, the square root
// of the rounding; the planar form's is the rounding itself.  With the rows e1, e2, n of an
// almost orthonormal frame M (in W, taken as exact), g(u) = n . Q'(u) the part out of the plane,
// G(u) = e1 . Q'(u) + i e2 . Q'(u) and F its coefficients rounded to Real, for real u
//   |f - f0| <= | |Q'| - |M Q'| | + | |M Q'| - |G| | + | |G| - |F| | + | |F| - f0 |
//            <= delta |Q'(u)| + |g(u)| + |G(u) - F(u)| + |e(u)| + | |F2| - a | prod |u - z_k|,
// since |M v|^2 = |v|^2 + v^T (M^T M - I) v with ||M^T M - I||_2 = ||M M^T - I||_2 <= delta (the
// sum of |M M^T - I|'s entries, so 1 - sqrt(1 - delta) <= delta), |M Q'|^2 = |G|^2 + g^2, and
// f0 = a prod |u - z_k| with a = sqrt(P's lead coefficient), which the variation bound takes as
// a.  Each term is a majorant in |u| of degree 2 at most, added to the residual.  The zeros are
// F's, refined from Q''s components where that certifies them better (refine_near_stops), and
// their radii are from P's components (component_smith_radius: F's own coefficients are not
// exact, so its Smith radii say nothing of P), or, at an exact stop at u = 0, exact (below).
// Taken only where the part out of the plane is within 16 eps of the coefficients' sizes (so
// the residual stays a few times the rounding bound), where F keeps P's degree, where d3 = 0
// only with a linear F, and where the residual comes out within 64 times that part's allowance
// (below); false otherwise, and `out` is left alone.
template <class Real, class W>
bool factor_in_plane(const Real (&d1)[3], const Real (&d2)[3], const Real (&d3)[3], speed_zeros<Real>& out) {
    using std::abs;
    using std::sqrt;
    const W ulp16 = W(16) * std::numeric_limits<W>::epsilon();
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real* d[3] = {d1, d2, d3};
    W v[3][3], size[3]{};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) v[k][i] = W(d[k][i]), size[k] += abs(v[k][i]);
    const auto dot = [](const W (&x)[3], const W (&y)[3]) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    const auto normalized = [&](W (&x)[3]) {
        const W s = sqrt(dot(x, x));
        for (auto& c : x) c /= s;
    };
    const auto cross = [](const W (&x)[3], const W (&y)[3], W (&z)[3]) {
        z[0] = x[1] * y[2] - x[2] * y[1], z[1] = x[2] * y[0] - x[0] * y[2], z[2] = x[0] * y[1] - x[1] * y[0];
    };
    int longest = 0;
    for (int k = 1; k < 3; ++k)
        if (dot(v[k], v[k]) > dot(v[longest], v[longest])) longest = k;
    if (!(dot(v[longest], v[longest]) > W(0))) return false;
    W e1[3] = {v[longest][0], v[longest][1], v[longest][2]};
    normalized(e1);
    // The normal: of the pair of coefficients with the largest cross product, or, where that gives
    // too much out of the plane (nearly parallel coefficients: a line), across e1 and the axis
    // along which e1 is shortest.
    W n[3], g[3], out_of_plane[3];
    const auto part_out_of_plane = [&] {
        W total(0);
        for (int k = 0; k < 3; ++k) {
            g[k] = dot(n, v[k]);
            out_of_plane[k] = abs(g[k]) + ulp16 * (abs(n[0] * v[k][0]) + abs(n[1] * v[k][1]) + abs(n[2] * v[k][2]));
            total += out_of_plane[k];
        }
        return total;
    };
    const W allowed = W(16) * W(eps) * (size[0] + size[1] + size[2]);
    W best(0);
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            W c[3];
            cross(v[i], v[j], c);
            if (dot(c, c) > best) best = dot(c, c), n[0] = c[0], n[1] = c[1], n[2] = c[2];
        }
    bool flat = false;
    if (best > W(0)) {
        normalized(n);
        flat = part_out_of_plane() <= allowed;
    }
    if (!flat) {
        int axis = 0;
        for (int i = 1; i < 3; ++i)
            if (abs(e1[i]) < abs(e1[axis])) axis = i;
        W unit[3] = {W(0), W(0), W(0)};
        unit[axis] = W(1);
        cross(e1, unit, n);
        normalized(n);
        flat = part_out_of_plane() <= allowed;
    }
    if (!flat) return false;
    W e2[3];
    cross(n, e1, e2);
    normalized(e2);
    // delta >= ||M M^T - I||_2, with the rounding of the products (each entry's terms sum to at
    // most about 1 in size).
    const W* rows[3] = {e1, e2, n};
    W delta(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const W x = rows[i][0] * rows[j][0] + rows[i][1] * rows[j][1] + rows[i][2] * rows[j][2];
            delta += abs(x - W(i == j ? 1 : 0)) + ulp16;
        }
    cplx<Real> f[3];
    W extra[3];
    for (int k = 0; k < 3; ++k) {
        const W x = dot(e1, v[k]), y = dot(e2, v[k]);
        f[k] = {Real(x), Real(y)};
        W sizes(0);
        for (int i = 0; i < 3; ++i) sizes += abs(e1[i] * v[k][i]) + abs(e2[i] * v[k][i]);
        extra[k] = out_of_plane[k] + abs(x - W(f[k].x)) + abs(y - W(f[k].y)) + ulp16 * sizes + delta * size[k];
    }
    const bool cubic_term = d3[0] != Real(0) || d3[1] != Real(0) || d3[2] != Real(0);
    const bool f2 = f[2].x != Real(0) || f[2].y != Real(0), f1 = f[1].x != Real(0) || f[1].y != Real(0);
    if (cubic_term ? !f2 : (f2 || !f1)) return false;
    speed_zeros<Real> in;
    cplx<Real> w[2];
    factor_complex_quadratic<Real, W>(f, in, w);
    using Z = quartic_zero_type<Real>;
    Z z1[3], z2[3], z3[3];
    for (int i = 0; i < 3; ++i) z1[i] = Z(d1[i]), z2[i] = Z(d2[i]), z3[i] = Z(d3[i]);
    const cplx<Real> w_of_f[2] = {w[0], w[1]};
    const cplx<Z> of_f[2] = {{Z(in.re[0]), Z(in.im[0])}, {Z(in.re[1]), Z(in.im[1])}};
    const auto place = [&](const cplx<Z> (&z)[2]) {
        // The zeros z (refined, or F's), on F's side of the real axis, for its residual.
        for (int k = 0; k < in.count; ++k) {
            in.re[k] = Real(z[k].x), in.im[k] = Real(abs(z[k].y));
            w[k] = {in.re[k], w_of_f[k].y < Real(0) ? -in.im[k] : in.im[k]};
            in.radius[k] = std::numeric_limits<Real>::infinity();
        }
        if (d1[0] == Real(0) && d1[1] == Real(0) && d1[2] == Real(0)) {
            // An exact stop at u = 0 (Q'(u) = u (d2 + d3 u): a Bezier curve whose first two control
            // points coincide): P = u^2 R with R = |d2 + d3 u|^2, so 0 is an exact double zero of P
            // (radius 0, where Smith's radius from P, whose approximations of it coincide, is
            // infinite), and P's other zeros are R's, in the disks Smith's theorem gives from R alone
            // (component_smith_radius of the linear d2 + d3 u, at the other stored zero).  F's zero
            // nearest 0 is taken as 0 itself, which F = u (F1 + F2 u) has too.
            const int k0 = in.count == 2 && modulus(w[1]) < modulus(w[0]) ? 1 : 0;
            in.re[k0] = Real(0), in.im[k0] = Real(0), w[k0] = {Real(0), Real(0)}, in.radius[k0] = Real(0);
            if (in.count == 2) {
                const int j = 1 - k0;
                const Z none[3] = {Z(0), Z(0), Z(0)};
                const cplx<Z> zs[2] = {{Z(in.re[j]), Z(in.im[j])}, {Z(in.re[j]), -Z(in.im[j])}};
                in.radius[j] = radius_in<Real>(component_smith_radius<Z, 3, 2>(z2, z3, none, zs, 0));
            }
        } else if (in.count == 2) {
            take_component_radii<Real, Z, 3, 4>(z1, z2, z3, in);
        } else {
            take_component_radii<Real, Z, 3, 2>(z1, z2, z3, in);
        }
    };
    cplx<Z> z[2] = {of_f[0], of_f[1]};
    refine_near_stops<Z, 3>(z1, z2, z3, z, in.count);
    place(z);
    // A refined zero whose disk still reaches past an eighth of its height certifies nothing the
    // variation bound can use near it; where the refined zeros also widen F's residual past 64
    // times what it is at F's own zeros with the parts out of the plane (by |F2| times their
    // distance from F's zeros: on the lines of
    // gauss_legendre_test.lines_that_stop_twice_close_together_converge, 2e-13 to 3e-10 of the
    // scale, float 2e-4 to 4e-4, against 1e-16 to 7e-16 at F's zeros, printed from a copy of this
    // function), F's zeros are kept for those pairs.  (At the cusps in tilted planes of a
    // throwaway draw the refined zero moved by 1e-16 to 3e-16 and its disk was 0.4 to 0.7 times
    // F's: they keep it.)
    const auto moved = [&](int k) { return z[k].x != of_f[k].x || z[k].y != of_f[k].y; };
    std::array<W, 2> e = planar_residual<Real, W>(f, w, in.count);
    if (moved(0) || moved(1)) {
        const std::array<W, 2> own = planar_residual<Real, W>(f, w_of_f, in.count);
        if (!(e[0] + e[1] <= W(64) * (own[0] + own[1] + extra[0] + extra[1] + extra[2]))) {
            bool revert = false;
            for (int k = 0; k < in.count; ++k)
                if (moved(k) && !pair_certified(in.radius[k], in.im[k])) z[k] = of_f[k], revert = true;
            if (revert) place(z), e = planar_residual<Real, W>(f, w, in.count);
        }
    }
    const W lead = in.count == 2 ? dot(v[2], v[2]) : dot(v[1], v[1]);
    in.scale = Real(sqrt(lead));
    const cplx<Real>& top = f[in.count];
    const W top_modulus = sqrt(W(top.x) * W(top.x) + W(top.y) * W(top.y));
    const W scale_gap = abs(W(in.scale) - top_modulus) + ulp16 * (W(in.scale) + top_modulus);
    // prod |u - z_k| <= prod (|u| + |z_k|), |z_k| <= |Re| + |Im|.
    const W m0 = abs(W(in.re[0])) + W(in.im[0]), m1 = in.count == 2 ? abs(W(in.re[1])) + W(in.im[1]) : W(0);
    const W gap[3] = {in.count == 2 ? scale_gap * m0 * m1 : scale_gap * m0, in.count == 2 ? scale_gap * (m0 + m1) : scale_gap,
                      in.count == 2 ? scale_gap : W(0)};
    W residual_size(0);
    for (int j = 0; j < 3; ++j) {
        const W total = (j < 2 ? e[std::size_t(j)] : W(0)) + extra[j] + gap[j];
        in.residual[std::size_t(j)] = round_up<Real>(total * (W(1) + ulp16));
        residual_size += total;
    }
    // Not where the residual is past a few times what is taken as in the plane (at most 9.5
    // times it on the curves of speed_factorization_test and gauss_legendre_test that take the
    // form, the ratio printed from a copy of this function): a nearly quadratic curve, whose d3
    // is within that of 0, has F2 tiny and a far zero about |F1 / F2| out, where the scale's gap
    // times prod |z_k| is of the speed's own size, and the far zero, F's rather than P's, may get
    // a disk from P that reaches the panels.  The squared form separates its pairs instead
    // (separate_near_pair).
    if (!(residual_size <= W(64) * allowed)) return false;
    out = in;
    return true;
}

// Both stored pairs' disks within an eighth of their height.
template <class Real>
bool pairs_certified(const speed_zeros<Real>& o) {
    return pair_certified(o.radius[0], o.im[0]) && pair_certified(o.radius[1], o.im[1]);
}

// The larger of the two pairs' radius over height (0 for a radius of 0, infinite for a real
// zero with a positive radius or a NaN): the smaller, the nearer the certified ellipses come to
// the zeros.
template <class Real>
Real uncertified_share(const speed_zeros<Real>& o) {
    Real worst(0);
    for (int k = 0; k < 2; ++k) {
        const Real r = o.radius[std::size_t(k)], h = o.im[std::size_t(k)];
        const Real share = r == Real(0) ? Real(0) : h > Real(0) ? r / h : std::numeric_limits<Real>::infinity();
        if (!(share <= worst)) worst = share == share ? share : std::numeric_limits<Real>::infinity();
    }
    return worst;
}

// P's pairs from the quartic of Q' expanded about t0: Q'(t0 + s) = v + w s + d3 s^2 with v =
// Q'(t0), w = Q''(t0), so P(t0 + s) = |d3|^2 s^4 + 2 (w . d3) s^3 + (|w|^2 + 2 v . d3) s^2 +
// 2 (v . w) s + |v|^2.  Where P's four zeros lie within delta of each other (a near-double stop,
// Q' = (u - t)^2 V plus parts of order delta and delta^2), P's coefficients about 0 resolve them
// only to about eps^(1/4) of the coefficients' sizes, while about t0 = their mean (-c3 / (4 c4))
// v and w are of order delta^2 and delta, each within eps of the sizes of Q''s terms, and the
// zeros come to about eps / delta.
template <class Z, int Dim>
void recentred_pair_zeros(const Z (&d1)[Dim], const Z (&d2)[Dim], const Z (&d3)[Dim], const Z& t0, cplx<Z> (&z)[2]) {
    std::array<Z, 5> local{};
    for (int i = 0; i < Dim; ++i) {
        const Z v = d1[i] + t0 * (d2[i] + t0 * d3[i]), w = d2[i] + Z(2) * t0 * d3[i];
        local[0] += v * v;
        local[1] += Z(2) * v * w;
        local[2] += w * w + Z(2) * v * d3[i];
        local[3] += Z(2) * w * d3[i];
        local[4] += d3[i] * d3[i];
    }
    quartic_pair_zeros(local, z);
    for (auto& zk : z) zk.x += t0;
}

// The factored speed: zeros in Real, residuals in W (wider than Real where possible).
template <class Real, class W, int Dim>
speed_zeros<Real> find_speed_zeros_in(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    using std::abs;
    using std::sqrt;
    speed_zeros<Real> out;
    const W ulp16 = W(16) * std::numeric_limits<W>::epsilon();
    bool planar = true;
    for (int i = 2; i < Dim; ++i) planar = planar && d1[i] == Real(0) && d2[i] == Real(0) && d3[i] == Real(0);
    auto store = [&](int k, const cplx<Real>& z) {
        out.re[k] = z.x;
        out.im[k] = abs(z.y);
    };
    if (planar) {
        const Real y1 = Dim > 1 ? d1[1] : Real(0), y2 = Dim > 1 ? d2[1] : Real(0), y3 = Dim > 1 ? d3[1] : Real(0);
        const cplx<Real> f[3] = {{d1[0], y1}, {d2[0], y2}, {d3[0], y3}};
        cplx<Real> w[2];
        factor_complex_quadratic<Real, W>(f, out, w);
        return out;
    }
    if constexpr (Dim == 3) {
        if (factor_in_plane<Real, W>(d1, d2, d3, out)) return out;
    }
    out.squared = true;
    // P's coefficients in W; the sizes of the products that make them up, for the rounding
    // terms only, in Real.
    std::array<W, 5> c{};
    std::array<Real, 5> m{};
    for (int i = 0; i < Dim; ++i) {
        const W e1 = d1[i], e2 = d2[i], e3 = d3[i];
        c[4] += e3 * e3;
        c[3] += W(2) * e3 * e2;
        c[2] += e2 * e2 + W(2) * e3 * e1;
        c[1] += W(2) * e2 * e1;
        c[0] += e1 * e1;
        m[4] += d3[i] * d3[i];
        m[3] += Real(2) * abs(d3[i] * d2[i]);
        m[2] += d2[i] * d2[i] + Real(2) * abs(d3[i] * d1[i]);
        m[1] += Real(2) * abs(d2[i] * d1[i]);
        m[0] += d1[i] * d1[i];
    }
    // Q''s coefficients in the arithmetic of the zeros and radii (exactly: Z is at least Real).
    using Z = quartic_zero_type<Real>;
    Z e1[Dim], e2[Dim], e3[Dim];
    for (int i = 0; i < Dim; ++i) e1[i] = Z(d1[i]), e2[i] = Z(d2[i]), e3[i] = Z(d3[i]);
    // The residual E = P - lead q of the product q of the factors (u - z)(u - conj z) = u^2 - 2 x u
    // + |z|^2, in W (the sizes of q's terms, qm, in Real).
    const auto finish = [&](speed_zeros<Real>& o, const std::array<W, 5>& q, const std::array<Real, 5>& qm, const W& lead) {
        const Real lead_size = Real(lead);
        for (int j = 0; j <= 4; ++j) {
            const W e = c[j] - lead * q[j];
            o.residual[j] = round_up<Real>(abs(e)) + Real(ulp16) * Real(2) * (m[j] + lead_size * qm[j]);
        }
        o.scale = Real(sqrt(lead));
    };
    if (c[4] > W(0)) {
        const auto from_pairs = [&](const cplx<Z> (&z)[2]) {
            speed_zeros<Real> o;
            o.squared = true;
            o.re = {Real(z[0].x), Real(z[1].x)};
            o.im = {abs(Real(z[0].y)), abs(Real(z[1].y))};
            const W a1 = W(-2) * W(o.re[0]), b1 = W(o.re[0]) * W(o.re[0]) + W(o.im[0]) * W(o.im[0]);
            const W a2 = W(-2) * W(o.re[1]), b2 = W(o.re[1]) * W(o.re[1]) + W(o.im[1]) * W(o.im[1]);
            pair_radii<Real, W, 4>(c, m, o);
            take_component_radii<Real, Z, Dim, 4>(e1, e2, e3, o);
            const Real A1 = Real(abs(a1)), B1 = Real(b1), A2 = Real(abs(a2)), B2 = Real(b2);
            o.count = 2;
            finish(o, {b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2, W(1)},
                   {B1 * B2, A1 * B2 + A2 * B1, B1 + B2 + A1 * A2, A1 + A2, Real(1)}, c[4]);
            return o;
        };
        std::array<Z, 5> cr;
        for (int j = 0; j < 5; ++j) cr[j] = Z(c[j]);
        cplx<Z> z[2];
        quartic_pair_zeros(cr, z);
        refine_near_stops<Z, Dim>(e1, e2, e3, z);
        out = from_pairs(z);
        // Four zeros close together (a near-double stop): solved again about their mean.
        if (!(pairs_certified(out))) {
            recentred_pair_zeros<Z, Dim>(e1, e2, e3, Z(-c[3] / (W(4) * c[4])), z);
            refine_near_stops<Z, Dim>(e1, e2, e3, z);
            const speed_zeros<Real> again = from_pairs(z);
            if (uncertified_share(again) < uncertified_share(out)) out = again;
        }
        return out;
    } else if (c[2] > W(0)) {
        // d3 = 0: P = c2 u^2 + c1 u + c0 = |d1 + d2 u|^2, whose zeros are
        // (-(d1 . d2) +- i |d1 x d2|) / |d2|^2 (Lagrange's identity, as in zero_near_stop: no
        // cancellation where the line through the derivative's values nearly passes 0).
        W v[Dim], w[Dim];
        for (int i = 0; i < Dim; ++i) v[i] = d1[i], w[i] = d2[i];
        const cplx<Real> z{Real(-c[1] / (W(2) * c[2])), Real(sqrt(squared_cross(v, w)) / c[2])};
        store(0, z);
        const W a1 = W(-2) * W(z.x), b1 = W(z.x) * W(z.x) + W(z.y) * W(z.y);
        pair_radii<Real, W, 2>(std::array<W, 3>{c[0], c[1], c[2]}, std::array<Real, 3>{m[0], m[1], m[2]}, out);
        take_component_radii<Real, Z, Dim, 2>(e1, e2, e3, out);
        out.count = 1;
        finish(out, {b1, a1, W(1), W(0), W(0)}, {Real(b1), Real(abs(a1)), Real(1), Real(0), Real(0)}, c[2]);
        return out;
    }
    finish(out, {W(1), W(0), W(0), W(0), W(0)}, {Real(1), Real(0), Real(0), Real(0), Real(0)}, c[0]);
    return out;
}

}  // namespace detail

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

namespace detail {

// What every bound of a panel [a, b] starts from: its centre and half-width, 2 h sup f, and per
// zero its distance from c, the sup of |u - z_k| on the panel, its ellipse's semi-major axis,
// whether |u - x_k| is a polynomial on the panel, and ||f - f0|| (the file comment).
template <class Real>
struct panel_geometry {
    Real c, h, flat;  // flat: 2 h sup f
    Real dist[2], sup[2], axis[2];
    Real inside[2];  // the distance from Re z_k to the panel's nearer end, if inside it; else 0
    Real residual;
};

// 4 h ||f - f0||: the part of a panel's bound that the factorization's residual puts there, which
// like the tolerance's share is proportional to the width, so that no split and no order reduces it.
template <class Real>
Real residual_share(const panel_geometry<Real>& g) {
    return Real(4) * g.h * g.residual;
}

// A zero (x, y)'s distance from c, and the semi-major axis (in units of h) of the Bernstein
// ellipse of [c - h, c + h] through it; branch-free (variation_lane runs it in SIMD lanes).
template <class Real>
[[gnu::always_inline]] inline void zero_distance_and_axis(const Real& c, const Real& h, const Real& x, const Real& y, Real& dist,
                                                          Real& axis) {
    using std::sqrt;
    dist = sqrt((c - x) * (c - x) + y * y);
    const Real wx = (x - c) / h, wy = y / h;
    axis = (sqrt((wx - Real(1)) * (wx - Real(1)) + wy * wy) + sqrt((wx + Real(1)) * (wx + Real(1)) + wy * wy)) / Real(2);
}

// |Q'(c)| + h |Q''(c)| + h^2 |d3| >= sup f on [c - h, c + h] (Taylor at c, each term's norm).
template <class Real, int Dim>
[[gnu::always_inline]] inline Real speed_sup_bound(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], const Real& c,
                                                   const Real& h) {
    using std::sqrt;
    Real v0(0), v1(0), v2(0);
    for (int i = 0; i < Dim; ++i) {
        const Real q1 = d1[i] + c * (d2[i] + c * d3[i]);
        const Real q2 = d2[i] + Real(2) * c * d3[i];
        v0 += q1 * q1;
        v1 += q2 * q2;
        v2 += d3[i] * d3[i];
    }
    return sqrt(v0) + h * (sqrt(v1) + h * sqrt(v2));
}

// The panel's geometry (panel_geometry) from the zeros x_k + i y_k, k < count (count <= 2), and
// speed_zeros' scale, squared and residual, branch-free (a zero past `count` has distance and
// axis 0 and leaves the products alone), so that a plan computes it one SIMD lane per panel too
// (candidates_lane) with the same bits as geometry_of.  `Count` is an integer type (a SIMD loop
// passes its lane integers: variation_of_geometry says why).
template <class Real, class Count, int Dim, class Residual>
[[gnu::always_inline]] inline void geometry_lane(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], Count count,
                                                 Count squared, const Real& scale, const Real& x0, const Real& y0, const Real& x1,
                                                 const Real& y1, const Residual& residual, const Real& a, const Real& b,
                                                 panel_geometry<Real>& g) {
    using std::abs;
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const bool has0 = count > 0, has1 = count > 1;
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    g.c = c, g.h = h;
    zero_distance_and_axis(c, h, x0, y0, g.dist[0], g.axis[0]);
    zero_distance_and_axis(c, h, x1, y1, g.dist[1], g.axis[1]);
    g.dist[0] = has0 ? g.dist[0] : Real(0), g.axis[0] = has0 ? g.axis[0] : Real(0);
    g.dist[1] = has1 ? g.dist[1] : Real(0), g.axis[1] = has1 ? g.axis[1] : Real(0);
    g.flat = Real(2) * h * speed_sup_bound<Real, Dim>(d1, d2, d3, c, h);  // 2 h sup f
    g.sup[0] = g.dist[0] + h, g.sup[1] = g.dist[1] + h;
    g.inside[0] = ((x0 > a) & (x0 < b)) ? (x0 - a < b - x0 ? x0 - a : b - x0) : Real(0);
    g.inside[1] = ((x1 > a) & (x1 < b)) ? (x1 - a < b - x1 ? x1 - a : b - x1) : Real(0);
    const Real gap0 = x0 < a ? a - x0 : (x0 > b ? x0 - b : Real(0)), gap1 = x1 < a ? a - x1 : (x1 > b ? x1 - b : Real(0));
    const Real low0 = sqrt(gap0 * gap0 + y0 * y0), low1 = sqrt(gap1 * gap1 + y1 * y1);
    Real sup_f0 = scale, min_f0 = scale;
    sup_f0 = has0 ? sup_f0 * g.sup[0] : sup_f0, min_f0 = has0 ? min_f0 * low0 : min_f0;
    sup_f0 = has1 ? sup_f0 * g.sup[1] : sup_f0, min_f0 = has1 ? min_f0 * low1 : min_f0;
    // ||f - f0|| on the panel.
    const Real r = abs(c) + h;
    const Real R = (((residual[4] * r + residual[3]) * r + residual[2]) * r + residual[1]) * r + residual[0];
    const Real root = sqrt(R), by_min = R / min_f0;
    Real res = squared != 0 ? (((min_f0 > Real(0)) & (by_min < root)) ? by_min : root) : R;
    res += Real(2) * eps * sup_f0;
    g.residual = res;
}

template <class Real, int Dim>
panel_geometry<Real> geometry_of(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], const speed_zeros<Real>& z,
                                 const Real& a, const Real& b) {
    panel_geometry<Real> g;
    geometry_lane<Real, int, Dim>(d1, d2, d3, z.count, z.squared ? 1 : 0, z.scale, z.re[0], z.im[0], z.re[1], z.im[1], z.residual, a,
                                  b, g);
    return g;
}

// For each g that keeps the factors in `keep` (bit k: factor k) and projects the others onto the
// real axis, keep = 0 .. 3, branch-free: whether it applies on the panel (keep < 2^count, and
// A > 1 where it keeps a factor), its fixed part 4 h (||f - f0|| + projection), and (keep != 0)
// the semi-major axis A and the bound M on its ellipse.  The zeros as geometry_lane takes them.
template <class Real, class Count>
[[gnu::always_inline]] inline void kept_factors(const panel_geometry<Real>& g, Count count, const Real& scale, const Real& x0,
                                                const Real& y0, const Real& x1, const Real& y1, const Real& cap_axis, Real (&fixed)[4],
                                                Real (&A)[4], Real (&M)[4], Count (&applies)[4]) {
    using std::abs;
    const bool has0 = count > 0, has1 = count > 1;
    const Real h = g.h;
    // Each factor projected: its `others` (the other factors' sups) times its distance to the axis.
    const Real off0 = (has1 ? scale * g.sup[1] : scale) * (y0 + Real(2) * g.inside[0]);
    const Real off1 = scale * g.sup[0] * (y1 + Real(2) * g.inside[1]);
    const Real none = has0 ? Real(0) + off0 : Real(0);
    Real projection[4];
    projection[0] = has1 ? none + off1 : none;
    projection[1] = has1 ? Real(0) + off1 : Real(0);
    projection[2] = Real(0) + off0;
    projection[3] = Real(0);
    A[0] = cap_axis;
    A[1] = g.axis[0] < cap_axis ? g.axis[0] : cap_axis;
    A[2] = g.axis[1] < cap_axis ? g.axis[1] : cap_axis;
    A[3] = g.axis[1] < A[1] ? g.axis[1] : A[1];
    M[0] = Real(0);
    M[1] = scale * (g.dist[0] + h * A[1]);
    M[1] = has1 ? M[1] * (abs(g.c - x1) + h * A[1]) : M[1];
    M[2] = scale * (abs(g.c - x0) + h * A[2]) * (g.dist[1] + h * A[2]);
    M[3] = scale * (g.dist[0] + h * A[3]) * (g.dist[1] + h * A[3]);
#pragma GCC unroll 4
    for (int keep = 0; keep < 4; ++keep) {
        fixed[keep] = Real(4) * h * (g.residual + projection[keep]);
        applies[keep] = (keep == 0 || ((keep == 1 ? has0 : has1) & (A[keep] > Real(1)))) ? Count(1) : Count(0);
    }
}

// The double-pair bound a |u - m|^2 of the file comment (count == 2).
template <class Real>
[[gnu::always_inline]] inline Real double_pair_bound(const panel_geometry<Real>& g, const Real& scale, const Real& x0, const Real& y0,
                                                     const Real& x1, const Real& y1) {
    const Real dx = (x0 - x1) / Real(2), dy = (y0 - y1) / Real(2);
    return Real(4) * g.h * (g.residual + scale * (dx * dx + dy * dy));
}

// A kept candidate's rho and coef = 8 M h / (rho - 1) from its A and M.
template <class Real>
[[gnu::always_inline]] inline void kept_ellipse(const Real& A, const Real& M, const Real& h, Real& rho, Real& coef) {
    using std::sqrt;
    rho = A + sqrt((A - Real(1)) * (A + Real(1)));
    coef = Real(8) * M * h / (rho - Real(1));
}

// The least fixed part of a polynomial g of degree 2 (every factor projected, or the double
// pair), which any rule exact to degree 2 integrates and any interpolant of degree 2 or more
// reproduces (infinite if none).
template <class Real, class Count>
[[gnu::always_inline]] inline Real polynomial_part(const panel_geometry<Real>& g, Count count, const Real& scale, const Real& x0,
                                                   const Real& y0, const Real& x1, const Real& y1, const Real& projected) {
    const Real pair = double_pair_bound(g, scale, x0, y0, x1, y1);
    Real polynomial = projected < std::numeric_limits<Real>::infinity() ? projected : std::numeric_limits<Real>::infinity();
    return ((count > 1) & (pair < polynomial)) ? pair : polynomial;
}

// The candidates with kept factors (keep != 0, those that apply): their fixed parts, coef =
// 8 M h / (rho - 1) and rho; returns their count.  `polynomial` receives polynomial_part.
template <class Real>
int kept_candidates(const panel_geometry<Real>& g, const speed_zeros<Real>& z, const Real& cap_axis, Real (&fixed)[4], Real (&coef)[4],
                    Real (&rho)[4], Real& polynomial) {
    Real part[4], A[4], M[4];
    int applies[4];
    kept_factors(g, z.count, z.scale, z.re[0], z.im[0], z.re[1], z.im[1], cap_axis, part, A, M, applies);
    int count = 0;
    for (int keep = 1; keep < 4; ++keep) {
        if (applies[keep] == 0) continue;
        fixed[count] = part[keep];
        kept_ellipse(A[keep], M[keep], g.h, rho[count], coef[count]);
        ++count;
    }
    polynomial = polynomial_part(g, z.count, z.scale, z.re[0], z.im[0], z.re[1], z.im[1], part[0]);
    return count;
}

// M of the excess's near bound (variation_of_geometry), and 1 / g(M e) = (1 + 2 / M)^(-1/2).
template <class Real>
inline constexpr Real excess_reach = Real(1);
template <class Real>
inline constexpr Real inv_g_of_reach = Real(0.577350269189625764509148780501957456L);

// k1 of the file comment's near bound for the zero x + i y in its disk of radius `radius` (e = y +
// radius), on the upper half of E_rho about c (semi-axes h A and h B, 1 / h given): the ends
// X_lo, X_hi of the x-range (x - c -+ (radius + M e)) / h, moved outward for their rounding and
// brought into [-A, A]; the tangents t = (W, -(B / A) X) there, W = (A^2 - X^2)^(1/2) lowered by
// 4 eps A^2 (more than the rounding of A^2 - X^2 and of its square root) at an end beyond the
// centre and raised at one before it, so that the turning can only grow; with m = |t_lo| |t_hi|,
// 1 + cos tau = (m + t_lo . t_hi) / m, its numerator lowered by 8 eps m; k1 = 2 (2 / (1 + cos
// tau))^(1/2), raised 8 eps for its own rounding; k where that is larger or the numerator <= 0.
template <class Real>
[[gnu::always_inline]] inline Real near_slope(const Real& c, const Real& inv_h, const Real& A, const Real& x, const Real& radius, const Real& e,
                                              const Real& k) {
    using std::abs;
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real AA = A * A, beta2 = (A - Real(1)) * (A + Real(1)) / AA, slack = Real(4) * eps * AA;
    const Real d = x - c;
    const Real span = (radius + excess_reach<Real> * e) * (Real(1) + Real(8) * eps) + Real(8) * eps * abs(d);
    const Real lo_ = (d - span) * inv_h, hi_ = (d + span) * inv_h;
    const Real lo = lo_ > -A ? lo_ : -A, hi = hi_ < A ? hi_ : A;
    const Real wl = AA - lo * lo + (lo < Real(0) ? -slack : slack), wh = AA - hi * hi + (hi > Real(0) ? -slack : slack);
    const Real Wl = sqrt(wl > Real(0) ? wl : Real(0)), Wh = sqrt(wh > Real(0) ? wh : Real(0));
    const Real dot = Wl * Wh + beta2 * (lo * hi);
    const Real nn = (Wl * Wl + beta2 * (lo * lo)) * (Wh * Wh + beta2 * (hi * hi));
    const Real m = sqrt(nn), den = dot + m * (Real(1) - Real(8) * eps);
    const Real k1 = Real(2) * sqrt(Real(2) * m / (den > Real(0) ? den : m)) * (Real(1) + Real(8) * eps);
    return (den > Real(0)) & (k1 < k) ? k1 : k;
}

// The variation bound of the file comment for the speed itself (no factorization residual):
// with the ellipse E_rho through the nearest certified disk and, per pair of disks k, D_k, J_k,
// T_k, E_k and B_k of the file comment, V = a sum_k min(D_o T_k, B_o + D_o E_k) >= the integral
// of |f'| along E_rho.  Sets rho, lead = h V / pi and coef = lead / (1 - rho^-2), both grown by
// 256 eps for this computation's own rounding (about sixty operations on positive terms; the
// subtractions that can cancel, all in E_k, err by a few ulps of sqrt(D_k) J_k or of
// 4 k eta / (1 + S), which bounds each term the near bound subtracts, and E_k carries them as
// 16 eps of their sum; near_slope's k1 carries its own margins), so that the n-point Gauss-Legendre rule
// errs by at most variation_sum / rho^2n (variation_bound).  False when no disk
// separates from the panel (a zero on it, or a double zero, whose radius is infinite).
//
// Branch-free on the panel [c - h, c + h] (its half-width h) and the zeros (x_k, y_k), radius r_k,
// k < count, with each zero's distance from c and semi-major axis (zero_distance_and_axis's; any value for a
// zero past count), so that a plan evaluates it one SIMD lane per panel (gauss_legendre.hpp,
// through variation_lane).  `count` is any integer type: a SIMD loop passes its lane integers, as
// wide as Real (an int beside 64-bit Reals would make GCC's vectors twice as many lanes as the
// loop has, so that it falls back to 32-byte vectors).
template <class Real, class Count>
[[gnu::always_inline]] inline bool variation_of_geometry(const Real& c, const Real& h, Count count, const Real& scale, const Real& x0,
                                                         const Real& y0, const Real& r0, const Real& dist0, const Real& axis0,
                                                         const Real& x1, const Real& y1, const Real& r1, const Real& dist1,
                                                         const Real& axis1, const Real& cap_axis, Real& rho, Real& coef, Real& lead) {
    using std::sqrt;
    constexpr Real pi = Real(3.14159265358979323846264338327950288L);
    constexpr Real period = Real(10.488230217162351L * 10.488230217162351L);  // (the integral of |sin(t / 2)|^(-1/2))^2
    constexpr Real root_eight = Real(2.82842712474619009760337744841939616L), root_half = Real(0.707106781186547524400844362104849039L);
    constexpr Real four_thirds = Real(4) / Real(3);
    constexpr Real k = pi + Real(2), two_k = Real(2) * k, four_k = Real(4) * k, inv_two_k = Real(1) / two_k;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const bool two = count == 2;
    // A zero's axis moves by at most radius / h with it (|w - 1| + |w + 1| is 2-Lipschitz);
    // 8 eps covers the axis's own rounding.  NaN: no disk known.
    const Real inv_h = Real(1) / h;
    const Real a0 = axis0 * (Real(1) - Real(8) * eps) - r0 * inv_h, a1 = axis1 * (Real(1) - Real(8) * eps) - r1 * inv_h;
    // (Non-short-circuit & and |, and every operand computed unconditionally: the compiler may
    // then turn each choice into a select, which a SIMD loop needs.)
    Real A = a0 < cap_axis ? a0 : cap_axis;
    A = two & (a1 < A) ? a1 : A;
    const bool ok = (count > 0) & (a0 == a0) & (!two | (a1 == a1)) & (A > Real(1));
    const Real B = sqrt((A - Real(1)) * (A + Real(1)));
    rho = A + B;
    const Real hA = h * A;
    const Real L = pi * h * sqrt(Real(2) * (A * A + B * B));  // >= the perimeter of E_rho
    // J^2 for any zeta outside the open ellipse: by its length within each distance, and by its
    // parametrization (the file comment); squares, so that one square root per pair remains.
    const Real Jl = four_k * L, Jp = period * A * A * h / (Real(2) * B);
    const Real J = Jp < Jl ? Jp : Jl;
    // gap: from the disk to the disk |u - c| <= hA.
    Real D0 = dist0 + r0 + hA, D1 = dist1 + r1 + hA;
    const Real gap0 = dist0 - r0 - hA, gap1 = dist1 - r1 - hA;
    const Real inv_gap0 = Real(1) / gap0, inv_gap1 = Real(1) / gap1;
    const Real L2 = L * L, by_gap0 = L2 * inv_gap0, by_gap1 = L2 * inv_gap1;
    Real J0 = (gap0 > Real(0)) & (L2 < J * gap0) ? by_gap0 : J, J1 = (gap1 > Real(0)) & (L2 < J * gap1) ? by_gap1 : J;
    // Per pair (the file comment): q = D^(1/2) J; the excess E >= the integral of t - 1 over
    // E_rho, by the length within each distance (whole: the bound for no known gap; by_length:
    // with the gap, below and above R = L / (2 k), k = pi + 2) or by q; T >= the integral of t.
    const Real e0 = y0 + r0, e1 = y1 + r1;
    const Real q0 = sqrt(J0 * D0), q1 = sqrt(J1 * D1);
    const Real R = L * inv_two_k, per_eta = four_k / L;
    const Real S0 = sqrt(Real(1) + per_eta * e0), S1 = sqrt(Real(1) + per_eta * e1);
    const Real whole0 = four_k * e0 / (Real(1) + S0), whole1 = four_k * e1 / (Real(1) + S1);
    const Real g0 = sqrt(Real(1) + Real(2) * e0 * inv_gap0), g1 = sqrt(Real(1) + Real(2) * e1 * inv_gap1);
    const Real ig0 = Real(1) / g0, ig1 = Real(1) / g1;
    // The excess near each zero (near_slope): l(r) <= k1 r within r1 = M e of it.
    const Real k1_0 = near_slope(c, inv_h, A, x0, r0, e0, k), k1_1 = near_slope(c, inv_h, A, x1, r1, e1, k);
    const Real iS0 = Real(1) / S0, iS1 = Real(1) / S1;
    const Real t0 = excess_reach<Real> * e0, t1 = excess_reach<Real> * e1;
    const Real ir0 = (gap0 > Real(0)) & (t0 <= gap0) ? ig0 : (t0 >= R ? iS0 : inv_g_of_reach<Real>);
    const Real ir1 = (gap1 > Real(0)) & (t1 <= gap1) ? ig1 : (t1 >= R ? iS1 : inv_g_of_reach<Real>);
    const Real sub0 = gap0 > Real(0) ? Real(2) * k1_0 * e0 * ig0 : Real(0), sub1 = gap1 > Real(0) ? Real(2) * k1_1 * e1 * ig1 : Real(0);
    const Real near0 = whole0 - sub0 - Real(2) * (k - k1_0) * e0 * ir0, near1 = whole1 - sub1 - Real(2) * (k - k1_1) * e1 * ir1;
    const Real far0 = L * (g0 - Real(1)) * (g0 - Real(1)) * (Real(0.5) * ig0), far1 = L * (g1 - Real(1)) * (g1 - Real(1)) * (Real(0.5) * ig1);
    const Real by_length0 = (gap0 > Real(0)) & !(gap0 < R) ? far0 : near0, by_length1 = (gap1 > Real(0)) & !(gap1 < R) ? far1 : near1;
    const Real reach = root_eight * hA, m0 = q0 - reach, m1 = q1 - reach;
    const Real by_q0 = (m0 > Real(0) ? m0 : Real(0)) * root_half, by_q1 = (m1 > Real(0) ? m1 : Real(0)) * root_half;
    Real E0 = (by_length0 < by_q0 ? by_length0 : by_q0) + Real(16) * eps * (whole0 + q0);
    Real E1 = (by_length1 < by_q1 ? by_length1 : by_q1) + Real(16) * eps * (whole1 + q1);
    Real T0 = q0 < L + E0 ? q0 : L + E0, T1 = q1 < L + E1 ? q1 : L + E1;
    const Real I2 = four_thirds * h * h * h * (A + B) * (A * A + A * B + B * B);
    const Real s0 = sqrt(L * (I2 + dist0 * dist0 * L)) + r0 * L, s1 = sqrt(L * (I2 + dist1 * dist1 * L)) + r1 * L;
    Real B0 = s0 < D0 * L ? s0 : D0 * L, B1 = s1 < D1 * L ? s1 : D1 * L;
    // Each pair of disks holds a conjugate pair of zeros when the pairs do not meet; else a zero
    // may be in either, and every D, T, E and B is the larger of the two.
    const Real dx = x0 - x1, r = r0 + r1;
    const Real near = dx * dx + (y0 - y1) * (y0 - y1), far = dx * dx + (y0 + y1) * (y0 + y1);
    const bool meet = two & !((near > r * r) & (far > r * r));
    const Real Dm = D0 > D1 ? D0 : D1, Tm = T0 > T1 ? T0 : T1, Em = E0 > E1 ? E0 : E1, Bm = B0 > B1 ? B0 : B1;
    D0 = meet ? Dm : D0, D1 = meet ? Dm : D1, T0 = meet ? Tm : T0, T1 = meet ? Tm : T1;
    E0 = meet ? Em : E0, E1 = meet ? Em : E1, B0 = meet ? Bm : B0, B1 = meet ? Bm : B1;
    // V = scale (U0 + U1) for two pairs, U_k = min(D_o T_k, B_o + D_o E_k) (o the other pair),
    // and scale T0 for one.
    const Real U0 = D1 * T0 < B1 + D1 * E0 ? D1 * T0 : B1 + D1 * E0, U1 = D0 * T1 < B0 + D0 * E1 ? D0 * T1 : B0 + D0 * E1;
    const Real V = scale * (two ? U0 + U1 : T0);
    // h V / pi and h V / (pi (1 - rho^-2)).
    lead = h * V / pi * (Real(1) + variation_margin<Real>);
    coef = lead * (rho * rho) / (rho * rho - Real(1));
    return ok;
}

// variation_of_geometry from the zeros alone; it also returns each zero's semi-major axis
// (zero_geometry's), which a plan's split needs.
template <class Real, class Count>
[[gnu::always_inline]] inline bool variation_lane(const Real& c, const Real& h, Count count, const Real& scale, const Real& x0, const Real& y0, const Real& r0,
                           const Real& x1, const Real& y1, const Real& r1, const Real& cap_axis, Real& axis0, Real& axis1, Real& rho,
                           Real& coef, Real& lead) {
    Real dist0, dist1;
    zero_distance_and_axis(c, h, x0, y0, dist0, axis0);
    zero_distance_and_axis(c, h, x1, y1, dist1, axis1);
    return variation_of_geometry(c, h, count, scale, x0, y0, r0, dist0, axis0, x1, y1, r1, dist1, axis1, cap_axis, rho, coef, lead);
}

// The same for a panel whose geometry is known (zero_geometry's distances and axes).
template <class Real>
bool variation_term(const panel_geometry<Real>& g, const speed_zeros<Real>& z, const Real& cap_axis, Real& rho, Real& coef, Real& lead) {
    return variation_of_geometry(g.c, g.h, z.count, z.scale, z.re[0], z.im[0], z.radius[0], g.dist[0], g.axis[0], z.re[1], z.im[1],
                                 z.radius[1], g.dist[1], g.axis[1], cap_axis, rho, coef, lead);
}

// The n-point rule's variation bound times rho^2n, lead (first + second r) + coef (middle r^2 +
// tail r^n) with r = rho^-2 and rn = r^n (the file comment; first .. tail:
// gauss_legendre_chebyshev_errors).  A plan computes it lane by lane (gauss_legendre.hpp), r^n by
// power_of's multiplications: a division in its place made the plan 8-10% slower.
template <class Real>
[[gnu::always_inline]] inline Real variation_sum(const Real& lead, const Real& coef, const Real& r, const Real& rn, const Real& first,
                                                 const Real& second, const Real& middle, const Real& tail) {
    return lead * (first + second * r) + coef * (middle * (r * r) + tail * rn);
}

// The variation bound of the n-point Gauss-Legendre rule, degree = 2n - 1, from rho, coef and lead
// (variation_term); infinite where rho^2n would overflow.
template <class Real>
Real variation_bound(const Real& rho, const Real& coef, const Real& lead, int degree) {
    const int n = (degree + 1) / 2;
    const Real power = power_of(rho, 2 * n);
    if (!(power < std::numeric_limits<Real>::infinity())) return std::numeric_limits<Real>::infinity();
    const Real r = Real(1) / (rho * rho);
    const auto& e = gauss_legendre_chebyshev_errors<Real>()[std::size_t(n)];
    return variation_sum(lead, coef, r, power_of(r, n), e.first, e.second, e.middle, e.tail) / power;
}

// The least even j above `degree`: the first Chebyshev polynomial on which a symmetric rule exact
// to that degree can err.
constexpr int first_nonzero_chebyshev_error(int degree) { return 2 * (degree / 2 + 1); }

// The variation bound for any symmetric rule with positive weights summing to 2, exact to degree
// j - 1, j even (a Kronrod rule; the file comment): E(T_i) is 0 below j and for odd i, and at most
// 2 + 2 / (i^2 - 1) for the others, so
//   |I - Q| <= (h V / pi) sum over even i >= j of (2 + 2 / (i^2 - 1)) rho^-i / i
//           <= coef (2 + 2 / (j^2 - 1)) / (j rho^j),
// coef = h V / (pi (1 - rho^-2)) (variation_term).  rho is lowered by 4 eps for its own rounding
// (a smaller rho only loosens the bound) and the result raised by 16 eps for the power's (at most
// 2 log2 j products) and the factor's; infinite where rho^j would overflow.
template <class Real>
Real symmetric_rule_variation_bound(const Real& rho, const Real& coef, int j) {
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real power = power_of(rho * (Real(1) - Real(4) * eps), j);
    if (!(power < std::numeric_limits<Real>::infinity())) return std::numeric_limits<Real>::infinity();
    const Real factor = (Real(2) + Real(2) / (Real(j) * Real(j) - Real(1))) / Real(j);
    return coef / power * factor * (Real(1) + Real(16) * eps);
}

}  // namespace detail

// The bound of the file comment, for a symmetric rule with positive weights exact to degree
// `degree`, on [a, b], for the speed with derivative coefficients d1, d2, d3 and factored speed z;
// cap = rho_cap(degree) (the variation bound's ellipse is capped at rho_cap of its own power).
// `irreducible` receives the part of the bound that halving the panel cannot reduce (4 h
// ||f - f0||, proportional to the width, as the rounding bound is; 0 where the variation bound,
// which has no residual, is the least).
template <class Real, int Dim>
Real speed_error_bound(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], const speed_zeros<Real>& z,
                       const Real& a, const Real& b, int degree, const Real& cap, Real& irreducible) {
    const detail::panel_geometry<Real> g = detail::geometry_of<Real, Dim>(d1, d2, d3, z, a, b);
    const Real cap_axis = (cap + Real(1) / cap) / Real(2);
    // The variation bound first.  Where it applies it carries the 1 / j and no residual that the
    // kept factors' sup-norm bounds lack, so those candidates, a power and a square root each,
    // are computed only where it does not (a choice of work, not of validity: any candidate left
    // out only loosens the bound); the degree-free ones always.
    const int j = detail::first_nonzero_chebyshev_error(degree);
    const Real variation_cap = rho_cap<Real>(j);
    Real rho, coef, lead;
    const bool variation = detail::variation_term(g, z, (variation_cap + Real(1) / variation_cap) / Real(2), rho, coef, lead);
    const Real by_variation = variation ? detail::symmetric_rule_variation_bound(rho, coef, j) : std::numeric_limits<Real>::infinity();
    Real bound = g.flat;
    Real fixed[4], A[4], M[4];
    int applies[4];
    detail::kept_factors(g, z.count, z.scale, z.re[0], z.im[0], z.re[1], z.im[1], cap_axis, fixed, A, M, applies);
    for (int keep = 0; keep < 4; ++keep) {
        if (applies[keep] == 0 || (keep != 0 && variation)) continue;
        const Real candidate = fixed[keep] + (keep != 0 ? detail::ellipse_bound(A[keep], M[keep], g.h, degree) : Real(0));
        bound = candidate < bound ? candidate : bound;
    }
    if (z.count == 2) {
        const Real candidate = detail::double_pair_bound(g, z.scale, z.re[0], z.im[0], z.re[1], z.im[1]);
        bound = candidate < bound ? candidate : bound;
    }
    // The variation bound has no residual: halving reduces all of it.
    if (by_variation <= bound) {
        irreducible = Real(0);
        return by_variation;
    }
    const Real floor_part = detail::residual_share(g);
    irreducible = floor_part < bound ? floor_part : bound;
    return bound;
}

// The same bound as a function of the degree, for choosing a symmetric rule a priori (bounded
// and fixed Gauss-Legendre): bound(n) = min(flat, min_k fixed_k + coef_k rho_k^-n, variation),
// with the candidates of speed_error_bound (coef_k = 8 M_k h / (rho_k - 1)), the variation bound
// of the file comment, and flat the degree-free ones (2 h sup f, and the quadratic g, valid for
// rules exact to degree 2 or more; below that, 2 h sup f alone).  The ellipses are capped at
// cap = rho_cap(largest degree asked for).
template <class Real>
struct speed_bound_terms {
    Real flat;       // for rules exact to degree 2 or more
    Real sup_bound;  // 2 h sup f, for any positive-weight rule
    Real fixed[4], coef[4], rho[4];
    int count;       // (no initializers: a plan keeps a stack of these uninitialized)
    bool variation;  // the variation bound applies, with these:
    Real variation_rho, variation_coef, variation_lead;
    Real residual_part;  // detail::residual_share: what no order and no split of the panel reduces

    Real bound(int degree) const {
        Real b = degree >= 2 ? flat : sup_bound;
        for (int k = 0; k < count; ++k) {
            const Real candidate = fixed[k] + coef[k] / power_of(rho[k], degree);
            b = candidate < b ? candidate : b;
        }
        if (variation) {
            const Real candidate = detail::variation_bound(variation_rho, variation_coef, variation_lead, degree);
            b = candidate < b ? candidate : b;
        }
        return b;
    }
};

// A panel's variation terms already computed, for the same panel, zeros and cap (a plan's SIMD
// lanes compute them first: variation_lane, the same operations as variation_term, so the same
// bits).
template <class Real>
struct known_variation {
    bool applies;
    Real rho, coef, lead;
};

// `known`, where given, stands for variation_term's result.
template <class Real, int Dim>
speed_bound_terms<Real> speed_bound_terms_of(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim],
                                             const speed_zeros<Real>& z, const Real& a, const Real& b, const Real& cap,
                                             const known_variation<Real>* known = nullptr) {
    using std::sqrt;
    const detail::panel_geometry<Real> g = detail::geometry_of<Real, Dim>(d1, d2, d3, z, a, b);
    const Real cap_axis = (cap + Real(1) / cap) / Real(2);
    speed_bound_terms<Real> t;
    Real polynomial;
    t.count = detail::kept_candidates(g, z, cap_axis, t.fixed, t.coef, t.rho, polynomial);
    t.flat = polynomial < g.flat ? polynomial : g.flat;
    t.sup_bound = g.flat;
    if (known) {
        t.variation = known->applies;
        t.variation_rho = known->rho, t.variation_coef = known->coef, t.variation_lead = known->lead;
    } else {
        t.variation = detail::variation_term(g, z, cap_axis, t.variation_rho, t.variation_coef, t.variation_lead);
    }
    t.residual_part = detail::residual_share(g);
    return t;
}

namespace detail {

// speed_bound_terms_of's candidates other than the variation bound, branch-free (geometry_lane,
// kept_factors, kept_ellipse, polynomial_part: what geometry_of and kept_candidates compute, so
// the same bits), so that a plan computes them one SIMD lane per panel where the variation bound
// does not apply (gauss_legendre.hpp).  The candidates that keep factors are in slots keep - 1
// (keep = 1, 2, 3), valid[keep - 1] where kept_candidates keeps them, which it does in that
// order.  The zeros as geometry_lane takes them.
template <class Real, class Count, int Dim>
[[gnu::always_inline]] inline void candidates_lane(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], Count count,
                                                   Count squared, const Real& scale, const Real& x0, const Real& y0, const Real& x1,
                                                   const Real& y1, const Real (&residual)[5], const Real& a, const Real& b,
                                                   const Real& cap_axis, Real& flat, Real& sup_bound, Real& residual_part,
                                                   Real (&fixed)[3], Real (&coef)[3], Real (&rho)[3], Count (&valid)[3]) {
    panel_geometry<Real> g;
    geometry_lane<Real, Count, Dim>(d1, d2, d3, count, squared, scale, x0, y0, x1, y1, residual, a, b, g);
    Real part[4], A[4], M[4];
    Count applies[4];
    kept_factors(g, count, scale, x0, y0, x1, y1, cap_axis, part, A, M, applies);
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
        fixed[k] = part[k + 1];
        kept_ellipse(A[k + 1], M[k + 1], g.h, rho[k], coef[k]);
        valid[k] = applies[k + 1];
    }
    const Real polynomial = polynomial_part(g, count, scale, x0, y0, x1, y1, part[0]);
    flat = polynomial < g.flat ? polynomial : g.flat;
    sup_bound = g.flat;
    residual_part = residual_share(g);
}

// speed_bound_terms::bound(degree) for candidates_lane's slots and no variation bound, degree >=
// 2 and < 64, with squares[k][j] = rho[k]^(2^j) as power_of squares them: power_of's products, in
// its order, so the same bits.
template <class Real, class Count>
[[gnu::always_inline]] inline Real candidates_bound(const Real& flat, const Real (&fixed)[3], const Real (&coef)[3],
                                                    const Real (&squares)[3][6], const Count (&valid)[3], Count degree) {
    Real bound = flat;
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
        Real power(1);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) power = ((degree >> j) & 1) != 0 ? power * squares[k][j] : power;
        const Real candidate = fixed[k] + coef[k] / power;
        bound = ((valid[k] != 0) & (candidate < bound)) ? candidate : bound;
    }
    return bound;
}

}  // namespace detail

// The rounding bound of the file comment; norms[k] = |d_(k+1)| (Euclidean).
template <class Real>
Real speed_rounding_bound(const Real (&norms)[3], const Real& a, const Real& b, const Real& resabs) {
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real r = abs(a) > abs(b) ? abs(a) : abs(b);
    const Real c = abs((a + b) / Real(2)), h = (b - a) / Real(2);
    const Real m1 = (a >= Real(0) || b <= Real(0)) ? (abs(a) + abs(b)) / Real(2) : r;
    const Real m2 = (a * a + a * b + b * b) / Real(3);
    const Real k = c + Real(3) * h;
    const Real terms = norms[0] + m1 * norms[1] + m2 * norms[2];
    const Real shift = k * norms[1] + m1 * (norms[1] + Real(2) * k * norms[2]) + Real(2) * m2 * norms[2];
    return eps * (Real(6) * resabs + (b - a) * (Real(3) * terms + shift / Real(2)));
}

}  // namespace arcbench
