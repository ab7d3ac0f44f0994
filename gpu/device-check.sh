#!/usr/bin/env bash
# gpu/device-check.sh: on a machine with a real GPU, builds arcbench, lists the Vulkan devices,
# runs the GPU tests on the preferred device (a discrete GPU when there is one), then the GPU
# benchmarks beside the CPU engine's in one run of the benchmark binary (ratios of medians from
# one run), and the README's table of them (tools/performance_table.py).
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
./arcbench_benchmarks --benchmark_min_time=0.1 --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out=device-bench.json --benchmark_out_format=json \
  --benchmark_filter='gpu/|^evaluate/.*threads|simpson/n:64/set:(random|hard)/threads|method:gauss/tol:1e-12/set:(random|hard)/threads|newton.*threads'
python3 ../../../tools/performance_table.py device-bench.json
