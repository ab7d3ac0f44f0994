#!/usr/bin/env bash
# ./test.sh: installs what is missing, configures, builds and runs every test (ctest).
#   ./test.sh             the Release build and all its tests
#   ./test.sh --sanitize  the same suite under AddressSanitizer and UndefinedBehaviorSanitizer too
set -euo pipefail
cd "$(dirname "$0")"
tools/ensure-packages.sh --tests
jobs=$(nproc)
presets=(release)
[ "${1:-}" = "--sanitize" ] && presets+=(sanitize)
for preset in "${presets[@]}"; do
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done
