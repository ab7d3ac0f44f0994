// gauss_legendre_test: the bounded Gauss-Legendre method (gauss_legendre.hpp) returns an error
// estimate that bounds its true error against the 50-digit reference on every curve of a class
// chosen to defeat estimates (the hard set, hairpins with legs 1e-2 to 1e-8 apart, one out of the
// plane, exact cusps at non-dyadic parameters, near-cusps, scales 1e-9 to 1e6, random curves in
// 2D and 3D, and curves drawn from those families in any orientation, size and offset), for
// relative and absolute tolerances from 1e-3 to 1e-14, in double and float; it
// converges wherever the tolerance is 1e-10 or looser; its plan tiles [a, b] in order; and it
// needs fewer evaluations than adaptive Gauss-Kronrod on random curves (the point of planning).
#include <gtest/gtest.h>

#include <boost/math/special_functions/legendre.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/batch.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gauss_legendre.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {

arclength_options<double> with_tolerance(const tolerance<double>& t) {
    arclength_options<double> o;
    o.method = arclength_method::gauss_legendre_bounded;
    o.tol = t;
    return o;
}

// Bounded Gauss-Legendre on the float curve cf over [a, b] at relative tolerance tol, its result
// widened to double.
quadrature_result<double> bounded_in_float(const cubic<float, 3>& cf, float a, float b, double tol) {
    arclength_options<float> o;
    o.method = arclength_method::gauss_legendre_bounded;
    o.tol = {float(tol), 0.0f};
    const auto rf = segment_arclength(cf, a, b, o);
    return {double(rf.value), double(rf.error_estimate), rf.evaluations, rf.subdivisions, rf.status};
}

// The curves and panels of the variation bound's tests: the adversarial curves and 12 random
// cubics each in 2D and 3D; the segment, and panels beside and across each zero's real part, of
// widths 0.3 to 1e-4.
std::vector<test::named_cubic> variation_test_curves() {
    std::vector<test::named_cubic> curves = test::adversarial_curves(404);
    for (int dim : {2, 3}) {
        int k = 0;
        for (auto c : random_beziers(std::uint64_t(60 + dim), 12)) {
            for (int j = 0; j < 4; ++j)
                if (dim == 2) c.p[j][2] = 0;
            curves.push_back({"random" + std::to_string(dim) + "d_" + std::to_string(k++), c});
        }
    }
    return curves;
}

std::vector<std::pair<double, double>> variation_test_spans(const speed_zeros<double>& z) {
    std::vector<std::pair<double, double>> spans{{0.0, 1.0}};
    for (int k = 0; k < z.count; ++k)
        for (double w : {0.3, 1e-2, 1e-4}) {
            const double x = std::clamp(z.re[k], 0.0, 1.0);
            for (auto [a, b] : {std::pair{x - w, x + 0.7 * w}, std::pair{x + 0.1 * w, x + 1.1 * w}, std::pair{x - 2 * w, x - 0.05 * w}})
                if (a >= 0 && b <= 1 && b > a) spans.push_back({a, b});
        }
    return spans;
}

// The rounding bound against the rounding it bounds, in Real: on each curve of the variation
// tests (cast to Real) and each span of variation_test_spans plus [0.6, 1] and [0.99, 1] (the
// node term grows with |x|), for orders 1 to 64, the rule computed in Real
// (gauss_legendre_panel_sum) against the same rule on the same Real curve computed in long double
// (the same function on the curve cast to long double, whose nodes and weights are not rounded
// to Real and whose d3 = 3 p3 is exact).  Returns the bound / difference ratios; counts the
// differences above the bound.
template <class Real>
std::vector<double> rounding_bound_ratios(int& above, int& cases) {
    using LD = long double;
    std::vector<double> ratios;
    for (const auto& nc : variation_test_curves()) {
        const scaled_segment<Real, 3> form(nc.c.template cast<Real>());
        const speed_function<Real, 3> f(form.s);
        const speed_function<LD, 3> exact_f(form.s.template cast<LD>(), speed_function<LD, 3>::unfactored);
        std::vector<std::pair<double, double>> spans = variation_test_spans(speed_function<double, 3>(scaled_segment<double, 3>(nc.c).s).zeros);
        spans.push_back({0.6, 1.0}), spans.push_back({0.99, 1.0});
        for (const auto& [da, db] : spans) {
            const Real a = Real(da), b = Real(db);
            if (!(b > a)) continue;
            for (int n : {1, 2, 4, 8, 12, 16, 24, 32, 48, 64}) {
                const Real computed = gauss_legendre_panel_sum(f, gauss_legendre_panel<Real>{a, b, 0, Real(0)}, &gauss_legendre_rule_of<Real>(n)).value;
                const LD exact = gauss_legendre_panel_sum(exact_f, gauss_legendre_panel<LD>{LD(a), LD(b), 0, LD(0)}, &gauss_legendre_rule_of<LD>(n)).value;
                const double diff = double(std::fabs(LD(computed) - exact));
                const double bound = double(f.rounding_bound(a, b, computed));
                ++cases;
                if (!(diff <= bound) && above++ < 10)
                    ADD_FAILURE() << nc.name << " [" << da << ", " << db << "] n " << n << (sizeof(Real) == 4 ? " float" : " double")
                                  << ": rounding " << diff << " above its bound " << bound;
                if (diff > 0) ratios.push_back(bound / diff);
            }
        }
    }
    std::sort(ratios.begin(), ratios.end());
    return ratios;
}

// Each pair (the curve in the xy-plane, integrated in the 2D form, and the same curve tilted
// into space) at relative tolerances 1e-6, 1e-9 and 1e-12: every result in space converges,
// bounds its true error against the 50-digit reference and meets the tolerance, and at each
// tolerance the evaluations in space total at most `most` times the plane's.  Returns the cases.
int expect_space_costs_what_the_plane_costs(const std::vector<std::pair<cubic<double, 2>, cubic<double, 3>>>& curves, double most) {
    std::size_t planar_evaluations[3] = {}, space_evaluations[3] = {};
    int cases = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& [flat, tilted] = curves[i];
        const reference_real ref = checked_reference_arclength(tilted);
        const double L = double(ref);
        for (int t = 0; t < 3; ++t) {
            const double tol = std::pow(10.0, -6 - 3 * t);
            const auto r2 = segment_arclength(flat, with_tolerance({tol, 0}));
            const auto r3 = segment_arclength(tilted, with_tolerance({tol, 0}));
            const double err = std::fabs(double(reference_real(r3.value) - ref));
            EXPECT_EQ(r3.status, quadrature_status::converged) << "curve " << i << " tol " << tol;
            EXPECT_LE(err, r3.error_estimate) << "curve " << i << " tol " << tol;
            EXPECT_LE(err, tol * L) << "curve " << i << " tol " << tol;
            planar_evaluations[t] += r2.evaluations, space_evaluations[t] += r3.evaluations;
            ++cases;
        }
    }
    for (int t = 0; t < 3; ++t) {
        std::printf("tol 1e-%d: %zu evaluations in space, %zu in the plane\n", 6 + 3 * t, space_evaluations[t], planar_evaluations[t]);
        EXPECT_LE(double(space_evaluations[t]), most * double(planar_evaluations[t])) << "tol 1e-" << 6 + 3 * t;
    }
    return cases;
}

}  // namespace

