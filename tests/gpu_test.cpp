// gpu_test: the Vulkan backend on whatever device there is (lavapipe here and in CI), under the
// Khronos validation layer.  Skips only when no Vulkan device exists at all, and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "arcbench/batch.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gpu/gpu_batch.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {
std::unique_ptr<gpu::vulkan_context> open_device() {
    try {
        gpu::list_devices();
    } catch (const gpu::gpu_error& e) {
        return nullptr;  // no Vulkan device at all
    }
    return std::make_unique<gpu::vulkan_context>("", true);
}

#define REQUIRE_DEVICE(ctx)                                                    \
    auto ctx = open_device();                                                  \
    if (!ctx) GTEST_SKIP() << "no Vulkan device exists on this machine";

template <class Real>
void compare_evaluation(gpu::vulkan_context& ctx, std::size_t n, std::size_t max_chunk) {
    std::vector<cubic<Real, 3>> curves;
    for (const auto& c : random_beziers(3, 97)) curves.push_back(c.cast<Real>());
    for (const auto& h : hard_curves()) curves.push_back(h.curve.segments[0].cast<Real>());
    const auto records = to_records(curves);
    std::vector<std::uint32_t> index(n);
    std::vector<Real> u(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = std::uint32_t((i * 31) % curves.size()), u[i] = Real(double(i % 1001) / 1000.0);
    gpu::gpu_batch batch(ctx, max_chunk);
    for (int order = 0; order <= 3; ++order) {
        std::vector<point_record<Real>> cpu(n), gpu(n);
        batch_evaluate<Real>(records, index, u, order, cpu, 2);
        const auto t = batch.evaluate<Real>(records, index, u, order, gpu);
        if (max_chunk) {
            EXPECT_EQ(t.chunks, (n + max_chunk - 1) / max_chunk);
        }
        // Bitwise: the same operations in the same order, no fused multiply-adds on either side
        // (the CPU is built with -ffp-contract=off, the shader marks its arithmetic precise).
        EXPECT_EQ(std::memcmp(cpu.data(), gpu.data(), n * sizeof(point_record<Real>)), 0) << "order " << order;
        if (std::memcmp(cpu.data(), gpu.data(), n * sizeof(point_record<Real>)) != 0)
            for (std::size_t i = 0; i < n; ++i)
                if (cpu[i].x != gpu[i].x) {
                    ADD_FAILURE() << "first difference at " << i << ": " << cpu[i].x << " vs " << gpu[i].x;
                    break;
                }
    }
}
}  // namespace

TEST(gpu_test, lists_devices) {
    std::vector<gpu::device_info> devices;
    try {
        devices = gpu::list_devices();
    } catch (const gpu::gpu_error& e) {
        GTEST_SKIP() << "no Vulkan device exists on this machine: " << e.what();
    }
    ASSERT_FALSE(devices.empty());
    for (const auto& d : devices) {
        EXPECT_FALSE(d.name.empty());
        EXPECT_GT(d.max_storage_buffer_range, 0u);
    }
}

