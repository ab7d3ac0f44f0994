// bound_slack.cpp: where the bounded Gauss-Legendre estimate's slack lies, term by term.  For
// the random set of the default experiment (128 Beziers, seed 1) at relative tolerances 1e-3 to
// 1e-12, in double, every curve is planned as bounded_gauss_legendre plans it (first pass), and
// for every panel of the plan it measures, against the 50-digit reference of the panel:
//   ratio       the panel's truncation bound / its true error at the chosen order n;
//   residual    the share of that bound that is the factorization's residual term (the `fixed`
//               part, 4 h ||f - f0||, which no order reduces) rather than the ellipse term;
//   rho         the Bernstein-ellipse parameter of the winning bound term (the bound falls as
//               rho^-(2n - 1) with the order);
//   rho_true    the rate at which the true error itself falls with the degree, from the errors of
//               the panel's rule and of the ladder's next lower order (where both are above the
//               rounding: 1e3 eps of the panel's length): rho_true > rho means the bound's
//               ellipse is smaller than the convergence shows;
//   constant    the rest of the slack: (bound / true) / (rho_true / rho)^(2n - 1), what the
//               bound's constant (8 M h / (rho - 1), M the sup of |f| on the ellipse) adds;
//   rung        the panel's share of the tolerance / its bound at n (how far below its share
//               the ladder's rounding of n left it);
//   V           where the variation bound wins: its V (the bound on the integral of |f'| along
//               the ellipse E_rho, speed_error_bound.hpp) / that integral, computed in long
//               double from P = |Q'|^2 by the midpoint rule in the angle (2^16 points; against
//               2^20, on the panels at 1e-3 and 1e-12, it moved by a median 0.1%, 0.3% at the
//               90th percentile, at most 17% on one of the 406 panels);
//   V by zeros  the same integral's bound by the triangle inequality alone, |f'| <= (a / 2)
//               sum_j prod_(i != j) |u - zeta_i|^(1/2) |u - zeta_j|^(-1/2) with the computed
//               zeros, over the integral: the least any bound built on the zeros' distances
//               alone can reach;
//   V by arcs   another bound on it: the upper half of E_rho cut into 8 or 16 arcs of equal
//               angle (the lower half is its mirror image, as are the zeros), each factor
//               |u - zeta| bounded on an arc by its value at the arc's midpoint plus the zero's
//               radius and half the arc's length, the singular one by arc length / sqrt(its
//               least distance) or 2 sqrt((pi + 2) arc length), whichever is smaller (the
//               bound of speed_error_bound.hpp, within one arc); over the integral.  It shows
//               what V's closed form leaves to gain, at 8 square roots per arc or more (4
//               distances, 4 products, and the singular terms' own) where the plan's lane takes
//               16 in all;
// and per curve the estimate / true error (the calibration table's ratio) and the part of the
// estimate that is the rounding bound.  Prints medians and the 10th and 90th percentiles.
// Usage: arcbench_bound_slack [reference-cache-file]
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gauss_legendre.hpp"
#include "arcbench/reference.hpp"

using namespace arcbench;

namespace {

struct quantiles {
    double p10, median, p90;
};

quantiles of(std::vector<double> v) {
    if (v.empty()) return {NAN, NAN, NAN};
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::size_t(q * double(v.size() - 1))]; };
    return {at(0.1), at(0.5), at(0.9)};
}

void print(const char* name, double tol, const std::vector<double>& v) {
    const auto q = of(v);
    std::printf("%g,%s,%zu,%.3g,%.3g,%.3g\n", tol, name, v.size(), q.p10, q.median, q.p90);
}

// The zeros of P as a list: each z_k and its conjugate, with its certified radius.
struct zero_list {
    std::array<std::complex<long double>, 4> zeta{};
    std::array<long double, 4> radius{};
    int count = 0;
};

zero_list zeros_of(const speed_zeros<double>& z) {
    zero_list l;
    for (int k = 0; k < z.count; ++k) {
        l.zeta[std::size_t(2 * k)] = {z.re[std::size_t(k)], z.im[std::size_t(k)]};
        l.zeta[std::size_t(2 * k + 1)] = {z.re[std::size_t(k)], -z.im[std::size_t(k)]};
        l.radius[std::size_t(2 * k)] = l.radius[std::size_t(2 * k + 1)] = z.radius[std::size_t(k)];
    }
    l.count = 2 * z.count;
    return l;
}

constexpr long double pi = std::numbers::pi_v<long double>;

