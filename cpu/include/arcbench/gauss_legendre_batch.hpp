// gauss_legendre_batch.hpp: bounded Gauss-Legendre (gauss_legendre.hpp) over a batch of curves,
// with the panels of many curves evaluated together, one SIMD lane per panel:
// batch_gauss_legendre_bounded.
//
// The work is cut into blocks of curves (gauss_legendre_batch_block).  Within a block:
//   plan     every curve is prepared as segment_arclength prepares it (scaled_segment), and all
//            of them are planned together (gauss_legendre_planner, one SIMD lane per panel); the
//            panels of all of them go into one flat list of (curve, a, b, rule);
//   evaluate the flat list is grouped by rule, and each group is evaluated two vectors of
//            panels at a time: at node k, lane l computes panel l's f(c_l + h_l x_k) and adds
//            w_k f to its own compensated sum.  One vector register holds a node of 8 panels in
//            double or 16 in float on AVX-512 (`objdump -d` of arcbench_benchmarks shows vsqrtpd
//            and vsqrtps on zmm registers in evaluate_panel_group), so the square roots, the
//            Horner forms and the sums run full width whatever the panels' orders, where the
//            scalar form (gauss_legendre_panel_sum) vectorizes over the nodes of one panel only;
//   finish   every curve's result from its panels (finish_gauss_legendre); the rare curve that
//            must be planned again (gauss_legendre.hpp, "The tolerance") is finished by the
//            scalar form.
// Blocks go to threads dynamically.  A lane's operations are the scalar form's operations in the
// same order (the same Horner form, the same compensated sum; contraction is off), and nothing is
// reduced across curves, so every result is bitwise equal to segment_arclength's, whatever the
// thread count and whichever panels share a vector (gauss_legendre_test checks both).
#pragma once

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "arcbench/arclength.hpp"

