// batch.hpp: every operation as a batch operation, parallel over the cores, in the one data
// layout that the Vulkan backend shares (STYLE.md, principle 8).
//
// Layout.  A curve is a curve_record: its four power-basis coefficients p0..p3, each padded to
// four lanes (x, y, z, 0), exactly like a GLSL std430 block `struct { vec4 p[4]; }` (dvec4 for
// double), so a std::vector<curve_record<Real>> is uploaded to a storage buffer as it is.
// Queries are structure-of-arrays: curve indices (uint32) and parameters (u, or distances s).
// Results are arrays: points as padded vec4, lengths and inversions as result records.
//
// Determinism.  Each item is computed by the same scalar code (cubic.hpp, arclength.hpp,
// inversion.hpp) whatever thread runs it, and nothing is reduced across items, so results are
// bitwise identical for any thread count (batch_test checks 1 against 2 threads).
//
// Memory.  The batch functions write into caller-provided spans and allocate nothing per query;
// inversion allocates its per-curve tables once, in batch_inverse's constructor.  Callers stream
// large batches in chunks (batch_chunk_size items at a time; see experiments/cli/eval_command.cpp).
#pragma once

#include <omp.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/batch_contract.h"
#include "arcbench/gauss_legendre_batch.hpp"
#include "arcbench/inversion.hpp"

namespace arcbench {

// Four lanes of a std430 record (a GLSL vec4, dvec4 or ivec4), indexed like an array.
template <class T>
struct lanes4 {
    T v[4];
    T& operator[](int i) { return v[i]; }
    const T& operator[](int i) const { return v[i]; }
};

template <class Real>
struct alignas(4 * sizeof(Real)) curve_record {
    ARCBENCH_CURVE_RECORD(lanes4<Real>)  // p[k] = (x, y, z, 0) of the coefficient of u^k (batch_contract.h)

    static curve_record from(const cubic<Real, 3>& c) {
        curve_record r{};
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) r.p[k][d] = c.p[k][d];
        return r;
    }
    cubic<Real, 3> to_cubic() const {
        cubic<Real, 3> c;
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) c.p[k][d] = p[k][d];
        return c;
    }
};
static_assert(sizeof(curve_record<double>) == 128 && alignof(curve_record<double>) == 32, "std430 dvec4 p[4]");
static_assert(sizeof(curve_record<float>) == 64 && alignof(curve_record<float>) == 16, "std430 vec4 p[4]");
static_assert(offsetof(curve_record<double>, p) == 0);

// A point or derivative, padded like a std430 vec4 / dvec4 (w: +0 from batch_evaluate).
template <class Real>
struct alignas(4 * sizeof(Real)) point_record {
    Real x, y, z, w;
};
static_assert(sizeof(point_record<double>) == 32 && sizeof(point_record<float>) == 16);

// One arclength or inversion result, std430-compatible (4 lanes of Real).
template <class Real>
struct alignas(4 * sizeof(Real)) scalar_result {
    // value: the length, or the parameter U; error_estimate: the length's error estimate, or
    // the inversion's residual; evaluations: integrand evaluations (exact in float up to 2^24);
    // status: batch_contract.h's ARCBENCH_RECORD_*: met (0); not met (1; a length: stopped at
    // the roundoff floor; an inversion: missed or clamped); invalid input (2; a NaN or infinite
    // coefficient, a NaN s; value is NaN); a length that stopped at the maximum depth (3).
    ARCBENCH_SCALAR_RESULT(Real)
};

// The status code of a length (scalar_result::status) from the quadrature's status, and back
// (code 0 is converged for an adaptive method, not_adaptive for a fixed rule).
// The codes are batch_contract.h's ARCBENCH_RECORD_*.
inline double batch_status_code(quadrature_status s) {
    switch (s) {
        case quadrature_status::converged:
        case quadrature_status::not_adaptive: return ARCBENCH_RECORD_MET;
        case quadrature_status::roundoff_limited: return ARCBENCH_RECORD_NOT_MET;
        case quadrature_status::invalid_input: return ARCBENCH_RECORD_INVALID_INPUT;
        default: return ARCBENCH_RECORD_MAX_DEPTH;
    }
}
inline quadrature_status quadrature_status_of(double code, bool adaptive) {
    if (code == ARCBENCH_RECORD_NOT_MET) return quadrature_status::roundoff_limited;
    if (code == ARCBENCH_RECORD_INVALID_INPUT) return quadrature_status::invalid_input;
    if (code == ARCBENCH_RECORD_MAX_DEPTH) return quadrature_status::max_depth;
    return adaptive ? quadrature_status::converged : quadrature_status::not_adaptive;
}

