// strategies_test: the arclength strategies of other libraries, implemented from their
// descriptions, behave as described and as measured against the 50-digit reference:
//   romberg                   exact (to rounding) where the speed is a quadratic, 2^(k-1) + 1
//                             evaluations, and fast convergence in the order on smooth curves;
//   chord-wang                Wang's count keeps the chord polygon within the flatness of the
//                             curve, the chords never exceed the length, and a smaller flatness
//                             gives a smaller error;
//   gauss-legendre-estimated  one 8-point rule on a straight line, more work for a tighter
//                             accuracy, and its (absolute) accuracy met on random curves;
//   wang-table inversion      the table is Wang's chords (count and length those of chord-wang),
//                             every answer lies on the polygon at the distance asked, its true
//                             distance error is within the chords' deficit plus one chord, and
//                             it falls in proportion to the flatness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/inversion.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {

arclength_options<double> method(arclength_method m, int n, tolerance<double> tol = {0, 0}) {
    arclength_options<double> o;
    o.method = m;
    o.n = n;
    o.tol = tol;
    return o;
}

double relative_error(const cubic<double, 3>& c, double value) {
    const reference_real ref = checked_reference_arclength(c);
    return std::fabs(double((reference_real(value) - ref) / ref));
}

}  // namespace

// A Pythagorean-hodograph cubic has a quadratic speed, which Simpson's rule, R(1, 1), integrates
// exactly: every order from 2 is exact to a few ulps of the length (the compensated sums of at
// most 2^19 terms round to within 8 eps).
TEST(strategies_test, romberg_is_exact_on_quadratic_speeds) {
    int checked = 0;
    for (const auto& h : test::hard_curves()) {
        if (h.name.rfind("ph_", 0) != 0) continue;
        const auto& c = h.curve.segments[0];
        for (int k = 2; k <= 12; ++k) {
            const auto r = segment_arclength(c, method(arclength_method::romberg, k));
            EXPECT_LE(relative_error(c, r.value), 8 * std::numeric_limits<double>::epsilon()) << h.name << " order " << k;
            EXPECT_EQ(r.evaluations, (std::size_t(1) << (k - 1)) + 1);
            EXPECT_EQ(r.status, quadrature_status::not_adaptive);
            ++checked;
        }
    }
    EXPECT_GT(checked, 0);
    EXPECT_THROW(segment_arclength(test::smooth_curve(), method(arclength_method::romberg, 21)), std::invalid_argument);
    EXPECT_THROW(segment_arclength(test::smooth_curve(), method(arclength_method::romberg, 0)), std::invalid_argument);
}

// On smooth curves (random Beziers whose speed stays away from zero) the error falls by orders of
// magnitude per order: the median relative error at order 8 is at least 1e4 times below order 4's,
// and order 12 is at rounding level (1e-13).
TEST(strategies_test, romberg_converges_on_smooth_curves) {
    std::vector<double> e4, e8, e12;
    for (const auto& c : random_beziers(3, 48)) {
        e4.push_back(relative_error(c, segment_arclength(c, method(arclength_method::romberg, 4)).value));
        e8.push_back(relative_error(c, segment_arclength(c, method(arclength_method::romberg, 8)).value));
        e12.push_back(relative_error(c, segment_arclength(c, method(arclength_method::romberg, 12)).value));
    }
    for (auto* v : {&e4, &e8, &e12}) std::sort(v->begin(), v->end());
    const std::size_t m = e4.size() / 2;
    std::printf("romberg median relative error: order 4 %.3g, order 8 %.3g, order 12 %.3g\n", e4[m], e8[m], e12[m]);
    EXPECT_LT(e8[m], e4[m] / 1e4);
    EXPECT_LT(e12[m], 1e-13);
}

