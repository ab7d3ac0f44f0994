// inversion_test: s -> U by bisection, Newton and the table, against the 50-digit reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "arcbench/curve_sets.hpp"
#include "arcbench/inversion.hpp"
#include "arcbench/kochanek_bartels.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;
using arcbench::test::reference_distance;

namespace {
inversion_options<double> with(inversion_method m, double rel, double abs = 0, arclength_method quadrature = arclength_method::gauss) {
    inversion_options<double> o;
    o.method = m;
    o.tol = {rel, abs};
    o.quadrature = quadrature;
    return o;
}


const std::vector<double> fractions = {0.013, 0.37, 0.5, 0.999};
}  // namespace

// Round trips s -> U -> s_ref(U) within the tolerance, for tolerances from 1e-2 down to 1e-13
// relative to L, on every hard curve, for bisection, Newton and ITP, with the set-up and the pieces
// integrated by adaptive Gauss and by bounded Gauss-Legendre.
TEST(inversion_test, round_trips_within_tolerance) {
    int checked = 0;
    for (const auto& h : test::hard_curves()) {
        for (int e = 2; e <= 13; ++e) {
            const double tol = std::pow(10.0, -e);
            for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::itp})
            for (auto q : {arclength_method::gauss, arclength_method::gauss_legendre_bounded}) {
                const arclength_inverse<double, 3> inv(h.curve, with(m, tol, 0, q));
                const double L = inv.length();
                for (double f : fractions) {
                    const auto r = inv(f * L);
                    ASSERT_TRUE(std::isfinite(r.U)) << h.name;
                    const double err = std::fabs(double(reference_distance(h.curve, r.U) - reference_real(f * L)));
                    EXPECT_LE(err, tol * L) << h.name << " " << to_string(m) << " " << to_string(q) << " tol " << tol << " fraction " << f;
                    EXPECT_TRUE(r.met_tolerance) << h.name << " " << to_string(m) << " " << to_string(q) << " tol " << tol;
                    ++checked;
                }
            }
        }
    }
    std::printf("%d round trips checked\n", checked);
}

// Bounded Gauss-Legendre pieces on the curves chosen to defeat estimates (hairpins, non-dyadic
// cusps, near-cusps, scales 1e-9 to 1e6): Newton, bisection and ITP meet |s_ref(U) - s| <= T; and
// only gauss and gauss-legendre-bounded are accepted as the inversion's quadrature.
TEST(inversion_test, bounded_pieces_meet_the_tolerance_on_adversarial_curves) {
    int checked = 0;
    for (const auto& nc : test::adversarial_curves(404)) {
        const spline<double, 3> sp{{nc.c}};
        for (double tol : {1e-8, 1e-12})
            for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::itp}) {
                const arclength_inverse<double, 3> inv(sp, with(m, tol, 0, arclength_method::gauss_legendre_bounded));
                const double L = inv.length();
                for (double f : fractions) {
                    const auto r = inv(f * L);
                    const double err = std::fabs(double(reference_distance(sp, r.U) - reference_real(f * L)));
                    EXPECT_LE(err, tol * L) << nc.name << " " << to_string(m) << " tol " << tol << " fraction " << f;
                    EXPECT_TRUE(r.met_tolerance) << nc.name << " " << to_string(m) << " tol " << tol;
                    ++checked;
                }
            }
    }
    std::printf("%d answers checked\n", checked);
    EXPECT_THROW((arclength_inverse<double, 3>(spline<double, 3>{{test::smooth_curve()}},
                                               with(inversion_method::newton, 1e-9, 0, arclength_method::simpson))),
                 std::invalid_argument);
}

