// gauss_legendre.hpp: the arclength of one segment by Gauss-Legendre rules whose panels and
// orders are chosen a priori from the speed's complex zeros, with a proven error bound and no
// trial evaluations: bounded_gauss_legendre.
//
// The plan.  The speed f(u) = |Q'(u)| is factored once (speed_function: f = a |u - z_1| |u - z_2|
// up to a rigorous residual, speed_error_bound.hpp).  For a panel [a, b], speed_bound_terms
// gives the proven bound of the n-point Gauss-Legendre rule, of degree d = 2n - 1, as a function
// of d: the variation bound (h V / pi) rho^-2n S_n(rho^-2) on the Bernstein ellipse through the
// nearest certified zero, S_n summing the rule's own errors on the Chebyshev polynomials past its
// degree (gauss_legendre_rule.hpp), which is what wins on nearly every panel; the
// Chebyshev-truncation bound 8 M h rho^-d / (rho - 1) on the ellipses
// that avoid the kept zeros (Trefethen, "Approximation Theory and Approximation Practice", SIAM
// 2013, Theorem 8.2), with the zeros projected onto the real axis or the double-pair quadratic
// where that is smaller; and 2 h sup f.  The n-point Gauss-Legendre rule is symmetric with
// positive weights and degree 2n - 1, so the least n of the ladder below with bound(2n - 1) <=
// the panel's share of the tolerance (its share of the width) is found: the planner's lanes scan
// the ladder from the cheapest order, order_for (every candidate) searches it by bisection, since
// the bound falls with n.  A panel that no order of the ladder can bound is split: at the real part of
// the zero nearest to it when that lies well inside, else a fifth of the way from the end nearest
// to that zero, so that panels grade geometrically toward cusps, near-cusps and hairpins
// (hp-quadrature; e.g. Schwab, "p- and hp-Finite Element Methods", 1998, ch. 4) and stay few
// where the zeros are far.  Only then is f evaluated: once per node of the chosen panels.
// gauss_legendre_planner makes the plans of many segments at once, round by round, with the
// variation bound and the order of every waiting panel computed one SIMD lane per panel; a
// segment's plan is the same, bit for bit, in any batch (plan_gauss_legendre is a batch of one).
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

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
#include "arcbench/gauss_legendre_rule.hpp"
#include "arcbench/quadrature_result.hpp"
#include "arcbench/speed_error_bound.hpp"

