// speed_error_bound_test: the adaptive Gauss-Kronrod method's error is bounded, not estimated
// (speed_error_bound.hpp): on every curve of a class chosen to defeat estimates (hairpins,
// near-cusps, interior cusps at non-dyadic parameters, the hard set, random curves in 2D and 3D),
// for every pair and for relative and absolute tolerances from 1e-3 to 1e-14, the returned
// error estimate is at least the true error against the 50-digit reference, and the tolerance
// is met whenever the status says converged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/reference.hpp"

using namespace arcbench;

namespace {

struct named_curve {
    std::string name;
    cubic<double, 3> c;
};

// x = (t - t0)^2 + eps t, y = (t - t0)^3: minimum speed about eps near t0 (a cusp for eps = 0,
// up to the rounding of the coefficients).
cubic<double, 3> near_cusp(double t0, double eps) {
    cubic<double, 3> c;
    c.p[0] = {t0 * t0, -t0 * t0 * t0, 0};
    c.p[1] = {-2 * t0 + eps, 3 * t0 * t0, 0};
    c.p[2] = {1, -3 * t0, 0};
    c.p[3] = {0, 1, 0};
    return c;
}

std::vector<named_curve> adversarial_curves() {
    std::vector<named_curve> out;
    for (const auto& h : hard_curves()) out.push_back({h.name, h.curve.segments[0]});
    for (double gap : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8})
        out.push_back({"hairpin_" + std::to_string(gap), bezier({0, 0, 0}, {1, 0, 0}, {1, gap, 0}, {0, gap, 0})});
    // A hairpin out of the plane: the quartic's zeros from Aberth-Ehrlich, not the closed form.
    out.push_back({"hairpin_3d_1e-4", bezier({0, 0, 0}, {1, 0, 0.3}, {1, 1e-4, 0.3}, {0, 1e-4, 0})});
    for (double t0 : {0.3, 1.0 / 3.0, 0.7123}) out.push_back({"cusp_at_" + std::to_string(t0), near_cusp(t0, 0)});
    for (double eps : {1e-3, 1e-6, 1e-9}) out.push_back({"near_cusp_" + std::to_string(eps), near_cusp(0.41, eps)});
    const auto r3 = random_beziers(101, 24);
    for (std::size_t i = 0; i < r3.size(); ++i) {
        out.push_back({"random3_" + std::to_string(i), r3[i]});
        cubic<double, 3> flat = r3[i];
        for (auto& p : flat.p) p[2] = 0;
        out.push_back({"random2_" + std::to_string(i), flat});
    }
    return out;
}

}  // namespace

// The claim itself, every pair, both kinds of tolerance, double.  Also counts what the statuses
// say, so that a method that gave up everywhere would not pass: at 1e-10 and looser, every curve
// converges.
TEST(speed_error_bound_test, estimate_bounds_the_true_error_on_every_curve_and_pair) {
    const auto curves = adversarial_curves();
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
    int below = 0, unmet = 0, cases = 0, converged = 0;
    for (const auto& nc : adversarial_curves()) {
        const cubic<float, 3> cf = nc.c.cast<float>();
        const reference_real ref = checked_reference_arclength(cf.cast<double>());
        const double L = double(ref);
        for (int points : {15, 61})
            for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
                arclength_options<float> o;
                o.method = arclength_method::gauss;
                o.rule_points = points;
                o.tol = {float(tol), 0.0f};
                const auto r = segment_arclength(cf, o);
                const double err = std::fabs(double(reference_real(double(r.value)) - ref));
                ++cases;
                converged += r.status == quadrature_status::converged;
                if (!(double(r.error_estimate) >= err) && below++ < 10)
                    ADD_FAILURE() << nc.name << " float pair " << points << " tol " << tol << ": error " << err << " above "
                                  << r.error_estimate;
                if (r.status == quadrature_status::converged && !(err <= tol * L) && unmet++ < 10)
                    ADD_FAILURE() << nc.name << " float pair " << points << " tol " << tol << ": converged with error " << err;
            }
    }
    std::printf("float: %d cases, %d converged\n", cases, converged);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
    EXPECT_GT(converged, cases / 4);
}

// One panel at a time, without the adaptive driver: the bound of gauss_kronrod_rule on random
// sub-panels of random and adversarial curves is at least the rule's true error there.
TEST(speed_error_bound_test, each_panel_bound_holds) {
    std::mt19937_64 rng(7);
    auto uniform = [&] { return double(rng() >> 11) * 0x1.0p-53; };
    const auto curves = adversarial_curves();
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
