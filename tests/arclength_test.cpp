// arclength_test: every arclength method against the 50-digit reference (reference.hpp), on the
// hard set and on smooth curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/kochanek_bartels.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

double reference(const cubic<double, 3>& c) { return static_cast<double>(reference_arclength(c).value); }

arclength_options<double> with(arclength_method m, int n = 64, double rel = 1e-12, double abs = 0) {
    arclength_options<double> o;
    o.method = m;
    o.n = n;
    o.tol = {rel, abs};
    return o;
}

// Least-squares slope of log(error) against log(n): the measured convergence order is -slope.
double measured_order(const cubic<double, 3>& c, arclength_method m, std::initializer_list<int> ns) {
    const reference_real ref = reference_arclength(c).value;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, k = 0;
    for (int n : ns) {
        const double err = std::fabs(double(reference_real(segment_arclength(c, with(m, n)).value) - ref));
        const double x = std::log(double(n)), y = std::log(err);
        sx += x, sy += y, sxx += x * x, sxy += x * y, k += 1;
    }
    return -(k * sxy - sx * sy) / (k * sxx - sx * sx);
}
}  // namespace

// Adaptive Gauss meets its relative tolerance against the reference on every hard curve, for
// tolerances from 1e-6 down to 1e-14, and its error estimate bounds the true error: the count of
// exceptions is kept at zero.  Down to 1e-12 every curve converges; at 1e-14 the proven rounding
// bound (speed_error_bound.hpp) exceeds the tolerance on curves whose power-basis terms are
// much larger than their length, and the status says roundoff_limited there.
TEST(arclength_test, gauss_meets_tolerance_on_hard_curves) {
    int exceptions = 0, checked = 0;
    for (const auto& h : test::hard_curves()) {
        const auto& c = h.curve.segments[0];
        const reference_real ref = reference_arclength(c).value;
        for (double tol : {1e-6, 1e-9, 1e-12, 1e-14}) {
            const auto r = segment_arclength(c, with(arclength_method::gauss, 0, tol));
            const double err = std::fabs(double(reference_real(r.value) - ref));
            const double L = double(ref);
            EXPECT_LE(err, tol * L) << h.name << " tol " << tol << " length " << r.value << " status " << to_string(r.status);
            if (tol >= 1e-12)
                EXPECT_EQ(r.status, quadrature_status::converged) << h.name << " tol " << tol;
            else
                EXPECT_NE(r.status, quadrature_status::max_depth) << h.name << " tol " << tol;
            EXPECT_TRUE(std::isfinite(r.value));
            ++checked;
            if (err > r.error_estimate) {
                ++exceptions;
                ADD_FAILURE() << h.name << " tol " << tol << ": error " << err << " above estimate " << r.error_estimate;
            }
        }
    }
    std::printf("gauss: %d of %d error estimates below the true error\n", exceptions, checked);
    EXPECT_EQ(exceptions, 0);
}

// Below what double resolves (1e-17 relative), the method stops at its roundoff floor, says so,
// and is still accurate to a few ulps: no recursion to the maximum depth.
TEST(arclength_test, gauss_stops_at_the_roundoff_floor) {
    const auto c = test::smooth_curve();
    const auto r = segment_arclength(c, with(arclength_method::gauss, 0, 1e-17));
    EXPECT_EQ(r.status, quadrature_status::roundoff_limited);
    EXPECT_LT(r.evaluations, 15u * 64);
    const double ref = reference(c);
    EXPECT_LE(std::fabs(r.value - ref), 8 * eps * ref);
    EXPECT_GE(r.error_estimate, std::fabs(r.value - ref));
}

