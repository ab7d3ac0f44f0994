// engine_test: the engine interface (engine.hpp) gives the library's results whatever engine
// runs the batch: spline lengths are spline_arclength's (one function adds segments:
// segment_sum), inversions are arclength_inverse's, and the Vulkan engine decodes its records to
// exactly what the CPU engine returns (bitwise on lavapipe, which rounds like the CPU; within
// the methods' tolerances on any device).  Also: partial lengths and cumulative tables pass on
// the worst status of their parts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "arcbench/cpu_engine.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gpu/vulkan_engine.hpp"

using namespace arcbench;

namespace {

std::unique_ptr<gpu::vulkan_engine> open_vulkan() {
    try {
        gpu::list_devices();
    } catch (const gpu::gpu_error&) {
        return nullptr;  // no Vulkan device at all
    }
    return std::make_unique<gpu::vulkan_engine>("");
}

bool rounds_like_the_cpu(gpu::vulkan_engine& e) { return e.name().find("llvmpipe") != std::string::npos; }

template <class Real>
std::vector<spline<Real, 3>> test_splines() {
    std::vector<spline<Real, 3>> v;
    for (const auto& p : random_paths(11, 5, 6, true)) v.push_back(p.curve.template cast<Real>());   // 5 segments
    for (const auto& p : random_paths(12, 4, 3, false)) v.push_back(p.curve.template cast<Real>());  // 2 segments
    for (const auto& h : hard_curves()) v.push_back(h.curve.template cast<Real>());                    // 1 segment
    return v;
}

template <class Real>
bool same(const quadrature_result<Real>& a, const quadrature_result<Real>& b) {
    return std::memcmp(&a.value, &b.value, sizeof(Real)) == 0 && std::memcmp(&a.error_estimate, &b.error_estimate, sizeof(Real)) == 0 &&
           a.evaluations == b.evaluations && a.status == b.status;
}

// Every option set, relative and absolute tolerances (the absolute one is shared among a
// spline's segments, so splines of different lengths need different options).
template <class Real>
std::vector<arclength_options<Real>> option_sets(Real tol) {
    std::vector<arclength_options<Real>> v;
    for (auto t : {tolerance<Real>{tol, 0}, tolerance<Real>{0, tol}}) {
        arclength_options<Real> o;
        o.tol = t;
        v.push_back(o);
    }
    arclength_options<Real> s;
    s.method = arclength_method::simpson;
    s.n = 16;
    v.push_back(s);
    return v;
}

template <class Real>
void cpu_spline_lengths_are_spline_arclength(Real tol) {
    const auto splines = test_splines<Real>();
    cpu_engine e(2);
    for (const auto& o : option_sets(tol)) {
        const auto got = spline_lengths<Real>(e, splines, o);
        ASSERT_EQ(got.size(), splines.size());
        for (std::size_t i = 0; i < splines.size(); ++i) {
            const auto t = spline_arclength(splines[i], o);
            quadrature_result<Real> want;
            want.value = t.total, want.error_estimate = t.error_estimate, want.evaluations = t.evaluations, want.status = t.status;
            EXPECT_TRUE(same(got[i], want)) << "spline " << i << ": " << got[i].value << " vs " << want.value << ", "
                                             << to_string(got[i].status) << " vs " << to_string(want.status);
        }
    }
}

}  // namespace

TEST(engine_test, cpu_spline_lengths_are_spline_arclength) {
    cpu_spline_lengths_are_spline_arclength<double>(1e-12);
    cpu_spline_lengths_are_spline_arclength<float>(1e-5f);
}

// A NaN curve is invalid_input with a NaN value in a batch, and poisons its spline's status.
TEST(engine_test, a_nan_segment_is_invalid_input) {
    spline<double, 3> s = random_paths(13, 1, 4, false)[0].curve;
    s.segments[1].p[2][0] = std::nan("");
    cpu_engine e(1);
    const auto r = spline_lengths<double>(e, std::span(&s, 1), arclength_options<double>{}).front();
    EXPECT_EQ(r.status, quadrature_status::invalid_input);
    EXPECT_TRUE(std::isnan(r.value));
}

// The status of a whole is its worst part's, whatever the order of the parts.
TEST(engine_test, segment_sum_keeps_the_worst_status) {
    using s = quadrature_status;
    for (auto order : {std::vector<s>{s::max_depth, s::roundoff_limited, s::converged}, std::vector<s>{s::roundoff_limited, s::max_depth},
                       std::vector<s>{s::converged, s::max_depth, s::converged}}) {
        segment_sum<double> sum(true);
        for (auto st : order) {
            quadrature_result<double> q;
            q.value = 1;
            q.status = st;
            sum.add(q);
        }
        EXPECT_EQ(sum.result().status, s::max_depth);
        EXPECT_EQ(sum.result().value, double(order.size()));
    }
    EXPECT_EQ(segment_sum<double>(false).result().status, s::not_adaptive);
}

