// gpu_batch.cpp: see gpu_batch.hpp.
#include "arcbench/gpu/gpu_batch.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "buffer.hpp"
#include "pipeline_cache.hpp"
#include "records.hpp"
#include "submission.hpp"

namespace arcbench::gpu {

// The operations' state on top of the layers: the pipelines, the submission, and one buffer per
// binding, kept between calls and grown when too small (allocating fresh memory per call made
// every call pay the first-touch page faults of its output: on lavapipe, most of the evaluation
// kernel's time).
struct gpu_batch::impl {
    const vulkan_context& ctx;
    pipeline_cache pipelines;
    submission submit;
    std::array<std::unique_ptr<buffer>, binding_count> slots;

    explicit impl(const vulkan_context& c) : ctx(c), pipelines(c), submit(c) {}
    ~impl() {
        for (auto& b : slots) b.reset();
    }

    buffer& slot(std::uint32_t binding, std::size_t bytes) {
        auto& b = slots[binding];
        if (!b || b->size < bytes) {
            b.reset();
            b = std::make_unique<buffer>(ctx, bytes);
        }
        return *b;
    }

    // One dispatch of `pipe`: (push constants, their size, items) -> kernel seconds.
    auto dispatcher(VkPipeline pipe) {
        return [this, pipe](const void* push, std::uint32_t size, std::size_t items) {
            return submit.dispatch(pipe, pipelines.layout(), pipelines.set(), push, size, items);
        };
    }
};

gpu_batch::gpu_batch(vulkan_context& context, std::size_t max_chunk_items)
    : impl_(std::make_unique<impl>(context)), context_(context), max_chunk_items_(max_chunk_items), float64_(context.info().float64) {}

gpu_batch::~gpu_batch() = default;

void gpu_batch::inject_failure(VkResult r) { impl_->submit.inject_failure(r); }

template <class Real>
void gpu_batch::require_precision() const {
    if (std::is_same_v<Real, double> && !float64_)
        throw gpu_error(context_.info().name + ": the device has no float64 support (shaderFloat64); double precision needs it, float precision does not");
}

// Items per chunk: every per-item binding within maxStorageBufferRange, the workgroup count
// within its limit, and within max_chunk_items (tests).
std::size_t gpu_batch::chunk_items(std::size_t n, std::size_t largest_item_bytes) const {
    const auto& info = context_.info();
    std::size_t chunk = std::min<std::size_t>(info.max_storage_buffer_range / largest_item_bytes,
                                              std::size_t(info.max_workgroup_count_x) * workgroup);
    if (max_chunk_items_) chunk = std::min(chunk, max_chunk_items_);
    return std::max<std::size_t>(1, std::min(chunk, n));
}

namespace {
void require_one_binding(std::size_t bytes, const device_info& info, const char* what) {
    if (bytes > info.max_storage_buffer_range)
        throw gpu_error(std::string(what) + " (" + std::to_string(bytes) + " bytes) exceeds one storage-buffer binding (" +
                        std::to_string(info.max_storage_buffer_range) + " bytes)");
}
}  // namespace

namespace {
// What every operation shares around its work: the wall clock (uploads, dispatches and
// downloads), and nothing at all for an empty batch.
template <class Body>
gpu_timing timed_operation(std::size_t n, Body&& body) {
    const auto t0 = std::chrono::steady_clock::now();
    gpu_timing timing;
    if (n == 0) return timing;
    body(timing);
    timing.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return timing;
}

// The push constants of a shader that reads only the chunk's size (evaluate.comp).
template <class Real>
push_constants<Real> chunk_only(std::size_t m) {
    return {std::uint32_t(m), 0, 0, 0, Real(0), Real(0), Real(0)};
}

// The chunk loop of every operation: for each chunk of at most `chunk` items, upload(first, m)
// fills the per-item inputs, one dispatch runs with the push constants pc(m), and the m outputs
// are copied back from out_buf into out[first ..]; the kernel times and chunks add up in timing.
template <class Out, class Dispatch, class Upload, class Push>
void run_chunks(Dispatch dispatch, std::size_t n, std::size_t chunk, Upload upload, Push pc, const buffer& out_buf,
                std::span<Out> out, gpu_timing& timing) {
    for (std::size_t first = 0; first < n; first += chunk) {
        const std::size_t m = std::min(chunk, n - first);
        upload(first, m);
        const auto push = pc(m);
        timing.kernel_seconds += dispatch(&push, sizeof push, m);
        std::memcpy(out.data() + first, out_buf.mapped, m * sizeof(Out));
        ++timing.chunks;
    }
}
}  // namespace

template <class Real>
gpu_timing gpu_batch::evaluate(std::span<const curve_record<Real>> curves, std::span<const std::uint32_t> index,
                               std::span<const Real> u, int order, std::span<point_record<Real>> out) {
    require_precision<Real>();
    if (order < 0 || order > 3) throw std::invalid_argument("the derivative order must be 0, 1, 2 or 3");
    const std::size_t n = u.size();
    return timed_operation(n, [&](gpu_timing& timing) {
        require_one_binding(curves.size_bytes(), context_.info(), "the curve table");
        const std::size_t chunk = chunk_items(n, sizeof(point_record<Real>));
        buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, curves.size_bytes()),
               &index_buf = impl_->slot(ARCBENCH_BINDING_INDICES, chunk * sizeof(std::uint32_t)),
               &param_buf = impl_->slot(ARCBENCH_BINDING_PARAMS, chunk * sizeof(Real)),
               &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(point_record<Real>));
        std::memcpy(curve_buf.mapped, curves.data(), curves.size_bytes());
        impl_->pipelines.bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_INDICES, &index_buf}, {ARCBENCH_BINDING_PARAMS, &param_buf},
                     {ARCBENCH_BINDING_OUT, &out_buf}});
        const VkPipeline pipe = impl_->pipelines.pipeline(shader::evaluate, std::is_same_v<Real, double>, {order});
        run_chunks(impl_->dispatcher(pipe), n, chunk,
                   [&](std::size_t first, std::size_t m) {
                       std::memcpy(index_buf.mapped, index.data() + first, m * sizeof(std::uint32_t));
                       std::memcpy(param_buf.mapped, u.data() + first, m * sizeof(Real));
                   },
                   chunk_only<Real>,
                   out_buf, out, timing);
    });
}

