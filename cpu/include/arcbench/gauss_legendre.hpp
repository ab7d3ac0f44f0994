// gauss_legendre.hpp: the arclength of one segment by Gauss-Legendre rules whose panels and
// orders are chosen a priori from the speed's complex zeros, with a proven error bound and no
// trial evaluations: bounded_gauss_legendre.
//
// The plan.  The speed f(u) = |Q'(u)| is factored once (speed_function: f = a |u - z_1| |u - z_2|
// up to a rigorous residual, speed_error_bound.hpp).  For a panel [a, b], speed_bound_terms
// gives the proven bound of a symmetric positive-weight rule exact to degree d as a function of
// d: the variation bound h V rho^-(d + 1) / (pi (d + 1) (1 - rho^-2)) (times 2 + 2 / ((d + 1)^2
// - 1)) on the Bernstein ellipse through the nearest certified zero, which is what wins on
// nearly every panel; the Chebyshev-truncation bound 8 M h rho^-d / (rho - 1) on the ellipses
// that avoid the kept zeros (Trefethen, "Approximation Theory and Approximation Practice", SIAM
// 2013, Theorem 8.2), with the zeros projected onto the real axis or the double-pair quadratic
// where that is smaller; and 2 h sup f.  The n-point Gauss-Legendre rule is symmetric with
// positive weights and degree 2n - 1, so the least n of the ladder below with bound(2n - 1) <=
// the panel's share of the tolerance (its share of the width) is found by binary search
// (order_for; the bound falls with n).  A panel that no order of the ladder can bound is split: at the real part of
// the zero nearest to it when that lies well inside, else a fifth of the way from the end nearest
// to that zero, so that panels grade geometrically toward cusps, near-cusps and hairpins
// (hp-quadrature; e.g. Schwab, "p- and hp-Finite Element Methods", 1998, ch. 4) and stay few
// where the zeros are far.  Only then is f evaluated: once per node of the chosen panels.
//
// The tolerance.  max(absolute, relative |I|) needs |I| before it is computed: the plan is made
// for relative * L0 with L0 = max(|Q(b) - Q(a)|, 2 h |Q'(c)|), a lower bound of the length and
// its midpoint estimate (one speed evaluation), and when the bound then exceeds what |I|
// allows, planned again for half of what the computed |I| allows (counted in the evaluations).
//
// The estimate.  The returned error estimate is the sum of the panels' proven truncation bounds
// and their rounding bounds (speed_rounding_bound, which covers nodes, the speed, a square root
// off by up to 5 ulps, and the compensated weighted sum): it bounds the true error of the
// computed value.  converged means it is within the tolerance; roundoff_limited that it is not
// because of what splitting cannot reduce (the rounding bound, or the factorization's residual
// 4 h ||f - f0||, which like the tolerance's share is proportional to the width); max_depth
// that the panel cap or the smallest panel width was reached first.  The estimate bounds the
// error in every case.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/legendre.hpp>

#include "arcbench/cubic.hpp"
#include "arcbench/quadrature_result.hpp"
#include "arcbench/speed_error_bound.hpp"

