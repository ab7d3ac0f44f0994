#!/usr/bin/env bash
# ./run.sh: installs what is missing, configures, builds, and runs the main job.
# For now: evaluates and measures the bundled example curves by every method against the
# 50-digit reference, writing CSV to results/ (the experiments issue makes this the default
# experiment and its report).
set -euo pipefail
cd "$(dirname "$0")"
tools/ensure-packages.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
bin=build/release/experiments/arcbench
curves=experiments/curves/examples.json
mkdir -p results
"$bin" eval --curves "$curves" --samples 9 > results/examples-eval.csv
{
  "$bin" length --curves "$curves" --method reference
  for m in simpson simpson-quartic chord chord-richardson gauss; do
    "$bin" length --curves "$curves" --method "$m" | tail -n +2
  done
} > results/examples-length.csv
echo "arcbench: wrote results/examples-eval.csv and results/examples-length.csv"
column -s, -t < results/examples-length.csv