// A length as a record, and back (the subdivision count does not travel).
template <class Real>
scalar_result<Real> to_record(const quadrature_result<Real>& r) {
    return {r.value, r.error_estimate, Real(r.evaluations), Real(batch_status_code(r.status))};
}
template <class Real>
quadrature_result<Real> length_of_record(const scalar_result<Real>& r, bool adaptive) {
    quadrature_result<Real> q;
    q.value = r.value;
    q.error_estimate = r.error_estimate;
    q.evaluations = std::size_t(r.evaluations);
    q.status = quadrature_status_of(double(r.status), adaptive);
    return q;
}

// An inversion as a record (status 0 only when met and not clamped; 2 for invalid input), and
// back: the answer to the distance s on `inverse`, whose length tells a clamped query (which,
// as on the CPU, meets its tolerance: its answer is the end, exactly).  The iteration count
// does not travel (-1, not counted).
template <class Real>
scalar_result<Real> to_record(const inversion_result<Real>& r) {
    const Real status = Real(r.invalid_input                     ? ARCBENCH_RECORD_INVALID_INPUT
                             : (r.met_tolerance && !r.clamped) ? ARCBENCH_RECORD_MET
                                                               : ARCBENCH_RECORD_NOT_MET);
    return {r.U, r.residual, Real(r.evaluations), status};
}
template <class Real>
inversion_result<Real> inversion_of_record(const scalar_result<Real>& r, Real s, const Real& length) {
    inversion_result<Real> q;
    q.U = r.value;
    q.residual = r.error_estimate;
    q.evaluations = std::size_t(r.evaluations);
    q.iterations = -1;
    if (r.status == Real(ARCBENCH_RECORD_INVALID_INPUT)) {
        q.invalid_input = true;
        q.met_tolerance = false;
        q.s = s;
        return q;
    }
    q.clamped = s < Real(0) || s > length;
    q.s = s < Real(0) ? Real(0) : (s > length ? length : s);
    q.met_tolerance = q.clamped || r.status == Real(ARCBENCH_RECORD_MET);
    return q;
}
static_assert(sizeof(scalar_result<double>) == 32 && sizeof(scalar_result<float>) == 16);

// Batches larger than this are streamed by the callers; 2^16 items of 32 bytes is 2 MiB.
inline constexpr std::size_t batch_chunk_size = std::size_t(1) << 16;

// The number of threads to use: `requested` if positive, else all cores.
inline int batch_threads(int requested) { return requested > 0 ? requested : omp_get_num_procs(); }

template <class Real>
std::vector<curve_record<Real>> to_records(const std::vector<cubic<Real, 3>>& curves) {
    std::vector<curve_record<Real>> r;
    r.reserve(curves.size());
    for (const auto& c : curves) r.push_back(curve_record<Real>::from(c));
    return r;
}

// out[i] = derivative `order` (0..3) of curve curve_index[i] at u[i].
template <class Real>
void batch_evaluate(std::span<const curve_record<Real>> curves, std::span<const std::uint32_t> curve_index,
                    std::span<const Real> u, int order, std::span<point_record<Real>> out, int threads = 0) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(u.size());
    // All four lanes of the padded records at once (x, y, z and the pad): four independent
    // Horner chains on contiguous lanes, one vector register per coefficient, and one vector
    // store (storing a constant 0 in w instead is slower: arcbench_benchmarks
    // evaluate/precision:double/threads:1, docs/performance.md).  The pad of a record from
    // curve_record::from is 0, and every Horner form maps 0 to exactly +0 for finite u, so w is
    // +0.  The same Horner forms as cubic::evaluate: x, y, z equal the scalar ones bit for bit.
    auto run = [&](auto horner) {
#pragma omp parallel for schedule(static) num_threads(batch_threads(threads))
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const auto& c = curves[curve_index[i]];
            const Real t = u[i];
            Real v[4];
            for (int l = 0; l < 4; ++l) v[l] = horner(c.p[0][l], c.p[1][l], c.p[2][l], c.p[3][l], t);
            out[i] = {v[0], v[1], v[2], v[3]};
        }
    };
    switch (order) {
        case 0: run([](Real p0, Real p1, Real p2, Real p3, Real t) { return p0 + t * (p1 + t * (p2 + t * p3)); }); break;
        case 1: run([](Real, Real p1, Real p2, Real p3, Real t) { return p1 + t * (Real(2) * p2 + t * (Real(3) * p3)); }); break;
        case 2: run([](Real, Real, Real p2, Real p3, Real t) { return Real(2) * p2 + t * (Real(6) * p3); }); break;
        default: run([](Real, Real, Real, Real p3, Real) { return Real(6) * p3; }); break;
    }
}

