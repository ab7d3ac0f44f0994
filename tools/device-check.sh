#!/usr/bin/env bash
# tools/device-check.sh: on a machine with a real GPU, builds arcbench, lists the Vulkan devices,
# runs the GPU tests on the preferred device (a discrete GPU when there is one), then the GPU
# benchmarks beside the CPU engine's in one run of the benchmark binary (ratios of medians from
# one run), and the README's table of them (tools/performance_table.py).
# Every step runs even when an earlier one fails; the table and the list of failed steps come
# last, and the exit code is 1 when any step failed.  Takes a few minutes.
set -uo pipefail
cd "$(dirname "$0")/.."
failed=()
step() {
  local name=$1; shift
  echo "== $name"
  "$@" || failed+=("$name (exit $?)")
}
step packages tools/ensure-packages.sh
step configure cmake --preset release
step build cmake --build --preset release -j "$(nproc)"
bin=build/release/experiments/arcbench
step devices "$bin" devices
step gpu-tests ctest --test-dir build/release -R 'gpu_test|engine_test' --output-on-failure
step benchmarks bash -c 'cd build/release/experiments && ./arcbench_benchmarks --benchmark_min_time=0.1 --benchmark_repetitions=3 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true --benchmark_out=device-bench.json \
  --benchmark_out_format=json \
  --benchmark_filter="gpu/|^evaluate/.*threads|simpson/n:64/set:(random|hard)/threads|method:gauss/tol:1e-12/set:(random|hard)/threads|newton.*threads"'
echo "== the GPU table"
python3 tools/performance_table.py build/release/experiments/device-bench.json || failed+=("table")
if [ ${#failed[@]} -gt 0 ]; then
  echo "== failed steps: ${failed[*]}"
  exit 1
fi
echo "== every step passed"