template <class Real>
gpu_timing gpu_batch::stream_write(std::span<point_record<Real>> out) {
    require_precision<Real>();
    const std::size_t n = out.size();
    return timed_operation(n, [&](gpu_timing& timing) {
        const std::size_t chunk = chunk_items(n, sizeof(point_record<Real>));
        buffer& out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(point_record<Real>));
        impl_->pipelines.bind({{ARCBENCH_BINDING_OUT, &out_buf}});
        const VkPipeline pipe = impl_->pipelines.pipeline(shader::evaluate, std::is_same_v<Real, double>, {-1});
        run_chunks(impl_->dispatcher(pipe), n, chunk, [](std::size_t, std::size_t) {},
                   chunk_only<Real>,
                   out_buf, out, timing);
    });
}

template <class Real>
gpu_timing gpu_batch::arclength(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                                std::span<scalar_result<Real>> out) {
    require_precision<Real>();
    using m = arclength_method;
    check_options(opt);
    if (!has_gpu_twin(opt.method))
        throw std::invalid_argument(std::string(to_string(opt.method)) + " has no GPU twin (it runs on the cpu engine only)");
    if (opt.method == m::gauss_legendre_bounded || opt.method == m::gauss_legendre) return gauss_legendre_lengths<Real>(curves, opt, out);
    const int points = opt.method == m::gauss ? opt.rule_points : 15;
    const std::vector<Real> rule = rule_table<Real>(points);
    const std::size_t n = curves.size();
    return timed_operation(n, [&](gpu_timing& timing) {
        const std::size_t chunk = chunk_items(n, std::max(sizeof(curve_record<Real>), sizeof(speed_zeros_record<Real>)));
        buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, chunk * sizeof(curve_record<Real>)),
               &rule_buf = impl_->slot(ARCBENCH_BINDING_RULE, rule.size() * sizeof(Real)),
               &zeros_buf = impl_->slot(ARCBENCH_BINDING_ZEROS, chunk * sizeof(speed_zeros_record<Real>)),
               &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(scalar_result<Real>));
        std::memcpy(rule_buf.mapped, rule.data(), rule.size() * sizeof(Real));
        impl_->pipelines.bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_RULE, &rule_buf}, {ARCBENCH_BINDING_ZEROS, &zeros_buf},
                     {ARCBENCH_BINDING_OUT, &out_buf}});
        const VkPipeline pipe = impl_->pipelines.pipeline(shader::arclength, std::is_same_v<Real, double>,
                                                {int(opt.method), points, int(rule.size() / 3)});
        run_chunks(impl_->dispatcher(pipe), n, chunk,
                   [&](std::size_t first, std::size_t k) {
                       std::memcpy(curve_buf.mapped, curves.data() + first, k * sizeof(curve_record<Real>));
                       // The factored speed of each rescaled curve, for the error bound (adaptive Gauss).
                       auto* zeros = static_cast<speed_zeros_record<Real>*>(zeros_buf.mapped);
                       if (opt.method == m::gauss)
                           for (std::size_t q = 0; q < k; ++q) zeros[q] = speed_zeros_of(curves[first + q]);
                   },
                   [&](std::size_t k) {
                       return push_constants<Real>{std::uint32_t(k), 0, opt.n, opt.max_depth, opt.tol.relative, opt.tol.absolute, opt.split_ratio};
                   },
                   out_buf, out, timing);
    });
}