// A curve along a line that turns back twice (x' = 30 u^2 - 30 u + 6, zeros at irrational u): the
// splits at the speed minima land within an ulp of the zeros, so each zero may sit an ulp inside
// a panel.  Such a kink costs an ulp of the bound (the projected factor's distance to the end),
// not a bisection down to the ulp: one application of the pair per piece, for every pair, and
// the tolerance met against the reference.
TEST(arclength_test, gauss_splits_at_real_zeros_cost_no_subdivision) {
    const auto c = bezier({0, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {1, 0, 0});
    const double ref = reference(c);
    for (int points : {15, 31, 61}) {
        arclength_options<double> o = with(arclength_method::gauss, 0, 1e-12);
        o.rule_points = points;
        const auto r = segment_arclength(c, o);
        EXPECT_EQ(r.status, quadrature_status::converged) << points;
        EXPECT_EQ(r.evaluations, 3u * unsigned(points)) << points << "-point pair: three pieces, none subdivided";
        EXPECT_LE(std::fabs(r.value - ref), 1e-12 * ref) << points;
        EXPECT_GE(r.error_estimate, std::fabs(r.value - ref)) << points;
    }
}

// The Pythagorean-hodograph family: length 1/3 + d^2 (up to the rounding of the control points,
// which the reference sees too); the reference agrees with the closed form to about 1e-16 and
// Gauss with the reference to its tolerance, for every d down to 0.
TEST(arclength_test, pythagorean_hodograph_lengths) {
    for (double d : test::pythagorean_hodograph_parameters()) {
        const auto c = test::pythagorean_hodograph(d);
        const double ref = reference(c);
        EXPECT_NEAR(ref, 1.0 / 3 + d * d, 8 * eps) << "d = " << d;
        const auto r = segment_arclength(c, with(arclength_method::gauss, 0, 1e-13));
        EXPECT_NEAR(r.value, ref, 1e-13 * ref) << "d = " << d;
    }
}

// Convergence orders on a smooth curve: Simpson 4, chord sum 2, extrapolated chord sum 4
// (simpson.hpp, chord_sum.hpp).  Ranges allow for the pre-asymptotic terms at these n.
TEST(arclength_test, convergence_orders_on_smooth_curves) {
    const auto c = test::smooth_curve();
    const double simpson = measured_order(c, arclength_method::simpson, {16, 32, 64, 128, 256});
    const double chord = measured_order(c, arclength_method::chord, {16, 32, 64, 128, 256});
    const double richardson = measured_order(c, arclength_method::chord_richardson, {16, 32, 64, 128, 256});
    std::printf("orders on a smooth curve: simpson %.2f, chord %.2f, chord-richardson %.2f\n", simpson, chord, richardson);
    EXPECT_NEAR(simpson, 4.0, 0.3);
    EXPECT_NEAR(chord, 2.0, 0.15);
    EXPECT_NEAR(richardson, 4.0, 0.4);
}

// At an interior cusp the speed has a kink, and the fixed rules degrade: Simpson and the
// extrapolated chord sum to about order 2, the chord sum stays near 2.
TEST(arclength_test, convergence_orders_degrade_at_cusps) {
    const auto hard = test::hard_curves();
    ASSERT_EQ(hard[5].name, "interior_cusp");
    const auto c = hard[5].curve.segments[0];
    const double simpson = measured_order(c, arclength_method::simpson, {16, 32, 64, 128, 256, 512});
    const double richardson = measured_order(c, arclength_method::chord_richardson, {16, 32, 64, 128, 256, 512});
    const double chord = measured_order(c, arclength_method::chord, {16, 32, 64, 128, 256, 512});
    std::printf("orders at a cusp: simpson %.2f, chord %.2f, chord-richardson %.2f\n", simpson, chord, richardson);
    EXPECT_NEAR(simpson, 2.0, 0.5);
    EXPECT_NEAR(chord, 2.0, 0.5);
    EXPECT_LT(richardson, 3.0);
}

// The chord sum approaches the length from below.
TEST(arclength_test, chord_sum_is_below_the_length) {
    for (const auto& h : test::hard_curves()) {
        const auto& c = h.curve.segments[0];
        const double ref = reference(c);
        for (int n : {1, 2, 7, 64}) EXPECT_LE(segment_arclength(c, with(arclength_method::chord, n)).value, ref * (1 + 4 * eps)) << h.name;
    }
}

// The expanded quartic loses relative accuracy near zero speed: at a point where the speed is
// 1e-6 of the curve's scale, sqrt(quartic) is wrong in about the 6th digit (the quartic's
// roundoff, ~eps C^2, is then a 1e-4 relative error of speed^2 = 1e-12 C^2... halved by the
// square root), while |Q'| from the derivative keeps a relative error of about eps C / speed.
TEST(arclength_test, quartic_integrand_loses_accuracy_near_zero_speed) {
    const auto c = test::hard_curves()[5].curve.segments[0];  // interior_cusp, at u = 0.3
    const auto cr = c.cast<reference_real>();
    const auto q = c.quartic();
    const double u = 0.3 + 1e-6;
    const double exact = double(cr.speed(reference_real(u)));
    const double direct = c.speed(u);
    const double quartic = std::sqrt(std::max(0.0, q(u)));
    const double direct_err = std::fabs(direct - exact) / exact, quartic_err = std::fabs(quartic - exact) / exact;
    std::printf("relative error at speed %.2e: direct %.2e, quartic %.2e\n", exact, direct_err, quartic_err);
    EXPECT_LE(direct_err, 64 * eps / 1e-6);
    EXPECT_GT(quartic_err, 100 * direct_err);
}

// The reference reproduces closed forms to 40 digits: a line, the parabola y = x^2 and the cusp
// (t^2, t^3), whose lengths are 5, sqrt(5)/2 + asinh(2)/4 and (13^(3/2) - 8)/27.
TEST(arclength_test, reference_reproduces_closed_forms) {
    using boost::multiprecision::asinh;
    using boost::multiprecision::sqrt;
    cubic<double, 3> line, parabola, cusp;
    line.p[1] = {3, 4, 0};
    parabola.p[1] = {1, 0, 0};
    parabola.p[2] = {0, 1, 0};
    cusp.p[2] = {1, 0, 0};
    cusp.p[3] = {0, 1, 0};
    const reference_real five = 5;
    const reference_real p = sqrt(reference_real(5)) / 2 + asinh(reference_real(2)) / 4;
    const reference_real k = (sqrt(reference_real(13)) * 13 - 8) / 27;
    for (auto [c, expected] : {std::pair{line, five}, std::pair{parabola, p}, std::pair{cusp, k}}) {
        const auto r = reference_arclength(c);
        const reference_real rel = abs(r.value - expected) / expected;
        EXPECT_LT(rel, reference_real("1e-40")) << to_string(r.value) << " vs " << to_string(expected);
        EXPECT_GE(r.agreement_digits, 40);
    }
}

// Two independent rules agree to 40 digits on every hard curve.
TEST(arclength_test, reference_rules_agree_on_hard_curves) {
    for (const auto& h : test::hard_curves()) EXPECT_GE(reference_arclength(h.curve.segments[0]).agreement_digits, 40) << h.name;
}

// A zero-length curve has length exactly 0 by every method, with no NaN.
TEST(arclength_test, zero_length_curve_is_exactly_zero) {
    cubic<double, 3> point;
    point.p[0] = {1, 2, 3};
    for (auto m : {arclength_method::simpson, arclength_method::simpson_quartic, arclength_method::gauss,
                   arclength_method::gauss_legendre_bounded, arclength_method::chord, arclength_method::chord_richardson}) {
        const auto r = segment_arclength(point, with(m, 8));
        EXPECT_EQ(r.value, 0.0) << to_string(m);
        EXPECT_EQ(r.error_estimate, 0.0);
    }
    EXPECT_EQ(reference_arclength(point).value, 0);
}

// Every method gives a finite length on every hard curve (zero-speed points included), within
// a loose bound for the fixed rules at n = 256.
TEST(arclength_test, every_method_is_finite_on_hard_curves) {
    for (const auto& h : test::hard_curves()) {
        const auto& c = h.curve.segments[0];
        const double ref = reference(c);
        for (auto m : {arclength_method::simpson, arclength_method::simpson_quartic, arclength_method::chord,
                       arclength_method::chord_richardson}) {
            const auto r = segment_arclength(c, with(m, 256));
            EXPECT_TRUE(std::isfinite(r.value) && std::isfinite(r.error_estimate)) << h.name << " " << to_string(m);
            EXPECT_NEAR(r.value, ref, 1e-3 * ref) << h.name << " " << to_string(m);
        }
    }
}

// Scale invariance: the scaled curve's length is the scaled length, bit for bit for a power of
// two (the rescaling in arclength.hpp is exact), and curves near 1e300 and 1e-300 are measured.
TEST(arclength_test, lengths_scale_exactly_with_powers_of_two) {
    const auto c = test::smooth_curve();
    const auto base = segment_arclength(c, with(arclength_method::gauss));
    for (int e : {-1000, -30, 30, 990}) {
        const auto r = segment_arclength(c.scaled(std::ldexp(1.0, e)), with(arclength_method::gauss));
        EXPECT_EQ(r.value, std::ldexp(base.value, e)) << e;
    }
}

// Splines: the cumulative table, the total, and partial lengths s(U0, U1) against the reference.
TEST(arclength_test, spline_tables_and_partial_lengths) {
    const auto s = catmull_rom_spline(std::vector<vec<double, 3>>{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {6, 0, 1}});
    const auto opt = with(arclength_method::gauss, 0, 1e-13);
    const auto t = spline_arclength(s, opt);
    ASSERT_EQ(t.cumulative.size(), s.size() + 1);
    const double total_ref = double(reference_spline_length(s));
    EXPECT_NEAR(t.total, total_ref, 1e-13 * total_ref);
    for (std::size_t i = 0; i < s.size(); ++i)
        EXPECT_NEAR(t.cumulative[i + 1] - t.cumulative[i], double(reference_arclength(s.segments[i]).value), 1e-12);
    for (auto [U0, U1] : {std::pair{0.25, 0.75}, std::pair{0.5, 3.5}, std::pair{1.0, 2.0}, std::pair{0.0, 4.0}, std::pair{2.2, 2.2}}) {
        const auto r = partial_arclength(s, t, U0, U1, opt);
        reference_real ref = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const double a = std::clamp(U0 - double(i), 0.0, 1.0), b = std::clamp(U1 - double(i), 0.0, 1.0);
            if (b > a) ref += reference_arclength(s.segments[i], a, b).value;
        }
        EXPECT_NEAR(r.value, double(ref), 1e-13 * total_ref) << U0 << " " << U1;
    }
}

