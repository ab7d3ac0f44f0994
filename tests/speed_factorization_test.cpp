// The factorization across curves (speed_factorization.hpp): the same bits as one curve at a time
// in any company, residual majorants that bound the exact residuals, the near pair certified
// where a second pair lies far out and at near-stops in space, and the resolvent's starting
// polynomial within its stated error.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <complex>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "arcbench/curve_sets.hpp"
#include "arcbench/reference.hpp"
#include "arcbench/speed_factorization.hpp"
#include "test_support.hpp"

using namespace arcbench;
using arcbench::test::stops_in_tilted_planes;

namespace {

template <class Real>
struct speed_curve {
    Real d1[3], d2[3], d3[3];
    speed_zeros<Real> zeros;
};

// Random 3D cubics, planar ones, ones with d3 = 0 (P quadratic), straight lines (double zeros),
// curves with a stop in a tilted plane and the hard set (cusps, hairpins, Pythagorean-hodograph
// curves, extreme scales), shuffled.
template <class Real>
std::vector<speed_curve<Real>> mixed_curves() {
    std::vector<cubic<double, 3>> cs = random_beziers(31, 200);
    for (const auto& c : stops_in_tilted_planes(36, 40)) cs.push_back(c.tilted);
    for (auto c : random_beziers(32, 60)) {
        for (auto& p : c.p) p[2] = 0;
        cs.push_back(c);
    }
    for (auto c : random_beziers(33, 30)) {
        c.p[3] = {0, 0, 0};
        cs.push_back(c);
    }
    for (const auto& c : random_beziers(34, 20)) {
        cubic<double, 3> line;
        line.p[1] = c.p[1];
        line.p[2] = c.p[1] * 0.25;
        line.p[3] = c.p[1] * -0.5;
        cs.push_back(line);
    }
    for (const auto& h : hard_curves()) cs.push_back(h.curve.segments[0]);
    std::mt19937_64 rng(35);
    std::shuffle(cs.begin(), cs.end(), rng);
    std::vector<speed_curve<Real>> out(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i)
        for (int k = 0; k < 3; ++k)
            out[i].d1[k] = Real(cs[i].p[1][k]), out[i].d2[k] = Real(2 * cs[i].p[2][k]), out[i].d3[k] = Real(3 * cs[i].p[3][k]);
    return out;
}

template <class Real>
bool same_bits(const speed_zeros<Real>& a, const speed_zeros<Real>& b) {
    auto eq = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    return a.count == b.count && a.squared == b.squared && eq(a.scale, b.scale) && eq(a.re, b.re) && eq(a.im, b.im) && eq(a.residual, b.residual) &&
           eq(a.radius, b.radius);
}

template <class Real>
void check_same_bits() {
    auto curves = mixed_curves<Real>();
    // All at once, then in groups of 3 from an offset (every lane position and company changes).
    find_speed_zeros_of<Real, 3>(curves.size(), [&](std::size_t i) -> speed_curve<Real>& { return curves[i]; });
    auto again = curves;
    for (std::size_t begin = 0; begin < again.size(); begin += 3) {
        const std::size_t count = std::min<std::size_t>(3, again.size() - begin);
        find_speed_zeros_of<Real, 3>(count, [&](std::size_t i) -> speed_curve<Real>& { return again[begin + i]; });
    }
    int quartics = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& c = curves[i];
        const speed_zeros<Real> one = find_speed_zeros<Real, 3>(c.d1, c.d2, c.d3);
        EXPECT_TRUE(same_bits(one, c.zeros)) << "curve " << i;
        EXPECT_TRUE(same_bits(one, again[i].zeros)) << "curve " << i;
        quartics += c.zeros.count == 2 && c.zeros.squared;
    }
    EXPECT_GE(quartics, 200);
    // The lanes are the path of the generic curve: every random 3D one takes it (none is sent to
    // the scalar path).
    for (const auto& c : random_beziers(31, 200)) {
        Real d1[3], d2[3], d3[3], re[2], im[2], radius[2], residual[5], scale;
        for (int k = 0; k < 3; ++k) d1[k] = Real(c.p[1][k]), d2[k] = Real(2 * c.p[2][k]), d3[k] = Real(3 * c.p[3][k]);
        EXPECT_TRUE(detail::quartic_lane(d1, d2, d3, re, im, radius, residual, scale));
    }
}

}  // namespace

