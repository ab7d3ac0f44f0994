// gauss_legendre_pieces_test: a piece of a bounded Gauss-Legendre panel integrated on the panel's
// ellipse (gauss_legendre_pieces.hpp).  The panel's ellipse holds no zero of P (the argument
// principle, in long double) and M bounds the speed on it; every piece's estimate bounds its true
// error against the 50-digit reference, in double and float, on the curves chosen to defeat
// estimates; short pieces take few nodes (the point of inheriting the ellipse); the partials a
// guess starts from are close to the reference's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "arcbench/curve_sets.hpp"
#include "arcbench/gauss_legendre_pieces.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {

struct planned {
    std::vector<gauss_legendre_panel<double>> panels;
    std::vector<gauss_legendre_sum<double>> sums;
    std::vector<double> values;
};

planned plan_of(const speed_function<double, 3>& f, double rel) {
    planned p;
    bounded_gauss_legendre(f, 0.0, 1.0, {rel, 0.0}, p.panels, p.sums, &p.values);
    return p;
}

// At most `most` panels of a plan, spread over it (a graded mesh toward a cusp has dozens).
std::vector<std::size_t> some_panels(std::size_t count, std::size_t most) {
    std::vector<std::size_t> out;
    if (count > most && most == 1) return {count / 2};
    for (std::size_t i = 0; i < std::min(count, most); ++i) out.push_back(count <= most ? i : i * (count - 1) / (most - 1));
    return out;
}

std::complex<long double> P_at(const speed_function<double, 3>& f, std::complex<long double> z) {
    std::complex<long double> p = 0;
    for (int i = 0; i < 3; ++i) {
        const std::complex<long double> v = (long double)f.d1[i] + z * ((long double)f.d2[i] + z * (long double)f.d3[i]);
        p += v * v;
    }
    return p;
}

}  // namespace

// On the boundary of every usable panel ellipse (2^14 points), sqrt|P| <= M, and P winds around 0
// no times: no zero inside.  Every random curve's panels have an ellipse.
TEST(gauss_legendre_pieces_test, the_panels_ellipse_holds_no_zero_and_M_bounds_the_speed) {
    int usable = 0, panels = 0, random_unusable = 0;
    for (const auto& nc : test::adversarial_curves(606)) {
        const speed_function<double, 3> f(nc.c);
        for (double rel : {1e-6, 1e-12}) {
            const auto p = plan_of(f, rel);
            for (const auto& panel : p.panels) {
                ++panels;
                const auto e = panel_ellipse_of(f, panel.a, panel.b);
                if (!e.usable()) {
                    random_unusable += nc.name.rfind("random", 0) == 0;
                    continue;
                }
                ++usable;
                const long double c = (panel.a + panel.b) / 2.0L, h = (panel.b - panel.a) / 2.0L;
                const long double A = 1.0L + e.q, B = std::sqrt(e.q * (e.q + 2.0L));
                constexpr int N = 1 << 14;
                long double winding = 0, largest = 0;
                std::complex<long double> previous = P_at(f, c + h * A);
                for (int k = 1; k <= N; ++k) {
                    const long double theta = 2 * std::numbers::pi_v<long double> * k / N;
                    const std::complex<long double> z(c + h * A * std::cos(theta), h * B * std::sin(theta));
                    const auto v = P_at(f, z);
                    winding += std::arg(v / previous);
                    largest = std::max(largest, std::sqrt(std::abs(v)));
                    previous = v;
                }
                EXPECT_LE(largest, (long double)e.M) << nc.name << " panel [" << panel.a << ", " << panel.b << "]";
                EXPECT_LT(std::fabs(winding / (2 * std::numbers::pi_v<long double>)), 0.5L)
                    << nc.name << " panel [" << panel.a << ", " << panel.b << "] q " << e.q;
            }
        }
    }
    std::printf("%d of %d panels have an ellipse\n", usable, panels);
    EXPECT_EQ(random_unusable, 0);
}