// Newton on bounded panels ends, where it can, on a step taken without a piece, whose bound is
// then the answer's residual: the first-order step's Taylor remainder, or the second-order
// (Halley) step's.  On random and adversarial curves at 1e-4 to 1e-12 every answer meets
// |s_ref(U) - s| <= T and lies within its residual plus the tables' and the pieces' shares of T
// (T/8 + T/16), so a residual that understated the step's error would show; and on the random
// curves at 1e-12 most queries end on the first step (the second-order one: for a curve of unit
// size, the first-order remainder needs a guess within about 1e-6, the second-order one within
// about 1e-4).
TEST(inversion_test, steps_without_a_piece_bound_their_answers) {
    std::vector<test::named_cubic> curves = test::adversarial_curves(405);
    for (const auto& c : random_beziers(53, 48)) curves.push_back({"random", c});
    int checked = 0, first_step = 0, random_queries = 0;
    for (const auto& nc : curves) {
        const spline<double, 3> sp{{nc.c}};
        for (double tol : {1e-4, 1e-8, 1e-12}) {
            const arclength_inverse<double, 3> inv(sp, with(inversion_method::newton, tol, 0, arclength_method::gauss_legendre_bounded));
            const double L = inv.length(), T = inv.absolute_tolerance();
            for (int k = 0; k < 8; ++k) {
                const double s = L * (k + 0.5) / 8;
                const auto r = inv(s);
                const double err = std::fabs(double(reference_distance(sp, r.U) - reference_real(s)));
                EXPECT_TRUE(r.met_tolerance) << nc.name << " tol " << tol << " s " << s;
                EXPECT_LE(err, T) << nc.name << " tol " << tol << " s " << s;
                EXPECT_LE(err, r.residual + T * (3.0 / 16)) << nc.name << " tol " << tol << " s " << s;
                ++checked;
                if (nc.name == "random" && tol == 1e-12) ++random_queries, first_step += r.iterations == 1;
            }
        }
    }
    std::printf("%d answers checked; %d of %d random queries at 1e-12 ended on the first step\n", checked, first_step, random_queries);
    EXPECT_GT(first_step, random_queries / 2);
}

// ITP keeps bisection's worst case and beats its average: on the hard and random curves at 1e-12
// it needs at most bisection's iterations per query plus n0 = 1, and on average under half.
TEST(inversion_test, itp_needs_fewer_iterations_than_bisection) {
    std::vector<spline<double, 3>> curves;
    for (const auto& h : test::hard_curves()) curves.push_back(h.curve);
    for (const auto& c : random_beziers(9, 16)) curves.push_back(spline<double, 3>{{c}});
    double itp = 0, bisection = 0;
    for (const auto& sp : curves) {
        const arclength_inverse<double, 3> a(sp, with(inversion_method::itp, 1e-12)), b(sp, with(inversion_method::bisection, 1e-12));
        for (double f : fractions) {
            const auto ri = a(f * a.length()), rb = b(f * b.length());
            EXPECT_LE(ri.residual, a.absolute_tolerance() / 2);  // converged: |F| <= T/2
            EXPECT_LE(ri.iterations, rb.iterations + 1);
            itp += ri.iterations, bisection += rb.iterations;
        }
    }
    std::printf("iterations per query: itp %.2f, bisection %.2f\n", itp / (4.0 * curves.size()), bisection / (4.0 * curves.size()));
    EXPECT_LT(itp, bisection / 2);
}

// The table meets the tolerance when its size bound allows it (here down to 1e-8), and says
// so; beyond the size cap it reports met_tolerance = false rather than pretending.
TEST(inversion_test, table_meets_tolerance_or_says_it_does_not) {
    for (const auto& h : test::hard_curves()) {
        for (double tol : {1e-2, 1e-4, 1e-6, 1e-8}) {
            const arclength_inverse<double, 3> inv(h.curve, with(inversion_method::table, tol));
            for (double f : fractions) {
                const auto r = inv(f * inv.length());
                const double err = std::fabs(double(reference_distance(h.curve, r.U) - reference_real(f * inv.length())));
                if (r.met_tolerance) {
                    EXPECT_LE(err, tol * inv.length()) << h.name << " tol " << tol;
                }
                EXPECT_LE(err, r.residual + tol * inv.length() / 2) << h.name << " residual bound";
            }
        }
    }
    const arclength_inverse<double, 3> tight(test::hard_curves()[7].curve, with(inversion_method::table, 1e-15));
    EXPECT_FALSE(tight(0.5 * tight.length()).met_tolerance);
}

