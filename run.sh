#!/usr/bin/env bash
# ./run.sh: installs what is missing, configures, builds, and runs the main job: the default
# experiment (experiments/default.toml) with its report, in results/default/.
#   results/default/results.jsonl   one record per configuration (errors, work, throughput)
#   results/default/report/         tables (Markdown, LaTeX, CSV) and plots (SVG, PNG)
# Interrupted, it continues where it stopped when run again (--resume); results of an older
# revision are set aside in results.stale.jsonl and recomputed (--rerun-stale); delete
# results/default to start over.
set -euo pipefail
cd "$(dirname "$0")"
tools/ensure-packages.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
bin=build/release/experiments/arcbench
out=results/default
mkdir -p "$out"
# The kinetic-control example: the bundled 3D path with ease-in/ease-out, plotted by the report.
"$bin" animate --curves experiments/curves/examples.json --kinetic experiments/curves/ease_path.kinetic.json \
  --frames 200 > "$out/kinetic.csv"
"$bin" run experiments/default.toml --out "$out" --resume --rerun-stale
echo "arcbench: results in $out/results.jsonl, tables and plots in $out/report/"