// Pieces at both ends of each panel, inside it and across it, from 1e-6 of its width to all of
// it, to an allowance of rel L (y - x) / (b - a) for rel 1e-8 and 1e-13: the estimate is at least
// the true error; converged means the allowance is met.  In float too (rel 1e-4), each float
// curve against its own reference.
TEST(gauss_legendre_pieces_test, piece_estimates_bound_the_true_error) {
    int pieces = 0, below = 0, unmet = 0;
    const std::vector<std::pair<double, double>> spans = {{0, 1e-6}, {0, 0.3}, {0, 1}, {0.77, 1}, {1 - 1e-5, 1}, {0.4, 0.6}, {0.2, 0.2 + 1e-4}};
    for (const auto& nc : test::adversarial_curves(707)) {
        const speed_function<double, 3> f(nc.c);
        const double L = double(checked_reference_arclength(nc.c));
        const auto p = plan_of(f, 1e-12);
        for (std::size_t i : some_panels(p.panels.size(), 3)) {
            const auto& panel = p.panels[i];
            const auto e = panel_ellipse_of(f, panel.a, panel.b, true);
            const double w = panel.b - panel.a;
            for (double rel : {1e-8, 1e-13})
                for (const auto& [s, t] : spans) {
                    const double x = panel.a + s * w, y = t == 1 ? panel.b : panel.a + t * w;
                    if (!(y > x)) continue;
                    const double allowance = rel * L * (y - x) / w;
                    const auto r = piece_gauss_legendre(f, e, x, y, allowance);
                    // (from 0: a piece's own reference has 40 digits of its length, not of L)
                    const double err = std::fabs(
                        double(reference_real(r.value) - (checked_reference_arclength(nc.c, 0, y) - checked_reference_arclength(nc.c, 0, x))));
                    ++pieces;
                    if (!(err <= r.error_estimate) && below++ < 10)
                        ADD_FAILURE() << nc.name << " [" << x << ", " << y << "] rel " << rel << ": error " << err << " above the estimate "
                                      << r.error_estimate;
                    if (r.status == quadrature_status::converged && !(err <= allowance) && unmet++ < 10)
                        ADD_FAILURE() << nc.name << " [" << x << ", " << y << "]: converged with error " << err << " above " << allowance;
                }
        }
    }
    // float: the curve rounded to float, and the reference of that float curve.
    int float_pieces = 0;
    for (const auto& nc : test::adversarial_curves(708)) {
        cubic<float, 3> cf;
        cubic<double, 3> back;
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) cf.p[k][d] = float(nc.c.p[k][d]), back.p[k][d] = double(cf.p[k][d]);
        if (cf.is_point()) continue;
        const speed_function<float, 3> f(cf);
        std::vector<gauss_legendre_panel<float>> panels;
        std::vector<gauss_legendre_sum<float>> sums;
        bounded_gauss_legendre(f, 0.0f, 1.0f, {1e-5f, 0.0f}, panels, sums);
        const double L = double(checked_reference_arclength(back));
        for (std::size_t i : some_panels(panels.size(), 1)) {
            const auto& panel = panels[i];
            const auto e = panel_ellipse_of(f, panel.a, panel.b, true);
            const float w = panel.b - panel.a;
            for (const auto& [s, t] : spans) {
                const float x = panel.a + float(s) * w, y = t == 1 ? panel.b : panel.a + float(t) * w;
                if (!(y > x)) continue;
                const float allowance = float(1e-4 * L) * (y - x) / w;
                const auto r = piece_gauss_legendre(f, e, x, y, allowance);
                const double err = std::fabs(double(reference_real(double(r.value)) -
                                                    (checked_reference_arclength(back, 0, double(y)) - checked_reference_arclength(back, 0, double(x)))));
                ++float_pieces;
                if (!(err <= double(r.error_estimate)) && below++ < 10)
                    ADD_FAILURE() << nc.name << " float [" << x << ", " << y << "]: error " << err << " above the estimate " << r.error_estimate;
                if (r.status == quadrature_status::converged && !(err <= double(allowance)) && unmet++ < 10)
                    ADD_FAILURE() << nc.name << " float [" << x << ", " << y << "]: converged with error " << err << " above " << allowance;
            }
        }
    }
    std::printf("%d double and %d float pieces: %d estimates below the true error, %d converged above the allowance\n", pieces, float_pieces,
                below, unmet);
    EXPECT_EQ(below, 0);
    EXPECT_EQ(unmet, 0);
}