namespace arcbench {

// Curves per block of the batch, planned gauss_legendre_block (gauss_legendre.hpp) at a time: up to
// four times that, so that each rule's vectors get more of their lanes filled (2.1 to 2.6 panels
// per random curve, spread over the ladder's 14 rules), but no more than a quarter of each
// thread's share, in steps of gauss_legendre_batch_grain curves, so that small batches still
// spread over the threads.  Measured with the planner's block (gauss_legendre.hpp); earlier,
// with planner blocks of 32 and batch blocks of up to 128 against 32 (`arcbench_benchmarks
// --benchmark_filter='^arclength/method:gauss-legendre-bounded/tol:1e-12/set:(random|random2d|hard)/threads:1/'
// --benchmark_min_time=0.2 --benchmark_repetitions=3`, medians, two runs alternated): 3.41 and
// 3.44 M curves/s against 3.33 and 3.33 M on the random set, 3.12 and 3.13 M against 3.04 and
// 3.02 M on random2d, 2.72 and 2.68 M against 2.61 and 2.60 M on the hard set.
// The GPU path's CPU share takes its tasks by the same rule (gpu_batch.cpp).
inline constexpr std::size_t gauss_legendre_batch_grain = 32, gauss_legendre_batch_most = 4 * gauss_legendre_block;
inline std::size_t gauss_legendre_batch_block(std::size_t n, int threads) {
    const std::size_t share = n / (4 * std::size_t(threads > 0 ? threads : 1)) / gauss_legendre_batch_grain * gauss_legendre_batch_grain;
    return std::clamp(share, gauss_legendre_batch_grain, gauss_legendre_batch_most);
}

namespace detail {

// One curve of a block: its scaled form, that form's speed and tolerance, its plan's outcome and
// where its panels lie in the block's flat list.
template <class Real>
struct planned_curve {
    // Built where it lies in the block's vector: a copy of a whole one, just written by smaller
    // stores, made each wide load of the copy wait on them (in `perf` of the random2d row,
    // docs/performance.md: about a tenth of the batch's own samples).
    planned_curve(const scaled_segment<Real, 3>& scaled, const tolerance<Real>& t)
        : f(scaled.s, speed_function<Real, 3>::unfactored), form(scaled), tol(scaled.scaled(t)) {}
    speed_function<Real, 3> f;
    scaled_segment<Real, 3> form;
    tolerance<Real> tol;
    Real allowed{0};
    plan_outcome outcome = plan_outcome::met;
    std::uint32_t first = 0, count = 0;
    bool invalid = false, empty = false;
};

// The panels panels[index[g]] (all of rule `rule`), two vectors of them at a time (file
// comment): each node's compensated sum waits on the one before, and a second, independent
// vector in the same loop fills that wait (in two alternated rounds of
// `arcbench_benchmarks --benchmark_filter='^arclength/method:gauss-legendre-bounded/tol:1e-12/set:(random|random2d|hard)/threads:1/'
// --benchmark_min_time=0.3`, both builds with the planner's two-vector groups of
// gauss_legendre.hpp's terms_of_round, the method ran 1.01x to 1.05x the one-vector form on the
// random, planar and hard sets).  A group whose curves are all planar
// skips the third coordinate: its terms are +0, and adding +0 to a sum of squares leaves its
// bits as they are.
template <class Real>
void evaluate_panel_group(const std::vector<planned_curve<Real>>& curves, const std::vector<std::uint32_t>& owner,
                          const std::vector<gauss_legendre_panel<Real>>& panels, const std::vector<std::uint32_t>& index,
                          int rule_index, std::vector<gauss_legendre_sum<Real>>& sums) {
    constexpr int lanes = int(128 / sizeof(Real));
    const auto& rule = gauss_legendre_ladder<Real>()[std::size_t(rule_index)];
    for (std::size_t g = 0; g < index.size(); g += lanes) {
        const int used = int(std::min<std::size_t>(lanes, index.size() - g));
        alignas(64) Real pc[lanes], ph[lanes], c1[3][lanes], c2[3][lanes], c3[3][lanes];
        bool planar = true;
        for (int l = 0; l < lanes; ++l) {
            // Unused lanes repeat the group's first panel; their results are dropped.
            const std::uint32_t p = index[g + std::size_t(l < used ? l : 0)];
            const auto& f = curves[owner[p]].f;
            pc[l] = (panels[p].a + panels[p].b) / Real(2), ph[l] = (panels[p].b - panels[p].a) / Real(2);
            for (int i = 0; i < 3; ++i) c1[i][l] = f.d1[i], c2[i][l] = f.d2[i], c3[i][l] = f.d3[i];
            planar = planar && f.d1[2] == Real(0) && f.d2[2] == Real(0) && f.d3[2] == Real(0);
        }
        alignas(64) Real sum[lanes] = {}, comp[lanes] = {};
        const auto nodes = [&]<int dims>() {
            for (int k = 0; k < rule.n; ++k) {
                const Real xk = rule.x[k], wk = rule.w[k];
#pragma omp simd
                for (int l = 0; l < lanes; ++l) {
                    // speed_function::operator(), lane by lane.
                    const Real u = pc[l] + ph[l] * xk;
                    Real v = c1[0][l] + u * (c2[0][l] + u * c3[0][l]);
                    Real s = v * v;
                    v = c1[1][l] + u * (c2[1][l] + u * c3[1][l]);
                    s += v * v;
                    if constexpr (dims == 3) {
                        v = c1[2][l] + u * (c2[2][l] + u * c3[2][l]);
                        s += v * v;
                    }
                    const Real fv = std::sqrt(s);
                    // compensated_sum::add.
                    const Real x = wk * fv, t = sum[l] + x;
                    comp[l] += std::abs(sum[l]) >= std::abs(x) ? (sum[l] - t) + x : (x - t) + sum[l];
                    sum[l] = t;
                }
            }
        };
        if (planar) nodes.template operator()<2>();
        else nodes.template operator()<3>();
        for (int l = 0; l < used; ++l) sums[index[g + std::size_t(l)]] = {(sum[l] + comp[l]) * ph[l]};
    }
}

// Every planned curve's allowed = gauss_legendre_allowance(f, 0, 1, tol), lane_width curves at a
// time (allowance_lane: the same operations, so the same bits).
template <class Real>
void allowances_of(std::vector<planned_curve<Real>>& curves, const std::vector<std::uint32_t>& planned) {
    constexpr int lanes = int(64 / sizeof(Real));
    for (std::size_t g = 0; g < planned.size(); g += lanes) {
        const int used = int(std::min<std::size_t>(lanes, planned.size() - g));
        alignas(64) Real c1[3][lanes], c2[3][lanes], c3[3][lanes], relative[lanes], absolute[lanes], allowed[lanes];
        for (int l = 0; l < lanes; ++l) {
            // Unused lanes repeat the group's first curve; their results are dropped.
            const auto& pc = curves[planned[g + std::size_t(l < used ? l : 0)]];
            for (int i = 0; i < 3; ++i) c1[i][l] = pc.f.d1[i], c2[i][l] = pc.f.d2[i], c3[i][l] = pc.f.d3[i];
            relative[l] = pc.tol.relative, absolute[l] = pc.tol.absolute;
        }
#pragma omp simd
        for (int l = 0; l < lanes; ++l) {
            const Real d1[3] = {c1[0][l], c1[1][l], c1[2][l]}, d2[3] = {c2[0][l], c2[1][l], c2[2][l]}, d3[3] = {c3[0][l], c3[1][l], c3[2][l]};
            allowed[l] = allowance_lane<Real, 3>(d1, d2, d3, Real(0), Real(1), relative[l], absolute[l]);
        }
        for (int l = 0; l < used; ++l) curves[planned[g + std::size_t(l)]].allowed = allowed[l];
    }
}

}  // namespace detail

// emit(i, the length of cubic_of(i) over [0, 1]) for i < n, by bounded Gauss-Legendre to
// opt.tol, on `threads` threads: the same bits as segment_arclength with that method (file
// comment).  A NaN or infinite curve gets a NaN value and status invalid_input.
template <class Real, class CubicOf, class Emit>
void batch_gauss_legendre_bounded(std::size_t n, CubicOf&& cubic_of, const arclength_options<Real>& opt, int threads, Emit&& emit) {
    const std::size_t block_size = gauss_legendre_batch_block(n, threads);
    const std::ptrdiff_t blocks = std::ptrdiff_t((n + block_size - 1) / block_size);
#pragma omp parallel num_threads(threads)
    {
        std::vector<detail::planned_curve<Real>> curves;
        std::vector<gauss_legendre_panel<Real>> panels;
        std::vector<std::uint32_t> owner, planned;
        std::vector<gauss_legendre_sum<Real>> sums;
        std::array<std::vector<std::uint32_t>, gauss_legendre_orders.size()> by_rule;
        std::vector<gauss_legendre_plan_request<Real, 3>> requests;
        std::vector<gauss_legendre_plan_span> spans;
        gauss_legendre_planner<Real, 3> planner;
        curves.reserve(block_size);
#pragma omp for schedule(dynamic, 1)
        for (std::ptrdiff_t block = 0; block < blocks; ++block) {
            const std::size_t begin = std::size_t(block) * block_size, end = std::min(n, begin + block_size);
            curves.clear(), panels.clear(), owner.clear(), planned.clear(), requests.clear();
            for (auto& v : by_rule) v.clear();
            for (std::size_t i = begin; i < end; ++i) {
                const cubic<Real, 3> c = cubic_of(i);
                std::optional<scaled_segment<Real, 3>> form;
                try {
                    form.emplace(c);
                } catch (const std::domain_error&) {
                }
                const bool invalid = !form;
                if (invalid) form.emplace(cubic<Real, 3>{});
                auto& pc = curves.emplace_back(*form, opt.tol);
                pc.invalid = invalid;
                pc.empty = invalid || c.is_point();
                if (!pc.empty) planned.push_back(std::uint32_t(curves.size() - 1));
            }
            detail::allowances_of(curves, planned);
            // The block's zeros, eight curves at a time (find_speed_zeros_of).
            find_speed_zeros_of<Real, 3>(planned.size(), [&](std::size_t r) -> speed_function<Real, 3>& { return curves[planned[r]].f; });
            // (curves holds every curve of the block before the plan points into it.)
            for (std::uint32_t j : planned) requests.push_back({&curves[j].f, Real(0), Real(1), curves[j].allowed});
            spans.resize(requests.size());
            planner.plan(requests, panels, spans);
            for (std::size_t r = 0; r < planned.size(); ++r) {
                auto& pc = curves[planned[r]];
                pc.outcome = spans[r].outcome, pc.first = spans[r].first, pc.count = spans[r].count;
                for (std::uint32_t p = pc.first; p < pc.first + pc.count; ++p) {
                    by_rule[std::size_t(panels[p].rule)].push_back(p);
                    owner.push_back(planned[r]);
                }
            }
            sums.resize(panels.size());
            for (std::size_t r = 0; r < by_rule.size(); ++r)
                if (!by_rule[r].empty()) detail::evaluate_panel_group(curves, owner, panels, by_rule[r], int(r), sums);
            for (std::size_t j = 0; j < curves.size(); ++j) {
                const auto& pc = curves[j];
                quadrature_result<Real> r;
                r.status = quadrature_status::converged;
                if (pc.invalid) {
                    r.value = std::numeric_limits<Real>::quiet_NaN();
                    r.status = quadrature_status::invalid_input;
                } else if (!pc.empty) {
                    const std::span<const gauss_legendre_panel<Real>> mine(panels.data() + pc.first, pc.count);
                    const std::span<const gauss_legendre_sum<Real>> their(sums.data() + pc.first, pc.count);
                    r.evaluations = 1;
                    for (const auto& p : mine) r.evaluations += std::size_t(gauss_legendre_orders[std::size_t(p.rule)]);
                    Real allowed = pc.allowed;
                    if (!finish_gauss_legendre(pc.f, mine, their, pc.outcome, pc.tol, 0, allowed, r))
                        r = bounded_gauss_legendre(pc.f, Real(0), Real(1), pc.tol);  // planned again: the scalar form
                    r = pc.form.unscaled(r);
                }
                emit(begin + j, r);
            }
        }
    }
}

}  // namespace arcbench