TEST(gauss_legendre_test, estimate_bounds_the_true_error_on_every_curve) {
    int cases = 0, below = 0, unmet = 0, loose_not_converged = 0;
    std::vector<double> ratio;  // estimate / true error, random curves at 1e-12, for the record
    for (const auto& nc : test::adversarial_curves(202)) {
        const reference_real ref = checked_reference_arclength(nc.c);
        const double L = double(ref);
        for (int e = 3; e <= 14; ++e)
            for (bool relative : {true, false}) {
                const double tol = std::pow(10.0, -e);
                const auto r = segment_arclength(nc.c, with_tolerance(relative ? tolerance<double>{tol, 0} : tolerance<double>{0, tol * L}));
                const double err = std::fabs(double(reference_real(r.value) - ref));
                ++cases;
                if (!(r.error_estimate >= err) && below++ < 10)
                    ADD_FAILURE() << nc.name << " tol " << tol << (relative ? " rel" : " abs") << ": error " << err
                                  << " above the estimate " << r.error_estimate;
                if (r.status == quadrature_status::converged && !(err <= tol * L) && unmet++ < 10)
                    ADD_FAILURE() << nc.name << " tol " << tol << ": converged with error " << err << ", length " << L;
                if (r.status == quadrature_status::converged) {
                    EXPECT_LE(r.error_estimate, tol * L * (1 + 1e-12)) << nc.name;
                }
                if (e <= 10 && r.status != quadrature_status::converged && loose_not_converged++ < 10)
                    ADD_FAILURE() << nc.name << " tol " << tol << ": " << to_string(r.status) << " estimate " << r.error_estimate;
                if (e == 12 && relative && nc.name.rfind("random", 0) == 0 && err > 0) ratio.push_back(r.error_estimate / err);
            }
    }
    std::sort(ratio.begin(), ratio.end());
    std::printf("%d cases: %d estimates below the true error, %d converged above the tolerance; random curves at 1e-12: "
                "estimate / true error median %.3g, max %.3g\n",
                cases, below, unmet, ratio[ratio.size() / 2], ratio.back());
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
    EXPECT_EQ(loose_not_converged, 0);
}

TEST(gauss_legendre_test, estimate_bounds_the_true_error_in_float) {
    const double converged = test::check_float_bounds(202, [](float tol) {
        arclength_options<float> o;
        o.method = arclength_method::gauss_legendre_bounded;
        o.tol = {tol, 0.0f};
        return o;
    });
    EXPECT_GT(converged, 0.5);
}

// Two zeros of the speed near the real axis inside one panel: curves that run nearly along a
// line, stop twice and turn back (y' = (u - t1)(u - t2), x' and z' of random coefficients of size
// eps, 1e-6 to 1e-1), on sub-intervals [a, b] that hold both stops, where the first splits can
// leave a zero inside each half that bounds no better than the panel.  The plan must grade on
// toward the zeros (their disks lie clear of the axis) instead of stopping at a floor: all 4000
// converge at 1e-6, and on every 50th, at 1e-6 and 1e-10, the 50-digit reference is within the
// estimate and the tolerance.
TEST(gauss_legendre_test, panels_holding_two_near_zeros_grade_on) {
    std::mt19937_64 rng(5);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int unconverged = 0, checked = 0;
    for (int k = 0; k < 4000; ++k) {
        const double eps = std::pow(10.0, U(-6, -1)), t1 = U(0.1, 0.5), t2 = U(0.5, 0.9);
        const vec<double, 3> d1{eps * U(-1, 1), t1 * t2, eps * U(-1, 1)}, d2{eps * U(-1, 1), -(t1 + t2), eps * U(-1, 1)},
            d3{eps * U(-1, 1), 1.0, eps * U(-1, 1)};
        cubic<double, 3> c;  // Q'(u) = d1 + d2 u + d3 u^2 = p1 + 2 p2 u + 3 p3 u^2
        for (int i = 0; i < 3; ++i) c.p[1][i] = d1[i], c.p[2][i] = d2[i] / 2, c.p[3][i] = d3[i] / 3;
        const double a = U(0, t1), b = U(t2, 1);
        const auto r = segment_arclength(c, a, b, with_tolerance({1e-6, 0}));
        if (r.status != quadrature_status::converged && unconverged++ < 5)
            ADD_FAILURE() << "eps " << eps << " stops " << t1 << ", " << t2 << " on [" << a << ", " << b << "]: " << to_string(r.status)
                          << " estimate " << r.error_estimate;
        if (k % 50 != 0) continue;
        const reference_real ref = checked_reference_arclength(c, a, b);
        const double L = double(ref);
        for (double tol : {1e-6, 1e-10}) {
            const auto q = segment_arclength(c, a, b, with_tolerance({tol, 0}));
            const double err = std::fabs(double(reference_real(q.value) - ref));
            EXPECT_EQ(q.status, quadrature_status::converged) << "eps " << eps << " tol " << tol;
            EXPECT_LE(err, q.error_estimate) << "eps " << eps << " tol " << tol;
            EXPECT_LE(err, tol * L) << "eps " << eps << " tol " << tol;
            ++checked;
        }
    }
    EXPECT_EQ(unconverged, 0);
    EXPECT_EQ(checked, 160);
}

// Where the factorization certifies little, the method still bounds its error.  Thin hairpins out
// of any plane with legs of random direction (gaps 1e-2 to 1e-8: the cubic term then almost
// vanishes, and a second pair of zeros of |Q'|^2 lies far out), and curves that run exactly along
// a line of random direction and turn back (real double zeros, whose disks are not finite):
// at relative tolerances 1e-3 to 1e-12 the estimate is at least the true error against the
// 50-digit reference, and `converged` means the tolerance is met.  How many end roundoff_limited
// is printed (docs/numerics.md, "Where it gives up").
TEST(gauss_legendre_test, estimate_bounds_the_error_where_the_factorization_gives_up) {
    std::mt19937_64 rng(17);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto point = [&] { return vec<double, 3>{U(-1, 1), U(-1, 1), U(-1, 1)}; };
    std::vector<test::named_cubic> curves;
    for (int e = 2; e <= 8; ++e)
        for (int k = 0; k < 6; ++k) {
            const double gap = std::pow(10.0, -e);
            const vec<double, 3> p0 = point(), p1 = point(), d1 = point(), d2 = point();
            vec<double, 3> p2, p3;
            for (int i = 0; i < 3; ++i) p2[i] = p1[i] + gap * d1[i], p3[i] = p0[i] + gap * d2[i];
            curves.push_back({"hairpin_3d_1e-" + std::to_string(e), bezier(p0, p1, p2, p3)});
        }
    for (int k = 0; k < 12; ++k) {
        const vec<double, 3> d = point();
        vec<double, 3> p[4];
        for (auto& q : p) {
            const double t = U(-1, 1);
            for (int i = 0; i < 3; ++i) q[i] = t * d[i];
        }
        curves.push_back({"collinear_3d", bezier(p[0], p[1], p[2], p[3])});
    }
    // roundoff_limited results per gap 1e-2 .. 1e-8, then on the collinear curves
    int cases = 0, limited[8] = {};
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& nc = curves[i];
        const std::size_t group = std::min<std::size_t>(i / 6, 7);
        const reference_real ref = checked_reference_arclength(nc.c);
        const double L = double(ref);
        for (int e = 3; e <= 12; ++e) {
            const double tol = std::pow(10.0, -e);
            const auto r = segment_arclength(nc.c, with_tolerance({tol, 0}));
            const double err = std::fabs(double(reference_real(r.value) - ref));
            EXPECT_LE(err, r.error_estimate) << nc.name << " tol " << tol;
            if (r.status == quadrature_status::converged) {
                EXPECT_LE(err, tol * L) << nc.name << " tol " << tol;
            }
            ++cases;
            limited[group] += r.status == quadrature_status::roundoff_limited;
        }
    }
    std::printf("%d cases; roundoff_limited of 60 per hairpin gap 1e-2 .. 1e-8:", cases);
    for (int g = 0; g < 7; ++g) std::printf(" %d", limited[g]);
    std::printf("; of 120 on the collinear curves: %d\n", limited[7]);
    EXPECT_EQ(cases, 540);
}

