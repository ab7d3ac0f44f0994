// engine.hpp: the one interface through which the harness (CLI, experiment runner, benchmarks)
// runs batch work, whatever executes it: the CPU batch engine (cpu_engine.hpp) or the Vulkan
// one (arcbench/gpu/vulkan_engine.hpp).  A caller chooses an engine once and never branches on
// the backend, decodes a status code or adds segment lengths itself.
//
// Every operation takes a batch in the layout of batch.hpp and returns the library's result
// types with their statuses (quadrature_result, inversion_result), one per item:
//   evaluate         out[i] = derivative `order` (0..3) of curves[index[i]] at u[i]
//   segment_lengths  out[i] = the length of curves[i] (a NaN or infinite curve: invalid_input)
//   invert           out[i] = U with s(U) = s[i] on *inverses[index[i]], whose set-up (length,
//                    node tables) the CPU built; an invalid query: invalid_input, U NaN
//   spline_lengths   (below) a spline's length from its segments', by segment_sum, and
//                    spline_cumulative_lengths the distance at each of its keys
// Both precisions are virtual overloads (a virtual function cannot be a template).  Engines
// throw std::invalid_argument for invalid options (before any work) and their own error type
// for a failure of the machine (gpu::gpu_error).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "arcbench/batch.hpp"
#include "arcbench/segment_sum.hpp"

namespace arcbench {

// What runs the work: the CPU batch engine or the Vulkan one (arcbench/gpu/vulkan_engine.hpp's
// open_engine opens either).
enum class backend { cpu, gpu };

inline std::string_view to_string(backend b) { return b == backend::gpu ? "gpu" : "cpu"; }

// "cpu" or "gpu"; throws std::invalid_argument naming the choices otherwise.
inline backend parse_backend(const std::string& name) {
    if (name == "cpu") return backend::cpu;
    if (name == "gpu") return backend::gpu;
    throw std::invalid_argument("expected cpu or gpu, got '" + name + "'");
}

class engine {
public:
    virtual ~engine() = default;
    // What runs the work, for reports: "cpu, 2 threads", or the Vulkan device's name.
    virtual std::string name() const = 0;

    virtual void evaluate(std::span<const curve_record<float>> curves, std::span<const std::uint32_t> index,
                          std::span<const float> u, int order, std::span<point_record<float>> out) = 0;
    virtual void evaluate(std::span<const curve_record<double>> curves, std::span<const std::uint32_t> index,
                          std::span<const double> u, int order, std::span<point_record<double>> out) = 0;

    virtual void segment_lengths(std::span<const curve_record<float>> curves, const arclength_options<float>& opt,
                                 std::span<quadrature_result<float>> out) = 0;
    virtual void segment_lengths(std::span<const curve_record<double>> curves, const arclength_options<double>& opt,
                                 std::span<quadrature_result<double>> out) = 0;

    virtual void invert(std::span<const arclength_inverse<float, 3>* const> inverses, std::span<const std::uint32_t> index,
                        std::span<const float> s, inversion_method method, std::span<inversion_result<float>> out) = 0;
    virtual void invert(std::span<const arclength_inverse<double, 3>* const> inverses, std::span<const std::uint32_t> index,
                        std::span<const double> s, inversion_method method, std::span<inversion_result<double>> out) = 0;
};

// The segments of every spline measured by one or a few batches of e: splines with the same
// number of segments share a batch (an absolute tolerance is shared among a spline's segments, so
// their options, per_segment_options, differ with that number).  visit(i, parts) receives the
// results of spline i's segments, in order.
template <class Real, class Visit>
void for_each_spline_segments(engine& e, std::span<const spline<Real, 3>> splines, const arclength_options<Real>& opt, Visit&& visit) {
    std::map<std::size_t, std::vector<std::size_t>> by_segments;
    for (std::size_t i = 0; i < splines.size(); ++i) by_segments[splines[i].size()].push_back(i);
    for (const auto& [count, members] : by_segments) {
        std::vector<curve_record<Real>> records;
        for (std::size_t i : members)
            for (const auto& seg : splines[i].segments) records.push_back(curve_record<Real>::from(seg));
        std::vector<quadrature_result<Real>> parts(records.size());
        if (!records.empty()) e.segment_lengths(records, per_segment_options(splines[members.front()], opt), parts);
        for (std::size_t k = 0; k < members.size(); ++k)
            visit(members[k], std::span<const quadrature_result<Real>>(parts.data() + k * count, count));
    }
}

// The length of every spline, as spline_arclength computes it (per_segment_options, segments in
// order, segment_sum).
template <class Real>
std::vector<quadrature_result<Real>> spline_lengths(engine& e, std::span<const spline<Real, 3>> splines,
                                                    const arclength_options<Real>& opt) {
    std::vector<quadrature_result<Real>> out(splines.size());
    for_each_spline_segments<Real>(e, splines, opt, [&](std::size_t i, std::span<const quadrature_result<Real>> parts) {
        segment_sum<Real> total(is_adaptive(opt.method));
        for (const auto& p : parts) total.add(p);
        out[i] = total.result();
    });
    return out;
}

// The distance at every key of every spline (0 first, the length last: the same sum as
// spline_lengths', read after each segment).
template <class Real>
std::vector<std::vector<Real>> spline_cumulative_lengths(engine& e, std::span<const spline<Real, 3>> splines,
                                                         const arclength_options<Real>& opt) {
    std::vector<std::vector<Real>> out(splines.size());
    for_each_spline_segments<Real>(e, splines, opt, [&](std::size_t i, std::span<const quadrature_result<Real>> parts) {
        segment_sum<Real> total(is_adaptive(opt.method));
        out[i].push_back(Real(0));
        for (const auto& p : parts) {
            total.add(p);
            out[i].push_back(total.result().value);
        }
    });
    return out;
}

}  // namespace arcbench
