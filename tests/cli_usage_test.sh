#!/usr/bin/env bash
# cli_usage_test.sh ARCBENCH CURVES KINETIC: every malformed option of every subcommand exits 2
# with a message naming the option; --version prints the version and revision; arcbench alone
# prints the help and exits 0.
set -uo pipefail
bin=$1 curves=$2 kinetic=$3
fail=0
# expect_usage_error OPTION-NAMED-IN-MESSAGE ARGS...
expect_usage_error() {
  local named=$1; shift
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL (exit $rc, expected 2): arcbench $*: $err"; fail=1; return; fi
  if ! grep -qF -- "$named" <<<"$err"; then echo "FAIL (message does not name $named): arcbench $*: $err"; fail=1; return; fi
  echo "ok: arcbench $* -> $err"
}
expect_usage_error --method length --curves "$curves" --method trapezoid
expect_usage_error --n length --curves "$curves" --method romberg --n 21
expect_usage_error --backend length --curves "$curves" --method chord-wang --backend gpu
expect_usage_error --precision length --curves "$curves" --precision half
expect_usage_error --backend length --curves "$curves" --backend tpu
expect_usage_error --n length --curves "$curves" --method simpson --n abc
expect_usage_error --tol length --curves "$curves" --tol -1
expect_usage_error --bogus length --curves "$curves" --bogus
expect_usage_error --method invert --curves "$curves" --method secant --fractions 0.5
expect_usage_error --backend invert --curves "$curves" --method itp --backend gpu --fractions 0.5
expect_usage_error --backend invert --curves "$curves" --method wang-table --backend gpu --fractions 0.5
expect_usage_error --precision invert --curves "$curves" --precision half --fractions 0.5
expect_usage_error --out-of-range invert --curves "$curves" --out-of-range wrap --fractions 0.5
expect_usage_error --quadrature invert --curves "$curves" --quadrature simpson --fractions 0.5
expect_usage_error --quadrature invert --curves "$curves" --quadrature gauss-legendre-bounded --backend gpu --fractions 0.5
expect_usage_error --fractions invert --curves "$curves" --fractions 0.5,x
expect_usage_error --inversion animate --curves "$curves" --kinetic "$kinetic" --inversion secant --frames 3
expect_usage_error --frames animate --curves "$curves" --kinetic "$kinetic" --frames x
expect_usage_error --derivative eval --curves "$curves" --samples 3 --derivative 9
expect_usage_error --u eval --curves "$curves" --u 0.5,nan
expect_usage_error --shard run /dev/null --shard 3/2
expect_usage_error --threads run /dev/null --threads -1
expect_usage_error --out merge /tmp
expect_usage_error frobnicate frobnicate
# Sizes beyond their documented limits (input_limits.hpp): refused before anything runs.
expect_usage_error "option --samples: 100000000000 samples; the limit here is 10000000000 samples" eval --curves "$curves" --samples 100000000000
expect_usage_error "--frames: Value 1000000000 not in range 1 to 100000000" animate --curves "$curves" --kinetic "$kinetic" --frames 1000000000
expect_usage_error "option --dt: 4000000000005 frames need about 256 TB; the limit here is 100000000 frames" animate --curves "$curves" --kinetic "$kinetic" --dt 1e-12
out=$("$bin" --version); rc=$?
if [ "$rc" -ne 0 ] || ! grep -Eq '^arcbench [0-9]+\.[0-9]+\.[0-9]+ \(revision [0-9a-f]{7,}|unknown' <<<"$out"; then
  echo "FAIL: --version printed '$out' (exit $rc)"; fail=1
else echo "ok: --version -> $out"; fi
out=$("$bin"); rc=$?
if [ "$rc" -ne 0 ] || ! grep -q 'Subcommands:' <<<"$out"; then echo "FAIL: arcbench alone (exit $rc): $out"; fail=1
else echo "ok: arcbench alone prints the help"; fi
exit $fail