// Against the 50-digit inverse: |U - U_ref| <= 2 T / speed where the speed is not small, and the
// residual small everywhere.
TEST(inversion_test, agrees_with_the_reference_inverse) {
    const auto hard = test::hard_curves();
    for (const auto& h : hard) {
        const arclength_inverse<double, 3> inv(h.curve, with(inversion_method::newton, 1e-12));
        const auto& seg = h.curve.segments[0];
        for (double f : fractions) {
            const double s = f * inv.length();
            const auto r = inv(s);
            const double U_ref = double(reference_spline_inverse(h.curve, reference_real(s)));
            const double speed = seg.speed(U_ref);
            const double T = inv.absolute_tolerance();
            if (speed > 1e-3 * inv.length()) {
                EXPECT_LE(std::fabs(r.U - U_ref), 2 * T / speed + 4e-16) << h.name << " fraction " << f;
            }
            EXPECT_LE(std::fabs(double(reference_distance(h.curve, r.U) - reference_real(s))), T) << h.name;
        }
    }
}

// The Pythagorean-hodograph family has the exact s(t) = ((2t-1)^3 + 1)/6 + d^2 t: inverted to the
// tolerance for every d (the rounding of its control points moves s by about 1e-16).
TEST(inversion_test, pythagorean_hodograph_inverts_to_tolerance) {
    for (double d : test::pythagorean_hodograph_parameters()) {
        spline<double, 3> s{{test::pythagorean_hodograph(d)}};
        for (double tol : {1e-4, 1e-8, 1e-12}) {
            for (auto m : {inversion_method::bisection, inversion_method::newton}) {
                const arclength_inverse<double, 3> inv(s, with(m, tol));
                for (double f : {0.1, 0.5, 0.5 + 1e-9, 0.9}) {
                    const double target = f * inv.length();
                    const auto r = inv(target);
                    const double exact = (std::pow(2 * r.U - 1, 3) + 1) / 6 + d * d * r.U;
                    EXPECT_LE(std::fabs(exact - target), tol * inv.length() + 1e-15) << "d " << d << " " << to_string(m);
                }
            }
        }
    }
}

// Newton stays in its bracket and never divides by a zero speed (a NaN or a U outside the
// segment would show it), including at the zero-speed points of the cusps; on smooth curves it
// needs a handful of iterations where bisection needs dozens.
TEST(inversion_test, newton_is_safeguarded_and_fast) {
    for (const auto& h : test::hard_curves()) {
        const arclength_inverse<double, 3> inv(h.curve, with(inversion_method::newton, 1e-13));
        for (double f : {1e-12, 1e-6, 0.25, 0.5, 0.75, 1 - 1e-12}) {
            const auto r = inv(f * inv.length());
            EXPECT_TRUE(std::isfinite(r.U) && r.U >= 0 && r.U <= 1) << h.name;
            EXPECT_LE(r.iterations, 64);
        }
    }
    const spline<double, 3> smooth{{test::smooth_curve()}};
    const arclength_inverse<double, 3> newton(smooth, with(inversion_method::newton, 1e-12));
    const arclength_inverse<double, 3> bisection(smooth, with(inversion_method::bisection, 1e-12));
    int worst_newton = 0, least_bisection = 1000;
    for (int k = 1; k < 50; ++k) {
        const double s = k / 50.0 * newton.length();
        worst_newton = std::max(worst_newton, newton(s).iterations);
        least_bisection = std::min(least_bisection, bisection(s).iterations);
    }
    std::printf("iterations at 1e-12: newton at most %d, bisection at least %d\n", worst_newton, least_bisection);
    EXPECT_LE(worst_newton, 4);
    EXPECT_GE(least_bisection, 30);
}