TEST(speed_factorization_test, lanes_give_each_curve_the_bits_it_gets_alone) {
    check_same_bits<double>();
    check_same_bits<float>();
}

// The residual majorant R(r) = sum_j residual[j] r^j of c's factored speed, in 50 digits.
template <class Real>
reference_real residual_majorant(const speed_curve<Real>& c, const reference_real& r) {
    reference_real bound = 0;
    for (int j = 4; j >= 0; --j) bound = bound * r + reference_real(c.zeros.residual[std::size_t(j)]);
    return bound;
}

// The planar form of a curve in a tilted plane (factor_in_plane): at 201 points of [-0.5, 1.5]
// and at each zero's real part, |f(u) - f0(u)| <= R(|u|) with f = |Q'(u)| and f0 = scale prod
// |u - z_k| in 50 digits (R alone: its majorant includes the scale's own rounding), and, where
// `rounding`, R(1) is rounding, at most 64 eps of the sizes of Q''s coefficients (the part out of
// the plane may be 16 eps of them, and each other term a few).
template <class Real>
void check_residual_in_plane(const speed_curve<Real>& c, const std::string& what, bool rounding = true) {
    using R = reference_real;
    const auto& z = c.zeros;
    std::vector<R> us;
    for (int i = 0; i <= 200; ++i) us.push_back(R(-0.5) + R(i) / 100);
    for (int k = 0; k < z.count; ++k) us.push_back(R(z.re[std::size_t(k)]));
    for (const R& u : us) {
        R q = 0;
        for (int i = 0; i < 3; ++i) {
            const R x = R(c.d1[i]) + u * (R(c.d2[i]) + u * R(c.d3[i]));
            q += x * x;
        }
        R f0 = R(z.scale);
        for (int k = 0; k < z.count; ++k) {
            const R x = u - R(z.re[std::size_t(k)]), y = R(z.im[std::size_t(k)]);
            f0 *= sqrt(x * x + y * y);
        }
        const R bound = residual_majorant(c, abs(u));
        EXPECT_TRUE(abs(sqrt(q) - f0) <= bound) << what << " at u = " << double(u) << ": " << double(abs(sqrt(q) - f0)) << " above "
                                                << double(bound);
    }
    double sizes = 0, at_one = 0;
    for (int i = 0; i < 3; ++i) sizes += std::fabs(double(c.d1[i])) + std::fabs(double(c.d2[i])) + std::fabs(double(c.d3[i]));
    for (double r : z.residual) at_one += double(r);
    if (rounding) {
        EXPECT_LE(at_one, 64 * double(std::numeric_limits<Real>::epsilon()) * sizes) << what;
    }
}