// On random curves at 1e-12, a piece of at most 1e-4 of its panel takes at most 3 nodes (its
// inherited ellipse's rho grows as the panel's width over the piece's), and a piece of half the
// panel no more than the panel's own order plus 4 (the sup-norm bound's constant against the
// variation bound's, which chose the panel's order).
TEST(gauss_legendre_pieces_test, short_pieces_take_few_nodes) {
    std::size_t short_pieces = 0, short_nodes = 0, half_pieces = 0, half_nodes = 0, panel_nodes = 0;
    for (const auto& c : random_beziers(808, 64)) {
        const speed_function<double, 3> f(c);
        const auto p = plan_of(f, 1e-12 / 8);
        double L = 0;
        for (const auto& s : p.sums) L += s.value;
        for (const auto& panel : p.panels) {
            const auto e = panel_ellipse_of(f, panel.a, panel.b);
            const double w = panel.b - panel.a;
            const int n = gauss_legendre_orders[std::size_t(panel.rule)];
            for (double t : {1e-4, 1e-6, 1e-9}) {
                const double x = panel.a + 0.37 * w, y = x + t * w;
                const auto r = piece_gauss_legendre(f, e, x, y, 1e-12 * L / 16 * (y - x) / w);
                EXPECT_LE(r.evaluations, 3u) << "piece of " << t << " of a panel of " << n << " points";
                ++short_pieces, short_nodes += r.evaluations;
            }
            const auto r = piece_gauss_legendre(f, e, panel.a, panel.a + w / 2, 1e-12 * L / 32);
            EXPECT_EQ(r.status, quadrature_status::converged);
            EXPECT_LE(r.evaluations, std::size_t(n + 4));
            ++half_pieces, half_nodes += r.evaluations, panel_nodes += std::size_t(n);
        }
    }
    std::printf("nodes per piece: %.2f for pieces of 1e-4 to 1e-9 of their panel, %.2f for half panels (the panels: %.2f)\n",
                double(short_nodes) / double(short_pieces), double(half_nodes) / double(half_pieces), double(panel_nodes) / double(half_pieces));
}

