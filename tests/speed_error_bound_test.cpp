// speed_error_bound_test: the adaptive Gauss-Kronrod method's error is bounded, not estimated
// (speed_error_bound.hpp): on every curve of a class chosen to defeat estimates (hairpins,
// near-cusps, interior cusps at non-dyadic parameters, the hard set, random curves in 2D and 3D),
// for every pair and for relative and absolute tolerances from 1e-3 to 1e-14, the returned
// error estimate is at least the true error against the 50-digit reference, and the tolerance
// is met whenever the status says converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/reference.hpp"
#include "arcbench/speed_error_bound.hpp"
#include "test_support.hpp"

using namespace arcbench;

// The claim itself, every pair, both kinds of tolerance, double.  Also counts what the statuses
// say, so that a method that gave up everywhere would not pass: at 1e-10 and looser, every curve
// converges.
TEST(speed_error_bound_test, estimate_bounds_the_true_error_on_every_curve_and_pair) {
    const auto curves = test::adversarial_curves(101);
    int cases = 0, below = 0, unmet = 0, not_converged_loose = 0;
    for (const auto& nc : curves) {
        const reference_real ref = checked_reference_arclength(nc.c);
        const double L = double(ref);
        for (int points : {15, 21, 31, 41, 51, 61})
            for (int e = 3; e <= 14; ++e)
                for (bool relative : {true, false}) {
                    const double tol = std::pow(10.0, -e);
                    arclength_options<double> o;
                    o.method = arclength_method::gauss;
                    o.rule_points = points;
                    o.tol = relative ? tolerance<double>{tol, 0} : tolerance<double>{0, tol * L};
                    const auto r = segment_arclength(nc.c, o);
                    const double err = std::fabs(double(reference_real(r.value) - ref));
                    ++cases;
                    if (!(r.error_estimate >= err)) {
                        if (below++ < 10)
                            ADD_FAILURE() << nc.name << " pair " << points << " tol " << tol << (relative ? " rel" : " abs")
                                          << ": error " << err << " above the estimate " << r.error_estimate;
                    }
                    if (r.status == quadrature_status::converged && !(err <= tol * L)) {
                        if (unmet++ < 10)
                            ADD_FAILURE() << nc.name << " pair " << points << " tol " << tol << ": converged with error " << err
                                          << ", length " << L;
                    }
                    if (r.status == quadrature_status::converged) {
                        EXPECT_LE(r.error_estimate, tol * L * (1 + 1e-12)) << nc.name;
                    }
                    if (e <= 10 && r.status != quadrature_status::converged) {
                        if (not_converged_loose++ < 10)
                            ADD_FAILURE() << nc.name << " pair " << points << " tol " << tol << ": " << to_string(r.status)
                                          << " estimate " << r.error_estimate;
                    }
                }
    }
    std::printf("%d cases: %d estimates below the true error, %d converged above the tolerance\n", cases, below, unmet);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
    EXPECT_EQ(not_converged_loose, 0);
}

// The same in float: the bounds are derived for any IEEE precision.
TEST(speed_error_bound_test, estimate_bounds_the_true_error_in_float) {
    for (int points : {15, 61}) {
        const double converged = test::check_float_bounds(101, [points](float tol) {
            arclength_options<float> o;
            o.method = arclength_method::gauss;
            o.rule_points = points;
            o.tol = {tol, 0.0f};
            return o;
        });
        EXPECT_GT(converged, 0.25) << "pair " << points;
    }
}