namespace arcbench {

// The orders tried, from the cheapest; degree 2n - 1.
inline constexpr std::array<int, 14> gauss_legendre_orders = {2, 3, 4, 5, 6, 7, 8, 10, 12, 14, 16, 20, 24, 30};
inline constexpr int gauss_legendre_max_order = 30;
// The fixed rule (method gauss-legendre, --n) takes any order up to this.
inline constexpr int gauss_legendre_max_fixed_order = 64;
// At most this many panels per segment (a mesh graded toward two cusps to double precision takes
// about 2 x 40).
inline constexpr int gauss_legendre_max_panels = 256;
// ... and at most this many nested splits (each leaves at most 4/5 of the panel).
inline constexpr int gauss_legendre_max_depth = 64;

// The n-point rule on [-1, 1]: nodes and weights, computed in long double (Boost.Math's gauss,
// its tables or its Legendre zeros) and rounded once to Real.
template <class Real>
struct gauss_legendre_rule {
    int n = 0;
    Real x[gauss_legendre_max_fixed_order], w[gauss_legendre_max_fixed_order];
};

namespace detail {

template <class Real, unsigned N>
gauss_legendre_rule<Real> make_gauss_legendre_rule() {
    using rule = boost::math::quadrature::gauss<long double, N>;
    const auto& ax = rule::abscissa();
    const auto& wt = rule::weights();
    gauss_legendre_rule<Real> r;
    r.n = int(N);
    // The half-rule (abscissa >= 0, the centre first for odd N), mirrored, in increasing order.
    int k = 0;
    for (int i = int(ax.size()) - 1; i >= 0; --i) {
        if (ax[std::size_t(i)] == 0) continue;
        r.x[k] = Real(-ax[std::size_t(i)]), r.w[k] = Real(wt[std::size_t(i)]), ++k;
    }
    for (std::size_t i = 0; i < ax.size(); ++i) r.x[k] = Real(ax[i]), r.w[k] = Real(wt[i]), ++k;
    return r;
}

template <class Real, std::size_t... I>
std::array<gauss_legendre_rule<Real>, sizeof...(I)> make_gauss_legendre_ladder(std::index_sequence<I...>) {
    return {make_gauss_legendre_rule<Real, unsigned(gauss_legendre_orders[I])>()...};
}

}  // namespace detail

// The n-point rule for any 1 <= n <= gauss_legendre_max_fixed_order: the zeros of the Legendre
// polynomial P_n and the weights 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz and Stegun 25.4.29), in
// long double by Boost.Math, rounded once; built once per order.  Throws std::invalid_argument
// for other n.
template <class Real>
const gauss_legendre_rule<Real>& gauss_legendre_rule_of(int n) {
    if (n < 1 || n > gauss_legendre_max_fixed_order)
        throw std::invalid_argument("gauss-legendre needs 1 <= n <= " + std::to_string(gauss_legendre_max_fixed_order) + " points, got " +
                                    std::to_string(n));
    static const auto rules = [] {
        std::array<gauss_legendre_rule<Real>, gauss_legendre_max_fixed_order + 1> r{};
        for (int m = 1; m <= gauss_legendre_max_fixed_order; ++m) {
            const std::vector<long double> zeros = boost::math::legendre_p_zeros<long double>(m);  // >= 0, ascending
            auto& rule = r[std::size_t(m)];
            rule.n = m;
            int k = 0;
            auto weight = [m](long double x) {
                const long double d = boost::math::legendre_p_prime(m, x);
                return 2 / ((1 - x * x) * d * d);
            };
            for (int i = int(zeros.size()) - 1; i >= 0; --i)
                if (zeros[std::size_t(i)] != 0) rule.x[k] = Real(-zeros[std::size_t(i)]), rule.w[k] = Real(weight(zeros[std::size_t(i)])), ++k;
            for (long double z : zeros) rule.x[k] = Real(z), rule.w[k] = Real(weight(z)), ++k;
        }
        return r;
    }();
    return rules[std::size_t(n)];
}

// The rules of gauss_legendre_orders, built once.
template <class Real>
const std::array<gauss_legendre_rule<Real>, gauss_legendre_orders.size()>& gauss_legendre_ladder() {
    static const auto ladder = detail::make_gauss_legendre_ladder<Real>(std::make_index_sequence<gauss_legendre_orders.size()>{});
    return ladder;
}

// A panel's bound terms, the best bound the largest order reaches, and whether the terms are all
// the candidates (full) or the variation bound alone, which a plan tries first: it needs only
// the zeros, and it is the smallest on nearly every panel.
template <class Real>
struct planned_terms {
    speed_bound_terms<Real> t;
    Real best;  // t.bound(2N - 1)
    bool full;
};

template <class Real, int Dim>
planned_terms<Real> planned_terms_of(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const Real& cap, bool full) {
    planned_terms<Real> p;
    p.full = full;
    if (!full) {
        p.t = speed_variation_terms_of(f.zeros, a, b, cap);
        p.full = !p.t.variation;
    }
    if (p.full) p.t = speed_bound_terms_of<Real, Dim>(f.d1, f.d2, f.d3, f.zeros, a, b, cap);
    p.best = p.t.bound(2 * gauss_legendre_max_order - 1);
    return p;
}

namespace detail {

// log(k0 / (2 + 2 / (k0^2 - 1))) for k0 = 2n, n on the ladder: the variation bound at order n is
// coef rho^-k0 / exp(this).
template <class Real>
const std::array<Real, gauss_legendre_orders.size()>& variation_log_divisors() {
    static const auto table = [] {
        std::array<Real, gauss_legendre_orders.size()> t{};
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double k0 = 2.0 * gauss_legendre_orders[i];
            t[i] = Real(std::log(k0 / (2 + 2 / (k0 * k0 - 1))));
        }
        return t;
    }();
    return table;
}

}  // namespace detail

