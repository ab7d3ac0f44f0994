#!/usr/bin/env bash
# check_bad_input.sh ARCBENCH KIND FILE: runs arcbench on a malformed FILE of KIND (curves,
# kinetic, experiment) and checks that it exits with code 2 and that stderr names the file and
# contains the fixed string in FILE's .expect sibling.
set -u
bin=$1 kind=$2 file=$3
expected=$(cat "${file%.*}.expect")
dir=$(dirname "$file")
err=$(mktemp)
out=$(mktemp -d)
trap 'rm -rf "$err" "$out"' EXIT
case "$kind" in
  curves) "$bin" length --curves "$file" --method gauss >/dev/null 2>"$err" ;;
  kinetic) "$bin" animate --curves "$dir/support.curves" --kinetic "$file" --frames 5 >/dev/null 2>"$err" ;;
  experiment) "$bin" run "$file" --out "$out/results" >/dev/null 2>"$err" ;;
  *) echo "unknown kind $kind"; exit 1 ;;
esac
rc=$?
msg=$(cat "$err")
if [ "$rc" -ne 2 ]; then echo "expected exit code 2, got $rc; stderr: $msg"; exit 1; fi
if ! grep -qF -- "$(basename "$file")" "$err"; then echo "message does not name the file: $msg"; exit 1; fi
if ! grep -qF -- "$expected" "$err"; then echo "expected '$expected' in: $msg"; exit 1; fi
echo "ok: $msg"
