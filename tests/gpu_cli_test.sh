#!/usr/bin/env bash
# gpu_cli_test.sh ARCBENCH CURVES: `eval --backend gpu` prints the same numbers as the CPU, and
# `devices` lists a device.  Skips (exit 0 with a message) only when no Vulkan device exists.
set -euo pipefail
bin=$1 curves=$2
if ! "$bin" devices > /tmp/arcbench-devices.$$ 2>&1; then
  if grep -q "no Vulkan" /tmp/arcbench-devices.$$; then echo "skipped: no Vulkan device exists"; rm -f /tmp/arcbench-devices.$$; exit 0; fi
  cat /tmp/arcbench-devices.$$; exit 1
fi
rm -f /tmp/arcbench-devices.$$
for k in 0 1 2 3; do
  diff <("$bin" eval --curves "$curves" --samples 2001 --derivative $k --backend gpu | cut -d, -f1-5) \
       <("$bin" eval --curves "$curves" --samples 2001 --derivative $k --backend cpu | cut -d, -f1-5) >/dev/null \
    || { echo "FAIL: gpu and cpu differ for derivative $k"; exit 1; }
done
echo "ok"