// On bounded panels the set-up integrates each panel once and a query's pieces inherit their
// panel's ellipse, so Newton at 1e-12 with 16 queries per random curve needs under 0.4 of the
// evaluations per query, set-up included, that it needs with adaptive Gauss (about 19 against
// 80); on splines too, every answer within T of the reference; and the table, whose size is
// chosen for its interpolation bound, answers only from its own set-up.
TEST(inversion_test, bounded_panels_need_fewer_evaluations) {
    double panels = 0, gauss = 0;
    int queries = 0;
    for (const auto& c : random_beziers(31, 48)) {
        const spline<double, 3> sp{{c}};
        const arclength_inverse<double, 3> a(sp, with(inversion_method::newton, 1e-12, 0, arclength_method::gauss_legendre_bounded));
        const arclength_inverse<double, 3> b(sp, with(inversion_method::newton, 1e-12));
        panels += double(a.setup_evaluations()), gauss += double(b.setup_evaluations());
        for (int k = 0; k < 16; ++k) {
            const double f = (k + 0.5) / 16;
            const auto ra = a(f * a.length()), rb = b(f * b.length());
            EXPECT_TRUE(ra.met_tolerance);
            panels += double(ra.evaluations), gauss += double(rb.evaluations);
            ++queries;
        }
    }
    std::printf("evaluations per query, set-up included: %.1f on bounded panels, %.1f with adaptive Gauss\n", panels / queries, gauss / queries);
    EXPECT_LT(panels, 0.4 * gauss);
    const auto path = catmull_rom_spline(std::vector<vec<double, 3>>{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {4, 1, 2}, {6, 0, 0}});
    for (auto m : {inversion_method::newton, inversion_method::bisection, inversion_method::itp}) {
        const arclength_inverse<double, 3> inv(path, with(m, 1e-12, 0, arclength_method::gauss_legendre_bounded));
        for (double f : fractions) {
            const auto r = inv(f * inv.length());
            EXPECT_TRUE(r.met_tolerance);
            EXPECT_LE(std::fabs(double(reference_distance(path, r.U) - reference_real(f * inv.length()))), inv.absolute_tolerance())
                << to_string(m) << " fraction " << f;
        }
        EXPECT_THROW(inv.invert(0.5 * inv.length(), inversion_method::table), std::invalid_argument);
    }
}

// The set-up in two steps with the first plans made elsewhere (as batch_inverse makes them, a
// block's segments planned together): on a spline whose segments include a point and a cusp,
// every segment's first plan planned in one batch gives the set-up and the answers of the
// one-step constructor, bit for bit.
TEST(inversion_test, first_plans_made_together_give_the_same_set_up) {
    auto path = catmull_rom_spline(std::vector<vec<double, 3>>{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {4, 1, 2}, {6, 0, 0}});
    cubic<double, 3> point;  // a segment of length 0, which plans nothing
    point.p[0] = path.segments.back().position(1.0);
    path.segments.push_back(point);
    path.segments.push_back(test::hard_curves()[0].curve.segments[0]);
    for (auto m : {inversion_method::newton, inversion_method::bisection}) {
        const auto o = with(m, 1e-11, 0, arclength_method::gauss_legendre_bounded);
        const arclength_inverse<double, 3> one(path, o);
        arclength_inverse<double, 3> two(path, o, arclength_inverse<double, 3>::unfactored);
        for (std::size_t i = 0; i < two.segment_count(); ++i) {
            auto& f = two.unfactored_speed(i);
            f.zeros = find_speed_zeros<double, 3>(f.d1, f.d2, f.d3);
        }
        std::vector<gauss_legendre_plan_request<double, 3>> requests;
        std::vector<std::size_t> owner;
        for (std::size_t i = 0; i < two.segment_count(); ++i) {
            gauss_legendre_plan_request<double, 3> q;
            if (two.first_plan_request(i, q)) requests.push_back(q), owner.push_back(i);
        }
        EXPECT_EQ(requests.size() + 1, two.segment_count());  // all but the point
        gauss_legendre_planner<double, 3> planner;
        std::vector<gauss_legendre_panel<double>> panels;
        std::vector<gauss_legendre_plan_span> spans(requests.size());
        planner.plan(requests, panels, spans);
        std::vector<gauss_legendre_first_pass<double>> first(two.segment_count());
        for (std::size_t k = 0; k < requests.size(); ++k)
            first[owner[k]] = {{panels.data() + spans[k].first, spans[k].count}, spans[k].outcome};
        two.complete(first);
        EXPECT_EQ(one.length(), two.length());
        EXPECT_EQ(one.setup_evaluations(), two.setup_evaluations());
        for (double f : fractions) {
            const auto a = one(f * one.length()), b = two(f * two.length());
            EXPECT_EQ(a.U, b.U) << to_string(m) << " " << f;
            EXPECT_EQ(a.residual, b.residual) << to_string(m) << " " << f;
        }
    }
}