// The integral of |f'| along E_rho of [a, b] (f = sqrt(P), |f'| = |P'| / (2 |P|^(1/2))), and its
// bound by the zeros' distances (the file comment, "V by zeros").
struct variation_integrals {
    long double exact = 0, by_zeros = 0;
};

variation_integrals variation_along(const speed_function<double, 3>& f, double a, double b, double rho) {
    using cplx = std::complex<long double>;
    constexpr int points = 1 << 16;
    const long double c = (static_cast<long double>(a) + b) / 2, h = (static_cast<long double>(b) - a) / 2, r = rho;
    const zero_list z = zeros_of(f.zeros);
    const long double step = 2 * pi / points;
    variation_integrals v;
    for (int k = 0; k < points; ++k) {
        const cplx e = std::polar(1.0L, step * (k + 0.5L));
        const cplx u = c + h * (r * e + 1.0L / (r * e)) / 2.0L;
        const long double ds = std::abs(h * (r * e - 1.0L / (r * e)) / 2.0L) * step;
        cplx P = 0, dP = 0;
        for (int i = 0; i < 3; ++i) {
            const long double d1 = f.d1[i], d2 = f.d2[i], d3 = f.d3[i];
            const cplx q = d1 + u * (d2 + u * d3);
            const cplx dq = d2 + 2.0L * u * d3;
            P += q * q;
            dP += 2.0L * q * dq;
        }
        v.exact += std::abs(dP) / (2 * std::sqrt(std::abs(P))) * ds;
        long double sum = 0;
        for (int j = 0; j < z.count; ++j) {
            long double product = 1;
            for (int i = 0; i < z.count; ++i)
                if (i != j) product *= std::sqrt(std::abs(u - z.zeta[std::size_t(i)]));
            sum += product / std::sqrt(std::abs(u - z.zeta[std::size_t(j)]));
        }
        v.by_zeros += f.zeros.scale / 2.0L * sum * ds;
    }
    return v;
}

// "V by arcs" of the file comment, with `arcs` arcs on the upper half of E_rho.
long double variation_by_arcs(const speed_function<double, 3>& f, double a, double b, double rho, int arcs) {
    using cplx = std::complex<long double>;
    const long double c = (static_cast<long double>(a) + b) / 2, h = (static_cast<long double>(b) - a) / 2;
    const long double A = (rho + 1.0L / rho) / 2, B = (rho - 1.0L / rho) / 2, step = pi / arcs;
    const zero_list z = zeros_of(f.zeros);
    long double sum = 0;
    for (int m = 0; m < arcs; ++m) {
        const long double t0 = m * step, t1 = t0 + step, mid = t0 + step / 2;
        // |du / dtheta| = h sqrt(A^2 sin^2 + B^2 cos^2) on the arc, at most with each at its largest.
        const long double sin_max = t0 <= pi / 2 && t1 >= pi / 2 ? 1 : std::max(std::fabs(std::sin(t0)), std::fabs(std::sin(t1)));
        const long double cos_max = std::max(std::fabs(std::cos(t0)), std::fabs(std::cos(t1)));
        const long double length = step * h * std::sqrt(A * A * sin_max * sin_max + B * B * cos_max * cos_max), reach = length / 2;
        const cplx um = c + h * cplx(A * std::cos(mid), B * std::sin(mid));
        std::array<long double, 4> far{}, near{};
        for (int i = 0; i < z.count; ++i) {
            const long double d = std::abs(um - z.zeta[std::size_t(i)]);
            far[std::size_t(i)] = d + z.radius[std::size_t(i)] + reach, near[std::size_t(i)] = d - z.radius[std::size_t(i)] - reach;
        }
        for (int j = 0; j < z.count; ++j) {
            long double product = 1;
            for (int i = 0; i < z.count; ++i)
                if (i != j) product *= far[std::size_t(i)];
            long double singular = 2 * std::sqrt((pi + 2) * length);
            if (near[std::size_t(j)] > 0) singular = std::min(singular, length / std::sqrt(near[std::size_t(j)]));
            sum += std::sqrt(product) * singular;
        }
    }
    return 2 * f.zeros.scale / 2.0L * sum;  // both halves
}

}  // namespace