// partial_arclength passes on the status of its pieces: on a spline whose segments cannot meet
// the tolerance within the depth allowed, a partial length is not `converged`.
TEST(engine_test, partial_lengths_pass_the_status_on) {
    // A hairpin with legs 1e-4 apart, which one halving cannot resolve to 1e-12.
    const auto hairpin = bezier({0, 0, 0}, {1, 0, 0}, {1, 1e-4, 0}, {0, 1e-4, 0});
    const spline<double, 3> sp{{hairpin, hairpin, hairpin}};
    arclength_options<double> o;
    o.tol = {1e-12, 0};
    o.max_depth = 1;
    const auto table = spline_arclength(sp, o);
    ASSERT_EQ(table.status, quadrature_status::max_depth) << "the set-up itself must miss for this test to mean anything";
    EXPECT_EQ(partial_arclength(sp, table, 0.25, 0.75, o).status, quadrature_status::max_depth) << "one piece";
    EXPECT_EQ(partial_arclength(sp, table, 0.25, 2.75, o).status, quadrature_status::max_depth) << "pieces and a whole segment";
    std::vector<double> steps(9);
    EXPECT_EQ(cumulative_lengths(sp.segments[0], o, std::span<double>(steps)).status, quadrature_status::max_depth);
}

// The Vulkan engine's spline lengths and inversions are the CPU engine's: the same bits on
// lavapipe; on any device the same statuses where the CPU converged, lengths within the error
// estimates, and the same decoding of clamped and invalid queries.
TEST(engine_test, vulkan_engine_returns_what_the_cpu_engine_returns) {
    auto g = open_vulkan();
    if (!g) GTEST_SKIP() << "no Vulkan device exists on this machine";
    if (!g->context().info().float64) GTEST_SKIP() << g->name() << " has no float64";
    cpu_engine c(2);
    const auto splines = test_splines<double>();
    for (const auto& o : option_sets(1e-12)) {
        const auto a = spline_lengths<double>(c, splines, o), b = spline_lengths<double>(*g, splines, o);
        for (std::size_t i = 0; i < splines.size(); ++i) {
            if (rounds_like_the_cpu(*g)) {
                EXPECT_TRUE(same(a[i], b[i])) << "spline " << i << ": " << a[i].value << " vs " << b[i].value;
            }
            EXPECT_LE(std::fabs(a[i].value - b[i].value), a[i].error_estimate + b[i].error_estimate + 64 * 2.2e-16 * a[i].value)
                << "spline " << i;
        }
    }
    // Inversion: queries inside, at both ends, below 0 and beyond L (clamped, and met, on both
    // engines), under the clamp policy; under the error policy an outside query is invalid.
    for (auto policy : {out_of_range_policy::clamp, out_of_range_policy::error}) {
        inversion_options<double> io;
        io.out_of_range = policy;
        std::vector<arclength_inverse<double, 3>> inverses;
        for (const auto& s : splines) inverses.emplace_back(s, io);
        std::vector<const arclength_inverse<double, 3>*> views;
        std::vector<std::uint32_t> index;
        std::vector<double> s;
        for (std::uint32_t k = 0; k < inverses.size(); ++k) {
            views.push_back(&inverses[k]);
            const double L = inverses[k].length();
            for (double f : {-0.5, 0.0, 0.3, 0.999, 1.0}) index.push_back(k), s.push_back(f * L);
            index.push_back(k), s.push_back(std::nextafter(L, 2 * L + 1));
        }
        std::vector<inversion_result<double>> a(s.size()), b(s.size());
        c.invert(views, index, s, inversion_method::newton, a);
        g->invert(views, index, s, inversion_method::newton, b);
        for (std::size_t i = 0; i < s.size(); ++i) {
            const bool outside = s[i] < 0 || s[i] > inverses[index[i]].length();
            EXPECT_EQ(a[i].invalid_input, outside && policy == out_of_range_policy::error) << "query " << i;
            EXPECT_EQ(b[i].invalid_input, a[i].invalid_input) << "query " << i;
            EXPECT_EQ(a[i].clamped, outside && policy == out_of_range_policy::clamp) << "query " << i;
            EXPECT_EQ(b[i].clamped, a[i].clamped) << "query " << i;
            if (rounds_like_the_cpu(*g) || a[i].clamped) {
                EXPECT_EQ(b[i].met_tolerance, a[i].met_tolerance) << "query " << i;
            }
            if (a[i].invalid_input) {
                EXPECT_TRUE(std::isnan(b[i].U)) << "query " << i;
                continue;
            }
            EXPECT_EQ(b[i].s, a[i].s) << "query " << i;
            if (a[i].clamped) {
                EXPECT_TRUE(a[i].met_tolerance) << "a clamped answer is the end, exactly";
            }
            if (rounds_like_the_cpu(*g)) {
                EXPECT_EQ(b[i].U, a[i].U) << "query " << i;
                EXPECT_EQ(b[i].residual, a[i].residual) << "query " << i;
            }
            EXPECT_EQ(b[i].iterations, -1) << "the Vulkan engine counts no iterations";
        }
    }
}
