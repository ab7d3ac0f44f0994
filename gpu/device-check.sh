#!/usr/bin/env bash
# gpu/device-check.sh: on a machine with a real GPU, builds arcbench, lists the Vulkan devices,
# runs the GPU tests on the preferred device (a discrete GPU when there is one) and times
# `eval --backend gpu` against the CPU engine on the same points, in the same run.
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
for backend in cpu gpu; do
  start=$(date +%s.%N)
  "$bin" eval --curves experiments/curves/examples.json --samples 2000000 --backend "$backend" > /dev/null
  end=$(date +%s.%N)
  echo "eval --samples 2000000 on 5 curves, backend $backend: $(awk "BEGIN {print $end - $start}") s (wall clock, CSV formatting included)"
done