// float: adaptive Gauss at 1e-5 relative meets it against the reference on the hard curves;
// the error of float itself is about its roundoff floor, 8 eps_float ~ 1e-6 relative.
TEST(arclength_test, float_results_against_the_reference) {
    double worst = 0;
    for (const auto& h : test::hard_curves()) {
        const auto c = h.curve.segments[0].cast<float>();
        // The reference of the float curve (its coefficients widened exactly).
        const double ref = reference(c.cast<double>());
        arclength_options<float> o;
        o.tol = {1e-5f, 0};
        const auto r = segment_arclength(c, o);
        const double rel = std::fabs(double(r.value) - ref) / ref;
        worst = std::max(worst, rel);
        EXPECT_LE(rel, 1e-5) << h.name;
    }
    std::printf("float gauss at 1e-5: worst relative error %.2e\n", worst);
}

// safeguarded_root on f(x) = x^3 + x - c, convex on (0, 1), from the bracket [0, 1]: the Newton
// iterates approach the root r from above, and the last correction rounds away.  f computed in
// double errs by at most about 3 eps (x^3 + x + c), so x is within 8 eps (r^3 + r + c) / f'(r)
// of r (r from Newton's method in 50 digits).
TEST(arclength_test, safeguarded_root_converging_from_one_side_returns_the_root) {
    std::mt19937_64 rng(3);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const double c = 0.5 + double(rng() >> 11) * 0x1.0p-53;
        const double x =
            safeguarded_root([&](double u) { return std::array<double, 2>{(u * u + 1) * u - c, 3 * u * u + 1}; }, 0.0, 1.0);
        reference_real r = 0.5;
        for (int k = 0; k < 12; ++k) r -= ((r * r + 1) * r - c) / (3 * r * r + 1);
        const double rd = double(r), allowed = 8 * eps * (rd * rd * rd + rd + c) / (3 * rd * rd + 1);
        const double off = double(abs(reference_real(x) - r));
        worst = std::max(worst, off / allowed);
        EXPECT_LE(off, allowed) << "c " << c << " root " << x << " true " << rd;
    }
    std::printf("safeguarded_root: at most %.3g of the allowed distance from the root\n", worst);
}