// Every residual coefficient bounds the exact one (planar curves: those of the complex quadratic),
// c_j - lead q_j in 50 digits (P's coefficients
// from the curve's own, the product q from the stored zeros), and is not loose: a median of at
// most 1 eps of the sizes of its terms and a 99th percentile of at most 8 (what the zeros' own
// rounding leaves is a few eps of them; more where two zeros nearly coincide and are found less
// accurately).  The scale is sqrt(lead) within the 2 eps the bound allows for it.  Curves in a
// tilted plane, whose planar form's F is not the curve's own, are checked point by point
// (check_residual_in_plane).
template <class Real>
void check_residuals() {
    using R = reference_real;
    auto curves = mixed_curves<Real>();
    find_speed_zeros_of<Real, 3>(curves.size(), [&](std::size_t i) -> speed_curve<Real>& { return curves[i]; });
    const double eps = double(std::numeric_limits<Real>::epsilon());
    double worst = 0;
    int checked = 0, planar = 0, in_plane = 0;
    std::vector<double> ratios;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& c = curves[i];
        const auto& z = c.zeros;
        if (z.count != 2) continue;
        if (!z.squared && (c.d1[2] != Real(0) || c.d2[2] != Real(0) || c.d3[2] != Real(0))) {
            check_residual_in_plane(c, "curve " + std::to_string(i));
            const R lead = sqrt(R(c.d3[0]) * R(c.d3[0]) + R(c.d3[1]) * R(c.d3[1]) + R(c.d3[2]) * R(c.d3[2]));
            EXPECT_TRUE(abs(R(z.scale) - lead) <= 2 * eps * lead) << "curve in a plane " << i;
            ++in_plane;
            continue;
        }
        if (!z.squared) {
            // Planar: e0 = F0 - F2 w0 w1, e1 = F1 + F2 (w0 + w1), F's coefficients the curve's
            // own (w_k = re_k + i im_k or its conjugate: the stored im is |Im w_k|, so each
            // sign pair is tried and the best taken, as one of them is the computed zero).
            using Z = std::complex<R>;
            const Z f0(c.d1[0], c.d1[1]), f1(c.d2[0], c.d2[1]), f2(c.d3[0], c.d3[1]);
            R best0 = -1, best1 = -1;
            for (double s0 : {1.0, -1.0})
                for (double s1 : {1.0, -1.0}) {
                    const Z w0(R(z.re[0]), R(s0 * z.im[0])), w1(R(z.re[1]), R(s1 * z.im[1]));
                    const R e0 = abs(f0 - f2 * w0 * w1), e1 = abs(f1 + f2 * (w0 + w1));
                    if (best0 < 0 || e0 + e1 < best0 + best1) best0 = e0, best1 = e1;
                }
            // (EXPECT_TRUE, not EXPECT_LE: GCC 12 warns falsely in Boost's printing of R.)
            EXPECT_TRUE(best0 <= R(z.residual[0])) << "planar curve " << i << ": " << double(best0);
            EXPECT_TRUE(best1 <= R(z.residual[1])) << "planar curve " << i << ": " << double(best1);
            const R lead = sqrt(R(c.d3[0]) * R(c.d3[0]) + R(c.d3[1]) * R(c.d3[1]));
            EXPECT_TRUE(abs(R(z.scale) - lead) <= 2 * eps * lead) << "planar curve " << i;
            ++planar;
            continue;
        }
        R p[5] = {0, 0, 0, 0, 0}, size[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            const R e1 = c.d1[k], e2 = c.d2[k], e3 = c.d3[k];
            p[4] += e3 * e3, p[3] += 2 * e3 * e2, p[2] += e2 * e2 + 2 * e3 * e1, p[1] += 2 * e2 * e1, p[0] += e1 * e1;
            size[4] += e3 * e3, size[3] += abs(2 * e3 * e2), size[2] += e2 * e2 + abs(2 * e3 * e1), size[1] += abs(2 * e2 * e1),
                size[0] += e1 * e1;
        }
        const R a1 = -2 * R(z.re[0]), b1 = R(z.re[0]) * R(z.re[0]) + R(z.im[0]) * R(z.im[0]);
        const R a2 = -2 * R(z.re[1]), b2 = R(z.re[1]) * R(z.re[1]) + R(z.im[1]) * R(z.im[1]);
        const R q[5] = {b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2, 1};
        const R qm[5] = {b1 * b2, abs(a1) * b2 + abs(a2) * b1, b1 + b2 + abs(a1 * a2), abs(a1) + abs(a2), 1};
        for (int j = 0; j < 5; ++j) {
            const R e = abs(p[j] - p[4] * q[j]);
            EXPECT_TRUE(e <= R(z.residual[j])) << "curve " << i << " coefficient " << j << ": " << double(e);
            const double ratio = double(z.residual[j]) / (eps * double(size[j] + p[4] * qm[j]));
            ratios.push_back(ratio);
            worst = std::max(worst, ratio);
        }
        const R lead = sqrt(p[4]);
        EXPECT_TRUE(abs(R(z.scale) - lead) <= 2 * eps * lead) << "curve " << i;
        ++checked;
    }
    EXPECT_GE(checked, 200);
    EXPECT_GE(planar, 60);
    EXPECT_GE(in_plane, 60);  // the lines, the stops in tilted planes, and the hard set's
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2], p99 = ratios[ratios.size() * 99 / 100];
    std::printf("%s: %d quartics, residual coefficients in eps of their terms' sizes: median %.2f, 99th percentile %.2f, worst %.2f\n",
                sizeof(Real) == 8 ? "double" : "float", checked, median, p99, worst);
    EXPECT_LE(median, 1.0);
    EXPECT_LE(p99, 8.0);
}

