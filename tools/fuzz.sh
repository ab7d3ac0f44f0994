#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS] [KIND...]: builds the libFuzzer targets (the fuzz preset, clang with
# ASan+UBSan) and fuzzes each parser for SECONDS (default 600), starting from the regression
# corpus and the bad-input corpus.  Crashes are written to build/fuzz/artifacts/; copy each to
# tests/fuzz/corpus/KIND/ once fixed, so that ctest replays it forever.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
kinds=("$@")
[ ${#kinds[@]} -eq 0 ] && kinds=(curves kinetic experiment)
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is needed (apt-get install clang)"; exit 2; }
cmake --preset fuzz >/dev/null
cmake --build build/fuzz -j "$(nproc)" --target $(printf 'fuzz_%s ' "${kinds[@]}")
mkdir -p build/fuzz/artifacts
for kind in "${kinds[@]}"; do
  work=build/fuzz/corpus-$kind
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/$kind/* "$work"/ 2>/dev/null || true
  cp -n tests/bad_input/$kind/* "$work"/ 2>/dev/null || true
  build/fuzz/tests/fuzz/fuzz_$kind "$work" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix=build/fuzz/artifacts/$kind- -print_final_stats=1
done