// The least order of the ladder (an index) whose proven bound t.bound(2n - 1) is at most
// `allowance`, or -1 when none is.  For the variation bound alone, from logarithms (one per
// panel and allowance), confirmed by the bound itself (the logarithms round); for all the
// candidates, a binary search, since the bound falls with the order.
template <class Real>
int order_for(const planned_terms<Real>& p, const Real& allowance) {
    using std::log;
    constexpr int last = int(gauss_legendre_orders.size()) - 1;
    if (!(p.best <= allowance)) return -1;
    const auto order = [](int i) { return 2 * gauss_legendre_orders[std::size_t(i)] - 1; };
    if (!p.full) {
        const Real target = log(p.t.variation_coef / allowance), log_rho = log(p.t.variation_rho);
        const auto& divisor = detail::variation_log_divisors<Real>();
        int i = 0;
        while (i < last && Real(2 * gauss_legendre_orders[std::size_t(i)]) * log_rho + divisor[std::size_t(i)] < target) ++i;
        if (i > 0 && p.t.bound(order(i - 1)) <= allowance) return i - 1;
        while (i < last && !(p.t.bound(order(i)) <= allowance)) ++i;
        return i;
    }
    int lo = 0, hi = last;  // bound(hi) <= allowance
    while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (p.t.bound(order(mid)) <= allowance) hi = mid;
        else lo = mid + 1;
    }
    return hi;
}

// One planned panel: [a, b], its rule (an index into the ladder), its truncation bound.
template <class Real>
struct gauss_legendre_panel {
    Real a, b;
    int rule;
    Real bound;
};

// How a plan ended: every panel meets its share, or some panel could not and splitting it would
// not bound it better (what is left is the factorization's residual), or the panel cap or the
// smallest width stopped a split.  In the last two cases the panels still carry their proven bounds.
enum class plan_outcome { met, floor, cap };