// The order a piece takes on its panel's ellipse (detail::piece_order) against the bound of
// the file comment in long double, from the same q and M: where an order reports, its bound is at
// least the exact one and within the allowance, and the order below it misses the allowance
// (up to the rounding margins: 1e-3 relative); where some order meets the allowance by that
// margin (and, in float, its bound's denominator is in range), one reports.  In double and
// float, on random curves' panels, pieces of 1e-6 to the whole of their panel.
template <class Real>
void check_piece_orders(int& checked, int& above_two) {
    const std::vector<std::pair<double, double>> spans = {{0, 1e-6}, {0, 1e-3}, {0, 0.3}, {0, 1}, {0.77, 1}, {0.4, 0.6}, {0.2, 0.2 + 1e-2}};
    const std::vector<double> rels = std::is_same_v<Real, float> ? std::vector<double>{1e-3, 1e-5} : std::vector<double>{1e-8, 1e-13};
    for (const auto& c : random_beziers(909, 48)) {
        cubic<Real, 3> cr;
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) cr.p[k][d] = Real(c.p[k][d]);
        const speed_function<Real, 3> f(cr);
        std::vector<gauss_legendre_panel<Real>> panels;
        std::vector<gauss_legendre_sum<Real>> sums;
        bounded_gauss_legendre(f, Real(0), Real(1), {Real(rels.back()), Real(0)}, panels, sums);
        long double L = 0;
        for (const auto& s : sums) L += s.value;
        for (const auto& panel : panels) {
            const auto e = panel_ellipse_of(f, panel.a, panel.b);
            if (!e.usable()) continue;
            const Real w = panel.b - panel.a;
            for (double rel : rels)
                for (const auto& [s, t] : spans) {
                    const Real x = panel.a + Real(s) * w, y = t == 1 ? panel.b : panel.a + Real(t) * w;
                    if (!(y > x)) continue;
                    const Real allowance = Real(rel * double(L)) * (y - x) / w;
                    Real bound = -1;
                    const int i = detail::piece_order(e, x, y, allowance, bound);
                    const long double q = (long double)e.q * ((long double)e.b - e.a) / ((long double)y - x);
                    const long double d = std::min(q + std::sqrt(q * (q + 2)), 65535.0L), rho2 = (1 + d) * (1 + d);
                    const auto exact = [&](std::size_t o) {
                        const int n = gauss_legendre_orders[o];
                        return ((long double)y - x) / 2 * 64 / 15 * e.M * rho2 / ((rho2 - 1) * std::pow(rho2, (long double)n));
                    };
                    const auto in_range = [&](std::size_t o) {
                        return (rho2 - 1) * std::pow(rho2, (long double)gauss_legendre_orders[o]) <= (long double)std::numeric_limits<Real>::max() / 2;
                    };
                    ++checked;
                    if (i >= 0) {
                        EXPECT_GE((long double)bound, exact(std::size_t(i)) * (1 - 1e-12L)) << "order index " << i;
                        EXPECT_LE(bound, allowance);
                        if (i > 0) {
                            EXPECT_GT(exact(std::size_t(i - 1)), (long double)allowance * (1 - 1e-3L)) << "order index " << i << " is not the least";
                        }
                        above_two += i > 1;
                    }
                    for (std::size_t o = 0; o < gauss_legendre_orders.size(); ++o)
                        if (in_range(o) && exact(o) <= (long double)allowance * (1 - 1e-3L)) {
                            EXPECT_GE(i, 0) << "order index " << o << " meets the allowance, none reported (q " << q << ")";
                            if (i >= 0) {
                                EXPECT_LE(std::size_t(i), o);
                            }
                            break;
                        }
                }
        }
    }
}

TEST(gauss_legendre_pieces_test, a_piece_takes_the_least_order_that_meets_its_allowance) {
    int checked = 0, above_two = 0, float_checked = 0, float_above_two = 0;
    check_piece_orders<double>(checked, above_two);
    check_piece_orders<float>(float_checked, float_above_two);
    std::printf("%d double pieces (%d above the two lowest orders), %d float pieces (%d)\n", checked, above_two, float_checked, float_above_two);
    EXPECT_GT(above_two, 0);
    EXPECT_GT(float_above_two, 0);
}

// The partials at the panel's eighths: nondecreasing from 0 to the panel's computed length, and on
// random curves at 1e-12 within 1e-6 of the panel's length of the reference's (the interpolant of
// degree n - 1 through the n node speeds, whose error is about the square root of the rule's).
TEST(gauss_legendre_pieces_test, partials_are_close_guesses) {
    double worst = 0;
    for (const auto& c : random_beziers(909, 24)) {
        const speed_function<double, 3> f(c);
        const auto p = plan_of(f, 1e-12);
        const double* v = p.values.data();
        for (std::size_t i = 0; i < p.panels.size(); ++i) {
            const auto& panel = p.panels[i];
            const auto q = panel_partials_of(panel, v, p.sums[i].value);
            v += gauss_legendre_orders[std::size_t(panel.rule)];
            EXPECT_EQ(q.partial[0], 0.0);
            EXPECT_EQ(q.partial[panel_partial_steps], p.sums[i].value);
            for (int j = 1; j <= panel_partial_steps; ++j) {
                EXPECT_GE(q.partial[std::size_t(j)], q.partial[std::size_t(j - 1)]);
                const double u = panel.a + (panel.b - panel.a) * j / panel_partial_steps;
                const double ref = double(checked_reference_arclength(c, panel.a, u));
                worst = std::max(worst, std::fabs(q.partial[std::size_t(j)] - ref) / p.sums[i].value);
                EXPECT_NEAR(q.speed[std::size_t(j)], c.speed(u), 1e-4 * (std::fabs(c.speed(u)) + p.sums[i].value));
            }
        }
    }
    std::printf("largest partial error: %.3g of the panel's length\n", worst);
    EXPECT_LE(worst, 1e-6);
}
