// speed_factorization.hpp: the factored speed of speed_error_bound.hpp (speed_zeros: the zeros of
// P = |Q'|^2, their certified radii and the residual majorant), for many curves at once.
//
// find_speed_zeros_of factors n curves; find_speed_zeros one (the same code, so the same bits:
// a curve's zeros never depend on the curves factored beside it).  Curves with d3 != 0 go eight
// at a time through a loop whose iterations are SIMD lanes, every step branch-free (selects, both
// arms computed), one loop for the planar ones (planar_lane) and one for the others
// (quartic_lane):
//   - the zeros in the working precision:
//       planar: those of the complex quadratic F = (d1x + i d1y) + (d2x + i d2y) u + (d3x + i d3y) u^2
//         in closed form, by speed_singularities.hpp's complex_quadratic_zeros itself;
//       others: P's coefficients first, in the residual arithmetic R below, then the quartic's
//         zeros (in double for float curves: quartic_zero_type) as quartic_pair_zeros finds
//         them (Ferrari's resolvent cubic, the near pair by separate_near_pair where the pairs
//         lie far apart, a Newton step per zero), except that the resolvent's largest root
//         starts from a polynomial in place of cos(acos(x) / 3) (resolvent_cosine: no
//         transcendental function, so the lanes stay vectors) and takes three Newton steps;
//   - Smith's radii in the working precision (for float curves' quartics in double, at the
//     stored zeros, rounded up; their P coefficients in double are each within 3 eps of their
//     sizes, inside Smith's rounding term as well), by speed_singularities.hpp's smith_radius
//     itself (that file's complex_sqrt, complex_quadratic_zeros and smith_radius are
//     branch-free, so the scalar path and the lanes share them);
//   - the residual (F - F2 (u - w0)(u - w1), or P - a^2 prod (u - z_k)(u - conj z_k)) in R from
//     the rounded zeros: double words (double_word.hpp) for double curves, double for float ones.
//     Products of two working-precision numbers are exact in R, and each other operation errs by
//     at most the unit roundoff of R, epsilon_R / 2, of its result (double: IEEE rounding; double
//     words: at most 4u^2 = 2^-104, within epsilon_R / 2 = 2^-101).  A coefficient takes fewer
//     than 20 such operations, all on numbers no larger than the sizes of its terms, so the
//     rounding term 32 epsilon_R times those sizes covers them with room for the sizes' own
//     rounding in the working precision; for double words, 64 times the smallest subnormal more
//     covers what underflow can lose (there two_prod is not exact).
// The zeros need no certificate of their own: the radii and the residual are computed from the
// rounded zeros, so a less accurate zero gives a larger radius or residual, never a false one.
// A lane whose resolvent cubic has a single real root (a cusp's double zero, split by rounding),
// whose results are not finite, or whose quartic has a pair with a disk reaching past an eighth
// of the pair's height (a near-stop in space, which the scalar path certifies from Q''s
// components: refine_near_stops, or, where Q' lies in a plane, in that plane's planar form:
// factor_in_plane) is factored again by speed_error_bound.hpp's scalar find_speed_zeros_in
// (residuals in long double), as are the curves with d3 = 0 (P quadratic,
// F linear) and other precisions.  speed_factorization_test checks the bits in any company, the
// residuals against 50 digits and that every random 3D curve takes the lanes.
//
// A curve factored alone runs the loop for that one lane, as scalar code (the same operations,
// IEEE-exact in either form, so the same bits: speed_factorization_test): 0.28 to 0.34 us on the
// random 3D set (`arcbench_benchmarks --benchmark_filter='speed_factorization/(block:1/)?set:random'`,
// five runs), against 0.28 to 0.29 us for the scalar path with long double and acos that it
// replaces (the `baseline/speed_factorization` row of the binary before it, alternated runs);
// adaptive Gauss, which factors each segment as it integrates it, pays that.  Eight at a time,
// 0.05 us a curve (the same rows).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "arcbench/double_word.hpp"
#include "arcbench/speed_error_bound.hpp"

