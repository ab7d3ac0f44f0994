// benchmarks.cpp: every speed claim of arcbench comes from this one binary, as a ratio against a
// baseline measured in the same run (README, "Performance").
//
// Items are evaluation points, curves (arclength) or queries (inversion).  Counters:
//   evaluations_per_item   integrand (speed) evaluations, or position evaluations for chord sums
//   max_rel_error          worst relative error against the 50-digit reference on the set
//                          (computed once, outside the timed loop; references cached on disk in
//                          $ARCBENCH_REFERENCE_CACHE, default arcbench-reference-cache.txt); for
//                          inversion the distance error |s_ref(U) - s| / L of the answers U
//   tolerance_missed       inversion: answers whose true distance error exceeds the tolerance
//   not_met                inversion: answers the method itself reports as not converged
// Multi-threaded benchmarks use real time.  Sets: "random" (256 random cubic Beziers in
// [-1, 1]^3, seed 1) and "hard" (curve_sets.hpp), each repeated to 4096 curves per batch.
#include <benchmark/benchmark.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>
#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>

#include "arcbench/batch.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gpu/vulkan_engine.hpp"
#include "arcbench/reference.hpp"

using namespace arcbench;

namespace {

// The sets: "random" (256 Beziers in [-1, 1]^3), "random2d" (the same with z = 0: Boost's
// standing differs between 2D and 3D) and "hard" (curve_sets.hpp).
const std::vector<cubic<double, 3>>& curve_set(const std::string& name) {
    static const auto random = random_beziers(1, 256);
    static const auto random2d = [] {
        auto v = random_beziers(1, 256);
        for (auto& c : v)
            for (auto& p : c.p) p[2] = 0;
        return v;
    }();
    static const auto hard = [] {
        std::vector<cubic<double, 3>> v;
        for (const auto& h : hard_curves()) v.push_back(h.curve.segments[0]);
        return v;
    }();
    return name == "hard" ? hard : (name == "random2d" ? random2d : random);
}

// The 50-digit lengths, kept in long double (64-bit significand), so that an error is measured
// without first rounding the reference to double (which alone is up to half an ulp).
const std::vector<long double>& reference_lengths(const std::string& name) {
    static std::map<std::string, std::vector<long double>> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    static bool file_set = false;
    if (!file_set) {
        const char* env = std::getenv("ARCBENCH_REFERENCE_CACHE");
        set_reference_cache_file(env ? env : "arcbench-reference-cache.txt");
        file_set = true;
    }
    std::vector<long double> v;
    for (const auto& c : curve_set(name)) v.push_back(static_cast<long double>(checked_reference_arclength(c)));
    return cache[name] = v;
}

// The set repeated to at least 4096 curves, so that a batch is large enough for two threads to
// pay off (a batch of 14 hard curves takes microseconds, less than waking a thread).
constexpr std::size_t batch_curves = 4096;

template <class Real>
std::vector<curve_record<Real>> records_of(const std::string& set) {
    std::vector<curve_record<Real>> r;
    const auto& curves = curve_set(set);
    while (r.size() < batch_curves)
        for (const auto& c : curves) r.push_back(curve_record<Real>::from(c.cast<Real>()));
    return r;
}

// The evaluation batch: 2^20 points on the random set (order 0), for the CPU and GPU rows alike;
// the in-cache rows use 2^14 (512 KiB of double output instead of 32 MiB).
template <class Real>
struct evaluation_batch {
    std::size_t n;
    std::vector<curve_record<Real>> curves = records_of<Real>("random");
    std::vector<std::uint32_t> index = std::vector<std::uint32_t>(n);
    std::vector<Real> u = std::vector<Real>(n);
    std::vector<point_record<Real>> out = std::vector<point_record<Real>>(n);
    explicit evaluation_batch(std::size_t points = std::size_t(1) << 20) : n(points) {
        for (std::size_t i = 0; i < n; ++i) index[i] = std::uint32_t(i % curves.size()), u[i] = Real(double(i) / double(n));
    }
    void count(benchmark::State& state) const {
        state.SetItemsProcessed(state.iterations() * std::int64_t(n));
        state.SetBytesProcessed(state.iterations() * std::int64_t(n * sizeof(point_record<Real>)));
    }
};

template <class Real>
void evaluate(benchmark::State& state, int threads, std::size_t points) {
    evaluation_batch<Real> b(points);
    for (auto _ : state) {
        batch_evaluate<Real>(b.curves, b.index, b.u, 0, b.out, threads);
        benchmark::DoNotOptimize(b.out.data());
        benchmark::ClobberMemory();
    }
    b.count(state);
}

// The roofline: a streaming write of the same output (2^20 padded points), nothing computed.
template <class Real>
void stream_write(benchmark::State& state, int threads, std::size_t n) {
    std::vector<point_record<Real>> out(n);
    const std::ptrdiff_t m = std::ptrdiff_t(n);
    for (auto _ : state) {
        const Real v = Real(state.iterations());
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::ptrdiff_t i = 0; i < m; ++i) out[i] = {v, v, v, Real(0)};
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(n));
    state.SetBytesProcessed(state.iterations() * std::int64_t(n * sizeof(point_record<Real>)));
}

