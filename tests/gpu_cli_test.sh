#!/usr/bin/env bash
# gpu_cli_test.sh ARCBENCH CURVES: `eval`, `length` and `invert --backend gpu` print the same
# numbers and statuses as the CPU (all but the backend column, and invert's iteration count,
# which the GPU does not report), and `devices` lists a device.  Without a Vulkan device it exits
# 77, which ctest reports as skipped (SKIP_RETURN_CODE).
set -euo pipefail
bin=$1 curves=$2
if ! "$bin" devices > /tmp/arcbench-devices.$$ 2>&1; then
  if grep -q "no Vulkan" /tmp/arcbench-devices.$$; then echo "skipped: no Vulkan device exists"; rm -f /tmp/arcbench-devices.$$; exit 77; fi
  cat /tmp/arcbench-devices.$$; exit 1
fi
rm -f /tmp/arcbench-devices.$$
for k in 0 1 2 3; do
  diff <("$bin" eval --curves "$curves" --samples 2001 --derivative $k --backend gpu | cut -d, -f1-5) \
       <("$bin" eval --curves "$curves" --samples 2001 --derivative $k --backend cpu | cut -d, -f1-5) >/dev/null \
    || { echo "FAIL: gpu and cpu differ for derivative $k"; exit 1; }
done
for args in "--method gauss --tol 1e-12" "--method gauss --tol 1e-6 --precision float" "--method simpson --n 32" \
            "--method simpson-quartic --n 16" "--method chord --n 25" "--method chord-richardson --n 24"; do
  # shellcheck disable=SC2086
  diff <("$bin" length --curves "$curves" $args --backend gpu | cut -d, -f1-7) \
       <("$bin" length --curves "$curves" $args --backend cpu | cut -d, -f1-7) >/dev/null \
    || { echo "FAIL: gpu and cpu lengths differ for $args"; exit 1; }
done
for m in bisection newton table; do
  diff <("$bin" invert --curves "$curves" --method $m --fractions -0.5,0,0.1,0.37,0.5,0.93,1,2 --backend gpu | cut -d, -f1-7,9-10) \
       <("$bin" invert --curves "$curves" --method $m --fractions -0.5,0,0.1,0.37,0.5,0.93,1,2 --backend cpu | cut -d, -f1-7,9-10) >/dev/null \
    || { echo "FAIL: gpu and cpu inversions differ for $m"; exit 1; }
done
# The statuses that name why a length missed its tolerance, the same on both backends: below
# roundoff (1e-17), and at the maximum depth on loops whose speed minimum is shallow enough not
# to be split at (0 subdivisions allowed at 1e-14).
loops=$(mktemp --suffix=.json)
trap 'rm -f "$loops"' EXIT
cat > "$loops" <<'JSON'
{"curves": [{"name": "loop_a", "bezier": [[0, 0, 0], [1, 1, 0], [0, 1, 0.05], [1, 0, 0]]},
            {"name": "loop_b", "bezier": [[0, 0, 0], [1, 1, 0], [0, 1, 0.1], [1, 0, 0]]}]}
JSON
for want in "$curves:--tol 1e-17:roundoff_limited" "$loops:--tol 1e-14 --max-depth 0:max_depth"; do
  IFS=: read -r file args status <<< "$want"
  # shellcheck disable=SC2086
  diff <("$bin" length --curves "$file" --method gauss $args --backend gpu | cut -d, -f1-7) \
       <("$bin" length --curves "$file" --method gauss $args --backend cpu | cut -d, -f1-7) >/dev/null \
    || { echo "FAIL: gpu and cpu lengths differ for $args"; exit 1; }
  # shellcheck disable=SC2086
  "$bin" length --curves "$file" --method gauss $args --backend gpu | grep -q ",$status,gpu$" \
    || { echo "FAIL: no $status status from the gpu for $args"; exit 1; }
done
if "$bin" length --curves "$curves" --method simpson --n 7 --backend gpu >/dev/null 2>&1; then echo "FAIL: odd n accepted"; exit 1; fi
echo "ok"