namespace detail {

// emit(i, length of curves[i]) for every curve, in parallel; a NaN or infinite curve gets a NaN
// value and status invalid_input, never a silent NaN.
template <class Real, class Emit>
void for_each_length(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt, int threads, Emit&& emit) {
    check_options(opt);  // std::invalid_argument here, not inside the parallel loop
    if (opt.method == arclength_method::gauss_legendre_bounded) {
        // Many curves' panels per vector (gauss_legendre_batch.hpp), the same bits.
        batch_gauss_legendre_bounded<Real>(curves.size(), [&](std::size_t i) { return curves[i].to_cubic(); }, opt, batch_threads(threads), emit);
        return;
    }
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(curves.size());
    // guided: large chunks first, then smaller ones for the uneven tail (adaptive Gauss);
    // dynamic, 16 costs short items their scaling (arcbench_benchmarks arclength/*/threads rows,
    // docs/performance.md).
#pragma omp parallel for schedule(guided) num_threads(batch_threads(threads))
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        quadrature_result<Real> r;
        try {
            r = segment_arclength(curves[i].to_cubic(), opt);
        } catch (const std::domain_error&) {
            r.value = std::numeric_limits<Real>::quiet_NaN();
            r.status = quadrature_status::invalid_input;
        }
        emit(std::size_t(i), r);
    }
}

// emit(i, answer to query i) for every query (inverse_of(curve_index[i]), s[i]), in parallel.  A
// NaN s, or one outside [0, length] under the error policy, gets a NaN U and invalid_input (the
// exception must not leave the OpenMP region).
template <class Real, class InverseOf, class Emit>
void for_each_inversion(InverseOf&& inverse_of, std::span<const std::uint32_t> curve_index, std::span<const Real> s,
                        inversion_method method, int threads, Emit&& emit) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(dynamic, 64) num_threads(batch_threads(threads))
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        inversion_result<Real> r;
        try {
            r = inverse_of(curve_index[i]).invert(s[i], method);
        } catch (const std::domain_error&) {
            r.U = std::numeric_limits<Real>::quiet_NaN();
            r.s = s[i];
            r.invalid_input = true;
            r.met_tolerance = false;
        }
        emit(std::size_t(i), r);
    }
}

}  // namespace detail

// out[i] = the length of curves[i] by the method of `opt` (a NaN or infinite curve: status 2).
template <class Real>
void batch_arclength(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                     std::span<scalar_result<Real>> out, int threads = 0) {
    detail::for_each_length(curves, opt, threads, [&](std::size_t i, const quadrature_result<Real>& r) { out[i] = to_record(r); });
}

// Cumulative tables of many curves: table[i (steps + 1) + j] = s_i(j / steps), j = 0..steps, by
// the method of `opt` (cumulative_lengths in arclength.hpp, the same bits), and totals[i] = the
// length of curve i with its error estimate, evaluations and status.  A NaN or infinite curve
// gets a row of NaN and status 2.  Throws std::invalid_argument, before any work, when steps < 1,
// the spans do not have those sizes, or the options are invalid.
template <class Real>
void batch_cumulative_lengths(std::span<const curve_record<Real>> curves, int steps, const arclength_options<Real>& opt,
                              std::span<Real> table, std::span<scalar_result<Real>> totals, int threads = 0) {
    if (steps < 1) throw std::invalid_argument("a cumulative table needs at least 1 step");
    const std::size_t row = std::size_t(steps) + 1;
    if (table.size() != curves.size() * row || totals.size() != curves.size())
        throw std::invalid_argument("cumulative table: the output spans must hold curves x (steps + 1) entries and one total per curve");
    check_options(opt);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(curves.size());
#pragma omp parallel for schedule(guided) num_threads(batch_threads(threads))
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const auto out = table.subspan(std::size_t(i) * row, row);
        try {
            totals[i] = to_record(cumulative_lengths(curves[i].to_cubic(), opt, out));
        } catch (const std::domain_error&) {
            for (auto& x : out) x = std::numeric_limits<Real>::quiet_NaN();
            totals[i] = {std::numeric_limits<Real>::quiet_NaN(), Real(0), Real(0), Real(ARCBENCH_RECORD_INVALID_INPUT)};
        }
    }
}