// The plan of [a, b] for an absolute allowance `allowed` (shared among panels by width): the
// panels in increasing order.
template <class Real, int Dim>
plan_outcome plan_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const Real& allowed,
                                 std::vector<gauss_legendre_panel<Real>>& panels) {
    using std::abs;
    using std::sqrt;
    constexpr int max_degree = 2 * gauss_legendre_max_order - 1;
    static const Real cap = rho_cap<Real>(max_degree);
    const Real density = allowed / (b - a);
    const Real min_width = Real(64) * std::numeric_limits<Real>::epsilon() * (abs(a) > abs(b) ? abs(a) : abs(b));
    panels.clear();
    plan_outcome outcome = plan_outcome::met;
    // Depth-first, left panel first, so the panels come out in increasing order; a pending panel
    // carries its bound terms once they are known.
    struct pending {
        Real a, b;
        planned_terms<Real> t;
    };
    auto terms = [&](const Real& lo, const Real& hi, bool full) { return planned_terms_of<Real, Dim>(f, lo, hi, cap, full); };
    pending stack[gauss_legendre_max_depth + 2];  // depth first: at most one pending panel per level
    int top = 0;
    stack[top++] = {a, b, terms(a, b, false)};
    while (top > 0) {
        pending p = stack[--top];
        const Real share = density * (p.b - p.a);
        // Where the variation bound alone cannot meet the share, the split is tried first on
        // it; every candidate only where the split does not reduce it (planned_terms_of computes
        // them at once where the variation bound does not apply).
        int order = order_for(p.t, share);
        bool accept = order >= 0;
        planned_terms<Real> left, right;
        Real split(0);
        if (!accept) {
            if (int(panels.size()) + top + 2 > gauss_legendre_max_panels || top >= gauss_legendre_max_depth || !(p.b - p.a > min_width)) {
                accept = true;
                outcome = plan_outcome::cap;
            } else {
                // Split toward the zero nearest to the panel (the smallest ellipse through it), or
                // in half; when the halves together bound no better than the whole (what is left
                // is the factorization's residual), the panel is at its floor.
                const Real c = (p.a + p.b) / Real(2), h = (p.b - p.a) / Real(2), margin = (p.b - p.a) / Real(5);
                Real nearest = std::numeric_limits<Real>::infinity();
                split = c;
                for (int k = 0; k < f.zeros.count; ++k) {
                    const Real wx = (f.zeros.re[k] - c) / h, wy = f.zeros.im[k] / h;
                    const Real axis = sqrt((wx - Real(1)) * (wx - Real(1)) + wy * wy) + sqrt((wx + Real(1)) * (wx + Real(1)) + wy * wy);
                    if (!(axis < nearest)) continue;
                    nearest = axis;
                    const Real x = f.zeros.re[k];
                    if (x > p.a + margin && x < p.b - margin) split = x;
                    else split = x <= c ? p.a + margin : p.b - margin;
                }
                if (!(split > p.a && split < p.b)) split = c;
                left = terms(p.a, split, false), right = terms(split, p.b, false);
                if (!(left.best + right.best < Real(0.9) * p.t.best) && !p.t.full) {
                    // The variation bound does not fall with the split: every candidate, here
                    // first, for the halves if this panel's cannot meet its share.
                    p.t = terms(p.a, p.b, true);
                    order = order_for(p.t, share);
                    if (order >= 0) {
                        panels.push_back({p.a, p.b, order, p.t.t.bound(2 * gauss_legendre_orders[std::size_t(order)] - 1)});
                        continue;
                    }
                }
                if (!(left.best + right.best < Real(0.9) * p.t.best)) left = terms(p.a, split, true), right = terms(split, p.b, true);
                if (!(left.best + right.best < Real(0.9) * p.t.best)) {
                    accept = true;
                    if (outcome == plan_outcome::met) outcome = plan_outcome::floor;
                }
            }
        }
        if (accept) {
            const int rule = order >= 0 ? order : int(gauss_legendre_orders.size()) - 1;
            panels.push_back({p.a, p.b, rule, p.t.t.bound(2 * gauss_legendre_orders[std::size_t(rule)] - 1)});
            continue;
        }
        stack[top++] = {split, p.b, right};
        stack[top++] = {p.a, split, left};
    }
    return outcome;
}

// The plan's first allowance (file comment, "The tolerance"): relative * L0, L0 = max(chord,
// midpoint estimate), or the absolute tolerance if larger; one speed evaluation.
template <class Real, int Dim>
Real gauss_legendre_allowance(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const tolerance<Real>& tol) {
    using std::sqrt;
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    Real chord2(0);
    for (int i = 0; i < Dim; ++i) {
        // Q(b) - Q(a) = d1 (b - a) + d2 (b^2 - a^2) / 2 + d3 (b^3 - a^3) / 3
        const Real d = f.d1[i] * (b - a) + f.d2[i] * (b * b - a * a) / Real(2) + f.d3[i] * (b * b * b - a * a * a) / Real(3);
        chord2 += d * d;
    }
    const Real chord = sqrt(chord2), mid = Real(2) * h * f(c);
    const Real allowed = tol.relative * (chord > mid ? chord : mid);
    return tol.absolute > allowed ? tol.absolute : allowed;
}

// One panel's rule applied: h sum w_k f(x_k) and h sum w_k |f(x_k)|, each summed with
// compensation (the GLSL twin is shaders/gauss_legendre.comp's main).
template <class Real>
struct gauss_legendre_sum {
    Real value, resabs;
};

template <class Real, int Dim>
gauss_legendre_sum<Real> gauss_legendre_panel_sum(const speed_function<Real, Dim>& f, const gauss_legendre_panel<Real>& p,
                                                  const gauss_legendre_rule<Real>* fixed = nullptr) {
    using std::abs;
    const auto& rule = fixed ? *fixed : gauss_legendre_ladder<Real>()[std::size_t(p.rule)];
    const Real pc = (p.a + p.b) / Real(2), ph = (p.b - p.a) / Real(2);
    Real x[gauss_legendre_max_fixed_order], fv[gauss_legendre_max_fixed_order];
    for (int i = 0; i < rule.n; ++i) x[i] = pc + ph * rule.x[i];
    f(x, fv, rule.n);
    compensated_sum<Real> s, s_abs;
    for (int i = 0; i < rule.n; ++i) s.add(rule.w[i] * fv[i]), s_abs.add(rule.w[i] * abs(fv[i]));
    return {s.value() * ph, s_abs.value() * ph};
}