TEST(gpu_test, evaluation_equals_cpu_bitwise_double) {
    REQUIRE_DEVICE(ctx);
    if (!ctx->info().float64) GTEST_SKIP() << ctx->info().name << " has no float64";
    compare_evaluation<double>(*ctx, 10007, 0);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

TEST(gpu_test, evaluation_equals_cpu_bitwise_float) {
    REQUIRE_DEVICE(ctx);
    compare_evaluation<float>(*ctx, 10007, 0);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

// Chunking: a batch split into many submissions (a small chunk stands in for the 128 MiB binding
// limit, which the same code path enforces) gives the same bits.
TEST(gpu_test, chunked_batches_equal_cpu) {
    REQUIRE_DEVICE(ctx);
    compare_evaluation<float>(*ctx, 5000, 777);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

// A float64 request on a device without float64 gets the clear error (mocked capability).
TEST(gpu_test, float64_without_support_is_a_clear_error) {
    REQUIRE_DEVICE(ctx);
    gpu::gpu_batch batch(*ctx);
    batch.pretend_no_float64();
    const std::vector<curve_record<double>> curves(1);
    const std::vector<std::uint32_t> index(4, 0);
    const std::vector<double> u(4, 0.5);
    std::vector<point_record<double>> out(4);
    try {
        batch.evaluate<double>(curves, index, u, 0, out);
        ADD_FAILURE() << "no error";
    } catch (const gpu::gpu_error& e) {
        EXPECT_NE(std::string(e.what()).find("no float64 support"), std::string::npos) << e.what();
    }
}

namespace {
// The test set of the arclength and inversion comparisons: random Beziers, the hard curves,
// stops in tilted planes (whose factored speed takes the planar form in space), a single point
// and a curve with a NaN coefficient.
template <class Real>
std::vector<curve_record<Real>> comparison_records(bool with_invalid) {
    std::vector<cubic<Real, 3>> curves;
    for (const auto& c : random_beziers(11, 61)) curves.push_back(c.cast<Real>());
    for (const auto& h : hard_curves()) curves.push_back(h.curve.segments[0].cast<Real>());
    for (const auto& pair : test::stops_in_tilted_planes(51, 4)) curves.push_back(pair.tilted.cast<Real>());
    curves.push_back(cubic<Real, 3>{});  // a point: length exactly 0
    if (with_invalid) {
        cubic<Real, 3> bad = curves.front();
        bad.p[2][1] = std::numeric_limits<Real>::quiet_NaN();
        curves.push_back(bad);
    }
    return to_records(curves);
}

template <class Real>
bool same_bits(const scalar_result<Real>& a, const scalar_result<Real>& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Whether the device rounds sqrt and division correctly, as the CPU does: Mesa's lavapipe
// (llvmpipe) does; Vulkan does not require it, so elsewhere results are compared with bounds.
bool rounds_like_the_cpu(gpu::vulkan_context& ctx) { return ctx.info().name.find("llvmpipe") != std::string::npos; }

// GPU lengths against the CPU's, bitwise (see evaluation above: the shader repeats the CPU's
// operations in order, `precise`, and lavapipe rounds like the CPU).
template <class Real>
void compare_arclength(gpu::vulkan_context& ctx, arclength_method method, int n, Real tol, int rule, std::size_t max_chunk = 0) {
    const auto records = comparison_records<Real>(true);
    arclength_options<Real> o;
    o.method = method;
    o.n = n;
    o.tol = {tol, Real(0)};
    o.rule_points = rule;
    std::vector<scalar_result<Real>> cpu(records.size()), gpu(records.size());
    batch_arclength<Real>(records, o, cpu, 2);
    gpu::gpu_batch batch(ctx, max_chunk);
    const auto t = batch.arclength<Real>(records, o, gpu);
    EXPECT_GT(t.wall_seconds, 0.0);
    // Everywhere: each GPU length is as close to the 50-digit reference as the CPU's, up to the
    // rounding of its evaluations.  Vulkan does not require correctly rounded sqrt or division,
    // so each evaluation may differ by a few ulps of the speed: 16 eps L per evaluation bounds it.
    for (std::size_t i = 0; i + 2 < records.size(); ++i) {
        const cubic<double, 3> c = records[i].to_cubic().template cast<double>();
        const double ref = static_cast<double>(checked_reference_arclength(c));
        const double allowance = 16 * double(std::numeric_limits<Real>::epsilon()) * ref * double(std::max<Real>(cpu[i].evaluations, 1));
        EXPECT_LE(std::fabs(double(gpu[i].value) - ref), std::fabs(double(cpu[i].value) - ref) + allowance)
            << to_string(method) << " curve " << i << ": gpu " << gpu[i].value << " (" << gpu[i].evaluations << " evals, status "
            << gpu[i].status << ") cpu " << cpu[i].value << " (" << cpu[i].evaluations << " evals, status " << cpu[i].status
            << ") reference " << ref;
    }
    if (!rounds_like_the_cpu(ctx)) return;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < records.size(); ++i)
        if (!same_bits(cpu[i], gpu[i]) && !(std::isnan(cpu[i].value) && std::isnan(gpu[i].value) && cpu[i].status == gpu[i].status)) {
            if (differ++ == 0)
                ADD_FAILURE() << to_string(method) << " curve " << i << ": cpu " << cpu[i].value << " (" << cpu[i].evaluations
                              << " evals, status " << cpu[i].status << ") gpu " << gpu[i].value << " (" << gpu[i].evaluations
                              << " evals, status " << gpu[i].status << ")";
        }
    EXPECT_EQ(differ, 0u) << to_string(method);
    EXPECT_EQ(gpu.back().status, Real(2)) << "the NaN curve is flagged";
    EXPECT_EQ(gpu[records.size() - 2].value, Real(0)) << "the point has length 0";
}

template <class Real>
void compare_inversion(gpu::vulkan_context& ctx, inversion_method method, Real tol) {
    const auto records = comparison_records<Real>(false);
    inversion_options<Real> o;
    o.method = method;
    o.tol = {tol, Real(0)};
    const batch_inverse<Real> inv(records, o, 2);
    std::vector<std::uint32_t> index;
    std::vector<Real> s;
    for (std::uint32_t c = 0; c < inv.size(); ++c)
        for (int k = -1; k <= 21; ++k) {  // includes s < 0 and s > L (clamped) and both ends
            index.push_back(c);
            s.push_back(inv.curve(c).length() * Real(k) / Real(20));
        }
    std::vector<scalar_result<Real>> cpu(s.size()), gpu(s.size());
    inv.invert(index, s, cpu, method);
    gpu::gpu_batch batch(ctx);
    batch.invert<Real>(inv, index, s, method, gpu);
    // Everywhere: a query the GPU says it met is met as computed (its residual within the
    // tolerance).
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (gpu[i].status == Real(0) && method != inversion_method::table) {
            EXPECT_LE(gpu[i].error_estimate, inv.curve(index[i]).absolute_tolerance()) << "query " << i;
        }
    }
    if (!rounds_like_the_cpu(ctx)) return;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (!same_bits(cpu[i], gpu[i]) && differ++ == 0)
            ADD_FAILURE() << to_string(method) << " query " << i << " (curve " << index[i] << ", s " << s[i] << "): cpu U "
                          << cpu[i].value << " residual " << cpu[i].error_estimate << " evals " << cpu[i].evaluations << "; gpu U "
                          << gpu[i].value << " residual " << gpu[i].error_estimate << " evals " << gpu[i].evaluations;
    EXPECT_EQ(differ, 0u) << to_string(method);
}
}  // namespace

TEST(gpu_test, arclength_equals_cpu_bitwise_double) {
    REQUIRE_DEVICE(ctx);
    if (!ctx->info().float64) GTEST_SKIP() << ctx->info().name << " has no float64";
    compare_arclength<double>(*ctx, arclength_method::simpson, 16, 0, 61);
    compare_arclength<double>(*ctx, arclength_method::simpson, 66, 0, 61);
    compare_arclength<double>(*ctx, arclength_method::simpson_quartic, 64, 0, 61);
    compare_arclength<double>(*ctx, arclength_method::chord, 33, 0, 61);
    compare_arclength<double>(*ctx, arclength_method::chord_richardson, 64, 0, 61);
    compare_arclength<double>(*ctx, arclength_method::chord_richardson, 30, 0, 61);
    for (int rule : {15, 31, 61}) compare_arclength<double>(*ctx, arclength_method::gauss, 0, 1e-12, rule);
    compare_arclength<double>(*ctx, arclength_method::gauss, 0, 1e-6, 61, 7);  // chunked
    for (double tol : {1e-6, 1e-12, 1e-14}) compare_arclength<double>(*ctx, arclength_method::gauss_legendre_bounded, 0, tol, 61);
    compare_arclength<double>(*ctx, arclength_method::gauss_legendre_bounded, 0, 1e-12, 61, 5);  // chunked panels
    for (int n : {1, 5, 24, 64}) compare_arclength<double>(*ctx, arclength_method::gauss_legendre, n, 0, 61);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

TEST(gpu_test, arclength_equals_cpu_bitwise_float) {
    REQUIRE_DEVICE(ctx);
    compare_arclength<float>(*ctx, arclength_method::simpson, 32, 0, 61);
    compare_arclength<float>(*ctx, arclength_method::chord_richardson, 32, 0, 61);
    compare_arclength<float>(*ctx, arclength_method::gauss, 0, 1e-5f, 15);
    compare_arclength<float>(*ctx, arclength_method::gauss, 0, 1e-6f, 61);
    compare_arclength<float>(*ctx, arclength_method::gauss_legendre_bounded, 0, 1e-5f, 61);
    compare_arclength<float>(*ctx, arclength_method::gauss_legendre, 24, 0, 61);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

TEST(gpu_test, inversion_equals_cpu_bitwise) {
    REQUIRE_DEVICE(ctx);
    if (ctx->info().float64)
        for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::table})
            compare_inversion<double>(*ctx, m, m == inversion_method::table ? 1e-8 : 1e-12);
    compare_inversion<float>(*ctx, inversion_method::newton, 1e-5f);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

TEST(gpu_test, bad_options_are_rejected_like_the_cpu) {
    REQUIRE_DEVICE(ctx);
    gpu::gpu_batch batch(*ctx);
    const auto records = comparison_records<float>(false);
    std::vector<scalar_result<float>> out(records.size());
    arclength_options<float> o;
    o.method = arclength_method::simpson;
    o.n = 7;
    EXPECT_THROW(batch.arclength<float>(records, o, out), std::invalid_argument);
    o.method = arclength_method::gauss;
    o.rule_points = 17;
    EXPECT_THROW(batch.arclength<float>(records, o, out), std::invalid_argument);
    const std::vector<std::uint32_t> index(4, 0);
    const std::vector<float> u(4, 0.5f);
    std::vector<point_record<float>> points(4);
    for (int order : {-1, 4}) EXPECT_THROW(batch.evaluate<float>(records, index, u, order, points), std::invalid_argument);
}

// The streaming-write roofline of the benchmarks writes every slot, chunk by chunk: (j, j, j, 0)
// with j the index within the chunk, exact in float below 2^24.
TEST(gpu_test, stream_write_fills_every_slot) {
    REQUIRE_DEVICE(ctx);
    const std::size_t n = 5000, chunk = 777;
    gpu::gpu_batch batch(*ctx, chunk);
    std::vector<point_record<float>> out(n, {-1, -1, -1, -1});
    EXPECT_EQ(batch.stream_write<float>(out).chunks, (n + chunk - 1) / chunk);
    for (std::size_t i = 0; i < n; ++i) {
        const float j = float(i % chunk);
        ASSERT_TRUE(out[i].x == j && out[i].y == j && out[i].z == j && out[i].w == 0) << "slot " << i;
    }
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

// A batch larger than one storage-buffer binding: 2^22 + 2^20 double points are 160 MiB of
// output, more than lavapipe's 128 MiB maxStorageBufferRange, so they go in several chunks.
TEST(gpu_test, batch_larger_than_one_binding_equals_cpu) {
    REQUIRE_DEVICE(ctx);
    const bool dbl = ctx->info().float64;
    const std::size_t n = (std::size_t(1) << 22) + (std::size_t(1) << 20);
    const auto records = comparison_records<double>(false);
    std::vector<std::uint32_t> index(n);
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = std::uint32_t(i % records.size()), u[i] = double(i % 4099) / 4098.0;
    if (!dbl) GTEST_SKIP() << ctx->info().name << " has no float64";
    // The chunk is forced below the batch (and below any device's binding limit), so that the
    // chunked path runs on every device, whatever its maxStorageBufferRange.
    const std::size_t chunk = std::min<std::size_t>(n / 3, ctx->info().max_storage_buffer_range / sizeof(point_record<double>));
    std::vector<point_record<double>> cpu(n), gpu(n);
    batch_evaluate<double>(records, index, u, 0, cpu, 2);
    gpu::gpu_batch batch(*ctx, chunk);
    const auto t = batch.evaluate<double>(records, index, u, 0, gpu);
    EXPECT_GE(t.chunks, 3u);
    if (rounds_like_the_cpu(*ctx)) {
        EXPECT_EQ(std::memcmp(cpu.data(), gpu.data(), n * sizeof(point_record<double>)), 0);
    } else {
        // Evaluation has no division or square root: only contraction could differ (the shader
        // forbids it), so allow 4 ulps of the coefficients' scale.
        for (std::size_t i = 0; i < n; i += 97)
            EXPECT_NEAR(cpu[i].x, gpu[i].x, 4 * std::numeric_limits<double>::epsilon() * (1 + std::fabs(cpu[i].x))) << i;
    }
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

// A lost device and an exhausted one (simulated at submission) are clear errors, not crashes.
TEST(gpu_test, lost_or_exhausted_device_is_a_clear_error) {
    REQUIRE_DEVICE(ctx);
    const auto records = comparison_records<float>(false);
    std::vector<scalar_result<float>> out(records.size());
    for (auto [result, words] : {std::pair{VK_ERROR_DEVICE_LOST, "the device was lost"}, std::pair{VK_ERROR_OUT_OF_DEVICE_MEMORY, "out of memory"}}) {
        gpu::gpu_batch batch(*ctx);
        batch.inject_failure(result);
        try {
            batch.arclength<float>(records, arclength_options<float>{}, out);
            ADD_FAILURE() << "no error";
        } catch (const gpu::gpu_error& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    }
}

// Splines of several segments: the global U of the GPU equals the CPU's arclength_inverse.
TEST(gpu_test, spline_inversion_equals_cpu_bitwise) {
    REQUIRE_DEVICE(ctx);
    if (!ctx->info().float64) GTEST_SKIP() << ctx->info().name << " has no float64";
    std::vector<arclength_inverse<double, 3>> inverses;
    for (const auto& p : random_paths(4, 6, 7, true)) inverses.emplace_back(p.curve, inversion_options<double>{});
    std::vector<const arclength_inverse<double, 3>*> views;
    std::vector<std::uint32_t> index;
    std::vector<double> s;
    for (std::uint32_t c = 0; c < inverses.size(); ++c) {
        views.push_back(&inverses[c]);
        for (int k = 0; k <= 40; ++k) index.push_back(c), s.push_back(inverses[c].length() * k / 40.0);
    }
    std::vector<scalar_result<double>> gpu(s.size());
    gpu::gpu_batch batch(*ctx);
    batch.invert<double>(std::span<const arclength_inverse<double, 3>* const>(views), index, s, inversion_method::newton, gpu);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto r = inverses[index[i]](s[i]);
        ASSERT_EQ(r.U, gpu[i].value) << "query " << i;
        ASSERT_EQ(r.residual, gpu[i].error_estimate) << "query " << i;
        ASSERT_EQ(double(r.evaluations), gpu[i].evaluations) << "query " << i;
    }
    EXPECT_EQ(gpu.back().value, double(inverses.back().curve().size())) << "a path of n segments ends at U = n";
    EXPECT_GT(inverses.back().curve().size(), 1u);
    EXPECT_EQ(ctx->validation_messages(), 0u);
}

// A fixed rule with more steps than Mesa's llvmpipe lets one invocation's loops run (65535
// iterations, gallivm's LP_MAX_TGSI_LOOP_ITERATIONS): on lavapipe the result comes back flagged
// (status 3, no value, an infinite error estimate), never as a partial sum; on a device without
// such a limit it is the CPU's, within the rounding allowance of compare_arclength.
TEST(gpu_test, a_loop_limit_of_the_device_is_flagged_not_summed) {
    REQUIRE_DEVICE(ctx);
    auto records = comparison_records<double>(false);
    records.resize(2);
    for (arclength_method method : {arclength_method::chord, arclength_method::simpson}) {
        arclength_options<double> o;
        o.method = method;
        o.n = 100000;
        std::vector<scalar_result<double>> cpu(records.size()), gpu(records.size());
        batch_arclength<double>(records, o, cpu, 1);
        gpu::gpu_batch batch(*ctx, 0);
        batch.arclength<double>(records, o, gpu);
        for (std::size_t i = 0; i < records.size(); ++i) {
            if (gpu[i].status == 3.0) {
                EXPECT_TRUE(std::isnan(gpu[i].value)) << i;
                EXPECT_TRUE(std::isinf(gpu[i].error_estimate)) << i;
            } else {
                EXPECT_EQ(gpu[i].status, 0.0) << i;
                EXPECT_NEAR(gpu[i].value, cpu[i].value, 16 * 2.220446049250313e-16 * cpu[i].value * 1e5) << i;
            }
            if (rounds_like_the_cpu(*ctx)) {
                EXPECT_EQ(gpu[i].status, 3.0) << "lavapipe's limit is not detected, " << to_string(method);
            }
        }
    }
}