// A near-cusp in space costs about what it costs in the plane.  Planar near-cusps, Q'(u) = (u - t0)
// (alpha + beta u) + e gamma in the xy-plane with e = 1e-4 to 1e-12, integrated in the 2D form
// (the closed-form zeros of x' + i y') and tilted into space by a rotation about the x-axis (the
// same curve, whose |Q'|^2 the quartic factors, with its conjugate pair about e from the real
// axis): at relative tolerances 1e-6, 1e-9 and 1e-12 every result in space converges, its
// estimate bounds the true error against the 50-digit reference, and at each tolerance they take
// at most 1.05 times the planar form's evaluations: their derivative lies in the tilted plane, so
// they take the planar form there (factor_in_plane), up to the rounding of the frame (at most
// 1.002 times on these curves; with the pair and its radius from the quartic's rounded
// coefficients alone, 1.07, 7.1 and 7.4 times).
TEST(gauss_legendre_test, near_cusps_tilted_into_space_cost_about_what_the_plane_costs) {
    std::mt19937_64 g(43);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
    std::vector<std::pair<cubic<double, 2>, cubic<double, 3>>> curves;
    for (int e = 4; e <= 12; e += 2)
        for (int k = 0; k < 4; ++k) {
            const double eps = std::pow(10.0, -e), t0 = U(0.05, 0.95), th = U(0.2, 1.3);
            const vec<double, 3> al{U(-1, 1), U(-1, 1), 0}, be{U(-1, 1), U(-1, 1), 0}, ga{U(-1, 1), U(-1, 1), 0};
            auto& [flat, tilted] = curves.emplace_back();
            const vec<double, 3> p[4] = {{0, 0, 0}, -t0 * al + eps * ga, 0.5 * (al - t0 * be), (1.0 / 3.0) * be};
            for (int j = 0; j < 4; ++j) {
                flat.p[j] = {p[j][0], p[j][1]};
                tilted.p[j] = {p[j][0], std::cos(th) * p[j][1], std::sin(th) * p[j][1]};
            }
        }
    EXPECT_EQ(expect_space_costs_what_the_plane_costs(curves, 1.05), 60);
}

// Stops in a tilted plane cost what they cost in the xy-plane (speed_error_bound.hpp's
// factor_in_plane): Beziers with a repeated control point, exact cusps and lines that stop twice
// (test::stops_in_tilted_planes), each integrated in the xy-plane (the 2D form) and rotated out of
// it, at relative tolerances 1e-6, 1e-9 and 1e-12.  Every result in space converges, bounds its
// error against the 50-digit reference and meets the tolerance, and its evaluations total at most
// 1.05 times the plane's (up to the frame's rounding, the same plan: on these curves the same
// totals).  In the squared form, whose residual near a stop is the square root of the rounding,
// these curves in space take 1.08, 4.4 and 8.6 times the plane's evaluations (this test compiled
// against the headers without factor_in_plane); in the planar form with the radii of P's
// approximations alone, whose two copies of an exact stop at u = 0 (P1 = P0) coincide, 1.00,
// 1.04 and 1.03 times.
TEST(gauss_legendre_test, stops_in_tilted_planes_cost_what_the_plane_costs) {
    std::vector<std::pair<cubic<double, 2>, cubic<double, 3>>> curves;
    for (const auto& pair : test::stops_in_tilted_planes(47, 16)) {
        auto& [flat, tilted] = curves.emplace_back();
        for (int k = 0; k < 4; ++k) flat.p[k] = {pair.flat.p[k][0], pair.flat.p[k][1]};
        tilted = pair.tilted;
    }
    EXPECT_EQ(expect_space_costs_what_the_plane_costs(curves, 1.05), 48);
}

// Curves drawn from the families the method must hold on, in any orientation and size: random
// Beziers, hairpins (gaps 1e-1 to 1e-9), cusps at random parameters, near-cusps (1e-2 to 1e-12),
// lines that stop and turn back, exactly or nearly (1e-2 to 1e-12 from a stop), nearly quadratic or nearly straight curves (cubic and quadratic
// terms scaled down by up to 1e-14), quadratic Beziers raised to cubics with the cubic term moved
// by 1e-17 to 1e-5 (within what factor_in_plane takes as in a plane, where the in-plane form's
// far zero would not be P's: a disk from P across the panels), wide loops and near-double stops
// (Q' = alpha (u - t0)^2 + f beta (u - t0) + e gamma, e from 1e-11 to 1e-2, f 0 or up to sqrt(e):
// four zeros within about sqrt(e), recentred_pair_zeros); half of each family in the xy-plane (rotated
// within it, and integrated in the 2D form), half rotated into space, each scaled by 2^-30 to
// 2^20, offset (a third of them by 1e3 times their size), on [0, 1] or a random sub-interval, in
// double and rounded to float.  At relative tolerances 1e-3 to 1e-12 (float: 1e-3) every estimate bounds the true
// error against the 50-digit reference and `converged` means the tolerance is met, and every
// result converges (exact cusps and stops in space too: their derivative lies in a plane, where
// factor_in_plane takes the planar form).
TEST(gauss_legendre_test, estimate_bounds_the_error_on_drawn_families) {
    std::mt19937_64 g(29);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
    struct drawn {
        std::string family;
        cubic<double, 3> c;
        double a, b;
        bool planar;
    };
    std::vector<drawn> curves;
    const auto from_derivative = [](const vec<double, 3>& d1, const vec<double, 3>& d2, const vec<double, 3>& d3) {
        cubic<double, 3> c;
        c.p[1] = d1, c.p[2] = 0.5 * d2, c.p[3] = (1.0 / 3.0) * d3;
        return c;
    };
    for (int i = 0; i < 8; ++i) {
        const bool planar = i % 2 == 0;
        const auto point = [&] { return vec<double, 3>{U(-1, 1), U(-1, 1), planar ? 0.0 : U(-1, 1)}; };
        const auto add = [&](std::string family, cubic<double, 3> c) {
            const double th = U(0, 6.283), ph = planar ? 0.0 : U(0, 3.1416);
            const double size = std::ldexp(U(0.5, 1.5), int(U(-30, 20)));
            const vec<double, 3> offset = (U(0, 1) < 0.3 ? 1e3 * size : size) * point();
            for (int k = 0; k < 4; ++k) {
                const vec<double, 3> q = c.p[k];
                const double x = std::cos(th) * q[0] - std::sin(th) * q[1], y = std::sin(th) * q[0] + std::cos(th) * q[1];
                c.p[k] = size * vec<double, 3>{x, std::cos(ph) * y - std::sin(ph) * q[2], std::sin(ph) * y + std::cos(ph) * q[2]};
            }
            c.p[0] = c.p[0] + offset;
            double a = 0, b = 1;
            if (U(0, 1) < 0.25) a = U(0, 0.5), b = U(0.5, 1);
            curves.push_back({family, c, a, b, planar});
        };
        add("random", bezier(point(), point(), point(), point()));
        const double gap = std::pow(10.0, U(-9, -1));
        add("hairpin", bezier({0, 0, 0}, {1, 0, 0}, {1, gap, 0}, {0, gap, 0}));
        const double t0 = U(0, 1), t1 = U(0, 1), eps = std::pow(10.0, U(-12, -2));
        const vec<double, 3> al = point(), be = point(), ga = point();
        add("cusp", from_derivative(-t0 * al, al - t0 * be, be));
        add("near_cusp", from_derivative(-t0 * al + eps * ga, al - t0 * be, be));
        const bool exact_stops = U(0, 1) < 0.5;
        add(exact_stops ? "stops" : "near_stops", from_derivative((t0 * t1) * al + (exact_stops ? 0.0 : eps) * ga, -(t0 + t1) * al, al));
        cubic<double, 3> flat = bezier(point(), point(), point(), point());
        flat.p[3] = std::pow(10.0, U(-14, 0)) * flat.p[3];
        if (U(0, 1) < 0.5) flat.p[2] = std::pow(10.0, U(-14, 0)) * flat.p[2];
        add("flat", flat);
        add("loop", bezier({0, 0, 0}, {1.5 + U(-1, 1), 1 + U(-0.5, 0.5), 0}, {-0.5 + U(-1, 1), 1 + U(-0.5, 0.5), 0}, {1, 0, 0}));
        const vec<double, 3> q0 = point(), q1 = point(), q2 = point();
        cubic<double, 3> raised = test::raised_quadratic(q0, q1, q2);
        raised.p[3] = raised.p[3] + std::pow(10.0, U(-17, -5)) * point();
        add("nearly_quadratic", raised);
        const double e2 = std::pow(10.0, U(-11, -2)), f2 = U(0, 1) < 0.5 ? 0.0 : std::sqrt(e2) * U(-1, 1);
        add("near_double_stop", from_derivative((t0 * t0) * al - (f2 * t0) * be + e2 * ga, -2 * t0 * al + f2 * be, al));
    }
    int cases = 0, below = 0, unmet = 0, unconverged = 0;
    for (const auto& d : curves) {
        for (bool single : {false, true}) {
            const cubic<float, 3> cf = d.c.cast<float>();
            const cubic<double, 3> c = single ? cf.cast<double>() : d.c;
            const double a = single ? double(float(d.a)) : d.a, b = single ? double(float(d.b)) : d.b;
            const reference_real ref = checked_reference_arclength(c, a, b);
            const double L = double(ref);
            for (double tol : {1e-3, 1e-6, 1e-9, 1e-12}) {
                if (single && tol < 1e-3) continue;
                quadrature_result<double> r;
                if (single) {
                    r = bounded_in_float(cf, float(a), float(b), tol);
                } else if (d.planar) {
                    cubic<double, 2> c2;
                    for (int k = 0; k < 4; ++k) c2.p[k] = {c.p[k][0], c.p[k][1]};
                    r = segment_arclength(c2, a, b, with_tolerance({tol, 0}));
                } else {
                    r = segment_arclength(c, a, b, with_tolerance({tol, 0}));
                }
                const double err = std::fabs(double(reference_real(r.value) - ref));
                char tol_text[16];
                std::snprintf(tol_text, sizeof tol_text, "%g", tol);
                const std::string what = d.family + (d.planar ? " 2d" : " 3d") + (single ? " float" : " double") + " tol " + tol_text;
                ++cases;
                if (!(err <= r.error_estimate) && below++ < 10) ADD_FAILURE() << what << ": error " << err << " above " << r.error_estimate;
                if (r.status == quadrature_status::converged && !(err <= tol * L) && unmet++ < 10)
                    ADD_FAILURE() << what << ": converged with error " << err;
                if (r.status != quadrature_status::converged && unconverged++ < 10)
                    ADD_FAILURE() << what << ": " << to_string(r.status) << ", estimate " << r.error_estimate << " of " << L;
            }
        }
    }
    std::printf("%zu curves, %d cases\n", curves.size(), cases);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
    EXPECT_EQ(unconverged, 0);
}