// Inversion of many distances on many curves: per-curve tables are built once (in parallel),
// then each query (curve index, s) is answered without allocating.
template <class Real>
class batch_inverse {
public:
    batch_inverse(std::span<const curve_record<Real>> curves, const inversion_options<Real>& opt, int threads = 0)
        : threads_(threads) {
        inverses_.reserve(curves.size());
        for (const auto& c : curves) inverses_.emplace_back(spline<Real, 3>{{c.to_cubic()}}, opt, deferred{});
        const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(curves.size());
        // An exception must not leave an OpenMP region (that would terminate the program): each
        // failure is kept, and the one of the first failing curve is thrown after the loop,
        // naming the curve.
        std::vector<std::string> failures(curves.size());
        // Blocks of 16 curves: their speeds factored together, eight to a SIMD loop
        // (find_speed_zeros_of: the same bits as one curve at a time), and on bounded panels
        // their first plans made together (gauss_legendre_planner: the same plans as one segment
        // at a time).  Blocks of 8, 16 and 32, three alternated rounds (`arcbench_benchmarks
        // --benchmark_filter='invert_setup/method:newton/quadrature:gauss-legendre-bounded/tol:1e-12/set:(random|hard)$'
        // --benchmark_min_time=0.2`, k curves/s): 1067-1145, 1157-1181 and 1165-1184 on the
        // random set, 935-982, 967-980 and 949-963 on the hard set; 16 is within the noise of 32
        // and ahead of 8.
        constexpr std::ptrdiff_t block = 16;
#pragma omp parallel for schedule(dynamic, 1) num_threads(batch_threads(threads_))
        for (std::ptrdiff_t first = 0; first < n; first += block) {
            const std::ptrdiff_t last = std::min(n, first + block);
            thread_local gauss_legendre_planner<Real, 3> planner;
            thread_local std::vector<gauss_legendre_plan_request<Real, 3>> requests;
            thread_local std::vector<gauss_legendre_panel<Real>> panels;
            std::array<gauss_legendre_plan_span, block> spans;
            std::array<int, block> planned;  // the request of each curve's one segment, or -1
            std::vector<speed_function<Real, 3>*> speeds;
            for (std::ptrdiff_t i = first; i < last; ++i) {
                try {
                    inverses_[i].start();
                    for (std::size_t k = 0; k < inverses_[i].inverse->segment_count(); ++k) speeds.push_back(&inverses_[i].inverse->unfactored_speed(k));
                } catch (const std::exception& e) {
                    failures[i] = e.what()[0] ? e.what() : "failed";
                }
            }
            find_speed_zeros_of<Real, 3>(speeds.size(), [&](std::size_t k) -> speed_function<Real, 3>& { return *speeds[k]; });
            requests.clear();
            for (std::ptrdiff_t i = first; i < last; ++i) {
                gauss_legendre_plan_request<Real, 3> q;
                const bool plan = failures[i].empty() && inverses_[i].inverse->segment_count() == 1 &&
                                  inverses_[i].inverse->first_plan_request(0, q);
                planned[std::size_t(i - first)] = plan ? int(requests.size()) : -1;
                if (plan) requests.push_back(q);
            }
            panels.clear();
            planner.plan(requests, panels, std::span(spans).first(requests.size()));
            for (std::ptrdiff_t i = first; i < last; ++i) {
                if (!failures[i].empty()) continue;
                try {
                    const int k = planned[std::size_t(i - first)];
                    if (k >= 0) {
                        const auto& span = spans[std::size_t(k)];
                        const gauss_legendre_first_pass<Real> pass{{panels.data() + span.first, span.count}, span.outcome};
                        inverses_[i].inverse->complete({&pass, 1});
                    } else {
                        inverses_[i].inverse->complete();
                    }
                } catch (const std::exception& e) {
                    failures[i] = e.what()[0] ? e.what() : "failed";
                }
            }
        }
        for (std::size_t i = 0; i < failures.size(); ++i)
            if (!failures[i].empty()) throw std::domain_error("curve " + std::to_string(i) + ": " + failures[i]);
    }

    const arclength_inverse<Real, 3>& curve(std::size_t i) const { return *inverses_[i].inverse; }
    std::size_t size() const { return inverses_.size(); }

    void invert(std::span<const std::uint32_t> curve_index, std::span<const Real> s, std::span<scalar_result<Real>> out,
                inversion_method method) const {
        detail::for_each_inversion<Real>([this](std::uint32_t c) -> const arclength_inverse<Real, 3>& { return *inverses_[c].inverse; },
                                         curve_index, s, method, threads_,
                                         [&](std::size_t i, const inversion_result<Real>& r) { out[i] = to_record(r); });
    }

private:
    struct deferred {};
    struct slot {
        spline<Real, 3> curve;
        inversion_options<Real> options;
        std::optional<arclength_inverse<Real, 3>> inverse;
        slot(spline<Real, 3> c, const inversion_options<Real>& o, deferred) : curve(std::move(c)), options(o) {}
        void start() { inverse.emplace(std::move(curve), options, arclength_inverse<Real, 3>::unfactored); }
    };
    std::vector<slot> inverses_;
    int threads_;
};

}  // namespace arcbench