namespace arcbench {

namespace detail {

// The residual arithmetic of the file comment: exact products of two working-precision numbers,
// +, -, * and a rounded-up magnitude.
template <class Real>
struct residual_arithmetic;

template <>
struct residual_arithmetic<float> {
    using type = double;
    static constexpr double epsilon = std::numeric_limits<double>::epsilon();
    static double product(float a, float b) { return double(a) * double(b); }
    static double of(float a) { return a; }
    static float nearest(double x) { return float(x); }
    static double twice(double x) { return 2.0 * x; }
    static float majorant(double x) { return round_up<float>(std::fabs(x)); }
    static double for_zeros(double x) { return x; }  // quartic_zero_type<float>
};

template <>
struct residual_arithmetic<double> {
    using type = double_word;
    static constexpr double epsilon = double_word_epsilon;
    static double_word product(double a, double b) { return two_prod(a, b); }
    static double_word of(double a) { return {a, 0.0}; }
    static double nearest(const double_word& x) { return x.hi; }
    static double for_zeros(const double_word& x) { return nearest(x); }  // quartic_zero_type<double>
    static double_word twice(const double_word& x) { return times_power_of_two(x, 2.0); }
    static double majorant(const double_word& x) {
        return round_up<double>(magnitude(x)) + 64.0 * std::numeric_limits<double>::denorm_min();
    }
};

// cos(acos(x) / 3) for x in [-1, 1], the largest root of 4 t^3 - 3 t = x, as a polynomial in
// s = sqrt((1 + x) / 2) = cos(acos(x) / 2): cos(2 acos(s) / 3) is analytic on [0, 1] (even in
// acos(s) at s = 1, singular only at s = -1), and its degree-6 Chebyshev fit on [0, 1], in
// monomial form, is within 1.7e-7 of it (speed_factorization_test).  A starting value only: the
// resolvent's Newton steps make it exact.
template <class Real>
[[gnu::always_inline]] inline Real resolvent_cosine(const Real& x) {
    using std::sqrt;
    const Real s = sqrt((Real(1) + x) / Real(2));
    return Real(0.5000001632013474) +
           s * (Real(0.5773334600449833) +
                s * (Real(-0.11082304023665707) +
                     s * (Real(0.051547910131039966) +
                          s * (Real(-0.02653821791632713) + s * (Real(0.010623049578120394) + s * Real(-0.0021434481548435304))))));
}

// The largest root of m^3 + a m^2 + b m + c when all three are real (false otherwise): the
// trigonometric form t = 2 k cos(acos(-Q / (2 k^3)) / 3) by resolvent_cosine, then three Newton
// steps, each kept only where it reduces |f| (largest_cubic_root's, branch-free).
template <class Real>
[[gnu::always_inline]] inline bool largest_resolvent_root(const Real& a, const Real& b, const Real& c, Real& m) {
    using std::abs;
    using std::sqrt;
    const Real P = b - a * a / Real(3), Q = Real(2) * a * a * a / Real(27) - a * b / Real(3) + c;
    const Real delta = Q * Q / Real(4) + P * P * P / Real(27);
    const Real kk = -P / Real(3);
    const Real k = sqrt(kk > Real(0) ? kk : Real(0));
    const Real quotient = -Q / (Real(2) * k * k * k);  // (every arm computed: selects, no branches)
    Real arg = k == Real(0) ? Real(0) : quotient;
    arg = arg > Real(1) ? Real(1) : (arg < Real(-1) ? Real(-1) : arg);
    m = Real(2) * k * resolvent_cosine(arg) - a / Real(3);
    Real f = ((m + a) * m + b) * m + c;
#pragma GCC unroll 8
    for (int i = 0; i < 3; ++i) {
        const Real df = (Real(3) * m + Real(2) * a) * m + b;
        const Real next = m - f / df;
        const Real fn = ((next + a) * next + b) * next + c;
        const bool keep = (df != Real(0)) & (abs(fn) < abs(f));
        m = keep ? next : m;
        f = keep ? fn : f;
    }
    return !(delta > Real(0));
}

// The real quartic sum_k c[k] z^k at z, and its derivative (Horner).
template <class Real>
[[gnu::always_inline]] inline cplx<Real> quartic_at(const Real (&c)[5], const cplx<Real>& z, cplx<Real>& dp) {
    cplx<Real> p{c[4], Real(0)};
    dp = {Real(0), Real(0)};
#pragma GCC unroll 8
    for (int j = 3; j >= 0; --j) {
        dp = dp * z + p;
        p = p * z;
        p.x = p.x + c[j];
    }
    return p;
}

// One Newton step on the quartic, kept only where it reduces |p| (polish_zero's, branch-free).
template <class Real>
[[gnu::always_inline]] inline cplx<Real> polish_lane(const Real (&c)[5], const cplx<Real>& z) {
    cplx<Real> dp, dn;
    const cplx<Real> p = quartic_at(c, z, dp);
    const bool moves = ((p.x != Real(0)) | (p.y != Real(0))) & ((dp.x != Real(0)) | (dp.y != Real(0)));
    const cplx<Real> next = z - p / dp;
    const cplx<Real> pn = quartic_at(c, next, dn);
    const bool keep = moves & (modulus(pn) < modulus(p));
    return {keep ? next.x : z.x, keep ? next.y : z.y};
}

// z or its conjugate, whichever has Im >= 0.
template <class Real>
[[gnu::always_inline]] inline cplx<Real> upper(const cplx<Real>& z) {
    const Real mx = -z.x, my = -z.y;
    const bool flip = z.y < Real(0);
    return {flip ? mx : z.x, flip ? my : z.y};
}

// One zero of each conjugate pair (Im >= 0) of the quartic sum_k c[k] z^k, c[4] > 0, >= 0 on the
// real line: quartic_pair_zeros, branch-free, with largest_resolvent_root.  False where the
// resolvent has a single real root.
template <class Real>
[[gnu::always_inline]] inline bool quartic_pair_lane(const Real (&c)[5], cplx<Real>& z0, cplx<Real>& z1) {
    using std::abs;
    using std::sqrt;
    Real p, q, r, shift;
    depressed_quartic(c, p, q, r, shift);
    Real m;
    const bool ok = largest_resolvent_root(p, p * p / Real(4) - r, -q * q / Real(8), m);
    m = m > Real(0) ? m : Real(0);
    const bool biquadratic = m <= Real(16) * std::numeric_limits<Real>::epsilon() * (abs(p) + sqrt(abs(r)));
    // Ferrari: y^2 -+ s y + h +- g, the root with Im >= 0 or the midpoint of two real roots.
    const Real s = sqrt(Real(2) * m), h = p / Real(2) + m, g = q / (Real(2) * s);
    const Real disc0 = s * s - Real(4) * (h + g), disc1 = s * s - Real(4) * (h - g);
    const Real root0 = sqrt(-disc0) / Real(2), root1 = sqrt(-disc1) / Real(2);
    cplx<Real> f0{s / Real(2) + shift, disc0 < Real(0) ? root0 : Real(0)};
    cplx<Real> f1{-s / Real(2) + shift, disc1 < Real(0) ? root1 : Real(0)};
    // Biquadratic: w = y^2 solves w^2 + p w + r = 0; y = sqrt(w), the one with Im >= 0.
    cplx<Real> w[2];
    complex_quadratic_zeros(cplx<Real>{r, Real(0)}, cplx<Real>{p, Real(0)}, cplx<Real>{Real(1), Real(0)}, w);
    const cplx<Real> y0 = upper(complex_sqrt(w[0])), y1 = upper(complex_sqrt(w[1]));
    f0 = {biquadratic ? y0.x + shift : f0.x, biquadratic ? y0.y : f0.y};
    f1 = {biquadratic ? y1.x + shift : f1.x, biquadratic ? y1.y : f1.y};
    separate_near_pair(c, f0, f1);
    z0 = polish_lane(c, f0), z1 = polish_lane(c, f1);
    z0.y = abs(z0.y), z1.y = abs(z1.y);
    return ok;
}

// The factored speed of one planar curve with d3 != 0 (speed_error_bound.hpp's planar case: the
// zeros w0, w1 of F(u) = (d1x + i d1y) + (d2x + i d2y) u + (d3x + i d3y) u^2 in closed form, the
// residual e = F - F2 (u - w0)(u - w1) in R), as one SIMD lane; false where the scalar path
// must factor it instead.
template <class Real>
[[gnu::always_inline]] inline bool planar_lane(const Real (&x)[3], const Real (&y)[3], Real (&zre)[2], Real (&zim)[2], Real (&radius)[2],
                                               Real (&residual)[5], Real& scale) {
    using A = residual_arithmetic<Real>;
    using W = typename A::type;
    using std::abs;
    const cplx<Real> c0{x[0], y[0]}, c1{x[1], y[1]}, c2{x[2], y[2]};
    cplx<Real> w[2];
    complex_quadratic_zeros(c0, c1, c2, w);
    const cplx<Real> w0 = w[0], w1 = w[1];
    const Real m2 = modulus(c2);
    const std::array<cplx<Real>, 3> cc{c0, c1, c2};
    const std::array<Real, 3> cm{modulus(c0), modulus(c1), m2};
    radius[0] = smith_radius<Real, 2>(cc, cm, w, 0);
    radius[1] = smith_radius<Real, 2>(cc, cm, w, 1);
    // e0 = F0 - F2 w0 w1, e1 = F1 + F2 (w0 + w1), in R; |x| + |y| >= |z| as sizes.
    const W px = A::product(w0.x, w1.x) - A::product(w0.y, w1.y), py = A::product(w0.x, w1.y) + A::product(w0.y, w1.x);
    const W sx = A::of(w0.x) + A::of(w1.x), sy = A::of(w0.y) + A::of(w1.y);
    const W f2x = A::of(c2.x), f2y = A::of(c2.y);
    const W e0x = A::of(c0.x) - (f2x * px - f2y * py), e0y = A::of(c0.y) - (f2x * py + f2y * px);
    const W e1x = A::of(c1.x) + (f2x * sx - f2y * sy), e1y = A::of(c1.y) + (f2x * sy + f2y * sx);
    const Real size_f2 = abs(c2.x) + abs(c2.y), size_w0 = abs(w0.x) + abs(w0.y), size_w1 = abs(w1.x) + abs(w1.y);
    const Real rounding = Real(32 * A::epsilon);
    residual[0] = A::majorant(e0x) + A::majorant(e0y) + rounding * (abs(c0.x) + abs(c0.y) + size_f2 * size_w0 * size_w1);
    residual[1] = A::majorant(e1x) + A::majorant(e1y) + rounding * (abs(c1.x) + abs(c1.y) + size_f2 * (size_w0 + size_w1));
    residual[2] = residual[3] = residual[4] = Real(0);
    scale = m2;
    zre[0] = w0.x, zim[0] = abs(w0.y), zre[1] = w1.x, zim[1] = abs(w1.y);
    // x - x is 0 for a finite x and NaN otherwise: one comparison for all (a select of masks
    // would not vectorize).
    return (zre[0] - zre[0]) + (zim[0] - zim[0]) + (zre[1] - zre[1]) + (zim[1] - zim[1]) + (residual[0] - residual[0]) +
               (residual[1] - residual[1]) ==
           Real(0);
}

// The factored speed of one three-dimensional quartic curve (file comment), as one SIMD lane;
// false where the scalar path must factor it instead.
template <class Real>
[[gnu::always_inline]] inline bool quartic_lane(const Real (&d1)[3], const Real (&d2)[3], const Real (&d3)[3], Real (&zre)[2],
                                                Real (&zim)[2], Real (&radius)[2], Real (&residual)[5], Real& scale) {
    using A = residual_arithmetic<Real>;
    using W = typename A::type;
    using std::abs;
    using std::sqrt;
    W c[5];
    Real m[5] = {};
#pragma GCC unroll 8
    for (int j = 0; j < 5; ++j) c[j] = A::of(Real(0));
#pragma GCC unroll 8
    for (int i = 0; i < 3; ++i) {
        c[4] = c[4] + A::product(d3[i], d3[i]);
        c[3] = c[3] + A::twice(A::product(d3[i], d2[i]));
        c[2] = c[2] + A::product(d2[i], d2[i]) + A::twice(A::product(d3[i], d1[i]));
        c[1] = c[1] + A::twice(A::product(d2[i], d1[i]));
        c[0] = c[0] + A::product(d1[i], d1[i]);
        m[4] += d3[i] * d3[i];
        m[3] += Real(2) * abs(d3[i] * d2[i]);
        m[2] += d2[i] * d2[i] + Real(2) * abs(d3[i] * d1[i]);
        m[1] += Real(2) * abs(d2[i] * d1[i]);
        m[0] += d1[i] * d1[i];
    }
    quartic_zero_type<Real> cz[5];
#pragma GCC unroll 8
    for (int j = 0; j < 5; ++j) cz[j] = A::for_zeros(c[j]);
    cplx<quartic_zero_type<Real>> y0, y1;
    const bool ok = quartic_pair_lane(cz, y0, y1);
    const cplx<Real> z0{Real(y0.x), Real(y0.y)}, z1{Real(y1.x), Real(y1.y)};
    zre[0] = z0.x, zim[0] = z0.y, zre[1] = z1.x, zim[1] = z1.y;
    // The radii at the stored zeros, in quartic_zero_type<Real> (speed_error_bound.hpp).
    using Z = quartic_zero_type<Real>;
    const cplx<Z> all[4] = {{Z(z0.x), Z(z0.y)}, {Z(z0.x), -Z(z0.y)}, {Z(z1.x), Z(z1.y)}, {Z(z1.x), -Z(z1.y)}};
    const std::array<cplx<Z>, 5> cc{cplx<Z>{cz[0], Z(0)}, {cz[1], Z(0)}, {cz[2], Z(0)}, {cz[3], Z(0)}, {cz[4], Z(0)}};
    const std::array<Z, 5> cm{Z(m[0]), Z(m[1]), Z(m[2]), Z(m[3]), Z(m[4])};
    radius[0] = radius_in<Real>(smith_radius<Z, 4>(cc, cm, all, 0));
    radius[1] = radius_in<Real>(smith_radius<Z, 4>(cc, cm, all, 2));
    // (u - z)(u - conj z) = u^2 + a u + b, a = -2 x, b = |z|^2; their product q, in R.
    const W a1 = A::of(Real(-2) * z0.x), b1 = A::product(z0.x, z0.x) + A::product(z0.y, z0.y);
    const W a2 = A::of(Real(-2) * z1.x), b2 = A::product(z1.x, z1.x) + A::product(z1.y, z1.y);
    const W q[5] = {b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2, A::of(Real(1))};
    const Real A1 = abs(Real(2) * z0.x), B1 = A::nearest(b1), A2 = abs(Real(2) * z1.x), B2 = A::nearest(b2);
    const Real qm[5] = {B1 * B2, A1 * B2 + A2 * B1, B1 + B2 + A1 * A2, A1 + A2, Real(1)};
    const Real lead_size = A::nearest(c[4]), rounding = Real(32 * A::epsilon);
    Real nonfinite(0);  // x - x: 0 for a finite x, NaN otherwise (as in planar_lane)
#pragma GCC unroll 8
    for (int j = 0; j < 5; ++j) {
        residual[j] = A::majorant(c[j] - c[4] * q[j]) + rounding * (m[j] + lead_size * qm[j]);
        nonfinite = nonfinite + (residual[j] - residual[j]);
    }
    scale = sqrt(lead_size);
#pragma GCC unroll 8
    for (int k = 0; k < 2; ++k) nonfinite = nonfinite + (zre[k] - zre[k]) + (zim[k] - zim[k]);
    return ok & (nonfinite == Real(0));
}

}  // namespace detail

// The factored speeds of n curves: curve(i) (i < n) is an object with arrays d1, d2, d3 of Dim
// Reals and a speed_zeros<Real> member zeros, which is set (file comment).
template <class Real, int Dim, class Curve>
void find_speed_zeros_of(std::size_t n, Curve&& curve) {
    using W = std::conditional_t<std::is_floating_point_v<Real> && sizeof(Real) <= sizeof(double), long double, Real>;
    auto scalar = [&](std::size_t i) {
        auto& f = curve(i);
        f.zeros = detail::find_speed_zeros_in<Real, W, Dim>(f.d1, f.d2, f.d3);
    };
    if constexpr ((Dim != 2 && Dim != 3) || !(std::is_same_v<Real, double> || std::is_same_v<Real, float>)) {
        for (std::size_t i = 0; i < n; ++i) scalar(i);
    } else {
        constexpr int lanes = 8;
        using lane_int = std::conditional_t<sizeof(Real) == 8, std::int64_t, std::int32_t>;
        struct group {
            std::size_t member[lanes];
            int used = 0;
        };
        group quartics, planars;
        auto flush = [&](group& g, bool planar) {
            alignas(64) Real d[3][3][lanes] = {};  // d[derivative coefficient][coordinate][lane]; z = 0 in 2D
            for (int l = 0; l < lanes; ++l) {
                // Unused lanes repeat the first curve; their results are dropped.
                const auto& f = curve(g.member[l < g.used ? l : 0]);
                for (int i = 0; i < Dim; ++i) d[0][i][l] = f.d1[i], d[1][i][l] = f.d2[i], d[2][i][l] = f.d3[i];
            }
            alignas(64) Real re[2][lanes], im[2][lanes], radius[2][lanes], residual[5][lanes], scale[lanes];
            alignas(64) lane_int ok[lanes];
            // One loop per kind, lane by lane.  (No omp simd: it would make the double words'
            // temporaries lane arrays in memory before inlining; GCC's loop vectorizer takes the
            // loops as they are.)
            auto run = [&](auto&& lane) __attribute__((always_inline)) {
                const int count = g.used == 1 ? 1 : lanes;
                for (int l = 0; l < count; ++l) {
                    Real zre[2], zim[2], rad[2], res[5], sc;
                    ok[l] = lane(l, zre, zim, rad, res, sc);
#pragma GCC unroll 8
                    for (int k = 0; k < 2; ++k) re[k][l] = zre[k], im[k][l] = zim[k], radius[k][l] = rad[k];
#pragma GCC unroll 8
                    for (int j = 0; j < 5; ++j) residual[j][l] = res[j];
                    scale[l] = sc;
                }
            };
            if (planar)
                run([&](int l, auto& zre, auto& zim, auto& rad, auto& res, auto& sc) __attribute__((always_inline)) {
                    const Real x[3] = {d[0][0][l], d[1][0][l], d[2][0][l]}, y[3] = {d[0][1][l], d[1][1][l], d[2][1][l]};
                    return detail::planar_lane(x, y, zre, zim, rad, res, sc);
                });
            else
                run([&](int l, auto& zre, auto& zim, auto& rad, auto& res, auto& sc) __attribute__((always_inline)) {
                    const Real e1[3] = {d[0][0][l], d[0][1][l], d[0][2][l]}, e2[3] = {d[1][0][l], d[1][1][l], d[1][2][l]},
                               e3[3] = {d[2][0][l], d[2][1][l], d[2][2][l]};
                    return detail::quartic_lane(e1, e2, e3, zre, zim, rad, res, sc);
                });
            for (int l = 0; l < g.used; ++l) {
                // A quartic's pair whose disk reaches past an eighth of its height (a near-stop
                // in space: refine_near_stops) is factored again by the scalar path.
                const bool near_stop = !planar && !((Real(8) * radius[0][l] <= im[0][l]) & (Real(8) * radius[1][l] <= im[1][l]));
                if (!ok[l] || near_stop) {
                    scalar(g.member[l]);
                    continue;
                }
                auto& z = curve(g.member[l]).zeros;
                z = speed_zeros<Real>{};
                z.count = 2, z.squared = !planar, z.scale = scale[l];
                for (int k = 0; k < 2; ++k) z.re[k] = re[k][l], z.im[k] = im[k][l], z.radius[k] = radius[k][l];
                for (int j = 0; j < 5; ++j) z.residual[j] = residual[j][l];
            }
            g.used = 0;
        };
        for (std::size_t i = 0; i < n; ++i) {
            const auto& f = curve(i);
            bool planar = true, quadratic = true;
            for (int k = 0; k < Dim; ++k) quadratic = quadratic && f.d3[k] == Real(0);
            for (int k = 2; k < Dim; ++k) planar = planar && f.d1[k] == Real(0) && f.d2[k] == Real(0) && f.d3[k] == Real(0);
            if (quadratic) {  // d3 = 0: the scalar path's closed forms
                scalar(i);
                continue;
            }
            group& g = planar ? planars : quartics;
            g.member[g.used++] = i;
            if (g.used == lanes) flush(g, planar);
        }
        if (quartics.used > 0) flush(quartics, false);
        if (planars.used > 0) flush(planars, true);
    }
}

// The factored speed of the cubic with derivative coefficients d1, d2, d3
// (speed_error_bound.hpp's file comment), as find_speed_zeros_of factors it.
template <class Real, int Dim>
speed_zeros<Real> find_speed_zeros(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim]) {
    struct one {
        const Real (&d1)[Dim];
        const Real (&d2)[Dim];
        const Real (&d3)[Dim];
        speed_zeros<Real> zeros;
    } curve{d1, d2, d3, {}};
    find_speed_zeros_of<Real, Dim>(1, [&](std::size_t) -> one& { return curve; });
    return curve.zeros;
}

}  // namespace arcbench
