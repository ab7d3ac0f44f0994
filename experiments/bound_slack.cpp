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
// and per curve the estimate / true error (the calibration table's ratio) and the part of the
// estimate that is the rounding bound.  Prints medians and the 10th and 90th percentiles.
// Usage: arcbench_bound_slack [reference-cache-file]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

}  // namespace

int main(int argc, char** argv) {
    set_reference_cache_file(argc > 1 ? argv[1] : "arcbench-reference-cache.txt");
    const auto curves = random_beziers(1, 128);
    constexpr int max_degree = 2 * gauss_legendre_max_order - 1;
    const double cap = rho_cap<double>(max_degree);
    std::printf("tolerance,quantity,count,p10,median,p90\n");
    for (double tol : {1e-3, 1e-6, 1e-9, 1e-12}) {
        std::vector<double> ratio, residual, rho, rho_true, constant, rung, curve_ratio, rounding_part;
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
    }
}