// The coefficients of the exact |Q'|^2 of c's coefficients, in 50 digits.
template <class Real>
std::array<reference_real, 5> exact_speed_square(const speed_curve<Real>& c) {
    using R = reference_real;
    std::array<R, 5> p{0, 0, 0, 0, 0};
    for (int i = 0; i < 3; ++i) {
        const R e1 = c.d1[i], e2 = c.d2[i], e3 = c.d3[i];
        p[4] += e3 * e3, p[3] += 2 * e3 * e2, p[2] += e2 * e2 + 2 * e3 * e1, p[1] += 2 * e2 * e1, p[0] += e1 * e1;
    }
    return p;
}

// The polynomial p and its derivative at w (Horner).
std::array<std::complex<reference_real>, 2> value_and_slope(const std::array<reference_real, 5>& p, const std::complex<reference_real>& w) {
    using Z = std::complex<reference_real>;
    Z v(p[4]), dv(0);
    for (int j = 3; j >= 0; --j) dv = dv * w + v, v = v * w + Z(p[std::size_t(j)]);
    return {v, dv};
}

// The stored zero k (re, im) as a 50-digit complex number.
template <class Real>
std::complex<reference_real> stored_zero(const speed_curve<Real>& c, int k) {
    return {reference_real(c.zeros.re[std::size_t(k)]), reference_real(c.zeros.im[std::size_t(k)])};
}

// The zero of the exact |Q'|^2, in 50 digits, that Newton's method reaches from the stored zero
// k in `steps` steps.
template <class Real>
std::complex<reference_real> exact_zero_from(const speed_curve<Real>& c, int k, int steps) {
    const auto p = exact_speed_square(c);
    std::complex<reference_real> w = stored_zero(c, k);
    for (int it = 0; it < steps; ++it) {
        const auto [v, dv] = value_and_slope(p, w);
        w -= v / dv;
    }
    return w;
}