// Edge cases: s = 0 and s = L give U = 0 and U = n exactly; outside [0, L] is clamped and
// flagged, or an error by option; NaN is an error.
TEST(inversion_test, ends_and_out_of_range) {
    const auto s = catmull_rom_spline(std::vector<vec<double, 3>>{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}});
    for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::table}) {
        const arclength_inverse<double, 3> inv(s, with(m, 1e-10));
        EXPECT_EQ(inv(0.0).U, 0.0);
        EXPECT_EQ(inv(inv.length()).U, 3.0);
        const auto below = inv(-1.0), above = inv(inv.length() * 2);
        EXPECT_TRUE(below.clamped && above.clamped);
        EXPECT_EQ(below.U, 0.0);
        EXPECT_EQ(above.U, 3.0);
        EXPECT_THROW(inv(std::nan("")), std::domain_error);
        auto strict = with(m, 1e-10);
        strict.out_of_range = out_of_range_policy::error;
        const arclength_inverse<double, 3> inv2(s, strict);
        EXPECT_THROW(inv2(-1e-300), std::domain_error);
        EXPECT_THROW(inv2(inv2.length() * (1 + 1e-15)), std::domain_error);
    }
}

// A curve that nearly retraces itself (a closed Bezier whose inner control points are 1e-5
// apart: the speed nearly vanishes at the turn, where the power-basis terms cancel, and |Q'|^2
// has a second pair of zeros far out).  At 1e-12 the set-up's node integrals meet their shares
// and every answer that claims the tolerance is within T of the 50-digit distance, for Newton,
// bisection and ITP, clamped ones too; at 1e-15, below what their rounding bounds resolve (the
// length's own estimate is about 5e-15 of it), their estimates exceed T, so no answer may claim it.
TEST(inversion_test, answers_claim_the_tolerance_only_within_their_estimates) {
    cubic<double, 3> c;  // power basis: p0 + p1 u + p2 u^2 + p3 u^3, p1 + p2 + p3 about 0
    c.p[0] = {-0.11333819461762085, -0.20991785801842577, -0.0085836250356265964};
    c.p[1] = {1.8798610233923967, 2.3951274807015097, 1.9193697407400361};
    c.p[2] = {-1.8798508500371418, -2.3951203828179288, -1.9193721084950401};
    c.p[3] = {-1.0173355254883276e-05, -7.0978835811086327e-06, 2.3677550040623885e-06};
    const spline<double, 3> sp{{c}};
    const reference_real L = checked_reference_arclength(c);
    for (double tol : {1e-12, 1e-15}) {
        int claimed = 0, refused = 0;
        for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::itp}) {
            const arclength_inverse<double, 3> inv(sp, with(m, tol));
            // (1 - 1e-9 and 1.5 of the length: clamped to the computed length, whose own error counts)
            for (double f : {0.1, 0.3, 0.49, 0.51, 0.7, 0.9, 0.999, 1 - 1e-9, 1.5}) {
                const double s = f * double(L);
                const auto r = inv(s);
                const double err = std::fabs(double(reference_distance(sp, r.U) - reference_real(r.s)));
                if (r.met_tolerance) {
                    ++claimed;
                    EXPECT_LE(err, inv.absolute_tolerance()) << to_string(m) << " tol " << tol << " fraction " << f;
                } else {
                    ++refused;
                }
            }
        }
        std::printf("nearly retraced curve at %g: %d answers claim the tolerance, %d do not\n", tol, claimed, refused);
        if (tol == 1e-15) {
            EXPECT_EQ(claimed, 0);
        } else {
            EXPECT_GT(claimed, 0);
        }
    }
    // The price on the random benchmark set (256 curves, the four distances of the other tests):
    // the answers whose estimates are above T, at most 1 in 1000.  (The node integrals' own
    // bounds decide it: a bound carrying the factorization's residual, which is proportional to
    // the panel's width as its share is, stops at that floor, far above the true error; the
    // variation bound has none.)
    int random_refused = 0, random_answers = 0;
    for (const auto& rc : random_beziers(1, 256)) {
        const arclength_inverse<double, 3> inv(spline<double, 3>{{rc}}, with(inversion_method::newton, 1e-12));
        for (double f : fractions) random_refused += !inv(f * inv.length()).met_tolerance, ++random_answers;
    }
    std::printf("random set at 1e-12: %d of %d newton answers do not claim the tolerance\n", random_refused, random_answers);
    EXPECT_LE(random_refused * 1000, random_answers);
}