// Lines in space that stop twice close together: Q'(u) = alpha (u - t0)(u - t1), alpha of random
// direction, t0 in [0.05, 0.9] and t1 - t0 from 1e-7 to 1e-5 (a line whose control points
// zigzag, at the edge of turning back), whose rounding takes Q' off the line by a few eps, so
// that factor_in_plane takes the planar form.  Each stop is a simple zero of F there, which F's
// own zeros resolve to rounding, while the stops of the curve in space, refined from Q''s
// components, lie about eps / (t1 - t0) from them and certify no disk: F's zeros are kept for
// them.  At relative tolerances 1e-9 and 1e-12 (float: 1e-3) every result converges, meets the
// tolerance and bounds its error against the 50-digit reference.  With the refined zeros kept,
// 7 of the 24 double results do not converge, all at 1e-12, with estimates 1e-11 to 1e-10 of
// the length (this test against a copy of the headers so changed).
TEST(gauss_legendre_test, lines_that_stop_twice_close_together_converge) {
    std::mt19937_64 g(67);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
    int unconverged = 0, below = 0, unmet = 0, cases = 0;
    for (int k = 0; k < 12; ++k) {
        const vec<double, 3> al{U(-1, 1), U(-1, 1), U(-1, 1)};
        const double t0 = U(0.05, 0.9), t1 = t0 + std::pow(10.0, U(-7, -5));
        cubic<double, 3> c;
        c.p[0] = {U(-1, 1), U(-1, 1), U(-1, 1)};
        c.p[1] = (t0 * t1) * al, c.p[2] = (-0.5 * (t0 + t1)) * al, c.p[3] = (1.0 / 3.0) * al;
        for (bool single : {false, true}) {
            const cubic<float, 3> cf = c.cast<float>();
            const reference_real ref = checked_reference_arclength(single ? cf.cast<double>() : c);
            const double L = double(ref);
            for (double tol : single ? std::vector<double>{1e-3} : std::vector<double>{1e-9, 1e-12}) {
                const quadrature_result<double> r = single ? bounded_in_float(cf, 0.0f, 1.0f, tol) : segment_arclength(c, with_tolerance({tol, 0}));
                const double err = std::fabs(double(reference_real(r.value) - ref));
                ++cases;
                if (r.status != quadrature_status::converged && unconverged++ < 10)
                    ADD_FAILURE() << (single ? "float" : "double") << " stops " << t1 - t0 << " apart, tol " << tol << ": "
                                  << to_string(r.status) << ", estimate " << r.error_estimate << " of " << L;
                if (!(err <= r.error_estimate)) ++below;
                if (r.status == quadrature_status::converged && !(err <= tol * L)) ++unmet;
            }
        }
    }
    EXPECT_EQ(cases, 36);
    EXPECT_EQ(unconverged, 0);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
}

// A panel at its floor (what no split reduces, the factorization's residual, is above its share)
// is still split while its bound is far above that floor.  Lines in space that stop and turn
// back twice, bent out of every plane by 2e-14 of their size, Q' = v (u - t0)(u - t1) + e (w1 +
// w2 u) with v, w1, w2 of random direction (the part out of any plane is above what
// factor_in_plane takes as in it on at least half of them, which take the squared form), stops
// and size (scaled by 2^-20 to 2^20): each near-stop is a pair about e from the real axis whose
// disk reaches across it, nearly a real double zero, with a residual of about eps whose square
// root is the floor near it.  A root panel holding both, and its halves split at a fifth from
// the end, each holding one, bound little better than the floor allows, and a plan that stopped
// at the floor there returned a bound far above the length (on one of these curves at 1e-9,
// 9e4 times it), where the next splits, at the stops, bound far better.  At 1e-6 and 1e-9 every
// estimate bounds the true error against the 50-digit reference and is at most 1e-5 of the
// length.
TEST(gauss_legendre_test, panels_at_their_floor_split_on_while_their_bound_falls) {
    std::mt19937_64 rng(23);
    const auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int cases = 0, converged = 0, squared = 0;
    for (int k = 0; k < 48; ++k) {
        const vec<double, 3> v{U(-1, 1), U(-1, 1), U(-1, 1)}, w1{U(-1, 1), U(-1, 1), U(-1, 1)}, w2{U(-1, 1), U(-1, 1), U(-1, 1)};
        const double t0 = U(0.05, 0.45), t1 = U(0.55, 0.95), scale = std::ldexp(1.0, int(U(-20, 20))), e = 2e-14;
        cubic<double, 3> c;
        c.p[0] = scale * vec<double, 3>{U(-1, 1), U(-1, 1), U(-1, 1)};
        c.p[1] = scale * ((t0 * t1) * v + e * w1);
        c.p[2] = scale * ((-(t0 + t1) / 2) * v + (e / 2) * w2);
        c.p[3] = (scale / 3) * v;
        double d1[3], d2[3], d3[3];
        for (int i = 0; i < 3; ++i) d1[i] = c.p[1][i], d2[i] = 2 * c.p[2][i], d3[i] = 3 * c.p[3][i];
        squared += find_speed_zeros<double, 3>(d1, d2, d3).squared;
        const reference_real ref = checked_reference_arclength(c);
        const double L = double(ref);
        for (double tol : {1e-6, 1e-9}) {
            const auto r = segment_arclength(c, with_tolerance({tol, 0}));
            const double err = std::fabs(double(reference_real(r.value) - ref));
            EXPECT_LE(err, r.error_estimate) << "line " << k << " tol " << tol;
            EXPECT_LE(r.error_estimate, 1e-5 * L) << "line " << k << " tol " << tol << ": " << to_string(r.status);
            if (r.status == quadrature_status::converged) {
                EXPECT_LE(err, tol * L) << "line " << k << " tol " << tol;
            }
            ++cases;
            converged += r.status == quadrature_status::converged;
        }
    }
    std::printf("%d cases, %d converged; %d of 48 curves in the squared form\n", cases, converged, squared);
    EXPECT_GE(squared, 24);
}