int main(int argc, char** argv) {
    set_reference_cache_file(argc > 1 ? argv[1] : "arcbench-reference-cache.txt");
    const auto curves = random_beziers(1, 128);
    constexpr int max_degree = 2 * gauss_legendre_max_order - 1;
    const double cap = rho_cap<double>(max_degree);
    std::printf("tolerance,quantity,count,p10,median,p90\n");
    for (double tol : {1e-3, 1e-6, 1e-9, 1e-12}) {
        std::vector<double> ratio, residual, rho, rho_true, constant, rung, curve_ratio, rounding_part, variation, variation_by_zeros, by_8_arcs,
            by_16_arcs;
        for (const auto& c : curves) {
            const scaled_segment<double, 3> form(c);
            const speed_function<double, 3> f(form.s);
            const tolerance<double> t = form.scaled({tol, 0});
            const double allowed = gauss_legendre_allowance(f, 0.0, 1.0, t);
            std::vector<gauss_legendre_panel<double>> panels;
            plan_gauss_legendre(f, 0.0, 1.0, allowed, panels);
            long double total = 0, truth = 0, bounds = 0, rounding = 0;
            for (const auto& p : panels) {
                const auto s = gauss_legendre_panel_sum(f, p);
                const long double ref = static_cast<long double>(reference_arclength(form.s, p.a, p.b).value);
                const double err = double(std::fabs(static_cast<long double>(s.value) - ref));
                total += s.value;
                truth += ref;
                bounds += p.bound;
                rounding += f.rounding_bound(p.a, p.b, s.value);
                const auto terms = planned_terms_of<double, 3>(f, p.a, p.b, cap).t;
                const int n = gauss_legendre_orders[std::size_t(p.rule)], degree = 2 * n - 1;
                // The winning candidate of the bound at this degree.
                int k_best = -1;
                double fixed = 0, rho_best = 0;
                for (int k = 0; k < terms.count; ++k)
                    if (terms.fixed[k] + terms.coef[k] / std::pow(terms.rho[k], degree) <= p.bound * (1 + 1e-12))
                        k_best = k, fixed = terms.fixed[k], rho_best = terms.rho[k];
                if (terms.variation && detail::variation_bound(terms.variation_rho, terms.variation_coef, terms.variation_lead, degree) <= p.bound * (1 + 1e-12))
                    k_best = terms.count, fixed = 0, rho_best = terms.variation_rho;
                const double share = allowed * (p.b - p.a);
                rung.push_back(share / p.bound);
                if (k_best == terms.count) {
                    const double h = (p.b - p.a) / 2;
                    const double V = terms.variation_lead * std::numbers::pi / h / (1 + detail::variation_margin<double>);
                    const auto along = variation_along(f, p.a, p.b, terms.variation_rho);
                    variation.push_back(double(V / along.exact));
                    variation_by_zeros.push_back(double(along.by_zeros / along.exact));
                    by_8_arcs.push_back(double(variation_by_arcs(f, p.a, p.b, terms.variation_rho, 8) / along.exact));
                    by_16_arcs.push_back(double(variation_by_arcs(f, p.a, p.b, terms.variation_rho, 16) / along.exact));
                }
                if (!(err > 0) || k_best < 0) continue;
                ratio.push_back(p.bound / err);
                residual.push_back(fixed / p.bound);
                rho.push_back(rho_best);
                if (p.rule > 0) {
                    auto lower = p;
                    lower.rule = p.rule - 1;
                    const double err_lower = double(std::fabs(static_cast<long double>(gauss_legendre_panel_sum(f, lower).value) - ref));
                    const int degree_lower = 2 * gauss_legendre_orders[std::size_t(lower.rule)] - 1;
                    const double floor = 1e3 * std::numeric_limits<double>::epsilon() * double(ref);
                    if (err > floor && err_lower > err) {
                        const double rate = std::pow(err_lower / err, 1.0 / double(degree - degree_lower));
                        rho_true.push_back(rate);
                        constant.push_back((p.bound / err) / std::pow(rate / rho_best, degree));
                    }
                }
            }
            const double e = double(std::fabs(total - truth));
            if (e > 0) curve_ratio.push_back(double((bounds + rounding) / e));
            rounding_part.push_back(double(rounding / (bounds + rounding)));
        }
        print("estimate/true (per curve)", tol, curve_ratio);
        print("rounding share of the estimate", tol, rounding_part);
        print("panel bound/true", tol, ratio);
        print("residual share of the panel bound", tol, residual);
        print("rho of the bound", tol, rho);
        print("rho_true (the true error's rate)", tol, rho_true);
        print("constant (slack not in the rate)", tol, constant);
        print("share/bound (ladder rounding)", tol, rung);
        print("V / its integral", tol, variation);
        print("V by zeros / its integral", tol, variation_by_zeros);
        print("V by 8 arcs / its integral", tol, by_8_arcs);
        print("V by 16 arcs / its integral", tol, by_16_arcs);
    }
}