// The chebyshev residual bounds the true distance error at the ends too: at s = L and above
// (clamped to the computed length), U = n and the distance error is the length's own, which
// its residual bounds (against the 50-digit length), at tolerances where that error is well
// above rounding; at s = 0 and below, U = 0 is exact and the residual 0.
TEST(inversion_test, chebyshev_residual_bounds_the_error_at_the_ends) {
    for (const auto& h : test::hard_curves()) {
        const auto& c = h.curve.segments[0];
        const reference_real L = checked_reference_arclength(c);
        for (double tol : {1e-3, 1e-6, 1e-9, 1e-12}) {
            const arclength_inverse<double, 3> inv(h.curve, with(inversion_method::chebyshev, tol));
            for (double s : {inv.length(), inv.length() * 2}) {
                const auto r = inv(s);
                EXPECT_EQ(r.U, 1.0) << h.name;
                const double err = double(abs(L - reference_real(r.s)));
                EXPECT_GE(r.residual, err) << h.name << " tol " << tol << " s " << s;
                EXPECT_TRUE(!r.met_tolerance || err <= tol * double(L)) << h.name;
            }
            for (double s : {0.0, -1.0}) {
                const auto r = inv(s);
                EXPECT_EQ(r.U, 0.0);
                EXPECT_EQ(r.residual, 0.0);
            }
        }
    }
}

// A zero-length segment inside a spline (a repeated key with zero tangents around it) is
// skipped: distances on either side invert into their own segments, and the key's distance
// round-trips.
TEST(inversion_test, zero_length_segments_inside_a_spline) {
    spline<double, 3> s;
    s.segments.push_back(test::bezier({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}));
    cubic<double, 3> point;
    point.p[0] = {3, 0, 0};
    s.segments.push_back(point);
    s.segments.push_back(test::bezier({3, 0, 0}, {3, 1, 0}, {3, 2, 0}, {3, 3, 0}));
    for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::table, inversion_method::chebyshev}) {
        const arclength_inverse<double, 3> inv(s, with(m, 1e-10));
        EXPECT_NEAR(inv.length(), 6.0, 1e-12);
        EXPECT_NEAR(inv(3.0).U, 2.0, 1e-9);  // the start of the third segment
        EXPECT_NEAR(inv(1.5).U, 0.5, 1e-9);
        EXPECT_NEAR(inv(4.5).U, 2.5, 1e-9);
    }
}

// No query fails to terminate, even with a tolerance below the spacing of doubles: a 1e6-long
// curve at 1e-13 relative, and at an absolute 1e-20.
TEST(inversion_test, terminates_below_the_spacing_of_doubles) {
    const auto hard = test::hard_curves();
    const auto& huge = hard[7].curve;
    ASSERT_EQ(hard[7].name, "huge_1e6");
    for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::chebyshev}) {
        for (auto t : {tolerance<double>{1e-13, 0}, tolerance<double>{0, 1e-20}}) {
            auto o = with(m, t.relative, t.absolute);
            const arclength_inverse<double, 3> inv(huge, o);
            for (double f : {0.1, 0.5, 0.9}) {
                const auto r = inv(f * inv.length());
                EXPECT_TRUE(std::isfinite(r.U));
                EXPECT_LE(r.iterations, 64);
                const double err = std::fabs(double(reference_distance(huge, r.U) - reference_real(f * inv.length())));
                EXPECT_LE(err, std::max(1e-13 * inv.length(), 4 * inv.length() * std::numeric_limits<double>::epsilon()));
            }
        }
    }
}

// float: Newton at 1e-5 relative round-trips against the reference.
TEST(inversion_test, float_round_trips) {
    for (const auto& h : test::hard_curves())
        for (auto q : {arclength_method::gauss, arclength_method::gauss_legendre_bounded}) {
            const auto sf = h.curve.cast<float>();
            inversion_options<float> o;
            o.tol = {1e-5f, 0};
            o.quadrature = q;
            const arclength_inverse<float, 3> inv(sf, o);
            const auto widened = sf.cast<double>();
            for (double f : fractions) {
                const float s = float(f) * inv.length();
                const auto r = inv(s);
                const double err = std::fabs(double(reference_distance(widened, double(r.U)) - reference_real(double(s))));
                EXPECT_LE(err, 2e-5 * inv.length()) << h.name << " " << to_string(q);
                // (T = 1e-5 L in float; the float L within a few ulps of the reference's)
                if (r.met_tolerance) {
                    EXPECT_LE(err, 1e-5 * inv.length() * (1 + 1e-5)) << h.name << " " << to_string(q);
                }
            }
        }
}