// One panel at a time, without the adaptive driver: the bound of gauss_kronrod_rule on random
// sub-panels of random and adversarial curves is at least the rule's true error there.
TEST(speed_error_bound_test, each_panel_bound_holds) {
    std::mt19937_64 rng(7);
    auto uniform = [&] { return double(rng() >> 11) * 0x1.0p-53; };
    const auto curves = test::adversarial_curves(101);
    int checked = 0;
    for (std::size_t i = 0; i < curves.size(); i += 3) {
        const auto& c = curves[i].c;
        const int e = scale_exponent(c);
        cubic<double, 3> s = c.times_power_of_two(-e);
        s.p[0] = vec<double, 3>{};
        const speed_function<double, 3> f(s);
        for (int k = 0; k < 4; ++k) {
            double a = uniform(), b = uniform();
            if (a > b) std::swap(a, b);
            if (!(b > a)) continue;
            for (const auto& iv : {gauss_kronrod_rule<15>(f, a, b), gauss_kronrod_rule<61>(f, a, b)}) {
                const double err = std::fabs(double(reference_real(iv.value) - checked_reference_arclength(s, a, b)));
                EXPECT_GE(iv.error, err) << curves[i].name << " [" << a << ", " << b << "]";
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 50);
}

// The hairpin with legs 1e-4 apart that an estimate gets wrong: converged at relative 1e-9 now
// means an error below 1e-9 L, with the estimate above the error.
TEST(speed_error_bound_test, hairpin_converges_only_within_its_tolerance) {
    const auto c = bezier({0, 0, 0}, {1, 0, 0}, {1, 1e-4, 0}, {0, 1e-4, 0});
    const double L = double(checked_reference_arclength(c));
    for (double tol : {1e-9, 1e-10, 1e-12, 1e-13}) {
        arclength_options<double> o;
        o.method = arclength_method::gauss;
        o.rule_points = 61;
        o.tol = {tol, 0};
        const auto r = segment_arclength(c, o);
        const double err = std::fabs(r.value - L);
        EXPECT_EQ(r.status, quadrature_status::converged) << tol;
        EXPECT_LE(err, tol * L) << tol;
        EXPECT_GE(r.error_estimate, err) << tol;
    }
}

// What the variation bound of the Kronrod rules assumes (symmetric_rule_variation_bound): each
// pair's Kronrod rule on [-1, 1] integrates T_i exactly for every i below
// first_nonzero_chebyshev_error(3m + 1), and its weights are positive and sum to 2.  In 50 digits
// from Boost.Math's tables, so an error of 1e-40 is the tables' rounding; the first even i at or
// above it is not integrated exactly (so the degree the bound assumes is the rule's, not less).
template <int Points>
void check_kronrod_exactness() {
    using R = reference_real;
    using boost::math::constants::pi;
    const auto& x = boost::math::quadrature::gauss_kronrod<R, Points>::abscissa();
    const auto& w = boost::math::quadrature::gauss_kronrod<R, Points>::weights();
    const int m = (Points - 1) / 2, j = detail::first_nonzero_chebyshev_error(3 * m + 1);
    const auto error = [&](int i) {
        R q = w[0] * cos(R(i) * pi<R>() / 2);  // the centre, x = 0
        R sum_w = w[0];
        for (std::size_t k = 1; k < x.size(); ++k) {
            const R t = acos(x[k]);
            q += w[k] * (cos(R(i) * t) + cos(R(i) * (pi<R>() - t)));  // +x and -x
            sum_w += 2 * w[k];
            EXPECT_GT(w[k], 0) << Points;
        }
        EXPECT_LT(abs(sum_w - 2), R(1e-40)) << Points;
        const R exact = i % 2 == 1 ? R(0) : R(2) / (1 - R(i) * R(i));
        return abs(exact - q);
    };
    for (int i = 0; i < j; ++i) EXPECT_LT(error(i), R(1e-40)) << Points << "-point rule, T_" << i;
    EXPECT_GT(error(j), R(1e-6)) << Points << "-point rule, T_" << j;
}

TEST(speed_error_bound_test, kronrod_rules_are_exact_below_their_first_chebyshev_error) {
    check_kronrod_exactness<15>();
    check_kronrod_exactness<21>();
    check_kronrod_exactness<31>();
    check_kronrod_exactness<41>();
    check_kronrod_exactness<51>();
    check_kronrod_exactness<61>();
}

// The near bound of the variation bound's excess (speed_error_bound.hpp, near_slope): the upper
// half of the ellipse c + h (A cos theta + i B sin theta) within distance r of a zero zeta is at
// most k1 r long, for r = M e / 4 to M e and every zeta in the zero's disk (its centre and four
// points on its rim), e = Im + radius.  On 600 random ellipses, flat (A - 1 down to 1e-6) to
// round (A up to 4), half-widths 1e-4 to 1, with zeros on the ellipse (where the bound is
// nearly tight on its flat part), outside it and inside it, beside its middle, its ends and
// beyond them.  The length is that of a polyline of 1024 points on the arc over the x-range
// that can lie within r (a lower bound of the arc's, off by at most two of its segments).  It
// must also be a gain: k1 < k = pi + 2 on at least a third of the cases.  It prints the largest
// length / (k1 r), which says how tight the bound is.
TEST(speed_error_bound_test, near_slope_bounds_the_length_near_a_zero) {
    using LD = long double;
    std::mt19937_64 rng(77);
    auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const double k = std::numbers::pi + 2;
    int cases = 0, above = 0, gain = 0;
    double tightest = 0;
    for (int i = 0; i < 600; ++i) {
        const double A = 1 + std::pow(10.0, U(-6, std::log10(3.0))), B = std::sqrt((A - 1) * (A + 1));
        const double h = std::pow(10.0, U(-4, 0)), c = U(0, 1);
        const double X = A * U(-1.3, 1.3);  // the zero's x, in units of h from c
        const int kind = i % 3;             // on the ellipse, outside it, inside it
        const double on = std::abs(X) < A ? B * std::sqrt(1 - (X / A) * (X / A)) : 0.0;
        const double y = h * (kind == 0 ? on : kind == 1 ? on + B * std::pow(10.0, U(-4, 0)) : on * U(0, 1));
        const double x = c + h * X, radius = (y + 1e-3 * h * B) * std::pow(10.0, U(-8, -1));
        const double e = y + radius;
        const double k1 = detail::near_slope(c, 1 / h, A, x, radius, e, k);
        ASSERT_TRUE(k1 > 0 && k1 <= k) << k1;
        gain += k1 < k;
        for (int p = 0; p < 5; ++p) {
            const LD zx = LD(x) + (p == 1 ? radius : p == 2 ? -radius : 0), zy = std::max(LD(0), LD(y) + (p == 3 ? radius : p == 4 ? -radius : 0));
            for (int j = 1; j <= 4; ++j) {
                const LD r = LD(detail::excess_reach<double>) * LD(e) * j / 4;
                const LD lo = std::max(LD(-A), (zx - r - LD(c)) / LD(h)), hi = std::min(LD(A), (zx + r - LD(c)) / LD(h));
                if (!(hi > lo)) continue;
                const LD t0 = std::acos(hi / LD(A)), t1 = std::acos(lo / LD(A));
                LD length = 0, px = 0, py = 0;
                bool inside = false;
                for (int s = 0; s <= 1024; ++s) {
                    const LD t = t0 + (t1 - t0) * s / 1024;
                    const LD qx = LD(c) + LD(h) * LD(A) * std::cos(t), qy = LD(h) * LD(B) * std::sin(t);
                    const bool in = std::hypot(qx - zx, qy - zy) <= r;
                    if (in && inside) length += std::hypot(qx - px, qy - py);
                    px = qx, py = qy, inside = in;
                }
                ++cases;
                const double ratio = double(length / (LD(k1) * r));
                tightest = std::max(tightest, ratio);
                if (!(ratio <= 1) && above++ < 10)
                    ADD_FAILURE() << "A " << A << " h " << h << " X " << X << " y " << y << " radius " << radius << " r " << double(r)
                                  << ": length " << double(length) << " above k1 r = " << k1 * double(r);
            }
        }
    }
    EXPECT_EQ(above, 0);
    EXPECT_GE(gain, 200);
    std::printf("near slope: %d cases, k1 < k on %d of 600 zeros; largest length / (k1 r) %.4f\n", cases, gain, tightest);
}