// Wang's count: the polygon through the count's points lies within the flatness of the curve
// (sampled at 33 points per chord, distance to that chord); its length never exceeds the arc's;
// and its error falls with the flatness.
TEST(strategies_test, wang_count_guarantees_its_flatness) {
    const auto curves = random_beziers(11, 24);
    for (double flatness : {1e-1, 1e-3, 1e-5}) {
        double worst_ratio = 0;
        for (const auto& c : curves) {
            const int n = wang_chords_used(wang_chord_count(c, 0.0, 1.0, flatness));
            for (int j = 0; j < n; ++j) {
                const double a = double(j) / n, b = double(j + 1) / n;
                const auto pa = c.position(a), pb = c.position(b), chord = pb - pa;
                const double len2 = dot(chord, chord);
                for (int k = 1; k < 32; ++k) {
                    const auto p = c.position(a + (b - a) * k / 32.0);
                    const double t = len2 > 0 ? std::clamp(dot(p - pa, chord) / len2, 0.0, 1.0) : 0.0;
                    worst_ratio = std::max(worst_ratio, norm(p - (pa + chord * t)) / flatness);
                }
            }
        }
        std::printf("flatness %g: worst sampled distance / flatness %.3f\n", flatness, worst_ratio);
        EXPECT_LE(worst_ratio, 1.0 + 1e-9) << "flatness " << flatness;
    }
    double previous = 1;
    for (double flatness : {1e-2, 1e-4, 1e-6}) {
        double worst = 0;
        for (const auto& c : curves) {
            const auto r = chord_sum_wang(c, 0.0, 1.0, flatness);
            const reference_real ref = checked_reference_arclength(c);
            EXPECT_LE(reference_real(r.value), ref * (1 + 1e-15)) << "a chord sum exceeds the length";
            worst = std::max(worst, double(abs((reference_real(r.value) - ref) / ref)));
        }
        std::printf("flatness %g: worst relative length error %.3g\n", flatness, worst);
        EXPECT_LT(worst, previous / 10);
        previous = worst;
    }
}

// kurbo's strategy: a straight segment costs one 8-point rule (plus the 8-point estimate); a
// tighter accuracy never costs less; and the true
// error is within the accuracy on every random curve from 1e-4 to 1e-10 absolute (the fitted
// formulas are meant to be conservative; measured here, not assumed).
TEST(strategies_test, estimated_gauss_legendre_behaves_as_described) {
    cubic<double, 3> line;
    line.p[1] = {3, 4, 0};
    const auto r = segment_arclength(line, method(arclength_method::gauss_legendre_estimated, 0, {0, 1e-12}));
    EXPECT_EQ(r.evaluations, 16u);
    EXPECT_EQ(r.subdivisions, 0u);
    EXPECT_NEAR(r.value, 5.0, 4 * std::numeric_limits<double>::epsilon() * 5);
    int missed = 0, total = 0;
    for (const auto& c : random_beziers(5, 48)) {
        const reference_real ref = checked_reference_arclength(c);
        std::size_t previous = 0;
        for (int e = 4; e <= 10; ++e) {
            const double accuracy = std::pow(10.0, -e);
            const auto q = segment_arclength(c, method(arclength_method::gauss_legendre_estimated, 0, {0, accuracy}));
            EXPECT_GE(q.evaluations, previous);
            previous = q.evaluations;
            ++total;
            missed += double(abs(reference_real(q.value) - ref)) > accuracy;
        }
    }
    std::printf("estimated gauss-legendre: %d of %d results outside their accuracy\n", missed, total);
    EXPECT_EQ(missed, 0);
}