void report_error(benchmark::State& state, const std::string& set, const std::vector<scalar_result<double>>& out) {
    const auto& ref = reference_lengths(set);
    long double worst = 0;
    double evals = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const long double r = ref[i % ref.size()];
        if (r > 0) worst = std::max(worst, std::fabs(static_cast<long double>(out[i].value) - r) / r);
        evals += out[i].evaluations;
    }
    state.counters["max_rel_error"] = double(worst);
    state.counters["evaluations_per_item"] = evals / double(out.size());
}

// Arclength of every curve of a set by the batch engine.
void arclength(benchmark::State& state, arclength_method method, int n, double tol, std::string set, int threads,
               int rule) {
    const auto curves = records_of<double>(set);
    arclength_options<double> o;
    o.method = method;
    o.rule_points = rule;
    o.n = n;
    o.tol = {tol, 0};
    std::vector<scalar_result<double>> out(curves.size());
    for (auto _ : state) {
        batch_arclength<double>(curves, o, out, threads);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    report_error(state, set, out);
}

// Cumulative tables (s at `steps` + 1 uniform parameters per curve) by the batch engine; items
// are curves, and max_rel_error is that of the last entry, the length.
void cumulative(benchmark::State& state, arclength_method method, int n, double tol, int steps, std::string set,
                int threads) {
    const auto curves = records_of<double>(set);
    arclength_options<double> o;
    o.method = method;
    o.n = n;
    o.tol = {tol, 0};
    std::vector<double> table(curves.size() * std::size_t(steps + 1));
    std::vector<scalar_result<double>> totals(curves.size());
    for (auto _ : state) {
        batch_cumulative_lengths<double>(curves, steps, o, table, totals, threads);
        benchmark::DoNotOptimize(table.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    report_error(state, set, totals);
}

// Baseline: a plain scalar single-thread loop of the same method.
void arclength_scalar_loop(benchmark::State& state, arclength_method method, int n, double tol, std::string set) {
    std::vector<cubic<double, 3>> curves;
    for (const auto& r : records_of<double>(set)) curves.push_back(r.to_cubic());
    arclength_options<double> o;
    o.method = method;
    o.n = n;
    o.tol = {tol, 0};
    std::vector<scalar_result<double>> out(curves.size());
    for (auto _ : state)
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const auto r = segment_arclength(curves[i], o);
            out[i] = {r.value, r.error_estimate, double(r.evaluations), 0};
        }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    report_error(state, set, out);
}

// Boost's maximum depth for its adaptive gauss_kronrod in every baseline: its default is 15; 30
// is never what stops it at these tolerances (the counter `unconverged` counts the curves whose
// returned estimate is above the tolerance, which a depth limit would show).
constexpr unsigned boost_max_depth = 30;

// One Boost baseline: integrate(speed, tol, &err) -> value on every curve of the set, timed;
// max_rel_error is its true error against the reference, `unconverged` counts the curves whose
// returned estimate is above the tolerance.
template <class Integrate>
void boost_baseline(benchmark::State& state, double tol, const std::string& set, Integrate&& integrate) {
    std::vector<cubic<double, 3>> curves;
    for (const auto& r : records_of<double>(set)) curves.push_back(r.to_cubic());
    std::vector<scalar_result<double>> out(curves.size());
    double unconverged = 0;
    for (auto _ : state) {
        unconverged = 0;
        for (std::size_t i = 0; i < curves.size(); ++i) {
            std::size_t evals = 0;
            const auto& c = curves[i];
            double err = 0;
            const double v = integrate(
                [&](double u) {
                    ++evals;
                    return c.speed(u);
                },
                tol, &err);
            out[i] = {v, err, double(evals), 0};
            unconverged += err > tol * std::fabs(v);
        }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    report_error(state, set, out);
    state.counters["unconverged"] = unconverged;
}

// Baseline: Boost.Math's adaptive gauss_kronrod<double, Points>::integrate on |Q'(u)| at the same
// relative tolerance.
template <int Points>
void boost_gauss_kronrod(benchmark::State& state, double tol, std::string set) {
    boost_baseline(state, tol, set, [](const auto& f, double t, double* err) {
        return boost::math::quadrature::gauss_kronrod<double, Points>::integrate(f, 0.0, 1.0, boost_max_depth, t, err);
    });
}

// Baseline: Boost.Math's tanh_sinh on |Q'(u)| at the same relative tolerance (its defaults: 15
// refinement levels), constructed once (its abscissas are set-up a user pays once).
void boost_tanh_sinh(benchmark::State& state, double tol, std::string set) {
    boost::math::quadrature::tanh_sinh<double> rule;  // (its integrate is not a const member)
    boost_baseline(state, tol, set, [&rule](const auto& f, double t, double* err) { return rule.integrate(f, 0.0, 1.0, t, err); });
}

// The per-curve set-up of the error bound alone: the factorization of |Q'|^2 of the whole set,
// as the batches make it (find_speed_zeros_of, speed_factorization.hpp: eight curves per SIMD
// loop), or one curve at a time as a segment alone gets it (find_speed_zeros; the same bits).
// Items are curves.
void speed_factorization(benchmark::State& state, std::string set, bool alone) {
    const auto& curves = curve_set(set);
    std::vector<speed_function<double, 3>> fs;
    for (const auto& c : curves) fs.emplace_back(c, speed_function<double, 3>::unfactored);
    for (auto _ : state) {
        if (alone)
            for (auto& f : fs) f.zeros = find_speed_zeros<double, 3>(f.d1, f.d2, f.d3);
        else
            find_speed_zeros_of<double, 3>(fs.size(), [&](std::size_t i) -> speed_function<double, 3>& { return fs[i]; });
        benchmark::DoNotOptimize(fs.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
}

// The plan of bounded Gauss-Legendre alone, as the batch makes it (gauss_legendre_planner, the
// set's curves gauss_legendre_block at a time, or one at a time as plan_gauss_legendre plans a
// segment alone; over [0, 1] at 1e-12 absolute; the factored speed built outside the loop): what
// the method costs before any evaluation.  Items are curves; panels_per_curve and
// one_panel_curves count the plan.
void gauss_legendre_plan(benchmark::State& state, std::string set, bool alone) {
    std::vector<speed_function<double, 3>> fs;
    for (const auto& c : curve_set(set)) fs.emplace_back(c);
    std::vector<gauss_legendre_plan_request<double, 3>> requests;
    for (const auto& f : fs) requests.push_back({&f, 0.0, 1.0, 1e-12});
    std::vector<gauss_legendre_plan_span> spans(requests.size());
    std::vector<gauss_legendre_panel<double>> panels;
    gauss_legendre_planner<double, 3> planner;
    for (auto _ : state) {
        panels.clear();
        if (alone) {
            for (std::size_t i = 0; i < requests.size(); ++i) planner.plan(std::span(requests).subspan(i, 1), panels, std::span(spans).subspan(i, 1));
        } else {
            planner.plan(requests, panels, spans);  // gauss_legendre_block at a time
        }
        benchmark::DoNotOptimize(panels.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(fs.size()));
    state.counters["panels_per_curve"] = double(panels.size()) / double(fs.size());
    // The curves planned as one panel: the whole segment, the plan's first try, kept.
    state.counters["one_panel_curves"] = double(std::count_if(spans.begin(), spans.end(), [](const auto& s) { return s.count == 1; }));
}

struct query_set {
    std::vector<std::uint32_t> index;
    std::vector<double> s;
};

// 4096 queries at distances uniform in (0, L) of each curve, deterministic.
query_set queries_for(const batch_inverse<double>& inv) {
    query_set q;
    std::mt19937_64 rng(5);
    for (int i = 0; i < 4096; ++i) {
        const auto c = std::uint32_t(rng() % inv.size());
        q.index.push_back(c);
        q.s.push_back(inv.curve(c).length() * (double(rng() >> 11) * 0x1.0p-53));
    }
    return q;
}

// The true distance error of inversion answers, outside the timed loop: for the query (curve c,
// distance s) answered by U, |s_ref(U) - s| / L with s_ref and L the 50-digit reference
// (reference_lengths_to, every answer of a curve in one pass).  Query c indexes the set's curves
// modulo their count (the batch repeats the set).  max_rel_error is the worst; tolerance_missed
// counts the answers whose true error exceeds tol, or that are not numbers: a row with misses is
// marked in the performance table, not left out.
void report_distance_error(benchmark::State& state, const std::string& set, const std::vector<std::uint32_t>& index,
                           const std::vector<double>& s, const std::vector<double>& U, double tol) {
    // The repetitions of a row give the same answers: their errors are computed once.
    struct distance_error {
        std::string set;
        std::vector<std::uint32_t> index;
        std::vector<double> s, U;
        double tol, worst, missed;
    };
    static std::vector<distance_error> known;
    for (const auto& k : known)
        if (k.set == set && k.tol == tol && k.index == index && k.s == s && k.U == U) {
            state.counters["max_rel_error"] = k.worst;
            state.counters["tolerance_missed"] = k.missed;
            return;
        }
    const auto& curves = curve_set(set);
    const auto& ref = reference_lengths(set);
    std::vector<std::vector<std::size_t>> of_curve(curves.size());
    for (std::size_t i = 0; i < index.size(); ++i) of_curve[index[i] % curves.size()].push_back(i);
    std::vector<double> error(index.size(), std::numeric_limits<double>::infinity());
    const std::ptrdiff_t n = std::ptrdiff_t(curves.size());
#pragma omp parallel for schedule(dynamic)
    for (std::ptrdiff_t c = 0; c < n; ++c) {
        std::vector<double> u;
        std::vector<std::size_t> which;
        for (std::size_t i : of_curve[std::size_t(c)])
            if (U[i] >= 0 && U[i] <= 1) u.push_back(U[i]), which.push_back(i);
        const auto at = reference_lengths_to(curves[std::size_t(c)], u);
        const long double L = ref[std::size_t(c)];
        for (std::size_t k = 0; k < which.size(); ++k) {
            const long double d = std::fabs(static_cast<long double>(at[k]) - static_cast<long double>(s[which[k]]));
            error[which[k]] = L > 0 ? double(d / L) : double(d);
        }
    }
    double worst = 0, missed = 0;
    for (double e : error) worst = std::max(worst, e), missed += !(e <= tol);
    known.push_back({set, index, s, U, tol, worst, missed});
    state.counters["max_rel_error"] = worst;
    state.counters["tolerance_missed"] = missed;
}

std::vector<double> values_of(const std::vector<scalar_result<double>>& out) {
    std::vector<double> v;
    for (const auto& r : out) v.push_back(r.value);
    return v;
}

// The queries of the set-up-included rows: q per curve of the set (once, not repeated to a
// batch), at s_j = (j + 1/2) / q of its reference length.
query_set queries_per_curve(const std::string& set, int per_curve) {
    const auto& ref = reference_lengths(set);
    query_set q;
    for (std::size_t c = 0; c < ref.size(); ++c)
        for (int j = 0; j < per_curve; ++j) {
            q.index.push_back(std::uint32_t(c));
            q.s.push_back(double(ref[c]) * ((j + 0.5) / per_curve));
        }
    return q;
}

void invert(benchmark::State& state, inversion_method method, double tol, std::string set, int threads) {
    const auto curves = records_of<double>(set);
    inversion_options<double> o;
    o.method = method;
    o.tol = {tol, 0};
    const batch_inverse<double> inv(curves, o, threads);
    const auto q = queries_for(inv);
    std::vector<scalar_result<double>> out(q.s.size());
    for (auto _ : state) {
        inv.invert(q.index, q.s, out, method);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(q.s.size()));
    double evals = 0, failed = 0, entries = 0;
    for (const auto& r : out) evals += r.evaluations, failed += r.status != double(ARCBENCH_RECORD_MET);
    for (std::size_t c = 0; c < inv.size(); ++c) entries += double(inv.curve(c).table_size());
    state.counters["evaluations_per_item"] = evals / double(out.size());
    state.counters["not_met"] = failed;
    report_distance_error(state, set, q.index, q.s, values_of(out), tol);
    // The table per segment (all curves here are one segment): its entries, and (invert_setup
    // rows) its build time.
    state.counters["table_entries_per_curve"] = entries / double(inv.size());
}

// Set-up plus queries (queries_per_curve).  Items are queries; the time includes everything a user pays for them: for arcbench the
// inversion's set-up (tables and piece set-up) of every curve, for Boost the length L of every
// curve (the bracket's end), both at the same tolerance.
void invert_with_setup(benchmark::State& state, inversion_method method, double tol, std::string set, int per_curve,
                       arclength_method quadrature) {
    std::vector<curve_record<double>> curves;  // the set once (256 random curves), not the 4096-curve batch
    for (const auto& c : curve_set(set)) curves.push_back(curve_record<double>::from(c));
    inversion_options<double> o;
    o.method = method;
    o.quadrature = quadrature;
    o.tol = {tol, 0};
    const query_set q = queries_per_curve(set, per_curve);
    std::vector<scalar_result<double>> out(q.s.size());
    double evals = 0, setup_evals = 0;
    for (auto _ : state) {
        const batch_inverse<double> inv(curves, o, 1);
        inv.invert(q.index, q.s, out, method);
        benchmark::DoNotOptimize(out.data());
        setup_evals = 0;
        for (std::size_t c = 0; c < inv.size(); ++c) setup_evals += double(inv.curve(c).setup_evaluations());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(q.s.size()));
    double failed = 0;
    for (const auto& r : out) evals += r.evaluations, failed += r.status != double(ARCBENCH_RECORD_MET);
    state.counters["evaluations_per_item"] = (evals + setup_evals) / double(out.size());
    state.counters["setup_evaluations_per_curve"] = setup_evals / double(curves.size());
    state.counters["not_met"] = failed;
    report_distance_error(state, set, q.index, q.s, values_of(out), tol);
}

// The inversion's set-up alone (items are curves).
void invert_setup(benchmark::State& state, inversion_method method, double tol, std::string set,
                  arclength_method quadrature) {
    std::vector<curve_record<double>> curves;
    for (const auto& c : curve_set(set)) curves.push_back(curve_record<double>::from(c));
    inversion_options<double> o;
    o.method = method;
    o.quadrature = quadrature;
    o.tol = {tol, 0};
    double setup_evals = 0, entries = 0;
    for (auto _ : state) {
        const batch_inverse<double> inv(curves, o, 1);
        benchmark::DoNotOptimize(&inv);
        setup_evals = 0, entries = 0;
        for (std::size_t c = 0; c < inv.size(); ++c)
            setup_evals += double(inv.curve(c).setup_evaluations()), entries += double(inv.curve(c).table_size());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    state.counters["evaluations_per_item"] = setup_evals / double(curves.size());
    state.counters["table_entries_per_curve"] = entries / double(curves.size());
}

// Baseline: Boost's toms748_solve on s(u) - s, with s(u) from Boost's gauss_kronrod<double, P>
// for each P = 15, 31, 61 (from 0 to u at every evaluation; tools/performance_table.py quotes
// the fastest that meets the tolerance) at the same tolerance, stopping as arcbench does: once
// the last |s(u) - s| is at most tol L, or the bracket is 2^-50 relative; the answer is the last
// u evaluated.  The queries are those of invert_with_setup (the same distances); the set-up is each
// curve's length L by the same rule (the bracket's end).  Items are queries.
// s(u) uses Boost's default maximum depth, 15: on a short [0, u] Boost 1.74's estimate is not
// scaled by the half-width (docs/numerics.md), so with depth 30 it recursed for minutes on the
// first query of 256 per curve; 15 bounds that (and max_rel_error, the true distance error,
// shows the accuracy it reaches).
constexpr unsigned boost_root_max_depth = 15;
template <unsigned P>
void boost_toms748(benchmark::State& state, double tol, std::string set, int per_curve) {
    std::vector<curve_record<double>> curves;  // as invert_with_setup
    for (const auto& c : curve_set(set)) curves.push_back(curve_record<double>::from(c));
    const query_set q = queries_per_curve(set, per_curve);
    std::vector<double> answer(q.s.size());
    double evals = 0;
    for (auto _ : state) {
        evals = 0;
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const auto c = curves[i].to_cubic();
            auto s_of = [&](double u) {
                return boost::math::quadrature::gauss_kronrod<double, P>::integrate(
                    [&](double x) {
                        ++evals;
                        return c.speed(x);
                    },
                    0.0, u, boost_root_max_depth, tol);
            };
            const double L = s_of(1.0), T = tol * L;
            for (int j = 0; j < per_curve; ++j) {
                const std::size_t k = i * std::size_t(per_curve) + std::size_t(j);
                const double target = q.s[k];
                double last = L, last_u = 1;
                auto f = [&](double u) {
                    const double v = s_of(u) - target;
                    last = std::fabs(v), last_u = u;
                    return v;
                };
                auto stop = [&](double a, double b) {
                    return last <= T || std::fabs(b - a) <= 0x1.0p-50 * std::max(std::fabs(a), std::fabs(b));
                };
                std::uintmax_t iterations = 100;
                auto r = boost::math::tools::toms748_solve(f, 0.0, 1.0, -target, L - target, stop, iterations);
                benchmark::DoNotOptimize(r);
                answer[k] = last_u;
            }
        }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(q.s.size()));
    state.counters["evaluations_per_item"] = evals / double(q.s.size());
    report_distance_error(state, set, q.index, q.s, answer, tol);
}

// The GPU twins, on the device arcbench picks (ARCBENCH_VULKAN_DEVICE overrides): lavapipe here.
// Two timings per operation, as manual time: "kernel" (timestamp queries, the dispatches alone)
// and "end_to_end" (wall clock, with the uploads and downloads).
gpu::gpu_batch* gpu_engine(benchmark::State& state) {
    static std::unique_ptr<gpu::vulkan_engine> engine;
    static std::string failure;
    if (!engine && failure.empty()) {
        try {
            engine = std::make_unique<gpu::vulkan_engine>("");
        } catch (const gpu::gpu_error& e) {
            failure = e.what();
        }
    }
    if (!engine) state.SkipWithError(("no Vulkan device: " + failure).c_str());
    else state.SetLabel(engine->name());
    return engine ? &engine->batch() : nullptr;
}

void set_time(benchmark::State& state, const gpu::gpu_timing& t, bool kernel) {
    state.SetIterationTime(kernel ? t.kernel_seconds : t.wall_seconds);
}

template <class Real>
void gpu_evaluate(benchmark::State& state, bool kernel) {
    auto* g = gpu_engine(state);
    if (!g) return;
    evaluation_batch<Real> b;
    for (auto _ : state) set_time(state, g->evaluate<Real>(b.curves, b.index, b.u, 0, b.out), kernel);
    b.count(state);
}

// The device's roofline for gpu/evaluate: the same output written by the same pipeline, nothing
// read or computed.
template <class Real>
void gpu_stream_write(benchmark::State& state) {
    auto* g = gpu_engine(state);
    if (!g) return;
    evaluation_batch<Real> b;
    for (auto _ : state) set_time(state, g->stream_write<Real>(b.out), true);
    b.count(state);
}

void gpu_arclength(benchmark::State& state, arclength_method method, int n, double tol, std::string set, bool kernel) {
    auto* g = gpu_engine(state);
    if (!g) return;
    const auto curves = records_of<double>(set);
    arclength_options<double> o;
    o.method = method;
    o.n = n;
    o.tol = {tol, 0};
    std::vector<scalar_result<double>> out(curves.size());
    for (auto _ : state) set_time(state, g->arclength<double>(curves, o, out), kernel);
    state.SetItemsProcessed(state.iterations() * std::int64_t(curves.size()));
    report_error(state, set, out);
}

void gpu_invert(benchmark::State& state, inversion_method method, double tol, std::string set, bool kernel) {
    auto* g = gpu_engine(state);
    if (!g) return;
    const auto curves = records_of<double>(set);
    inversion_options<double> o;
    o.method = method;
    o.tol = {tol, 0};
    const batch_inverse<double> inv(curves, o, 0);
    const auto q = queries_for(inv);
    std::vector<scalar_result<double>> out(q.s.size());
    for (auto _ : state) set_time(state, g->invert<double>(inv, q.index, q.s, method, out), kernel);
    state.SetItemsProcessed(state.iterations() * std::int64_t(q.s.size()));
    double evals = 0, failed = 0;
    for (const auto& r : out) evals += r.evaluations, failed += r.status != double(ARCBENCH_RECORD_MET);
    state.counters["evaluations_per_item"] = evals / double(out.size());
    state.counters["not_met"] = failed;
    report_distance_error(state, set, q.index, q.s, values_of(out), tol);
}

std::string fmt(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", x);
    return b;
}

void register_all() {
    const int default_rule = arclength_options<double>{}.rule_points;
    using benchmark::RegisterBenchmark;
    for (int t : {1, 2}) {
        const std::string th = "/threads:" + std::to_string(t);
        const std::size_t big = std::size_t(1) << 20;
        RegisterBenchmark(("evaluate/precision:double" + th).c_str(), evaluate<double>, t, big)->UseRealTime();
        RegisterBenchmark(("evaluate/precision:float" + th).c_str(), evaluate<float>, t, big)->UseRealTime();
        RegisterBenchmark(("stream_write/precision:double" + th).c_str(), stream_write<double>, t, big)->UseRealTime();
        RegisterBenchmark(("stream_write/precision:float" + th).c_str(), stream_write<float>, t, big)->UseRealTime();
    }
    // 2^14 points (512 KiB of output, a 64th of the rows above): how much of evaluation is memory.
    RegisterBenchmark("evaluate/precision:double/points:16384/threads:1", evaluate<double>, 1, std::size_t(1) << 14)->UseRealTime();
    RegisterBenchmark("stream_write/precision:double/points:16384/threads:1", stream_write<double>, 1, std::size_t(1) << 14)->UseRealTime();
    for (std::string set : {"random", "hard"}) {
        for (int t : {1, 2}) {
            const std::string tail = "/set:" + set + "/threads:" + std::to_string(t);
            for (int n : {16, 64, 256}) {
                RegisterBenchmark(("arclength/method:simpson/n:" + std::to_string(n) + tail).c_str(), arclength, arclength_method::simpson, n, 0.0, set, t, default_rule)->UseRealTime();
                RegisterBenchmark(("arclength/method:chord-richardson/n:" + std::to_string(n) + tail).c_str(), arclength, arclength_method::chord_richardson, n, 0.0, set, t, default_rule)->UseRealTime();
            }
            for (double tol : {1e-6, 1e-9, 1e-12})
                RegisterBenchmark(("arclength/method:gauss/tol:" + fmt(tol) + tail).c_str(), arclength, arclength_method::gauss, 0, tol, set, t, default_rule)->UseRealTime();
            for (int rule : {15, 31})
                RegisterBenchmark(("arclength/method:gauss/rule:" + std::to_string(rule) + "/tol:1e-12" + tail).c_str(), arclength, arclength_method::gauss, 0, 1e-12, set, t, rule)->UseRealTime();
            for (double tol : {1e-6, 1e-12})
                RegisterBenchmark(("arclength/method:gauss-legendre-bounded/tol:" + fmt(tol) + tail).c_str(), arclength, arclength_method::gauss_legendre_bounded, 0, tol, set, t, default_rule)->UseRealTime();
            RegisterBenchmark(("cumulative/method:gauss/steps:16/tol:1e-12" + tail).c_str(), cumulative, arclength_method::gauss, 0, 1e-12, 16, set, t)->UseRealTime();
            RegisterBenchmark(("cumulative/method:simpson/steps:16/n:4" + tail).c_str(), cumulative, arclength_method::simpson, 4, 0.0, 16, set, t)->UseRealTime();
            // The table method at 1e-8: at 1e-12 its a-priori table size (inversion.hpp, M =
            // sqrt(max|Q''| / (4 T))) is far above max_table_size (2^16; docs/performance.md), so
            // it would only report not_met.
            for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::table, inversion_method::chebyshev}) {
                const double tol = m == inversion_method::table ? 1e-8 : 1e-12;
                RegisterBenchmark(("invert/method:" + std::string(to_string(m)) + "/tol:" + fmt(tol) + tail).c_str(), invert, m, tol, set, t)->UseRealTime();
            }
        }
        RegisterBenchmark(("baseline/scalar_loop/method:gauss/tol:1e-12/set:" + set).c_str(), arclength_scalar_loop, arclength_method::gauss, 0, 1e-12, set);
        RegisterBenchmark(("baseline/scalar_loop/method:gauss-legendre-bounded/tol:1e-12/set:" + set).c_str(), arclength_scalar_loop,
                          arclength_method::gauss_legendre_bounded, 0, 1e-12, set);
        RegisterBenchmark(("baseline/scalar_loop/method:simpson/n:64/set:" + set).c_str(), arclength_scalar_loop, arclength_method::simpson, 64, 0.0, set);
        for (double tol : {1e-6, 1e-9, 1e-12})
            RegisterBenchmark(("baseline/boost_gauss_kronrod15/tol:" + fmt(tol) + "/set:" + set).c_str(), boost_gauss_kronrod<15>, tol, set);
        RegisterBenchmark(("baseline/boost_gauss_kronrod31/tol:1e-12/set:" + set).c_str(), boost_gauss_kronrod<31>, 1e-12, set);
        RegisterBenchmark(("baseline/boost_gauss_kronrod61/tol:1e-12/set:" + set).c_str(), boost_gauss_kronrod<61>, 1e-12, set);
        RegisterBenchmark(("baseline/boost_tanh_sinh/tol:1e-12/set:" + set).c_str(), boost_tanh_sinh, 1e-12, set);
        for (int q : {1, 16, 256}) {
            const std::string tail = "/tol:1e-12/queries_per_curve:" + std::to_string(q) + "/set:" + set;
            RegisterBenchmark(("baseline/boost_toms748_gk15" + tail).c_str(), boost_toms748<15>, 1e-12, set, q);
            RegisterBenchmark(("baseline/boost_toms748_gk31" + tail).c_str(), boost_toms748<31>, 1e-12, set, q);
            RegisterBenchmark(("baseline/boost_toms748_gk61" + tail).c_str(), boost_toms748<61>, 1e-12, set, q);
            RegisterBenchmark(("invert_with_setup/method:newton" + tail).c_str(), invert_with_setup, inversion_method::newton, 1e-12, set, q, arclength_method::gauss);
            RegisterBenchmark(("invert_with_setup/method:bisection" + tail).c_str(), invert_with_setup, inversion_method::bisection, 1e-12, set, q, arclength_method::gauss);
            RegisterBenchmark(("invert_with_setup/method:newton/quadrature:gauss-legendre-bounded" + tail).c_str(), invert_with_setup,
                              inversion_method::newton, 1e-12, set, q, arclength_method::gauss_legendre_bounded);
            RegisterBenchmark(("invert_with_setup/method:chebyshev" + tail).c_str(), invert_with_setup, inversion_method::chebyshev, 1e-12, set, q,
                              arclength_method::gauss);
        }
        RegisterBenchmark(("baseline/speed_factorization/set:" + set).c_str(), speed_factorization, set, false);
        RegisterBenchmark(("baseline/speed_factorization/block:1/set:" + set).c_str(), speed_factorization, set, true);
        RegisterBenchmark(("baseline/gauss_legendre_plan/set:" + set).c_str(), gauss_legendre_plan, set, false);
        RegisterBenchmark(("baseline/gauss_legendre_plan/block:1/set:" + set).c_str(), gauss_legendre_plan, set, true);
        RegisterBenchmark(("invert_setup/method:newton/tol:1e-12/set:" + set).c_str(), invert_setup, inversion_method::newton, 1e-12, set,
                          arclength_method::gauss);
        RegisterBenchmark(("invert_setup/method:newton/quadrature:gauss-legendre-bounded/tol:1e-12/set:" + set).c_str(), invert_setup,
                          inversion_method::newton, 1e-12, set, arclength_method::gauss_legendre_bounded);
        RegisterBenchmark(("invert_setup/method:table/tol:1e-08/set:" + set).c_str(), invert_setup, inversion_method::table, 1e-8, set,
                          arclength_method::gauss);
        RegisterBenchmark(("invert_setup/method:chebyshev/tol:1e-12/set:" + set).c_str(), invert_setup, inversion_method::chebyshev, 1e-12, set,
                          arclength_method::gauss);
    }
    // Planar curves, where Boost's standing differs: adaptive Gauss against every Boost rule.
    {
        const std::string set = "random2d", tail = "/set:random2d/threads:1";
        for (int rule : {15, 31, 61})
            RegisterBenchmark(("arclength/method:gauss/rule:" + std::to_string(rule) + "/tol:1e-12" + tail).c_str(), arclength, arclength_method::gauss, 0, 1e-12, set, 1, rule)->UseRealTime();
        RegisterBenchmark(("arclength/method:gauss-legendre-bounded/tol:1e-12" + tail).c_str(), arclength, arclength_method::gauss_legendre_bounded, 0, 1e-12, set, 1, default_rule)->UseRealTime();
        RegisterBenchmark("baseline/boost_gauss_kronrod15/tol:1e-12/set:random2d", boost_gauss_kronrod<15>, 1e-12, set);
        RegisterBenchmark("baseline/boost_gauss_kronrod31/tol:1e-12/set:random2d", boost_gauss_kronrod<31>, 1e-12, set);
        RegisterBenchmark("baseline/boost_gauss_kronrod61/tol:1e-12/set:random2d", boost_gauss_kronrod<61>, 1e-12, set);
        RegisterBenchmark("baseline/boost_tanh_sinh/tol:1e-12/set:random2d", boost_tanh_sinh, 1e-12, set);
        RegisterBenchmark("baseline/speed_factorization/set:random2d", speed_factorization, set, false);
        RegisterBenchmark("baseline/speed_factorization/block:1/set:random2d", speed_factorization, set, true);
        RegisterBenchmark("baseline/gauss_legendre_plan/set:random2d", gauss_legendre_plan, set, false);
        RegisterBenchmark("baseline/gauss_legendre_plan/block:1/set:random2d", gauss_legendre_plan, set, true);
    }
    RegisterBenchmark("gpu/stream_write/precision:double/time:kernel", gpu_stream_write<double>)->UseManualTime();
    RegisterBenchmark("gpu/stream_write/precision:float/time:kernel", gpu_stream_write<float>)->UseManualTime();
    for (bool kernel : {true, false}) {
        const std::string time = kernel ? "/time:kernel" : "/time:end_to_end";
        RegisterBenchmark(("gpu/evaluate/precision:double" + time).c_str(), gpu_evaluate<double>, kernel)->UseManualTime();
        RegisterBenchmark(("gpu/evaluate/precision:float" + time).c_str(), gpu_evaluate<float>, kernel)->UseManualTime();
        for (std::string set : {"random", "hard"}) {
            RegisterBenchmark(("gpu/arclength/method:simpson/n:64/set:" + set + time).c_str(), gpu_arclength, arclength_method::simpson, 64, 0.0, set, kernel)->UseManualTime();
            RegisterBenchmark(("gpu/arclength/method:gauss/tol:1e-12/set:" + set + time).c_str(), gpu_arclength, arclength_method::gauss, 0, 1e-12, set, kernel)->UseManualTime();
            RegisterBenchmark(("gpu/arclength/method:gauss-legendre-bounded/tol:1e-12/set:" + set + time).c_str(), gpu_arclength, arclength_method::gauss_legendre_bounded, 0, 1e-12, set, kernel)->UseManualTime();
            RegisterBenchmark(("gpu/invert/method:newton/tol:1e-12/set:" + set + time).c_str(), gpu_invert, inversion_method::newton, 1e-12, set, kernel)->UseManualTime();
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
