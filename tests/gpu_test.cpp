// gpu_test: the Vulkan backend on whatever device there is (lavapipe here and in CI), under the
// Khronos validation layer.  Skips only when no Vulkan device exists at all, and says so.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "arcbench/batch.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gpu/gpu_batch.hpp"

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