// The plan: panels tile [a, b] in increasing order, each with an order of the ladder, and the
// method's value is the same bits for any sub-interval call as segment_arclength's.
TEST(gauss_legendre_test, the_plan_tiles_the_interval) {
    for (const auto& nc : test::adversarial_curves(202)) {
        const speed_function<double, 3> f(nc.c);
        std::vector<gauss_legendre_panel<double>> panels;
        for (auto [a, b] : {std::pair{0.0, 1.0}, std::pair{0.25, 0.8}}) {
            plan_gauss_legendre(f, a, b, 1e-12, panels);
            ASSERT_FALSE(panels.empty()) << nc.name;
            EXPECT_EQ(panels.front().a, a) << nc.name;
            EXPECT_EQ(panels.back().b, b) << nc.name;
            for (std::size_t i = 0; i < panels.size(); ++i) {
                EXPECT_LT(panels[i].a, panels[i].b) << nc.name;
                if (i > 0) {
                    EXPECT_EQ(panels[i].a, panels[i - 1].b) << nc.name;
                }
                EXPECT_GE(panels[i].rule, 0);
                EXPECT_LT(panels[i].rule, int(gauss_legendre_orders.size()));
                EXPECT_GE(panels[i].bound, 0) << nc.name;
            }
            EXPECT_LE(panels.size(), std::size_t(gauss_legendre_max_panels));
        }
    }
}

// A plan of many segments (gauss_legendre_planner) gives each segment the plan it gets alone
// (plan_gauss_legendre), bit for bit, whatever the other segments of the batch and their order:
// the adversarial curves and 300 random ones, over [0, 1] and [0.25, 0.8], at 1e-3 to 1e-14.
TEST(gauss_legendre_test, a_batch_plan_is_each_segments_own_plan) {
    std::vector<speed_function<double, 3>> fs;
    for (const auto& nc : test::adversarial_curves(202)) fs.emplace_back(nc.c);
    for (const auto& c : random_beziers(9, 300)) fs.emplace_back(c);
    for (double allowed : {1e-3, 1e-8, 1e-14}) {
        std::vector<gauss_legendre_plan_request<double, 3>> requests;
        for (const auto& f : fs) requests.push_back({&f, 0.0, 1.0, allowed}), requests.push_back({&f, 0.25, 0.8, allowed});
        for (bool reversed : {false, true}) {
            if (reversed) std::reverse(requests.begin(), requests.end());
            gauss_legendre_planner<double, 3> planner;
            std::vector<gauss_legendre_panel<double>> panels, alone;
            std::vector<gauss_legendre_plan_span> spans(requests.size());
            planner.plan(requests, panels, spans);
            int differ = 0;
            for (std::size_t i = 0; i < requests.size(); ++i) {
                const auto& q = requests[i];
                const plan_outcome outcome = plan_gauss_legendre(*q.f, q.a, q.b, q.allowed, alone);
                bool same = spans[i].outcome == outcome && spans[i].count == alone.size();
                for (std::size_t k = 0; same && k < alone.size(); ++k) {
                    const auto& p = panels[spans[i].first + k];
                    same = p.a == alone[k].a && p.b == alone[k].b && p.rule == alone[k].rule && p.bound == alone[k].bound;
                }
                if (!same && differ++ < 5) ADD_FAILURE() << "request " << i << " allowance " << allowed << (reversed ? " reversed" : "");
            }
            EXPECT_EQ(differ, 0);
        }
    }
}

// The planner's SIMD lanes for panels the variation bound does not cover
// (detail::candidates_lane and detail::candidates_bound) give every candidate of
// speed_bound_terms_of bit for bit, called one panel at a time and eight to a SIMD loop: the
// degree-free bounds, the residual's share, the candidates that keep factors (in its order) and
// the bound at every degree of the ladder; on the adversarial curves (cusps on and beside the
// panels, hairpins, near-cusps), in 2D and 3D, double and float, on [0, 1] and random panels.
template <class Real, int Dim>
void check_candidate_lanes() {
    using lane_int = std::conditional_t<sizeof(Real) == 8, std::int64_t, std::int32_t>;
    constexpr int lanes = 8;
    const Real cap = rho_cap<Real>(2 * gauss_legendre_max_order - 1), cap_axis = (cap + Real(1) / cap) / Real(2);
    std::mt19937_64 rng(17);
    auto uniform = [&] { return Real(double(rng() >> 11) * 0x1.0p-53); };
    std::vector<speed_function<Real, Dim>> fs;
    for (const auto& nc : test::adversarial_curves(404)) {
        cubic<Real, Dim> c;
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < Dim; ++i) c.p[k][i] = Real(nc.c.p[k][i]);
        fs.emplace_back(c);
    }
    int checked = 0, differ = 0, unbounded = 0;
    for (const auto& f : fs) {
        const auto& z = f.zeros;
        Real a[lanes], b[lanes];
        for (int l = 0; l < lanes; ++l) {
            a[l] = l == 0 ? Real(0) : uniform(), b[l] = l == 0 ? Real(1) : uniform();
            if (a[l] > b[l]) std::swap(a[l], b[l]);
            if (!(b[l] > a[l])) a[l] = Real(0), b[l] = Real(1);
        }
        Real residual[5];
        for (int i = 0; i < 5; ++i) residual[i] = z.residual[std::size_t(i)];
        const lane_int count = z.count, squared = z.squared ? 1 : 0;
        Real flat[lanes], sup_bound[lanes], part[lanes], fixed[lanes][3], coef[lanes][3], rho[lanes][3];
        lane_int valid[lanes][3];
        Real at[lanes][gauss_legendre_orders.size()];
        // One lane at a time, and eight to a SIMD loop; both against the scalar terms.
        for (bool simd : {false, true}) {
            const auto lane = [&](int l) {
                Real fx[3], cf[3], rh[3], squares[3][6];
                lane_int va[3];
                detail::candidates_lane<Real, lane_int, Dim>(f.d1, f.d2, f.d3, count, squared, z.scale, z.re[0], z.im[0], z.re[1],
                                                             z.im[1], residual, a[l], b[l], cap_axis, flat[l], sup_bound[l], part[l], fx,
                                                             cf, rh, va);
                for (int k = 0; k < 3; ++k) {
                    squares[k][0] = rh[k];
                    for (int j = 1; j < 6; ++j) squares[k][j] = squares[k][j - 1] * squares[k][j - 1];
                    fixed[l][k] = fx[k], coef[l][k] = cf[k], rho[l][k] = rh[k], valid[l][k] = va[k];
                }
                for (std::size_t i = 0; i < gauss_legendre_orders.size(); ++i)
                    at[l][i] = detail::candidates_bound(flat[l], fx, cf, squares, va, lane_int(2 * gauss_legendre_orders[i] - 1));
            };
            if (simd) {
#pragma omp simd
                for (int l = 0; l < lanes; ++l) lane(l);
            } else {
                for (int l = 0; l < lanes; ++l) lane(l);
            }
            for (int l = 0; l < lanes; ++l) {
                auto t = speed_bound_terms_of<Real, Dim>(f.d1, f.d2, f.d3, z, a[l], b[l], cap);
                unbounded += !t.variation;
                t.variation = false;  // the lanes are for the panels it does not cover
                bool same = flat[l] == t.flat && sup_bound[l] == t.sup_bound && part[l] == t.residual_part;
                int kept = 0;
                for (int k = 0; k < 3; ++k) {
                    if (valid[l][k] == 0) continue;
                    same = same && kept < t.count && fixed[l][k] == t.fixed[kept] && coef[l][k] == t.coef[kept] && rho[l][k] == t.rho[kept];
                    ++kept;
                }
                same = same && kept == t.count;
                for (std::size_t i = 0; i < gauss_legendre_orders.size(); ++i)
                    same = same && at[l][i] == t.bound(2 * gauss_legendre_orders[i] - 1);
                ++checked;
                if (!same && differ++ < 5)
                    ADD_FAILURE() << (sizeof(Real) == 8 ? "double" : "float") << " " << Dim << "D, zeros " << z.count << ", panel [" << a[l]
                                  << ", " << b[l] << "]" << (simd ? " in a SIMD loop" : "");
            }
        }
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(checked, 500);
    EXPECT_GT(unbounded, 10);  // panels where the lanes are what the planner uses
}