// speed_minima returns minima of |Q'|^2: g = Q'.Q'' changes sign from negative to positive
// across each returned point, within the root's rounding (checked in 50 digits), and none is
// missed that a 4096-point grid of g in 50 digits sees.  The rounding: g at u, computed in the
// working precision, errs by a few eps S(u), S the product of Q' and Q'' with every term in
// absolute value (the terms cancel near a cusp, the rounding does not), so the root moves by
// about d, the least of e / |g'|, sqrt(2 e / |g''|) and cbrt(6 e / |g'''|) with e = 64 eps S
// (the first term of g's Taylor series that is not negligible: a double or triple root of g is
// located to the square or cube root of its rounding).  The margin is 4 d plus 8 ulps.  Random,
// hard and near-cusp curves, on sub-intervals too, in double and in 50 digits.
TEST(arclength_test, speed_minima_are_minima) {
    std::vector<cubic<double, 3>> curves = random_beziers(4, 512);
    for (const auto& h : test::hard_curves()) curves.push_back(h.curve.segments[0]);
    for (double t0 : {0.1, 0.3, 1.0 / 3.0, 0.7123, 0.9})
        for (double e : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) curves.push_back(test::near_cusp(t0, e));
    using R = reference_real;
    int checked = 0;
    for (const auto& c0 : curves) {
        const auto c = c0.times_power_of_two(-scale_exponent(c0));
        const auto cr = c.cast<R>();
        auto g = [&](const R& u) { return dot(cr.velocity(u), cr.acceleration(u)); };
        // Whether g changes sign across m within the rounding of a root found in precision eps_m.
        auto brackets = [&](const R& m, const R& eps_m, const R& ulp) {
            const auto j = cr.evaluate(m, 3);
            const R au = abs(m);
            R terms = 0;
            for (int d = 0; d < 3; ++d) {
                const R first = abs(cr.p[1][d]) + 2 * abs(cr.p[2][d]) * au + 3 * abs(cr.p[3][d]) * au * au;
                const R second = 2 * abs(cr.p[2][d]) + 6 * abs(cr.p[3][d]) * au;
                terms += first * second;
            }
            const R e = 64 * eps_m * terms;
            const R g1 = abs(dot(j.second, j.second) + dot(j.first, j.third)), g2 = abs(3 * dot(j.second, j.third)),
                    g3 = abs(3 * dot(j.third, j.third));
            R d = g1 > 0 ? R(e / g1) : R(1);
            if (g2 > 0) d = std::min(d, R(sqrt(2 * e / g2)));
            if (g3 > 0) d = std::min(d, R(cbrt(6 * e / g3)));
            const R margin = 4 * d + 8 * ulp;
            return g(m - margin) <= 0 && g(m + margin) >= 0;
        };
        for (auto [a, b] : {std::pair{0.0, 1.0}, {0.25, 0.875}}) {
            int seen = 0;
            R before = g(R(a));
            for (int k = 1; k < 4096; ++k) {
                const R here = g(R(a) + (R(b) - R(a)) * k / 4096);
                seen += before < 0 && here >= 0;
                before = here;
            }
            std::array<double, 2> m{};
            const int n = speed_minima(c, a, b, m);
            EXPECT_GE(n, seen) << "on [" << a << ", " << b << "]";
            for (int i = 0; i < n; ++i, ++checked)
                EXPECT_TRUE(brackets(R(m[i]), R(eps), R(std::nextafter(m[i], 2.0) - m[i])))
                    << "minimum " << m[i] << " on [" << a << ", " << b << "]: g there " << double(g(R(m[i])));
            std::array<R, 2> mr{};
            const int nr = speed_minima(cr, R(a), R(b), mr);
            EXPECT_GE(nr, seen);
            const R eps_r = std::numeric_limits<R>::epsilon();
            for (int i = 0; i < nr; ++i)
                EXPECT_TRUE(brackets(mr[i], eps_r, eps_r)) << "50-digit minimum " << double(mr[i]) << " on [" << a << ", " << b << "]";
        }
    }
    EXPECT_GT(checked, 500);
}