// Bounded Gauss-Legendre: each curve prepared as segment_arclength prepares it (rescaled by
// 2^-e, p0 dropped), planned together on the CPU (gauss_legendre_planner), every
// panel of every curve evaluated on the device (gauss_legendre.comp), each curve finished on the CPU from its panels' sums in order
// (finish_gauss_legendre); a curve whose first plan assumed too much length is planned again and
// its panels evaluated in a second round, as on the CPU.  The fixed rule (method gauss-legendre)
// is the same with one panel, [0, 1], of opt.n points, finished as fixed_gauss_legendre.  The
// CPU's share (preparing, factoring and planning in tasks of gauss_legendre_batch_block curves,
// as the CPU batch's blocks, finishing) runs on OpenMP's threads while the device waits; a segment's plan and its finish depend on that
// segment alone, so the results are the same bits on any number of threads.
template <class Real>
gpu_timing gpu_batch::gauss_legendre_lengths(std::span<const curve_record<Real>> curves, const arclength_options<Real>& opt,
                                             std::span<scalar_result<Real>> out) {
    const std::size_t n = curves.size();
    const bool fixed = opt.method == arclength_method::gauss_legendre;
    const gauss_legendre_rule<Real>* fixed_rule = fixed ? &gauss_legendre_rule_of<Real>(opt.n) : nullptr;
    return timed_operation(n, [&](gpu_timing& timing) {
        struct curve_state {
            std::optional<scaled_segment<Real, 3>> form;
            bool active = false;
            std::optional<speed_function<Real, 3>> f;
            tolerance<Real> tol{};
            Real allowed{0};
            plan_outcome outcome = plan_outcome::met;
            std::uint32_t first = 0, count = 0;  // its panels in this pass's flat list
            quadrature_result<Real> r;
        };
        // The working memory, kept from call to call on each thread: a large batch would
        // otherwise fault its pages in afresh on every call (glibc returns large blocks to the
        // system), which measured as much as the plan itself.
        struct working_memory {
            std::vector<curve_state> st;
            std::vector<curve_record<Real>> scaled;
            std::vector<gauss_legendre_planner<Real, 3>> planners;  // one per thread
            std::vector<gauss_legendre_plan_request<Real, 3>> requests;
            std::vector<gauss_legendre_plan_span> spans;
            std::vector<std::vector<gauss_legendre_panel<Real>>> block_panels;  // each block's plan
            std::vector<gauss_legendre_panel<Real>> panels;  // every active curve's, curve by curve
            std::vector<gauss_legendre_panel_record<Real>> records;
            std::vector<gauss_legendre_sum<Real>> panel_sums;
            std::vector<point_record<Real>> sums;
        };
        thread_local working_memory memory;
        auto& st = memory.st;
        st.assign(n, curve_state{});
        auto& scaled = memory.scaled;
        scaled.assign(n, curve_record<Real>{});
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            auto& c = st[i];
            c.r.status = fixed ? quadrature_status::not_adaptive : quadrature_status::converged;
            const cubic<Real, 3> q = curves[i].to_cubic();
            try {
                c.form.emplace(q);  // segment_arclength's scaled form
            } catch (const std::domain_error&) {
                c.r.value = std::numeric_limits<Real>::quiet_NaN();
                c.r.status = quadrature_status::invalid_input;
                continue;
            }
            if (q.is_point()) continue;
            scaled[i] = curve_record<Real>::from(c.form->s);
            c.f.emplace(c.form->s, speed_function<Real, 3>::unfactored);
            c.tol = c.form->scaled(opt.tol);
            if (!fixed) {
                c.allowed = gauss_legendre_allowance(*c.f, Real(0), Real(1), c.tol);
                c.r.evaluations = 1;
            }
            c.active = true;
        }
        // The zeros, a task's curves at a time (find_speed_zeros_of: SIMD lanes across curves;
        // the same bits on any thread count).
        const std::size_t task = gauss_legendre_batch_block(n, omp_get_max_threads());
        const auto chunks = std::ptrdiff_t((n + task - 1) / task);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t chunk = 0; chunk < chunks; ++chunk) {
            std::size_t active[gauss_legendre_batch_most], count = 0;
            for (std::size_t i = std::size_t(chunk) * task; i < std::min(n, std::size_t(chunk + 1) * task); ++i)
                if (st[i].active) active[count++] = i;
            find_speed_zeros_of<Real, 3>(count, [&](std::size_t k) -> speed_function<Real, 3>& { return *st[active[k]].f; });
        }
        std::vector<std::int32_t> offsets;
        std::vector<Real> rule = gauss_legendre_table<Real>(offsets);
        const auto fixed_offset = std::int32_t(rule.size());
        if (fixed) {
            rule.insert(rule.end(), fixed_rule->x, fixed_rule->x + fixed_rule->n);
            rule.insert(rule.end(), fixed_rule->w, fixed_rule->w + fixed_rule->n);
        }
        static const Real fixed_cap = rho_cap<Real>(2 * gauss_legendre_max_fixed_order - 1);
        require_one_binding(n * sizeof(curve_record<Real>), context_.info(), "the curve table");
        buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, n * sizeof(curve_record<Real>)),
               &rule_buf = impl_->slot(ARCBENCH_BINDING_RULE, rule.size() * sizeof(Real));
        std::memcpy(curve_buf.mapped, scaled.data(), n * sizeof(curve_record<Real>));
        std::memcpy(rule_buf.mapped, rule.data(), rule.size() * sizeof(Real));
        const VkPipeline pipe = impl_->pipelines.pipeline(shader::gauss_legendre, std::is_same_v<Real, double>, {0});
        auto& planners = memory.planners;
        planners.resize(std::size_t(omp_get_max_threads()));
        auto& block_panels = memory.block_panels;
        auto& requests = memory.requests;
        auto& spans = memory.spans;
        auto& panels = memory.panels;
        auto& records = memory.records;
        auto& panel_sums = memory.panel_sums;
        auto& sums = memory.sums;
        for (int pass = 0; pass < 2; ++pass) {
            requests.clear(), panels.clear(), records.clear();
            if (!fixed) {
                // The active curves planned together (gauss_legendre_planner).
                for (const auto& c : st)
                    if (c.active) requests.push_back({&*c.f, Real(0), Real(1), c.allowed});
                spans.resize(requests.size());
                // Each block into its own list, then the lists in order, their spans moved by the
                // panels before them.
                const std::size_t per_block = gauss_legendre_batch_block(requests.size(), omp_get_max_threads());
                const std::size_t blocks = (requests.size() + per_block - 1) / per_block;
                if (block_panels.size() < blocks) block_panels.resize(blocks);
#pragma omp parallel for schedule(dynamic, 1)
                for (std::size_t b = 0; b < blocks; ++b) {
                    const std::size_t first = b * per_block, k = std::min(per_block, requests.size() - first);
                    block_panels[b].clear();
                    planners[std::size_t(omp_get_thread_num())].plan(std::span(requests).subspan(first, k), block_panels[b],
                                                                     std::span(spans).subspan(first, k));
                }
                for (std::size_t b = 0; b < blocks; ++b) {
                    const auto base = std::uint32_t(panels.size());
                    for (std::size_t r = b * per_block; r < std::min(requests.size(), (b + 1) * per_block); ++r)
                        spans[r].first += base;
                    panels.insert(panels.end(), block_panels[b].begin(), block_panels[b].end());
                }
            }
            for (std::size_t i = 0, r = 0; i < n; ++i) {
                auto& c = st[i];
                if (!c.active) continue;
                if (fixed) {
                    const auto t = speed_bound_terms_of<Real, 3>(c.f->d1, c.f->d2, c.f->d3, c.f->zeros, Real(0), Real(1), fixed_cap);
                    c.first = std::uint32_t(panels.size()), c.count = 1;
                    panels.push_back({Real(0), Real(1), -1, t.bound(2 * opt.n - 1)});
                } else {
                    const auto& span = spans[r++];
                    c.outcome = span.outcome, c.first = span.first, c.count = span.count;
                }
                for (std::uint32_t j = c.first; j < c.first + c.count; ++j) {
                    const auto& p = panels[j];
                    const int order = fixed ? opt.n : gauss_legendre_orders[std::size_t(p.rule)];
                    records.push_back({{{p.a, p.b, Real(0), Real(0)}},
                                       {{std::int32_t(i), fixed ? fixed_offset : offsets[std::size_t(p.rule)], order, 0}}});
                    c.r.evaluations += std::size_t(order);
                }
            }
            if (records.empty()) break;
            const std::size_t np = records.size();
            sums.assign(np, point_record<Real>{});
            const std::size_t chunk = chunk_items(np, sizeof(gauss_legendre_panel_record<Real>));
            buffer &panel_buf = impl_->slot(ARCBENCH_BINDING_PIECES, chunk * sizeof(gauss_legendre_panel_record<Real>)),
                   &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(point_record<Real>));
            impl_->pipelines.bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_RULE, &rule_buf},
                                   {ARCBENCH_BINDING_PIECES, &panel_buf}, {ARCBENCH_BINDING_OUT, &out_buf}});
            run_chunks(impl_->dispatcher(pipe), np, chunk,
                       [&](std::size_t first, std::size_t k) {
                           std::memcpy(panel_buf.mapped, records.data() + first, k * sizeof(gauss_legendre_panel_record<Real>));
                       },
                       chunk_only<Real>, out_buf, std::span<point_record<Real>>(sums), timing);
            // The records, and so the sums, are in the panels' order.
            panel_sums.resize(np);
            for (std::size_t j = 0; j < np; ++j) panel_sums[j] = {sums[j].x};
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                auto& c = st[i];
                if (!c.active) continue;
                const std::span<const gauss_legendre_panel<Real>> mine(panels.data() + c.first, c.count);
                const std::span<const gauss_legendre_sum<Real>> their(panel_sums.data() + c.first, c.count);
                if (fixed) {
                    // As fixed_gauss_legendre: the panel's value, its bound plus its rounding bound.
                    c.r.value = their[0].value;
                    c.r.error_estimate = mine[0].bound + c.f->rounding_bound(Real(0), Real(1), their[0].value);
                    c.active = false;
                } else if (finish_gauss_legendre(*c.f, mine, their, c.outcome, c.tol, pass, c.allowed, c.r)) {
                    c.active = false;
                }
            }
        }
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = to_record(st[i].form ? st[i].form->unscaled(st[i].r) : st[i].r);
        }
    });
}