TEST(gauss_legendre_test, candidate_lanes_are_the_scalar_candidates) {
    check_candidate_lanes<double, 3>();
    check_candidate_lanes<double, 2>();
    check_candidate_lanes<float, 3>();
    check_candidate_lanes<float, 2>();
}

// The batch form (gauss_legendre_batch.hpp) equals segment_arclength bit for bit, in double and
// float, on the adversarial curves, random curves over several blocks, points and NaN curves; and
// for 1, 2 and 3 threads and any order of the curves (which changes which panels share a vector).
// The 978 curves make blocks of 224, 96 and 64 curves on 1, 2 and 3 threads
// (gauss_legendre_batch_block), so a block of two planner blocks, one full and one not, is
// checked too.
template <class Real>
void check_batch_equals_scalar() {
    std::vector<cubic<Real, 3>> curves;
    for (const auto& nc : test::adversarial_curves(303)) curves.push_back(nc.c.template cast<Real>());
    for (const auto& c : random_beziers(7, 900)) curves.push_back(c.template cast<Real>());
    curves.push_back(cubic<Real, 3>{});  // a point
    cubic<Real, 3> bad = curves.front();
    bad.p[2][1] = std::numeric_limits<Real>::quiet_NaN();
    curves.push_back(bad);
    arclength_options<Real> o;
    o.method = arclength_method::gauss_legendre_bounded;
    for (const tolerance<Real> tol : {tolerance<Real>{Real(1e-12), 0}, tolerance<Real>{Real(1e-5), 0}, tolerance<Real>{0, Real(1e-9)}}) {
        o.tol = tol;
        const auto records = to_records(curves);
        auto reversed = records;
        std::reverse(reversed.begin(), reversed.end());
        for (int threads : {1, 2, 3}) {
            EXPECT_EQ(gauss_legendre_batch_block(curves.size(), threads), std::size_t(threads == 1 ? 224 : threads == 2 ? 96 : 64));
            std::vector<scalar_result<Real>> out(curves.size()), back(curves.size());
            batch_arclength<Real>(records, o, out, threads);
            batch_arclength<Real>(reversed, o, back, threads);
            int differ = 0;
            for (std::size_t i = 0; i < curves.size(); ++i) {
                quadrature_result<Real> r;
                if (i + 1 == curves.size()) {
                    EXPECT_TRUE(std::isnan(out[i].value));
                    EXPECT_EQ(out[i].status, Real(ARCBENCH_RECORD_INVALID_INPUT));
                    continue;
                }
                r = segment_arclength(curves[i], o);
                const auto& b = back[curves.size() - 1 - i];
                const bool same = out[i].value == r.value && out[i].error_estimate == r.error_estimate &&
                                  out[i].evaluations == Real(r.evaluations) && out[i].status == Real(batch_status_code(r.status)) &&
                                  b.value == out[i].value && b.error_estimate == out[i].error_estimate;
                if (!same && differ++ < 5)
                    ADD_FAILURE() << "curve " << i << " threads " << threads << ": batch " << out[i].value << " / " << b.value
                                  << ", scalar " << r.value;
            }
            EXPECT_EQ(differ, 0);
        }
    }
}

TEST(gauss_legendre_test, batch_equals_scalar_bit_for_bit) {
    check_batch_equals_scalar<double>();
    check_batch_equals_scalar<float>();
}

// A Pythagorean-hodograph cubic (a double zero pair) and a line cost one panel of the smallest
// order: their speed is a polynomial of degree 2 or less.
TEST(gauss_legendre_test, polynomial_speeds_cost_one_small_panel) {
    cubic<double, 3> line;
    line.p[1] = {3, 4, 0};
    std::vector<cubic<double, 3>> curves = {line};
    for (const auto& h : hard_curves())
        if (h.name.rfind("ph_", 0) == 0) curves.push_back(h.curve.segments[0]);
    for (const auto& c : curves) {
        const auto r = segment_arclength(c, with_tolerance({1e-12, 0}));
        EXPECT_EQ(r.status, quadrature_status::converged);
        EXPECT_EQ(r.subdivisions, 0u);
        EXPECT_LE(r.evaluations, std::size_t(1 + gauss_legendre_orders[0])) << "the midpoint estimate and one smallest rule";
    }
}

// Fewer evaluations than adaptive Gauss-Kronrod on the random sets at 1e-12 (planning instead
// of trial panels), both converged.
TEST(gauss_legendre_test, fewer_evaluations_than_adaptive_gauss_on_random_curves) {
    for (bool planar : {false, true}) {
        double gl = 0, gk = 0;
        for (auto c : random_beziers(1, 64)) {
            if (planar)
                for (auto& p : c.p) p[2] = 0;
            arclength_options<double> o;
            o.tol = {1e-12, 0};
            const auto k = segment_arclength(c, o);
            const auto g = segment_arclength(c, with_tolerance({1e-12, 0}));
            gk += double(k.evaluations), gl += double(g.evaluations);
        }
        std::printf("%s: %.1f evaluations per curve against adaptive Gauss's %.1f\n", planar ? "2D" : "3D", gl / 64, gk / 64);
        EXPECT_LT(gl, gk / 2) << (planar ? "2D" : "3D");
    }
}

// The fixed rules: positive weights summing to 2, exact for x^k, k <= 2n - 1, to a few ulps of the
// sum of |w x^k| (the moments 2 / (k + 1) for even k, 0 for odd k).
TEST(gauss_legendre_test, fixed_rules_integrate_their_degree) {
    for (int n = 1; n <= gauss_legendre_max_fixed_order; ++n) {
        const auto& rule = gauss_legendre_rule_of<double>(n);
        ASSERT_EQ(rule.n, n);
        for (int k = 0; k <= 2 * n - 1; ++k) {
            long double sum = 0, size = 0;
            for (int i = 0; i < n; ++i) {
                EXPECT_GT(rule.w[i], 0) << n;
                const long double t = (long double)rule.w[i] * std::pow((long double)rule.x[i], k);
                sum += t, size += std::fabs(t);
            }
            const long double exact = k % 2 == 0 ? 2.0L / (k + 1) : 0.0L;
            EXPECT_LE(double(std::fabs(sum - exact)), 8 * n * 2.2e-16 * double(size)) << "n " << n << " k " << k;
        }
    }
    EXPECT_THROW(gauss_legendre_rule_of<double>(0), std::invalid_argument);
    EXPECT_THROW(gauss_legendre_rule_of<double>(65), std::invalid_argument);
}