// A second pair of zeros far out leaves the near pair certified.  A curve in space that is nearly
// quadratic has a tiny leading coefficient of |Q'|^2 and a second pair of zeros far beyond the
// first: a quadratic Bezier raised to a cubic in a tilted plane, with the cubic term left at the
// raise's rounding (about 1e-16 of the rest) or set to 1e-14 to 1e-4 of it, and hairpins in a
// tilted plane with gaps 1e-3 and 1e-5.  In double and float, the near zero's certified disk holds
// the zero that Newton's method on the exact |Q'|^2, in 50 digits, reaches from it, and is small:
// for the raised quadratic (its zeros about 0.25 from the axis), a radius under 1e-12 in double
// and 1e-6 in float (a few hundred eps of the zeros' size: what the evaluation's rounding term
// leaves, over |P'| at a simple zero); for the hairpins, under a quarter of the zero's distance
// from the axis, so that the variation bound applies.  And the raised quadratic's residual on
// [0, 1] is under 1e-12 (float: 1e-5) of P (squared form) or of the speed (planar form) there:
// the planar form in the plane of its Q', which factor_in_plane declines for it, has a residual
// of 0.21 to 0.86 of the speed on these curves (this test with that check removed), its tiny
// F2's gap from sqrt of P's lead coefficient times the far zero.
template <class Real>
void check_far_pairs() {
    using R = reference_real;
    using Z = std::complex<R>;
    const vec<double, 3> q0{0.1, -0.3, 0.7}, q1{0.9, 0.4, -0.2}, q2{-0.5, 0.8, 0.3};
    const cubic<double, 3> raised = test::raised_quadratic(q0, q1, q2);
    std::vector<std::pair<cubic<double, 3>, bool>> cases;  // (curve, a hairpin)
    for (double e : {0.0, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
        cubic<double, 3> c = raised;
        c.p[3] = c.p[3] + e * vec<double, 3>{0.3, -0.5, 0.8};
        cases.push_back({c, false});
    }
    for (double gap : {1e-3, 1e-5}) {
        const double cs = std::cos(0.3), sn = std::sin(0.3);
        cases.push_back({bezier({0, 0, 0}, {1, 0, 0}, {1, gap * cs, gap * sn}, {0, gap * cs, gap * sn}), true});
    }
    for (const auto& [curve, hairpin] : cases) {
        speed_curve<Real> c;
        for (int k = 0; k < 3; ++k)
            c.d1[k] = Real(curve.p[1][k]), c.d2[k] = Real(2 * Real(curve.p[2][k])), c.d3[k] = Real(3 * Real(curve.p[3][k]));
        c.zeros = find_speed_zeros<Real, 3>(c.d1, c.d2, c.d3);
        const auto& z = c.zeros;
        ASSERT_EQ(z.count, 2);
        const int near = std::abs(z.re[0]) + z.im[0] <= std::abs(z.re[1]) + z.im[1] ? 0 : 1;
        const Z start = stored_zero(c, near);
        const double radius = double(z.radius[near]), distance = double(abs(exact_zero_from(c, near, 60) - start));
        EXPECT_LE(distance, radius) << (hairpin ? "hairpin" : "raised quadratic") << " " << curve.p[3][0];
        if (!hairpin)  // (a hairpin's speed at the turn is about the gap)
            for (double u : {0.0, 0.5, 1.0}) {
                const R P = value_and_slope(exact_speed_square(c), Z(u))[0].real();
                EXPECT_LT(double(residual_majorant(c, R(u)) / (z.squared ? P : sqrt(P))), sizeof(Real) == 8 ? 1e-12 : 1e-5)
                    << "raised quadratic " << curve.p[3][0] << " at " << u;
            }
        if (hairpin) {
            EXPECT_LT(radius, double(z.im[near]) / 4) << "hairpin " << curve.p[3][1];
        } else {
            EXPECT_LT(radius, sizeof(Real) == 8 ? 1e-12 : 1e-6) << "raised quadratic " << curve.p[3][0];
        }
    }
}

TEST(speed_factorization_test, a_far_pair_leaves_the_near_pair_certified) {
    check_far_pairs<double>();
    check_far_pairs<float>();
}

// A near-stop of a curve in space is certified.  Near-cusps, Q'(u) = (u - t0)(alpha + beta u) +
// e gamma, and lines that nearly stop twice and turn back, Q'(u) = alpha (u - t0)(u - t1) +
// e gamma, with alpha, beta, gamma random in [-1, 1]^3 and e = 1e-2 to 1e-12: |Q'|^2 has a
// conjugate pair about e from the real axis at t0 (and at t1), nearly a double zero, which a
// solve of its rounded coefficients resolves only to about the square root of eps.  In double
// (and in float to e = 1e-4), each such pair's certified disk holds the zero that Newton's method
// on the exact |Q'|^2, in 50 digits, reaches from it, and its radius is at most an eighth of the
// pair's distance from the axis (so that the variation bound applies: the planner's ellipses pass between the disk and
// the axis).  With the pairs and their radii from the quartic's rounded coefficients alone
// (no zero_near_stop, no radius from the components), it fails in double from e = 1e-6 on the
// lines that stop twice and from 1e-8 on the near-cusps.
template <class Real>
void check_near_stops() {
    using R = reference_real;
    using Z = std::complex<R>;
    std::mt19937_64 rng(41);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto point = [&] { return vec<double, 3>{U(-1, 1), U(-1, 1), U(-1, 1)}; };
    int checked = 0;
    for (int e = 2; e <= 12; e += 2)
        for (int k = 0; k < 8; ++k) {
            const double gap = std::pow(10.0, -e), t0 = U(0.05, 0.45), t1 = U(0.55, 0.95);
            const vec<double, 3> al = point(), be = point(), ga = point();
            // (in float only to 1e-4: a zero stored in float is off by up to 3e-8 of its size, and
            // its radius covers that, so that pairs much nearer the axis cannot be told from it)
            if (sizeof(Real) < 8 && e > 4) continue;
            const bool twice = k % 2 == 1;
            vec<double, 3> d1, d2, d3;
            for (int i = 0; i < 3; ++i) {
                if (twice) d1[i] = t0 * t1 * al[i] + gap * ga[i], d2[i] = -(t0 + t1) * al[i], d3[i] = al[i];
                else d1[i] = -t0 * al[i] + gap * ga[i], d2[i] = al[i] - t0 * be[i], d3[i] = be[i];
            }
            speed_curve<Real> c;
            for (int i = 0; i < 3; ++i) c.d1[i] = Real(d1[i]), c.d2[i] = Real(d2[i]), c.d3[i] = Real(d3[i]);
            c.zeros = find_speed_zeros<Real, 3>(c.d1, c.d2, c.d3);
            const auto& z = c.zeros;
            ASSERT_EQ(z.count, 2);
            for (double stop : twice ? std::vector<double>{t0, t1} : std::vector<double>{t0}) {
                const int near = std::abs(z.re[0] - stop) <= std::abs(z.re[1] - stop) ? 0 : 1;
                const Z start = stored_zero(c, near);
                const double radius = double(z.radius[near]), distance = double(abs(exact_zero_from(c, near, 80) - start));
                const std::string what = std::string(twice ? "stops twice" : "near-cusp") + (sizeof(Real) == 8 ? " double" : " float");
                EXPECT_LE(distance, radius) << what << " e " << gap << " at " << stop;
                EXPECT_LE(8 * radius, double(z.im[near])) << what << " e " << gap << " at " << stop << ": radius " << radius;
                ++checked;
            }
        }
    EXPECT_EQ(checked, sizeof(Real) == 8 ? 72 : 24);
}

TEST(speed_factorization_test, near_stops_in_space_are_certified) {
    check_near_stops<double>();
    check_near_stops<float>();
}

// A near-double stop of a curve in space is certified.  Q'(u) = alpha (u - t0)^2 + f beta (u - t0)
// + e gamma, alpha, beta, gamma random in [-1, 1]^3, e = 1e-3 to 1e-11 and f = 0 or sqrt(e) (a
// line whose control points zigzag, bent): all four zeros of |Q'|^2 lie within about sqrt(e) of
// t0, which a solve of P's rounded coefficients about 0 resolves only to about eps^(1/4) of their
// sizes (1e-4), so that no disk could be certified there; about their mean
// (recentred_pair_zeros) the zeros come to about eps / sqrt(e).  In double (and in float to e =
// 1e-5: the float curve's own coefficients are the ones factored), both pairs' disks hold the
// zeros that Newton's method on the exact |Q'|^2, in 50 digits, reaches from them, each radius at
// most an eighth of its pair's distance from the axis.  Without the recentred solve, 1, 7 and 8 of
// the 8 curves at e = 1e-7, 1e-9 and 1e-11 fail in double (this test against the headers without
// it).
template <class Real>
void check_near_double_stops() {
    std::mt19937_64 rng(43);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto point = [&] { return vec<double, 3>{U(-1, 1), U(-1, 1), U(-1, 1)}; };
    int checked = 0;
    for (int e = 3; e <= 11; e += 2)
        for (int k = 0; k < 8; ++k) {
            const double gap = std::pow(10.0, -e), f = k % 2 == 0 ? 0.0 : std::sqrt(gap), t0 = U(0.05, 0.95);
            const vec<double, 3> al = point(), be = point(), ga = point();
            if (sizeof(Real) < 8 && e > 5) continue;
            speed_curve<Real> c;
            for (int i = 0; i < 3; ++i) {
                c.d1[i] = Real(t0 * t0 * al[i] - f * t0 * be[i] + gap * ga[i]);
                c.d2[i] = Real(-2 * t0 * al[i] + f * be[i]);
                c.d3[i] = Real(al[i]);
            }
            c.zeros = find_speed_zeros<Real, 3>(c.d1, c.d2, c.d3);
            const auto& z = c.zeros;
            ASSERT_EQ(z.count, 2);
            char what[64];
            std::snprintf(what, sizeof what, "%s e %g f %g curve %d", sizeof(Real) == 8 ? "double" : "float", gap, f, k);
            for (int pair = 0; pair < 2; ++pair) {
                const double radius = double(z.radius[std::size_t(pair)]);
                const double distance = double(abs(exact_zero_from(c, pair, 80) - stored_zero(c, pair)));
                EXPECT_LE(distance, radius) << what << " pair " << pair;
                EXPECT_LE(8 * radius, double(z.im[std::size_t(pair)])) << what << " pair " << pair << ": radius " << radius;
                ++checked;
            }
        }
    EXPECT_EQ(checked, sizeof(Real) == 8 ? 80 : 32);
}

TEST(speed_factorization_test, near_double_stops_in_space_are_certified) {
    check_near_double_stops<double>();
    check_near_double_stops<float>();
}

// A curve with a stop in a tilted plane (stops_in_tilted_planes: |Q'|^2 has a double zero, or a
// pair nearer the real axis than eps where the rotation rounds) takes the planar form in its
// plane, in double and float: its residual bounds |f - f0| point by point and is rounding
// (check_residual_in_plane), and each pair's disk, where it is finite, holds the zero (or its
// conjugate) that Newton's method on the exact |Q'|^2, in 50 digits, reaches from it.  So do the
// same curves with Q'(0) moved out of the plane by 4 eps of the sizes of Q''s coefficients
// (within what factor_in_plane takes as in the plane, and at a stop most of |f - f0|) where they
// take the planar form (in double at least half of them; in float, whose quartics the lanes
// solve in double, at least 4 of 48; the others' near-stops the squared form certifies), except
// that their residual need not be rounding: a zero refined from Q''s components (the near-stop
// of the curve in space, not the projection's stop) widens F's residual by |F2| times its
// distance from F's zero.
template <class Real>
void check_stops_in_tilted_planes() {
    using R = reference_real;
    using Z = std::complex<R>;
    int in_plane[2] = {}, finite = 0, count = 0, exact = 0;
    for (const auto& pair : stops_in_tilted_planes(37, 48)) {
        for (double moved : {0.0, 4.0}) {
            const cubic<double, 3>& cd = pair.tilted;
            speed_curve<Real> c;
            double sizes = 0;
            for (int i = 0; i < 3; ++i) sizes += std::fabs(cd.p[1][i]) + std::fabs(2 * cd.p[2][i]) + std::fabs(3 * cd.p[3][i]);
            const double out = moved * double(std::numeric_limits<Real>::epsilon()) * sizes;
            for (int i = 0; i < 3; ++i)
                c.d1[i] = Real(cd.p[1][i] + out * pair.normal[i]), c.d2[i] = Real(2 * cd.p[2][i]), c.d3[i] = Real(3 * cd.p[3][i]);
            c.zeros = find_speed_zeros<Real, 3>(c.d1, c.d2, c.d3);
            const auto& z = c.zeros;
            const std::string what = std::string(sizeof(Real) == 8 ? "double" : "float") + " curve " + std::to_string(count++);
            if (moved == 0) {
                EXPECT_FALSE(z.squared) << what;
            }
            if (z.squared) continue;
            ++in_plane[moved > 0];
            check_residual_in_plane(c, what, moved == 0);
            for (int k = 0; k < z.count; ++k) {
                if (!(z.radius[std::size_t(k)] < std::numeric_limits<Real>::infinity())) continue;
                if (z.radius[std::size_t(k)] == 0) {
                    // An exact double zero (a stop at u = 0 itself): |Q'|^2 and its derivative
                    // vanish there, in 50 digits.
                    const auto at = value_and_slope(exact_speed_square(c), stored_zero(c, k));
                    EXPECT_TRUE(at[0] == Z(0) && at[1] == Z(0)) << what << " zero " << k;
                    ++exact, ++finite;
                    continue;
                }
                const Z zero = exact_zero_from(c, k, 200), w = stored_zero(c, k);
                const double distance = std::min(double(abs(zero - w)), double(abs(zero - std::conj(w))));
                EXPECT_LE(distance, double(z.radius[std::size_t(k)])) << what << " zero " << k;
                ++finite;
            }
        }
    }
    EXPECT_EQ(in_plane[0], 48);
    EXPECT_GE(in_plane[1], sizeof(Real) == 8 ? 24 : 4);
    EXPECT_EQ(exact, 12);  // the Beziers with P1 = P0, as drawn
    std::printf("%s: %d moved curves in the plane, %d of %d disks finite\n", sizeof(Real) == 8 ? "double" : "float", in_plane[1], finite,
                2 * (in_plane[0] + in_plane[1]));
}

TEST(speed_factorization_test, stops_in_tilted_planes_take_the_planar_form) {
    check_stops_in_tilted_planes<double>();
    check_stops_in_tilted_planes<float>();
}

TEST(speed_factorization_test, residual_majorants_bound_the_exact_residuals) {
    check_residuals<double>();
    check_residuals<float>();
}

// resolvent_cosine(x) against cos(acos(x) / 3) in long double, on 200001 points of [-1, 1] and
// at the ends: within the 1.7e-7 its comment states.
TEST(speed_factorization_test, resolvent_start_is_within_its_stated_error) {
    double worst = 0;
    for (int i = 0; i <= 200000; ++i) {
        const double x = -1.0 + i * 1e-5;
        const long double exact = std::cos(std::acos((long double)x) / 3.0L);
        worst = std::max(worst, double(std::fabs((long double)detail::resolvent_cosine(x) - exact)));
    }
    std::printf("resolvent_cosine: worst error %.3g\n", worst);
    EXPECT_LE(worst, 1.7e-7);
}