// The result of one pass from its plan and its panels' sums (in the plan's order): the value,
// the estimate (truncation bounds plus rounding bounds), the status; `evaluations` is the work
// so far.  Returns false, with `allowed` lowered, when the first pass must be planned again
// (file comment, "The tolerance").
template <class Real, int Dim>
bool finish_gauss_legendre(const speed_function<Real, Dim>& f, std::type_identity_t<std::span<const gauss_legendre_panel<Real>>> panels,
                           std::type_identity_t<std::span<const gauss_legendre_sum<Real>>> sums, plan_outcome outcome, const tolerance<Real>& tol,
                           int pass, Real& allowed, quadrature_result<Real>& r) {
    using std::abs;
    compensated_sum<Real> total, truncation, rounding;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        total.add(sums[i].value);
        truncation.add(panels[i].bound);
        rounding.add(f.rounding_bound(panels[i].a, panels[i].b, sums[i].resabs));
    }
    r.value = total.value();
    r.subdivisions = panels.size() - 1;
    r.error_estimate = truncation.value() + rounding.value();
    Real wanted = tol.relative * abs(r.value);
    if (tol.absolute > wanted) wanted = tol.absolute;
    if (r.error_estimate <= wanted) {
        r.status = quadrature_status::converged;
    } else if (outcome == plan_outcome::cap) {
        r.status = quadrature_status::max_depth;
    } else if (outcome == plan_outcome::floor || !(rounding.value() < wanted) || pass > 0) {
        r.status = quadrature_status::roundoff_limited;
    } else {
        // The plan's allowance assumed more length than there is: plan for what there is.
        allowed = (wanted - rounding.value()) / Real(2);
        return false;
    }
    return true;
}

// The fixed n-point Gauss-Legendre rule on the whole of [a, b], without error control: the
// strategy of the bezier-js library (n = 24; Kamermans, "A Primer on Bezier Curves", section
// "Arc length").  Its error estimate is nevertheless the proven bound of the panel for degree
// 2n - 1 (speed_bound_terms) plus the rounding bound, so it bounds the true error; the status is
// not_adaptive.
template <class Real, int Dim>
quadrature_result<Real> fixed_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b, int n) {
    const auto& rule = gauss_legendre_rule_of<Real>(n);
    quadrature_result<Real> r;
    r.status = quadrature_status::not_adaptive;
    if (!(b > a)) return r;
    static const Real cap = rho_cap<Real>(2 * gauss_legendre_max_fixed_order - 1);
    const auto t = speed_bound_terms_of<Real, Dim>(f.d1, f.d2, f.d3, f.zeros, a, b, cap);
    const gauss_legendre_panel<Real> panel{a, b, -1, t.bound(2 * n - 1)};
    const auto s = gauss_legendre_panel_sum(f, panel, &rule);
    r.value = s.value;
    r.error_estimate = panel.bound + f.rounding_bound(a, b, s.resabs);
    r.evaluations = std::size_t(n);
    return r;
}

// The length of the speed f over [a, b] to max(tol.absolute, tol.relative |I|) (file comment).
template <class Real, int Dim>
quadrature_result<Real> bounded_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b,
                                               const tolerance<Real>& tol) {
    quadrature_result<Real> r;
    r.status = quadrature_status::converged;
    if (!(b > a)) return r;
    Real allowed = gauss_legendre_allowance(f, a, b, tol);
    r.evaluations = 1;
    thread_local std::vector<gauss_legendre_panel<Real>> panels;  // kept: no allocation per call
    thread_local std::vector<gauss_legendre_sum<Real>> sums;
    for (int pass = 0;; ++pass) {
        const plan_outcome outcome = plan_gauss_legendre(f, a, b, allowed, panels);
        sums.clear();
        for (const auto& p : panels) {
            sums.push_back(gauss_legendre_panel_sum(f, p));
            r.evaluations += std::size_t(gauss_legendre_orders[std::size_t(p.rule)]);
        }
        if (finish_gauss_legendre(f, panels, sums, outcome, tol, pass, allowed, r)) break;
    }
    return r;
}

}  // namespace arcbench