// The rules' errors on the Chebyshev polynomials (gauss_legendre_rule.hpp), recomputed from
// 50-digit nodes and weights: each entry of gauss_legendre_chebyshev_errors bounds |E_n(T_j)| / j
// on its range of j (the tail's general bound checked up to 4n + 40), and is that computed value
// plus the stated 1e-10 margin, no more (to 1e-12), so that the bound is as sharp as it says;
// and the bound it gives is nowhere above the general one it replaces.
TEST(gauss_legendre_test, chebyshev_errors_bound_each_rules_errors) {
    using R = reference_real;
    double e0[2] = {INFINITY, 0}, e1[2] = {INFINITY, 0}, mid = 0;  // for the record
    for (int n = 1; n <= gauss_legendre_max_fixed_order; ++n) {
        const std::vector<R> zeros = boost::math::legendre_p_zeros<R>(n);  // >= 0
        // I(T_j) - Q_n(T_j) for even j (T_j is even, the rule symmetric), j <= 4n + 40.
        const int top = 4 * n + 40;
        std::vector<R> q(std::size_t(top + 1), R(0));
        for (const R& x : zeros) {
            const R d = boost::math::legendre_p_prime(n, x);
            const R w = R(2) / ((R(1) - x * x) * d * d) * (x == 0 ? R(1) : R(2));
            R t0 = 1, t1 = x;
            q[0] += w;
            for (int j = 1; j <= top; ++j) {
                if (j % 2 == 0) q[std::size_t(j)] += w * t1;  // t0 = T_(j - 1), t1 = T_j
                const R t2 = R(2) * x * t1 - t0;
                t0 = t1, t1 = t2;
            }
        }
        const auto error = [&](int j) { return double(abs(R(2) / (R(1) - R(j) * R(j)) - q[std::size_t(j)])); };
        for (const bool single : {false, true}) {
            const auto check = [&](const auto& e) {
                const double first = double(e.first), second = double(e.second), middle = double(e.middle), tail = double(e.tail);
                EXPECT_LE(error(2 * n) / (2 * n), first) << "n " << n;
                EXPECT_LE(first, (error(2 * n) + 1e-10 + 1e-12) / (2 * n) * (1 + 2 * std::numeric_limits<decltype(e.first)>::epsilon())) << "n " << n;
                if (n >= 2) {
                    EXPECT_LE(error(2 * n + 2) / (2 * n + 2), second) << "n " << n;
                }
                for (int j = 2 * n + 4; j <= 4 * n - 2; j += 2) EXPECT_LE(error(j) / (2 * n + 4), middle) << "n " << n << " j " << j;
                for (int j = 4 * n; j <= top; j += 2) EXPECT_LE(error(j) / (4 * n), tail) << "n " << n << " j " << j;
            };
            if (single) check(gauss_legendre_chebyshev_errors<float>()[std::size_t(n)]);
            else check(gauss_legendre_chebyshev_errors<double>()[std::size_t(n)]);
        }
        e0[0] = std::min(e0[0], error(2 * n)), e0[1] = std::max(e0[1], error(2 * n));
        if (n >= 2) e1[0] = std::min(e1[0], error(2 * n + 2)), e1[1] = std::max(e1[1], error(2 * n + 2));
        for (int j = 2 * n + 4; j <= 4 * n - 2; j += 2) mid = std::max(mid, error(j));
    }
    // The table's S_n against the general bound (2 + 2 / (4n^2 - 1)) / (2n (1 - r)) of
    // |E_n(T_j)| <= 2 + 2 / (j^2 - 1): never larger, for every n and rho (speed_error_bound.hpp).
    double least = INFINITY, most = 0;
    for (int n = 1; n <= gauss_legendre_max_fixed_order; ++n)
        for (double rho = 1.01; rho < 8; rho *= 1.01) {
            const auto& e = gauss_legendre_chebyshev_errors<double>()[std::size_t(n)];
            const double r = 1 / (rho * rho);
            const double table = e.first + e.second * r + (e.middle * r * r + e.tail * std::pow(r, n)) / (1 - r);
            const double general = (2 + 2.0 / (4.0 * n * n - 1)) / (2 * n * (1 - r));
            EXPECT_LE(table, general) << "n " << n << " rho " << rho;
            if (n >= 4 && n <= 30 && rho >= 1.2 && rho <= 3) least = std::min(least, general / table), most = std::max(most, general / table);
        }
    std::printf("|E_n(T_2n)| %.3g to %.3g, |E_n(T_2n+2)| (n >= 2) %.3g to %.3g, |E_n(T_j)| for 2n + 4 <= j <= 4n - 2 at most %.3g; "
                "the general bound over the table's for n 4 to 30, rho 1.2 to 3: %.2f to %.2f\n",
                e0[0], e0[1], e1[0], e1[1], mid, least, most);
}

// The fixed n-point rule on the whole segment (no error control): its estimate, the proven bound
// for degree 2n - 1 plus rounding, bounds the true error on every adversarial curve for every n;
// on smooth random curves the error falls geometrically with n (the rate of an analytic speed),
// with the median error at n = 24 below that at n = 8, below that at n = 4.
TEST(gauss_legendre_test, fixed_rule_estimate_bounds_its_error) {
    int below = 0;
    for (const auto& nc : test::adversarial_curves(202)) {
        const reference_real ref = checked_reference_arclength(nc.c);
        for (int n : {1, 2, 4, 8, 16, 24, 32, 64}) {
            arclength_options<double> o;
            o.method = arclength_method::gauss_legendre;
            o.n = n;
            const auto r = segment_arclength(nc.c, o);
            EXPECT_EQ(r.status, quadrature_status::not_adaptive);
            EXPECT_EQ(r.evaluations, std::size_t(n));
            const double err = std::fabs(double(reference_real(r.value) - ref));
            if (!(r.error_estimate >= err) && below++ < 10)
                ADD_FAILURE() << nc.name << " n " << n << ": error " << err << " above the estimate " << r.error_estimate;
        }
    }
    EXPECT_EQ(below, 0);
    std::vector<double> e4s, e8s, e24s;
    for (const auto& c : random_beziers(9, 32)) {
        const double L = double(checked_reference_arclength(c));
        auto err = [&](int n) {
            arclength_options<double> o;
            o.method = arclength_method::gauss_legendre;
            o.n = n;
            return std::fabs(double(reference_real(segment_arclength(c, o).value) - checked_reference_arclength(c))) / L;
        };
        const double e4 = err(4), e8 = err(8);
        if (e4 > 1e-13) {
            EXPECT_LT(e8, e4) << "doubling n reduces the error";
        }
        e4s.push_back(e4), e8s.push_back(e8), e24s.push_back(err(24));
    }
    for (auto* v : {&e4s, &e8s, &e24s}) std::sort(v->begin(), v->end());
    std::printf("fixed rule on random curves, median relative error: n = 4 %.3g, n = 8 %.3g, n = 24 %.3g\n", e4s[16], e8s[16], e24s[16]);
    EXPECT_LT(e24s[16], e8s[16]);
    EXPECT_LT(e8s[16], e4s[16]);
}