// speed_splits skips the search for minima that cannot pass the split test; what it returns is
// exactly speed_minima's result filtered by that test, on the random set, the hard set and
// near-cusp curves built to sit at the test's threshold, for ratios from 0.001 to 10 and on
// sub-intervals (inversion pieces, the reference's recursion).
TEST(arclength_test, speed_splits_are_the_filtered_minima) {
    std::vector<cubic<double, 3>> curves = random_beziers(1, 256);
    for (const auto& h : test::hard_curves()) curves.push_back(h.curve.segments[0]);
    // Loops whose speed minimum at u = 1/2 is d: minimum speed / |Q''| runs through the
    // thresholds below.
    for (double d = 1e-4; d < 4; d *= 1.3) curves.push_back(bezier({0, 0, 0}, {1, 1, 0}, {0, 1, d}, {1, 0, 0}));
    int splits = 0, minima = 0;
    for (const auto& c0 : curves) {
        const auto c = c0.times_power_of_two(-scale_exponent(c0));
        for (double ratio : {0.001, 0.01, 0.05, 0.1, 0.25, 1.0, 10.0})
            for (auto [a, b] : {std::pair{0.0, 1.0}, {0.0, 0.5}, {0.25, 0.875}, {0.6, 1.0}}) {
                std::array<double, 2> m{}, want{}, got{};
                const int nm = speed_minima(c, a, b, m);
                int nw = 0;
                for (int i = 0; i < nm; ++i)
                    if (c.speed(m[i]) < ratio * (b - a) * norm(c.acceleration(m[i]))) want[nw++] = m[i];
                const int ng = speed_splits(c, a, b, ratio, got);
                ASSERT_EQ(ng, nw) << "ratio " << ratio << " on [" << a << ", " << b << "]";
                for (int i = 0; i < ng; ++i) EXPECT_EQ(got[i], want[i]);
                splits += ng, minima += nm;
            }
    }
    // Both outcomes occur, so the comparison is not vacuous.
    EXPECT_GT(splits, 100);
    EXPECT_GT(minima - splits, 100);
}

// A cumulative table by adaptive Gauss at 1e-12 relative: every entry s(j / M) within 1e-12 of
// the length (the steps' relative errors add up to at most rel * L) plus a few ulps of roundoff,
// against the 50-digit partial lengths, on smooth and hard curves.
TEST(arclength_test, cumulative_table_against_the_reference) {
    std::vector<cubic<double, 3>> curves = {test::smooth_curve()};
    for (const auto& h : test::hard_curves()) curves.push_back(h.curve.segments[0]);
    const int steps = 3;
    std::vector<double> table(steps + 1);
    for (const auto& c : curves) {
        const auto r = cumulative_lengths(c, with(arclength_method::gauss), std::span<double>(table));
        const double length = reference(c);
        for (int j = 1; j <= steps; ++j) {
            const double u = j == steps ? 1.0 : double(j) / double(steps);
            const double want = static_cast<double>(reference_arclength(c, 0.0, u).value);
            EXPECT_LE(std::fabs(table[j] - want), 1e-12 * length + 8 * eps * length) << "u = " << u;
        }
        EXPECT_EQ(r.value, table[steps]);
    }
}