namespace arcbench {

// The orders tried, from the cheapest; degree 2n - 1.  A ladder to 56 points (30, 40, 56 at the
// top) plans fewer, larger panels: in two pairs of runs of a build of each ladder, alternated
// (`arcbench_benchmarks --benchmark_filter='^arclength/method:gauss-legendre-bounded/tol:1e-12/set:(random|random2d|hard)/threads:1'
// --benchmark_min_time=0.3 --benchmark_repetitions=3`, medians), it was 6% and 17% faster on
// the random set, 20% and 46% on random2d and -0.5% and 9% on the hard set, but its
// estimate's median ratio to the true error on the random curves at 1e-12 (gauss_legendre_test)
// grew 2.7-fold, the larger orders overshooting their panels' shares.  The estimate's
// calibration is kept.
inline constexpr std::array<int, 14> gauss_legendre_orders = {2, 3, 4, 5, 6, 7, 8, 10, 12, 14, 16, 20, 24, 30};
inline constexpr int gauss_legendre_max_order = 30;
// At most this many panels per segment (a mesh graded toward two cusps to double precision takes
// about 2 x 40).
inline constexpr int gauss_legendre_max_panels = 256;
// ... and at most this many nested splits (each leaves at most 4/5 of the panel).
inline constexpr int gauss_legendre_max_depth = 64;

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

// The rules of gauss_legendre_orders, built once.
template <class Real>
const std::array<gauss_legendre_rule<Real>, gauss_legendre_orders.size()>& gauss_legendre_ladder() {
    static const auto ladder = detail::make_gauss_legendre_ladder<Real>(std::make_index_sequence<gauss_legendre_orders.size()>{});
    return ladder;
}

// A panel's bound terms, the best bound the largest order reaches, and whether the terms are all
// the candidates: what a plan computes where the variation bound alone (computed first, one SIMD
// lane per panel: it needs only the zeros, and it is the smallest on nearly every panel) does not
// apply or does not fall with a split.
template <class Real>
struct planned_terms {
    speed_bound_terms<Real> t;
    Real best;  // t.bound(2N - 1)
};

// Every candidate of the bound on [a, b]; the variation terms `known` where given.
template <class Real, int Dim>
planned_terms<Real> planned_terms_of(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const Real& cap,
                                     const known_variation<Real>* known = nullptr) {
    planned_terms<Real> p;
    p.t = speed_bound_terms_of<Real, Dim>(f.d1, f.d2, f.d3, f.zeros, a, b, cap, known);
    p.best = p.t.bound(2 * gauss_legendre_max_order - 1);
    return p;
}

// The least order of the ladder (an index) whose proven bound t.bound(2n - 1) is at most
// `allowance`, or -1 when none is: a binary search, since the bound falls with the order.
template <class Real>
int order_for(const planned_terms<Real>& p, const Real& allowance) {
    constexpr int last = int(gauss_legendre_orders.size()) - 1;
    if (!(p.best <= allowance)) return -1;
    int lo = 0, hi = last;  // bound(hi) <= allowance
    while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (p.t.bound(2 * gauss_legendre_orders[std::size_t(mid)] - 1) <= allowance) hi = mid;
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

// One segment to plan: its speed, [a, b] and the absolute allowance, shared among its panels
// by width.
template <class Real, int Dim>
struct gauss_legendre_plan_request {
    const speed_function<Real, Dim>* f;
    Real a, b, allowed;
};

// A segment's part of a plan: its panels are panels[first, first + count), in increasing order.
struct gauss_legendre_plan_span {
    std::uint32_t first = 0, count = 0;
    plan_outcome outcome = plan_outcome::met;
};

// Segments planned together by gauss_legendre_planner (its working set then stays in cache; the
// more segments, the fuller the vectors of a round's later, smaller groups), and the unit of the
// batch's largest blocks (gauss_legendre_batch_block, gauss_legendre_batch.hpp).  Measured with
// the batch's blocks, in two alternated runs of a build of each (`arcbench_benchmarks
// --benchmark_filter='^arclength/method:gauss-legendre-bounded/tol:1e-12/set:(random|random2d|hard)/threads:(1|2)/'
// --benchmark_min_time=0.2`, curves/s): 128 per plan and up to 512 per batch block against 32
// and 128, random, 1 and 2 threads, 4.43 and 4.45 M against 4.06 and 4.33 M, 8.69 and 8.59 M
// against 8.28 and 8.39 M; random2d 4.10 and 4.17 M against 4.01 and 4.03 M; hard 3.07 and
// 3.13 M against 2.98 and 3.03 M.
inline constexpr std::size_t gauss_legendre_block = 128;

// The plan of many segments at once (file comment, "The plan"), round by round: every panel waiting
// in a round gets its variation bound and its order one SIMD lane per panel (variation_lane; the
// order by a scan of the ladder, every lane at once), and only then, panel by panel, is it
// accepted or split; the halves of a split wait for the next round.  Every candidate of the bound
// is computed only where the variation bound does not apply (then, with the order, one SIMD lane
// per panel too: full_terms_of_group) or where a split does not reduce it (full_terms).
// A segment's panels, its decisions and every bit of their bounds depend on that segment alone (a
// lane's operations do not depend on the other lanes, and its panels are decided in an order of
// its own), so plan_gauss_legendre, one segment, gives the same plan as any batch that holds it.
// The scan costs less than the bisection it replaced, whose ladder factors each lane gathered
// (`baseline/gauss_legendre_plan`, alternated runs: 7.04 and 7.21 M curves/s against 4.95 and
// 5.26 M on the random set, 4.45 and 5.39 M against 3.77 and 4.18 M on random2d; the same
// evaluations per curve on both sets).
// Not thread-safe; one per thread.
template <class Real, int Dim>
class gauss_legendre_planner {
public:
    // Appends every request's panels to `panels`; spans[i] says where request i's lie.
    void plan(std::span<const gauss_legendre_plan_request<Real, Dim>> requests, std::vector<gauss_legendre_panel<Real>>& panels,
              std::span<gauss_legendre_plan_span> spans) {
        for (std::size_t i = 0; i < requests.size(); i += gauss_legendre_block) {
            const std::size_t k = std::min(gauss_legendre_block, requests.size() - i);
            plan_block(requests.subspan(i, k), panels, spans.subspan(i, k));
        }
    }

private:
    void plan_block(std::span<const gauss_legendre_plan_request<Real, Dim>> requests, std::vector<gauss_legendre_panel<Real>>& panels,
                    std::span<gauss_legendre_plan_span> spans) {
        using std::abs;
        requests_ = requests;
        const std::size_t m = requests.size();
        segments_.assign(m, {});
        nodes_.clear(), parents_.clear(), accepted_.clear(), full_.clear();
        for (std::size_t i = 0; i < m; ++i) {
            const auto& q = requests[i];
            auto& s = segments_[i];
            s.density = q.allowed / (q.b - q.a);
            s.min_width = Real(64) * std::numeric_limits<Real>::epsilon() * (abs(q.a) > abs(q.b) ? abs(q.a) : abs(q.b));
            s.live = 1;
            waiting(nodes_, q.a, q.b, std::uint32_t(i), 0);
        }
        for (bool roots = true; !nodes_.empty(); roots = false) {
            terms_of_round();
            next_.clear(), next_parents_.clear();
            if (roots) {
                for (auto& n : nodes_) decide(n);
            } else {
                for (std::size_t j = 0; j < parents_.size(); ++j) resolve(parents_[j], nodes_[2 * j], nodes_[2 * j + 1]);
            }
            std::swap(nodes_, next_), std::swap(parents_, next_parents_);
        }
        // Each segment's panels, in increasing order (they tile [a, b]).
        std::vector<std::uint32_t>& start = start_;
        start.assign(m + 1, 0);
        for (const auto& p : accepted_) ++start[p.curve + 1];
        for (std::size_t i = 0; i < m; ++i) start[i + 1] += start[i];
        const std::size_t base = panels.size();
        panels.resize(base + accepted_.size());
        for (std::size_t i = 0; i < m; ++i) spans[i] = {std::uint32_t(base + start[i]), start[i + 1] - start[i], segments_[i].outcome};
        for (const auto& p : accepted_) panels[base + start[p.curve]++] = p.panel;
        for (std::size_t i = 0; i < m; ++i) {
            auto* first = panels.data() + spans[i].first;
            std::sort(first, first + spans[i].count, [](const auto& x, const auto& y) { return x.a < y.a; });
        }
    }

    static constexpr int last_rule = int(gauss_legendre_orders.size()) - 1;

    struct segment {
        Real density, min_width;
        int live;  // panels accepted or waiting
        plan_outcome outcome = plan_outcome::met;
    };
    // A panel waiting or decided: its variation bound, or every candidate (full_[full]); best, its
    // bound at the largest order; order, the least order that meets its share (-1: none), and
    // bound, its bound there.
    struct node {
        Real a, b;
        std::uint32_t curve;
        int depth;
        int full = -1;
        int order = -1;
        Real best{0}, bound{0};
        Real axis[2]{};
        known_variation<Real> variation{};  // the lane's, which every candidate then reuses
    };
    struct accepted {
        std::uint32_t curve;
        gauss_legendre_panel<Real> panel;
    };
    // A panel appended field by field: built on the stack and copied, each wide load of the copy
    // waited on the narrow stores that had just written it (in `perf` of the random2d row,
    // docs/performance.md: 58% of the decisions' samples, about a tenth of the plan's).
    static void waiting(std::vector<node>& v, const Real& a, const Real& b, std::uint32_t curve, int depth) {
        node& x = v.emplace_back();
        x.a = a, x.b = b, x.curve = curve, x.depth = depth;
    }

    static const Real& cap() {
        static const Real c = rho_cap<Real>(2 * gauss_legendre_max_order - 1);
        return c;
    }
    // The semi-major axis of cap's ellipse, as speed_bound_terms_of computes it from cap.
    static const Real& cap_axis() {
        static const Real a = (cap() + Real(1) / cap()) / Real(2);
        return a;
    }
    // Lane integers as wide as Real, so that every array of a lane loop fills a vector the same
    // way.
    using lane_int = std::conditional_t<sizeof(Real) == 8, std::int64_t, std::int32_t>;

    Real share(const node& n) const { return segments_[n.curve].density * (n.b - n.a); }

    // Per order of the ladder: the variation bound's coefficients (gauss_legendre_chebyshev_errors),
    // as variation_bound takes them.
    struct ladder_table {
        Real first[gauss_legendre_orders.size()], second[gauss_legendre_orders.size()], middle[gauss_legendre_orders.size()],
            tail[gauss_legendre_orders.size()];
    };
    // The scan's step from order i - 1 of the ladder to order i, as an index into its powers
    // (rho^2, rho^4, rho^8, rho^12 for steps of 1, 2, 4 and 6 points); -1 for a step it lacks.
    static constexpr int step_power(std::size_t i) {
        const int step = gauss_legendre_orders[i] - gauss_legendre_orders[i - 1];
        return step == 1 ? 0 : step == 2 ? 1 : step == 4 ? 2 : step == 6 ? 3 : -1;
    }
    static constexpr bool every_step_has_its_power() {
        for (std::size_t i = 1; i < gauss_legendre_orders.size(); ++i)
            if (step_power(i) < 0) return false;
        return gauss_legendre_orders[0] == 2;  // the scan starts from rho^4 and r^2
    }
    static_assert(every_step_has_its_power(), "a step of gauss_legendre_orders that terms_of_group's scan has no power for");
    static const ladder_table& ladder_factors() {
        static const ladder_table t = [] {
            ladder_table r{};
            for (std::size_t i = 0; i < gauss_legendre_orders.size(); ++i) {
                const int n = gauss_legendre_orders[i];
                const auto& e = gauss_legendre_chebyshev_errors<Real>()[std::size_t(n)];
                r.first[i] = e.first, r.second[i] = e.second, r.middle[i] = e.middle, r.tail[i] = e.tail;
            }
            return r;
        }();
        return t;
    }

    // The variation terms and orders of this round's panels, one SIMD lane per panel, `widest`
    // at a time, or on narrower vectors where a group has few panels (a plan of one segment, a
    // piece of an inversion), each lane's operations the same; then every candidate, and the
    // order, of the panels where the variation bound does not apply (a zero on or near the real
    // axis: cusps, hairpins), gathered into groups of their own, again one lane per panel.  In
    // alternated runs of a build of each (`arcbench_benchmarks
    // --benchmark_filter='^arclength/method:gauss-legendre-bounded/tol:1e-12/set:(random|random2d|hard)/threads:1'
    // --benchmark_min_time=0.2 --benchmark_repetitions=3`, three rounds, medians), the hard set
    // went from 3.21-3.65 M curves/s, those candidates one panel at a time, to 3.94-4.30 M; the
    // same plans, bit for bit, on the random and hard sets, near-cusps and both precisions.
    // A group is two vectors wide: a lane's two dozen square roots and divisions form one chain
    // of dependent operations, and two independent vectors in one loop let the second's run
    // while the first's wait (in `perf annotate` of the one-vector groups, the hottest
    // instructions were the additions and products that take a square root's result).  In three
    // alternated rounds of the builds before and after (`--benchmark_filter='gauss_legendre_plan/set:(random|random2d|hard)$'
    // --benchmark_min_time=0.3`, curves/s), the plan ran 1.13x, 1.18x and 1.07x (medians of
    // the per-round ratios) on the random, planar and hard sets; four vectors ran 0.99x to 1.05x
    // two (two alternated rounds, the same rows).  Each lane's operations are the same, so the
    // same bits.
    void terms_of_round() {
        constexpr int vector = int(64 / sizeof(Real)), widest = 2 * vector;
        const auto in_groups = [](std::size_t size, auto&& group) {
            for (std::size_t g = 0; g < size; g += widest) {
                const int used = int(std::min<std::size_t>(widest, size - g));
                if (used == 1) group.template operator()<1>(g, used);
                else if (used <= 2) group.template operator()<2>(g, used);
                else if (used <= 4) group.template operator()<4>(g, used);
                else if (used <= 8) group.template operator()<8>(g, used);
                else if (used <= 16) group.template operator()<16>(g, used);
                else group.template operator()<widest>(g, used);  // (float: 32)
            }
        };
        unbounded_.clear();
        in_groups(nodes_.size(), [&]<int lanes>(std::size_t g, int used) { terms_of_group<lanes>(g, used); });
        in_groups(unbounded_.size(), [&]<int lanes>(std::size_t g, int used) { full_terms_of_group<lanes>(g, used); });
    }

    template <int lanes>
    void terms_of_group(std::size_t g, int used) {
        const Real& cap_axis = this->cap_axis();
        {
            alignas(64) Real c[lanes], h[lanes], allowance[lanes], scale[lanes], x0[lanes], y0[lanes], r0[lanes], x1[lanes], y1[lanes],
                r1[lanes];
            alignas(64) lane_int count[lanes];
            for (int l = 0; l < lanes; ++l) {
                // Unused lanes repeat the group's first panel; their results are dropped.
                const node& n = nodes_[g + std::size_t(l < used ? l : 0)];
                const auto& z = requests_[n.curve].f->zeros;
                c[l] = (n.a + n.b) / Real(2), h[l] = (n.b - n.a) / Real(2), allowance[l] = share(n);
                count[l] = z.count, scale[l] = z.scale;
                x0[l] = z.re[0], y0[l] = z.im[0], r0[l] = z.radius[0], x1[l] = z.re[1], y1[l] = z.im[1], r1[l] = z.radius[1];
            }
            alignas(64) Real rho[lanes], coef[lanes], lead[lanes], r[lanes], best[lanes], axis0[lanes], axis1[lanes];
            alignas(64) lane_int ok[lanes], order[lanes];
#pragma omp simd
            for (int l = 0; l < lanes; ++l) {
                ok[l] = detail::variation_lane(c[l], h[l], count[l], scale[l], x0[l], y0[l], r0[l], x1[l], y1[l], r1[l], cap_axis,
                                               axis0[l], axis1[l], rho[l], coef[l], lead[l]);
                r[l] = Real(1) / (rho[l] * rho[l]);
            }
            // Every order of the ladder in turn, from the cheapest, each lane keeping the first that
            // meets its allowance: variation_sum <= allowance rho^2n (the bound's inequality
            // without its division), with rho^2n and r^n carried from one order to the next by
            // the ladder's steps (step_power: rho^2, rho^4, rho^8, rho^12 and r, r^2, r^4, r^6), and
            // the ladder's factors the same for every lane (no gathers).  Like the repeated
            // squaring it replaced, a product for rho^2n errs by at most about 2n units of
            // roundoff (59 at n = 30: 30 eps), and r^n by about 3n (r = 1 / rho^2 carries two of
            // its own; 89 at n = 30: 45 eps, in the tail term only); with the variation lane's own
            // fifty operations that stays inside the 256 eps its coefficients carry.  The
            // largest order gives the best bound.
            const auto& ladder = ladder_factors();
            alignas(64) Real power[lanes], rn[lanes], rho_to[4][lanes], r_to[4][lanes], sum[lanes], chosen_sum[lanes], chosen_power[lanes];
            alignas(64) lane_int chosen[lanes];
#pragma omp simd
            for (int l = 0; l < lanes; ++l) {
                const Real rho2 = rho[l] * rho[l], rho4 = rho2 * rho2, rho8 = rho4 * rho4, r2 = r[l] * r[l], r4 = r2 * r2;
                rho_to[0][l] = rho2, rho_to[1][l] = rho4, rho_to[2][l] = rho8, rho_to[3][l] = rho8 * rho4;
                r_to[0][l] = r[l], r_to[1][l] = r2, r_to[2][l] = r4, r_to[3][l] = r4 * r2;
                power[l] = rho4, rn[l] = r2;  // n = 2
                chosen[l] = -1, chosen_sum[l] = Real(0), chosen_power[l] = Real(1);
            }
            // (Unrolled, each step's power known when compiled: the loop's own form chose the
            // step's factors at run time and kept its vectors on the stack.)
            const auto scan_order = [&]<int i>() {
                if constexpr (i > 0) {
                    constexpr int k = step_power(std::size_t(i));
#pragma omp simd
                    for (int l = 0; l < lanes; ++l) power[l] = power[l] * rho_to[k][l], rn[l] = rn[l] * r_to[k][l];
                }
                const Real first = ladder.first[i], second = ladder.second[i], middle = ladder.middle[i], tail = ladder.tail[i];
#pragma omp simd
                for (int l = 0; l < lanes; ++l) {
                    sum[l] = detail::variation_sum(lead[l], coef[l], r[l], rn[l], first, second, middle, tail);
                    const bool meets =
                        (chosen[l] < 0) & (power[l] < std::numeric_limits<Real>::infinity()) & (sum[l] <= allowance[l] * power[l]);
                    chosen[l] = meets ? lane_int(i) : chosen[l];
                    chosen_sum[l] = meets ? sum[l] : chosen_sum[l];
                    chosen_power[l] = meets ? power[l] : chosen_power[l];
                }
            };
            [&]<int... i>(std::integer_sequence<int, i...>) {
                (scan_order.template operator()<i>(), ...);
            }(std::make_integer_sequence<int, last_rule + 1>{});
            alignas(64) Real bound[lanes];
#pragma omp simd
            for (int l = 0; l < lanes; ++l) {
                best[l] = power[l] < std::numeric_limits<Real>::infinity() ? sum[l] / power[l] : std::numeric_limits<Real>::infinity();
                order[l] = ok[l] != 0 ? chosen[l] : lane_int(-1);
                bound[l] = chosen_sum[l] / chosen_power[l];
            }
            for (int l = 0; l < used; ++l) {
                node& n = nodes_[g + std::size_t(l)];
                n.axis[0] = axis0[l], n.axis[1] = axis1[l];
                n.variation = {ok[l] != 0, rho[l], coef[l], lead[l]};
                if (ok[l] != 0) {
                    n.full = -1;
                    n.best = best[l];
                    n.order = int(order[l]), n.bound = bound[l];
                } else {
                    unbounded_.push_back(std::uint32_t(g + std::size_t(l)));
                }
            }
        }
    }

    // Every candidate of the bound, and the least order that meets the share, for this round's
    // panels where the variation bound does not apply (unbounded_[g, g + used)), one SIMD lane per
    // panel: what full_terms computes, the same bits (detail::candidates_lane,
    // detail::candidates_bound; the bisection of order_for, each lane's own).
    template <int lanes>
    void full_terms_of_group(std::size_t g, int used) {
        const Real& cap_axis = this->cap_axis();
        alignas(64) Real a[lanes], b[lanes], allowance[lanes], scale[lanes], x0[lanes], y0[lanes], x1[lanes], y1[lanes];
        alignas(64) Real d1[Dim][lanes], d2[Dim][lanes], d3[Dim][lanes], residual[5][lanes];
        alignas(64) lane_int count[lanes], squared[lanes];
        for (int l = 0; l < lanes; ++l) {
            const node& n = nodes_[unbounded_[g + std::size_t(l < used ? l : 0)]];
            const auto& f = *requests_[n.curve].f;
            const auto& z = f.zeros;
            a[l] = n.a, b[l] = n.b, allowance[l] = share(n);
            count[l] = z.count, squared[l] = z.squared ? 1 : 0, scale[l] = z.scale;
            x0[l] = z.re[0], y0[l] = z.im[0], x1[l] = z.re[1], y1[l] = z.im[1];
            for (int i = 0; i < Dim; ++i) d1[i][l] = f.d1[i], d2[i][l] = f.d2[i], d3[i][l] = f.d3[i];
            for (int i = 0; i < 5; ++i) residual[i][l] = z.residual[std::size_t(i)];
        }
        alignas(64) Real flat[lanes], sup_bound[lanes], residual_part[lanes], fixed[3][lanes], coef[3][lanes], rho[3][lanes], best[lanes],
            bound[lanes];
        alignas(64) lane_int valid[3][lanes], order[lanes];
        // The ladder's degrees, 2n - 1, and the bisection's steps (order_for's: at most
        // bit_width(last_rule) halvings of [0, last_rule]).
        static constexpr auto degrees = [] {
            std::array<lane_int, gauss_legendre_orders.size()> d{};
            for (std::size_t i = 0; i < d.size(); ++i) d[i] = lane_int(2 * gauss_legendre_orders[i] - 1);
            return d;
        }();
        constexpr int halvings = std::bit_width(unsigned(last_rule));
        // (The inner loops unrolled: GCC vectorizes no loop with control flow left in it.)
#pragma omp simd
        for (int l = 0; l < lanes; ++l) {
            Real e1[Dim], e2[Dim], e3[Dim], res[5], fx[3], cf[3], rh[3];
            lane_int va[3];
#pragma GCC unroll 16
            for (int i = 0; i < Dim; ++i) e1[i] = d1[i][l], e2[i] = d2[i][l], e3[i] = d3[i][l];
#pragma GCC unroll 16
            for (int i = 0; i < 5; ++i) res[i] = residual[i][l];
            detail::candidates_lane<Real, lane_int, Dim>(e1, e2, e3, count[l], squared[l], scale[l], x0[l], y0[l], x1[l], y1[l], res, a[l], b[l],
                                                         cap_axis, flat[l], sup_bound[l], residual_part[l], fx, cf, rh, va);
            Real squares[3][6];
#pragma GCC unroll 3
            for (int k = 0; k < 3; ++k) {
                squares[k][0] = rh[k];
#pragma GCC unroll 5
                for (int j = 1; j < 6; ++j) squares[k][j] = squares[k][j - 1] * squares[k][j - 1];
            }
            const Real top = detail::candidates_bound(flat[l], fx, cf, squares, va, degrees[std::size_t(last_rule)]);
            lane_int lo = 0, hi = last_rule;
            Real at_hi = top;
#pragma GCC unroll 16
            for (int step = 0; step < halvings; ++step) {
                const lane_int mid = (lo + hi) / 2;
                const Real at_mid = detail::candidates_bound(flat[l], fx, cf, squares, va, degrees[std::size_t(mid)]);
                const bool active = lo < hi, meets = at_mid <= allowance[l];
                hi = (active & meets) ? mid : hi;
                at_hi = (active & meets) ? at_mid : at_hi;
                lo = (active & !meets) ? mid + 1 : lo;
            }
            best[l] = top;
            order[l] = top <= allowance[l] ? hi : lane_int(-1);
            bound[l] = at_hi;
#pragma GCC unroll 16
            for (int k = 0; k < 3; ++k) fixed[k][l] = fx[k], coef[k][l] = cf[k], rho[k][l] = rh[k], valid[k][l] = va[k];
        }
        for (int l = 0; l < used; ++l) {
            node& n = nodes_[unbounded_[g + std::size_t(l)]];
            speed_bound_terms<Real>& t = full_.emplace_back();
            t.flat = flat[l], t.sup_bound = sup_bound[l], t.residual_part = residual_part[l];
            t.count = 0;
            for (int k = 0; k < 3; ++k) {
                if (valid[k][l] == 0) continue;
                t.fixed[t.count] = fixed[k][l], t.coef[t.count] = coef[k][l], t.rho[t.count] = rho[k][l];
                ++t.count;
            }
            t.variation = false;  // (so bound() reads no variation terms)
            n.full = int(full_.size()) - 1;
            n.best = best[l];
            n.order = int(order[l]);
            if (n.order >= 0) n.bound = bound[l];
        }
    }

    void full_terms(node& n) {
        const planned_terms<Real> t = planned_terms_of<Real, Dim>(*requests_[n.curve].f, n.a, n.b, cap(), &n.variation);
        n.full = int(full_.size());
        full_.push_back(t.t);
        n.best = t.best;
        n.order = order_for(t, share(n));
        if (n.order >= 0) n.bound = t.t.bound(2 * gauss_legendre_orders[std::size_t(n.order)] - 1);
    }

    // A panel accepted at its order, or at the largest (a floor or the cap).
    void accept(const node& n, int rule) {
        const Real bound = rule == n.order ? n.bound
                           : n.full >= 0   ? full_[std::size_t(n.full)].bound(2 * gauss_legendre_orders[std::size_t(rule)] - 1)
                                           : n.best;
        accepted& x = accepted_.emplace_back();
        x.curve = n.curve, x.panel.a = n.a, x.panel.b = n.b, x.panel.rule = rule, x.panel.bound = bound;
    }

    // Accept a panel that meets its share, or split it (toward the zero nearest to it: the
    // smallest ellipse through it), or accept it at the cap.
    void decide(const node& n) {
        if (n.order >= 0) return accept(n, n.order);
        segment& s = segments_[n.curve];
        if (s.live + 1 > gauss_legendre_max_panels || n.depth >= gauss_legendre_max_depth || !(n.b - n.a > s.min_width)) {
            s.outcome = plan_outcome::cap;
            return accept(n, last_rule);
        }
        const auto& z = requests_[n.curve].f->zeros;
        const Real c = (n.a + n.b) / Real(2), margin = (n.b - n.a) / Real(5);
        Real nearest = std::numeric_limits<Real>::infinity(), split = c;
        for (int k = 0; k < z.count; ++k) {
            if (!(n.axis[k] < nearest)) continue;
            nearest = n.axis[k];
            const Real x = z.re[k];
            if (x > n.a + margin && x < n.b - margin) split = x;
            else split = x <= c ? n.a + margin : n.b - margin;
        }
        if (!(split > n.a && split < n.b)) split = c;
        ++s.live;
        next_parents_.push_back(n);
        waiting(next_, n.a, split, n.curve, n.depth + 1);
        waiting(next_, split, n.b, n.curve, n.depth + 1);
    }

    // Whether splits can still bring the variation bound, which has no residual, to where it does
    // not apply: a zero whose certified disk lies clear of the real axis (Im z > 2 radius) has its
    // real part inside the panel.  The grading toward it then reaches panels that end at or near
    // Re z, whose ellipses pass between the disk and the axis (for a panel ending at Re z, the
    // ellipse through z has semi-major axis about 1 + Im z / (2 h), the disk's margin radius / h).
    bool splits_separate(const node& n) const {
        const auto& z = requests_[n.curve].f->zeros;
        bool separable = false;
        for (int k = 0; k < z.count; ++k)
            separable = separable || (Real(2) * z.radius[k] < z.im[k] && z.re[k] > n.a && z.re[k] < n.b);
        return separable;
    }

    // A split panel p and its halves, their terms known: the halves go on when together they bound
    // better than p; else every candidate, first for p (which may then meet its share), then for
    // the halves; p is at its floor when even they do not bound better, no split can separate a
    // zero from it (splits_separate), what no split reduces is not below its share (the
    // factorization's residual, 4 h ||f - f0||, which like the share is proportional to the width;
    // the variation bound, where it applies, has none), and p's bound is within twice that: a
    // panel whose bound is the trivial 2 h sup f, two real double zeros inside it, bounds no
    // better in halves that each keep one, and far better once the splits reach them (the
    // residual over the smaller panels away from the zeros is |E| / min f0, not sqrt|E|;
    // gauss_legendre_test.panels_at_their_floor_split_on_while_their_bound_falls).  Otherwise the
    // halves go on even when they bound no better: a panel that holds zeros near the real axis well
    // inside it (two, or one that the split leaves inside a half) bounds little better until a
    // split passes close to them, and the grading gets there within the caps.
    void resolve(node& p, node& left, node& right) {
        const auto better = [&] { return left.best + right.best < Real(0.9) * p.best; };
        if (!better()) {
            segment& s = segments_[p.curve];
            if (p.full < 0) {
                full_terms(p);
                if (p.order >= 0) {
                    --s.live;
                    return accept(p, p.order);
                }
            }
            if (left.full < 0) full_terms(left);
            if (right.full < 0) full_terms(right);
            const auto& terms = full_[std::size_t(p.full)];
            const bool reducible = terms.variation || terms.residual_part < share(p) || splits_separate(p) || p.best > Real(2) * terms.residual_part;
            if (!better() && !reducible) {
                --s.live;
                if (s.outcome == plan_outcome::met) s.outcome = plan_outcome::floor;
                return accept(p, last_rule);
            }
        }
        decide(left);
        decide(right);
    }

    std::span<const gauss_legendre_plan_request<Real, Dim>> requests_;
    std::vector<segment> segments_;
    std::vector<node> nodes_, next_, parents_, next_parents_;
    std::vector<accepted> accepted_;
    std::vector<speed_bound_terms<Real>> full_;
    std::vector<std::uint32_t> start_, unbounded_;
};

// The plan of [a, b] for an absolute allowance `allowed` (shared among panels by width): the
// panels in increasing order.
template <class Real, int Dim>
plan_outcome plan_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const Real& allowed,
                                 std::vector<gauss_legendre_panel<Real>>& panels) {
    thread_local gauss_legendre_planner<Real, Dim> planner;
    const gauss_legendre_plan_request<Real, Dim> request{&f, a, b, allowed};
    gauss_legendre_plan_span span;
    panels.clear();
    planner.plan({&request, 1}, panels, {&span, 1});
    return span.outcome;
}

// The plan's first allowance (file comment, "The tolerance"): relative * L0, L0 = max(chord,
// midpoint estimate), or the absolute tolerance if larger; one speed evaluation (the operations
// of speed_function::operator()).  Branch-free, so that the batch computes it one SIMD lane per
// curve (gauss_legendre_batch.hpp) with the same bits.
template <class Real, int Dim>
[[gnu::always_inline]] inline Real allowance_lane(const Real (&d1)[Dim], const Real (&d2)[Dim], const Real (&d3)[Dim], const Real& a,
                                                  const Real& b, const Real& relative, const Real& absolute) {
    using std::sqrt;
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    Real chord2(0), s(0);
    for (int i = 0; i < Dim; ++i) {
        // Q(b) - Q(a) = d1 (b - a) + d2 (b^2 - a^2) / 2 + d3 (b^3 - a^3) / 3
        const Real d = d1[i] * (b - a) + d2[i] * (b * b - a * a) / Real(2) + d3[i] * (b * b * b - a * a * a) / Real(3);
        chord2 += d * d;
        const Real v = d1[i] + c * (d2[i] + c * d3[i]);
        s = i == 0 ? v * v : s + v * v;
    }
    const Real chord = sqrt(chord2), mid = Real(2) * h * sqrt(s);
    const Real allowed = relative * (chord > mid ? chord : mid);
    return absolute > allowed ? absolute : allowed;
}

template <class Real, int Dim>
Real gauss_legendre_allowance(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const tolerance<Real>& tol) {
    return allowance_lane<Real, Dim>(f.d1, f.d2, f.d3, a, b, tol.relative, tol.absolute);
}

// One panel's rule applied: h sum w_k f(x_k), summed with compensation (the GLSL twin is
// shaders/gauss_legendre.comp's main).  It is also the rounding bound's resabs = h sum w_k
// |f(x_k)|, bit for bit: the weights are positive and the computed speed, a square root of a sum
// of squares, is +0 or more.
template <class Real>
struct gauss_legendre_sum {
    Real value;
};

// `values`, where given, receives the speed at the rule's nodes (rule.n of them).
template <class Real, int Dim>
gauss_legendre_sum<Real> gauss_legendre_panel_sum(const speed_function<Real, Dim>& f, const gauss_legendre_panel<Real>& p,
                                                  const gauss_legendre_rule<Real>* fixed = nullptr, Real* values = nullptr) {
    const auto& rule = fixed ? *fixed : gauss_legendre_ladder<Real>().data()[p.rule];
    const Real pc = (p.a + p.b) / Real(2), ph = (p.b - p.a) / Real(2);
    Real x[gauss_legendre_max_fixed_order], fv[gauss_legendre_max_fixed_order];
    for (int i = 0; i < rule.n; ++i) x[i] = pc + ph * rule.x[i];
    f(x, fv, rule.n);
    compensated_sum<Real> s;
    for (int i = 0; i < rule.n; ++i) s.add(rule.w[i] * fv[i]);
    if (values)
        for (int i = 0; i < rule.n; ++i) values[i] = fv[i];
    return {s.value() * ph};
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
        rounding.add(f.rounding_bound(panels[i].a, panels[i].b, sums[i].value));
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
    r.error_estimate = panel.bound + f.rounding_bound(a, b, s.value);
    r.evaluations = std::size_t(n);
    return r;
}

// A first pass planned elsewhere, for the allowance gauss_legendre_allowance gives: by a batch's
// planner, which plans each segment as plan_gauss_legendre does (the same panels, bit for bit).
template <class Real>
struct gauss_legendre_first_pass {
    std::span<const gauss_legendre_panel<Real>> panels;
    plan_outcome outcome = plan_outcome::met;
};

// The length of the speed f over [a, b] to max(tol.absolute, tol.relative |I|) (file comment),
// with the plan's panels, their sums and (where `values` is given) the speed at every panel's
// nodes, panel after panel, left in the vectors; the first pass is `first`'s where given.
template <class Real, int Dim>
quadrature_result<Real> bounded_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b,
                                               const tolerance<Real>& tol, std::vector<gauss_legendre_panel<Real>>& panels,
                                               std::vector<gauss_legendre_sum<Real>>& sums, std::vector<Real>* values = nullptr,
                                               const gauss_legendre_first_pass<Real>* first = nullptr) {
    quadrature_result<Real> r;
    r.status = quadrature_status::converged;
    panels.clear();
    sums.clear();
    if (values) values->clear();
    if (!(b > a)) return r;
    Real allowed = gauss_legendre_allowance(f, a, b, tol);
    r.evaluations = 1;
    for (int pass = 0;; ++pass) {
        plan_outcome outcome;
        if (pass == 0 && first) {
            panels.assign(first->panels.begin(), first->panels.end());
            outcome = first->outcome;
        } else {
            outcome = plan_gauss_legendre(f, a, b, allowed, panels);
        }
        sums.clear();
        if (values) values->clear();
        for (const auto& p : panels) {
            const std::size_t n = std::size_t(gauss_legendre_orders[std::size_t(p.rule)]);
            Real* out = nullptr;
            if (values) {
                values->resize(values->size() + n);
                out = values->data() + (values->size() - n);
            }
            sums.push_back(gauss_legendre_panel_sum(f, p, static_cast<const gauss_legendre_rule<Real>*>(nullptr), out));
            r.evaluations += n;
        }
        if (finish_gauss_legendre(f, panels, sums, outcome, tol, pass, allowed, r)) break;
    }
    return r;
}

template <class Real, int Dim>
quadrature_result<Real> bounded_gauss_legendre(const speed_function<Real, Dim>& f, const Real& a, const Real& b,
                                               const tolerance<Real>& tol) {
    thread_local std::vector<gauss_legendre_panel<Real>> panels;  // kept: no allocation per call
    thread_local std::vector<gauss_legendre_sum<Real>> sums;
    return bounded_gauss_legendre(f, a, b, tol, panels, sums);
}

}  // namespace arcbench