// Skia's contour measure as an inversion (wang-table): per segment Wang's count of chords for the
// flatness, then binary search and linear interpolation on the cumulative chord lengths.
//   - Its set-up is Wang's chords: the count of chord-wang at the same flatness (positions
//     counted in setup_evaluations) and the same length, to the rounding of n chords.
//   - Each answer U lies on the polygon at the distance asked: recomputed here from the chords
//     of the segment up to U, independently of the table.
//   - Its true distance error, against the 50-digit reference, is at most the table's deficit
//     (L_ref - L_table, the sum over chords of arc minus chord) plus the longest chord: the
//     answer lies between two nodes, where the table is at most the arc's, and the chord spans
//     them.  It falls with the flatness by at least 10x per 100x (the error is first order in
//     it: deficit and interpolation both go as h^2 ~ flatness).
//   - It answers only from its own set-up, and its tolerance must be positive.
TEST(strategies_test, wang_table_inversion_behaves_as_described) {
    const double eps = std::numeric_limits<double>::epsilon();
    const auto curves = random_beziers(13, 16);
    double previous = 1;
    for (double flatness : {1e-2, 1e-4, 1e-6}) {
        double worst = 0, worst_claimed = 0;
        for (const auto& c : curves) {
            const spline<double, 3> sp{{c}};
            inversion_options<double> o;
            o.method = inversion_method::wang_table;
            o.tol = {flatness, 0};
            const arclength_inverse<double, 3> inv(sp, o);
            const double f = flatness * control_polygon_length(bezier_piece(c, 0.0, 1.0));
            const int n = wang_chords_used(wang_chord_count(c, 0.0, 1.0, f));
            EXPECT_EQ(inv.setup_evaluations(), std::size_t(n) + 1);
            const double chords = chord_sum_wang(c, 0.0, 1.0, f).value;
            EXPECT_NEAR(inv.length(), chords, 4 * n * eps * chords);
            const reference_real ref = checked_reference_arclength(c);
            const double deficit = double(ref) - inv.length();
            EXPECT_GE(deficit, -4 * n * eps * chords) << "the chords exceed the arc";
            double longest = 0;
            for (int j = 0; j < n; ++j) longest = std::max(longest, norm(c.position(double(j + 1) / n) - c.position(double(j) / n)));
            for (double fraction : {0.013, 0.25, 0.37, 0.5, 0.77, 0.999}) {
                const double s = fraction * inv.length();
                const auto r = inv(s);
                EXPECT_TRUE(r.met_tolerance);
                EXPECT_EQ(r.evaluations, 0u);
                // On the polygon: the chords before U's interval, and the part of its chord.
                const int j = std::min(n - 1, int(std::floor(r.U * n)));
                double polygon = 0;
                for (int k = 0; k < j; ++k) polygon += norm(c.position(double(k + 1) / n) - c.position(double(k) / n));
                const double a = double(j) / n, b = j + 1 == n ? 1.0 : double(j + 1) / n;
                polygon += norm(c.position(b) - c.position(a)) * (r.U - a) / (b - a);
                EXPECT_NEAR(polygon, s, 8 * n * eps * chords) << "flatness " << flatness;
                const double e = std::fabs(double(test::reference_distance(sp, r.U) - reference_real(s)));
                EXPECT_LE(e, deficit + longest) << "flatness " << flatness << " fraction " << fraction;
                worst = std::max(worst, e / double(ref));
                worst_claimed = std::max(worst_claimed, r.residual / double(ref));
            }
        }
        std::printf("wang-table, flatness %g: worst relative distance error %.3g, worst residual estimate %.3g\n", flatness,
                    worst, worst_claimed);
        EXPECT_LT(worst, previous / 10) << "flatness " << flatness;
        previous = worst;
    }
    const spline<double, 3> sp{{curves[0]}};
    inversion_options<double> o;
    o.method = inversion_method::wang_table;
    const arclength_inverse<double, 3> inv(sp, o);
    EXPECT_THROW((void)inv.invert(0.5, inversion_method::newton), std::invalid_argument);
    o.method = inversion_method::newton;
    const arclength_inverse<double, 3> newton(sp, o);
    EXPECT_THROW((void)newton.invert(0.5, inversion_method::wang_table), std::invalid_argument);
    o.method = inversion_method::wang_table;
    o.tol = {0, 0};
    EXPECT_THROW((arclength_inverse<double, 3>(sp, o)), std::invalid_argument);
}
