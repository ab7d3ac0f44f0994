#!/usr/bin/env bash
# gpu/device-check.sh: on a machine with a real GPU, builds arcbench, lists the Vulkan devices,
# runs the GPU tests on the preferred device (a discrete GPU when there is one), then the GPU
# benchmarks beside the CPU engine's in one run of the benchmark binary (ratios from one run).
# Prints everything to stdout; takes a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/ensure-packages.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
bin=build/release/experiments/arcbench
"$bin" devices
build/release/tests/gpu_test
ctest --test-dir build/release -R gpu_test --output-on-failure
cd build/release/experiments
./arcbench_benchmarks --benchmark_min_time=0.2 --benchmark_counters_tabular=true \
  --benchmark_filter='gpu/|^evaluate/.*threads|simpson/n:64/set:(random|hard)/threads|method:gauss/tol:1e-12/set:(random|hard)/threads|newton.*threads'