// The variation bound on its own (speed_error_bound.hpp, variation_term), with no other candidate
// to fall back on: on panels beside and across each zero's real part, of widths 1 to 1e-4 of the
// segment, for the adversarial and random 2D and 3D curves and the ladder's orders, it plus the
// rounding bound is at least the rule's true error against the 50-digit reference.  It must apply
// on most of them (a bound that never applies proves nothing), and it prints the median of
// bound / error where the truncation is well above rounding.
TEST(gauss_legendre_test, variation_bound_alone_bounds_the_error) {
    const std::vector<test::named_cubic> curves = variation_test_curves();
    constexpr int max_degree = 2 * gauss_legendre_max_order - 1;
    const double cap = rho_cap<double>(max_degree);
    int applied = 0, panels = 0, below = 0;
    std::vector<double> ratios;
    for (const auto& nc : curves) {
        const scaled_segment<double, 3> form(nc.c);
        const speed_function<double, 3> f(form.s);
        for (const auto& [a, b] : variation_test_spans(f.zeros)) {
            ++panels;
            const auto t = speed_bound_terms_of<double, 3>(f.d1, f.d2, f.d3, f.zeros, a, b, cap);
            if (!t.variation) continue;
            ++applied;
            const double ref = double(reference_arclength(form.s, a, b).value);
            for (std::size_t i = 0; i < gauss_legendre_orders.size(); i += 2) {
                const gauss_legendre_panel<double> p{a, b, int(i), 0.0};
                const auto s = gauss_legendre_panel_sum(f, p);
                const double err = std::fabs(s.value - ref);
                const double bound = detail::variation_bound(t.variation_rho, t.variation_coef, t.variation_lead, 2 * gauss_legendre_orders[i] - 1);
                const double rounding = f.rounding_bound(a, b, s.value);
                if (!(bound + rounding >= err) && below++ < 10)
                    ADD_FAILURE() << nc.name << " [" << a << ", " << b << "] n " << gauss_legendre_orders[i] << ": error " << err
                                  << " above the bound " << bound << " + " << rounding;
                if (err > 1e3 * rounding) ratios.push_back(bound / err);
            }
        }
    }
    EXPECT_EQ(below, 0);
    EXPECT_GE(applied, panels / 2) << "the variation bound applies on " << applied << " of " << panels << " panels";
    ASSERT_FALSE(ratios.empty());
    std::sort(ratios.begin(), ratios.end());
    std::printf("variation bound: applies on %d of %d panels; bound / error, %zu cases above rounding: min %.3g median %.3g max %.3g\n",
                applied, panels, ratios.size(), ratios.front(), ratios[ratios.size() / 2], ratios.back());
}

// V itself (speed_error_bound.hpp's file comment): the V of variation_term, pi lead / (h (1 +
// 256 eps)), is at least the integral of |f'| = |P'| / (2 |P|^(1/2)) along the ellipse E_rho it
// chose, on the panels of the test above.  That test has the slack of the rest of the bound (the
// rule's error falls faster than rho^-2n, and the error's Chebyshev terms need not align), which
// would hide a V several times too small; this one has only V's own.  The integral is computed
// in long double in the angle, split where E_rho passes each zero (at the angle of
// the zero's own confocal ellipse), where the integrand is singular when the zero's disk touches
// E_rho: every panel's integral must be resolved to 1e-6 (below), and V at least the integral
// less 2e-6 of it.  It prints the least and the median V / integral (the least, about 1.003, on
// panels beside a near-cusp, where V is almost the integral itself).
TEST(gauss_legendre_test, variation_is_at_least_the_integral_of_the_speeds_derivative) {
    using LD = long double;
    using cx = std::complex<LD>;
    const LD pi = std::numbers::pi_v<LD>;
    const double cap = rho_cap<double>(2 * gauss_legendre_max_order - 1);
    std::vector<double> ratios;
    int below = 0, unresolved = 0;
    for (const auto& nc : variation_test_curves()) {
        const scaled_segment<double, 3> form(nc.c);
        const speed_function<double, 3> f(form.s);
        for (const auto& [a, b] : variation_test_spans(f.zeros)) {
            const auto t = speed_bound_terms_of<double, 3>(f.d1, f.d2, f.d3, f.zeros, a, b, cap);
            if (!t.variation) continue;
            const LD c = (LD(a) + LD(b)) / 2, h = (LD(b) - LD(a)) / 2, rho = t.variation_rho;
            auto integrand = [&](LD theta) {
                const cx e = std::polar(rho, theta);
                const cx u = c + h * (e + LD(1) / e) / LD(2);
                cx P = 0, dP = 0;
                for (int i = 0; i < 3; ++i) {
                    const cx q = LD(f.d1[i]) + u * (LD(f.d2[i]) + u * LD(f.d3[i])), dq = LD(f.d2[i]) + LD(2) * u * LD(f.d3[i]);
                    P += q * q;
                    dP += LD(2) * q * dq;
                }
                return std::abs(dP) / (LD(2) * std::sqrt(std::abs(P))) * std::abs(h * (e - LD(1) / e) / LD(2));
            };
            std::vector<LD> cuts{-pi, pi};
            for (int k = 0; k < f.zeros.count; ++k) {
                const cx w = (cx(f.zeros.re[std::size_t(k)], f.zeros.im[std::size_t(k)]) - c) / h;
                cx z = w + std::sqrt(w - LD(1)) * std::sqrt(w + LD(1));
                if (std::abs(z) < 1) z = LD(1) / z;
                cuts.push_back(std::arg(z));
                cuts.push_back(-std::arg(z));
            }
            std::sort(cuts.begin(), cuts.end());
            // Each piece from a cut to the next is integrated in two halves, each from its cut
            // in s with theta = cut + s^2 or cut - s^2, which makes |theta - cut|^(-1/2) smooth, by
            // the midpoint rule with 2048 points (error O(N^-2) where smooth, also at the kinks
            // where P' vanishes; a singular point within a radius of its cut, about 1e-8 in s,
            // contributes about 1e-8 of the integral), whose difference from 1024 points, a third
            // of it, is its error's estimate.
            LD integral = 0, error = 0;
            for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
                if (!(cuts[i + 1] > cuts[i])) continue;
                const LD mid = (cuts[i] + cuts[i + 1]) / 2, reach = std::sqrt(mid - cuts[i]);
                for (const LD end : {cuts[i], cuts[i + 1]}) {
                    const LD sign = end < mid ? 1 : -1;
                    auto midpoint = [&](int n) {
                        LD sum = 0;
                        for (int j = 0; j < n; ++j) {
                            const LD s = reach * (LD(j) + LD(0.5)) / LD(n);
                            sum += integrand(end + sign * s * s) * 2 * s;
                        }
                        return sum * reach / LD(n);
                    };
                    const LD fine = midpoint(2048), coarse = midpoint(1024);
                    integral += fine;
                    error += std::abs(fine - coarse) / 3;
                }
            }
            const LD V = pi * LD(t.variation_lead) / (h * (1 + LD(detail::variation_margin<double>)));
            if (!(error <= LD(1e-6) * integral) && unresolved++ < 10)
                ADD_FAILURE() << nc.name << " [" << a << ", " << b << "]: the integral " << double(integral) << " is not resolved (" << double(error) << ")";
            if (!(V >= integral * (1 - LD(2e-6))) && below++ < 10)
                ADD_FAILURE() << nc.name << " [" << a << ", " << b << "]: V " << double(V) << " below the integral " << double(integral);
            ratios.push_back(double(V / integral));
        }
    }
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unresolved, 0);
    ASSERT_GE(ratios.size(), 1000u);
    std::sort(ratios.begin(), ratios.end());
    std::printf("V / the integral of |f'| along its ellipse on %zu panels: min %.4g median %.3g max %.3g\n", ratios.size(), ratios.front(),
                ratios[ratios.size() / 2], ratios.back());
}

// The rounding bound (speed_error_bound.hpp, speed_rounding_bound) holds: no computed rule
// differs from the exact rule on the same curve by more than it, in double and in float, on
// rounding_bound_ratios's panels (cusps, near-cusps and hairpins among them, where Q' cancels).
// It prints the least and the median bound / difference.
TEST(gauss_legendre_test, rounding_bound_holds_against_the_exact_rule) {
    int above = 0, cases = 0;
    const std::vector<double> d = rounding_bound_ratios<double>(above, cases);
    const std::vector<double> f = rounding_bound_ratios<float>(above, cases);
    EXPECT_EQ(above, 0);
    ASSERT_GT(d.size(), std::size_t(cases / 4));
    ASSERT_GT(f.size(), std::size_t(cases / 4));
    std::printf("rounding bound / rounding, %d cases: double least %.3g median %.3g, float least %.3g median %.3g\n", cases, d.front(),
                d[d.size() / 2], f.front(), f[f.size() / 2]);
}