template <class Real>
gpu_timing gpu_batch::invert(const batch_inverse<Real>& inverse, std::span<const std::uint32_t> index, std::span<const Real> s,
                             inversion_method method, std::span<scalar_result<Real>> out) {
    std::vector<const arclength_inverse<Real, 3>*> inverses;
    for (std::size_t i = 0; i < inverse.size(); ++i) inverses.push_back(&inverse.curve(i));
    return invert<Real>(std::span<const arclength_inverse<Real, 3>* const>(inverses), index, s, method, out);
}

template <class Real>
gpu_timing gpu_batch::invert(std::span<const arclength_inverse<Real, 3>* const> inverses, std::span<const std::uint32_t> index,
                             std::span<const Real> s, inversion_method method, std::span<scalar_result<Real>> out) {
    require_precision<Real>();
    const std::size_t n = s.size();
    return timed_operation(n, [&](gpu_timing& timing) {
        // The CPU's set-up, as it is: rescaled segments, tolerances and node tables.
        std::vector<curve_record<Real>> curves;
        std::vector<inverse_info<Real>> infos;
        std::vector<piece_info<Real>> pieces;
        std::vector<Real> nodes;
        for (const auto* inv : inverses) {
            const auto st = inv->scaled();
            inverse_info<Real> info{};
        info.tolerance = st.tolerance;
        info.piece_tolerance = st.piece_tolerance;
        info.total_length = st.length;
        info.interpolation_bound = st.interpolation_bound;
        info.scale = st.scale;
        info.first_node = std::int32_t(nodes.size());
        info.table_size = st.table_size;
        info.max_iterations = st.max_iterations;
        info.out_of_range_is_error = st.out_of_range_is_error ? 1 : 0;
        info.segments = std::int32_t(st.curve.size());
        info.first_segment = std::int32_t(curves.size());
        if (nodes.size() + st.nodes.size() + st.segment_errors.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
                throw gpu_error("the inversion tables are too large for one dispatch");
            for (const auto& seg : st.curve.segments) curves.push_back(curve_record<Real>::from(seg));
            for (const auto& p : st.pieces)
                pieces.push_back({curve_record<Real>::from(p.form.s), {{p.minima[0], p.minima[1], Real(p.count), Real(p.form.e)}},
                                  speed_zeros_record<Real>::of(p.f.zeros)});
            // The nodes, then the bound on their errors at each segment end (segment_error_).
            nodes.insert(nodes.end(), st.nodes.begin(), st.nodes.end());
            nodes.insert(nodes.end(), st.segment_errors.begin(), st.segment_errors.end());
            infos.push_back(info);
        }
        const auto& dev = context_.info();
        require_one_binding(curves.size() * sizeof(curve_record<Real>), dev, "the curve table");
        require_one_binding(nodes.size() * sizeof(Real), dev, "the inversion node tables");
        require_one_binding(pieces.size() * sizeof(piece_info<Real>), dev, "the inversion piece set-up");
        const std::vector<Real> rule = rule_table<Real>(15);
        const std::size_t chunk = chunk_items(n, sizeof(scalar_result<Real>));
        buffer &curve_buf = impl_->slot(ARCBENCH_BINDING_CURVES, curves.size() * sizeof(curve_record<Real>)),
               &rule_buf = impl_->slot(ARCBENCH_BINDING_RULE, rule.size() * sizeof(Real)),
               &info_buf = impl_->slot(ARCBENCH_BINDING_INFO, infos.size() * sizeof(inverse_info<Real>)),
               &node_buf = impl_->slot(ARCBENCH_BINDING_NODES, nodes.size() * sizeof(Real)),
               &index_buf = impl_->slot(ARCBENCH_BINDING_INDICES, chunk * sizeof(std::uint32_t)),
               &s_buf = impl_->slot(ARCBENCH_BINDING_PARAMS, chunk * sizeof(Real)),
               &piece_buf = impl_->slot(ARCBENCH_BINDING_PIECES, pieces.size() * sizeof(piece_info<Real>)),
               &out_buf = impl_->slot(ARCBENCH_BINDING_OUT, chunk * sizeof(scalar_result<Real>));
        std::memcpy(curve_buf.mapped, curves.data(), curves.size() * sizeof(curve_record<Real>));
        std::memcpy(rule_buf.mapped, rule.data(), rule.size() * sizeof(Real));
        std::memcpy(info_buf.mapped, infos.data(), infos.size() * sizeof(inverse_info<Real>));
        std::memcpy(node_buf.mapped, nodes.data(), nodes.size() * sizeof(Real));
        std::memcpy(piece_buf.mapped, pieces.data(), pieces.size() * sizeof(piece_info<Real>));
        impl_->pipelines.bind({{ARCBENCH_BINDING_CURVES, &curve_buf}, {ARCBENCH_BINDING_RULE, &rule_buf}, {ARCBENCH_BINDING_INFO, &info_buf},
                     {ARCBENCH_BINDING_NODES, &node_buf}, {ARCBENCH_BINDING_INDICES, &index_buf}, {ARCBENCH_BINDING_PARAMS, &s_buf},
                     {ARCBENCH_BINDING_PIECES, &piece_buf}, {ARCBENCH_BINDING_OUT, &out_buf}});
        const VkPipeline pipe = impl_->pipelines.pipeline(shader::inverse, std::is_same_v<Real, double>, {int(method), 15, int(rule.size() / 3)});
        const arclength_options<Real> piece_options;  // the pieces' depth and split ratio, as on the CPU
        run_chunks(impl_->dispatcher(pipe), n, chunk,
                   [&](std::size_t first, std::size_t k) {
                       for (std::size_t q = 0; q < k; ++q)
                           if (index[first + q] >= inverses.size())
                               throw std::out_of_range("a query names curve " + std::to_string(index[first + q]) + " of " +
                                                       std::to_string(inverses.size()));
                       std::memcpy(index_buf.mapped, index.data() + first, k * sizeof(std::uint32_t));
                       std::memcpy(s_buf.mapped, s.data() + first, k * sizeof(Real));
                   },
                   [&](std::size_t k) {
                       return push_constants<Real>{std::uint32_t(k), 0, 0, piece_options.max_depth, Real(0), Real(0), piece_options.split_ratio};
                   },
                   out_buf, out, timing);
    });
}

#define ARCBENCH_GPU_INSTANTIATE(Real)                                                                                     \
    template gpu_timing gpu_batch::evaluate<Real>(std::span<const curve_record<Real>>, std::span<const std::uint32_t>,     \
                                                  std::span<const Real>, int, std::span<point_record<Real>>);              \
    template gpu_timing gpu_batch::stream_write<Real>(std::span<point_record<Real>>);                                      \
    template gpu_timing gpu_batch::arclength<Real>(std::span<const curve_record<Real>>, const arclength_options<Real>&,    \
                                                   std::span<scalar_result<Real>>);                                        \
    template gpu_timing gpu_batch::invert<Real>(const batch_inverse<Real>&, std::span<const std::uint32_t>,                \
                                                std::span<const Real>, inversion_method, std::span<scalar_result<Real>>);  \
    template gpu_timing gpu_batch::invert<Real>(std::span<const arclength_inverse<Real, 3>* const>,                        \
                                                std::span<const std::uint32_t>, std::span<const Real>, inversion_method,   \
                                                std::span<scalar_result<Real>>);
ARCBENCH_GPU_INSTANTIATE(float)
ARCBENCH_GPU_INSTANTIATE(double)

}  // namespace arcbench::gpu