// The chebyshev inversion (Newton on each panel's integrated Chebyshev interpolant): on the hard
// curves, the adversarial ones (hairpins, non-dyadic cusps, near-cusps, scales 1e-9 to 1e6) and
// random ones at 1e-3 to 1e-13, every answer meets |s_ref(U) - s| <= T and its reported residual
// bounds that true error; the ends give U = 0 and U = n exactly; a query needs no speed
// evaluation; the length is within R of the reference length.
TEST(inversion_test, chebyshev_residual_bounds_the_true_error) {
    std::vector<std::pair<std::string, spline<double, 3>>> curves;
    for (const auto& h : test::hard_curves()) curves.emplace_back(h.name, h.curve);
    for (const auto& nc : test::adversarial_curves(405)) curves.emplace_back(nc.name, spline<double, 3>{{nc.c}});
    for (const auto& c : random_beziers(11, 16)) curves.emplace_back("random", spline<double, 3>{{c}});
    int checked = 0;
    double worst = 0;  // the largest true error / T
    for (const auto& [name, sp] : curves) {
        for (double tol : {1e-3, 1e-9, 1e-12, 1e-13}) {
            const arclength_inverse<double, 3> inv(sp, with(inversion_method::chebyshev, tol));
            const double L = inv.length(), T = inv.absolute_tolerance();
            EXPECT_EQ(inv(0.0).U, 0.0);
            EXPECT_EQ(inv(L).U, double(sp.size()));
            for (double f : {0.013, 0.37, 0.77, 0.999}) {
                const double s = f * L;
                const auto r = inv(s);
                ASSERT_TRUE(std::isfinite(r.U)) << name;
                const double err = std::fabs(double(reference_distance(sp, r.U) - reference_real(s)));
                EXPECT_TRUE(r.met_tolerance) << name << " tol " << tol << " fraction " << f;
                EXPECT_LE(err, T) << name << " tol " << tol << " fraction " << f;
                EXPECT_LE(err, r.residual) << name << " tol " << tol << " fraction " << f;
                EXPECT_EQ(r.evaluations, 0u);
                worst = std::max(worst, err / T);
                ++checked;
            }
        }
    }
    std::printf("%d answers checked, largest true error %.3g T\n", checked, worst);
}

// On splines (Catmull-Rom and Kochanek-Bartels through 6 keys), in float, with a hint,
// and out of range: the same guarantee, the hint changes nothing, the set-up is its own.
TEST(inversion_test, chebyshev_on_splines_in_float_and_with_hints) {
    std::vector<named_spline> splines = random_paths(3, 3, 6, false);
    for (const auto& ns : random_paths(4, 3, 6, true)) splines.push_back(ns);
    for (const auto& ns : splines) {
        const arclength_inverse<double, 3> inv(ns.curve, with(inversion_method::chebyshev, 1e-12));
        std::size_t hint = 0;
        for (int k = 1; k < 24; ++k) {
            const double s = k / 24.0 * inv.length();
            const auto r = inv(s), h = inv.invert(s, inversion_method::chebyshev, &hint);
            EXPECT_EQ(r.U, h.U) << ns.name;
            EXPECT_TRUE(r.met_tolerance) << ns.name;
            EXPECT_LE(std::fabs(double(reference_distance(ns.curve, r.U) - reference_real(s))), inv.absolute_tolerance()) << ns.name << " " << k;
        }
        EXPECT_THROW((void)inv.invert(0.5, inversion_method::newton), std::invalid_argument);
        EXPECT_TRUE(inv(2 * inv.length()).clamped);
    }
    for (const auto& h : test::hard_curves()) {
        const auto sf = h.curve.cast<float>();
        const auto sd = sf.cast<double>();
        inversion_options<float> o;
        o.method = inversion_method::chebyshev;
        o.tol = {1e-4f, 0};  // (at 1e-5 the set-up's rounding bound alone, a few dozen eps of L, can exceed T/2)
        const arclength_inverse<float, 3> inv(sf, o);
        for (float f : {0.1f, 0.5f, 0.9f}) {
            const auto r = inv(f * inv.length());
            const double err = std::fabs(double(reference_distance(sd, double(r.U)) - reference_real(double(r.s))));
            EXPECT_LE(err, double(r.residual)) << h.name;
            if (r.met_tolerance) {
                EXPECT_LE(err, double(inv.absolute_tolerance())) << h.name;
            }
            EXPECT_TRUE(r.met_tolerance) << h.name;
        }
    }
}
