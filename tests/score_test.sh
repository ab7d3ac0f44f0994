#!/usr/bin/env bash
# score_test.sh ARCBENCH EXAMPLE_SCRIPT: `arcbench score` end to end and on bad input.
#   - The docs' example program (an external 5-point Gauss-Legendre) writes curves, lengths and
#     inverses; score records them; the test recomputes the worst relative length error and the
#     worst parameter error |U - U_ref| from `arcbench length|invert --method reference` (40
#     digits, in Python's decimal) and finds the record's to 1e-9.
#   - merge with a run of arcbench's own gauss on the same curves puts both in one table.
#   - Every malformed input exits 2, names the file, the line and the problem, and leaves the
#     results already written as they were.
set -euo pipefail
bin=$1 example=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

python3 "$example" "$work/ext"
ext=$work/ext
"$bin" score --curves "$ext/curves.json" --lengths "$ext/lengths.csv" --inverses "$ext/inverses.csv" --name gl5-python \
  --out "$work/scored" >/dev/null
[ "$(wc -l < "$work/scored/results.jsonl")" -eq 2 ] || fail "expected two records"
"$bin" length --curves "$ext/curves.json" --method reference > "$work/ref_lengths.csv"
tail -n +2 "$ext/inverses.csv" | while IFS=, read -r curve s U; do
  "$bin" invert --curves "$ext/curves.json" --curve "$curve" --method reference --s "$s" | tail -n 1
done > "$work/ref_inverses.csv"
python3 - "$work" <<'PY' || fail "the scores differ from the reference recomputed here"
import csv, json, sys
from decimal import Decimal, getcontext
getcontext().prec = 60
w = sys.argv[1]
records = {json.loads(l)["operation"]: json.loads(l) for l in open(f"{w}/scored/results.jsonl")}
ref = {r["curve"]: Decimal(r["length"]) for r in csv.DictReader(open(f"{w}/ref_lengths.csv"))}
mine = {r["curve"]: Decimal(r["length"]) for r in csv.DictReader(open(f"{w}/ext/lengths.csv"))}
worst = max(abs(mine[c] - ref[c]) / ref[c] for c in ref)
got = Decimal(records["arclength"]["error"]["relative"]["max"])
assert abs(got - worst) <= Decimal("1e-9") * worst, (got, worst)
assert records["arclength"]["items"] == len(ref) and records["arclength"]["method"] == "gl5-python"
assert records["arclength"]["work"]["evaluations_per_item"] == 5 and records["arclength"]["not_converged"] is None
U_ref = [Decimal(line.split(",")[5]) for line in open(f"{w}/ref_inverses.csv")]
U = [Decimal(r["U"]) for r in csv.DictReader(open(f"{w}/ext/inverses.csv"))]
worst = max(abs(a - b) for a, b in zip(U, U_ref))
got = Decimal(records["inversion"]["error"]["parameter"]["max"])
assert abs(got - worst) <= Decimal("1e-9") * worst, (got, worst)
assert records["inversion"]["items"] == len(U) and records["inversion"]["throughput"]["items_per_second"] is None
print("the length and parameter errors recomputed")
PY
grep -q "| gl5-python" "$work/scored/report/error_by_method-curves-double.md" || fail "the report lacks the scored method"

# Beside arcbench's own gauss on the same curves (the curve set is named after the file).
cat > "$work/own.toml" <<TOML
name = "own"
repetitions = 1
[[curve_set]]
name = "curves"
kind = "file"
path = "$ext/curves.json"
[[operation]]
kind = "arclength"
methods = ["gauss"]
tol = [1e-12]
[[operation]]
kind = "arclength"
methods = ["gauss-legendre"]
n = [5]
TOML
"$bin" run "$work/own.toml" --out "$work/own" --no-report >/dev/null
"$bin" merge --out "$work/merged" "$work/own" "$work/scored" >/dev/null
for m in gauss gl5-python; do
  grep -q "^curves,arclength,$m," "$work/merged/report/error_by_configuration.csv" || fail "merged report lacks $m"
done
grep -q "^- \*\*gl5-python\*\*: [^(]" "$work/merged/report/strategies.md" || fail "no note for the scored method"
# The external rule is arcbench's gauss-legendre with n = 5: the same errors, to the rounding of
# two different programs (5 nodes, summed in another order: far below 1e-9 of a 1e-2 error).
python3 - "$work/merged/results.jsonl" <<'PY' || fail "the scored 5-point rule differs from arcbench's"
import json, sys
r = {(j["method"], j["operation"]): j for j in map(json.loads, open(sys.argv[1]))}
a, b = r[("gl5-python", "arclength")]["error"]["relative"], r[("gauss-legendre", "arclength")]["error"]["relative"]
for k in ("max", "median", "rms"):
    assert abs(a[k] - b[k]) <= 1e-9 * b[k], (k, a[k], b[k])
PY

# expect_bad NAMED-TEXT ARGS...: exit 2, the message holds NAMED-TEXT, results.jsonl untouched.
before=$(md5sum < "$work/scored/results.jsonl")
expect_bad() {
  local named=$1; shift
  local err rc
  set +e
  err=$("$bin" score --curves "$ext/curves.json" --name bad --out "$work/scored" --append "$@" 2>&1 >/dev/null); rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "exit $rc, expected 2: score $*: $err"
  grep -qF -- "$named" <<<"$err" || fail "message does not say '$named': score $*: $err"
  [ "$(md5sum < "$work/scored/results.jsonl")" = "$before" ] || fail "score $* changed the results"
  echo "ok: $err"
}
bad=$work/bad
mkdir -p "$bad"
body() { tail -n +2 "$ext/lengths.csv"; }
{ echo "curve,length"; echo "nope,1.5"; } > "$bad/unknown.csv"
expect_bad "unknown.csv:2: column curve: unknown curve 'nope'" --lengths "$bad/unknown.csv"
{ head -n 1 "$ext/lengths.csv"; body | head -n 3; } > "$bad/missing.csv"
expect_bad "missing.csv: no row for curve 'c3'" --lengths "$bad/missing.csv"
{ head -n 1 "$ext/lengths.csv"; body; body | head -n 1; } > "$bad/duplicate.csv"
expect_bad "duplicate.csv:10: curve 'c0' again (its row is line 2" --lengths "$bad/duplicate.csv"
{ head -n 1 "$ext/lengths.csv"; body | sed '4s/^\(c[0-9]*\),[^,]*,/\1,nan,/'; } > "$bad/nan.csv"
expect_bad "nan.csv:5: column length: 'nan' is not a finite number" --lengths "$bad/nan.csv"
{ echo "curve,len"; body | cut -d, -f1,2; } > "$bad/columns.csv"
expect_bad "columns.csv:1: unknown column 'len'" --lengths "$bad/columns.csv"
{ echo "curve"; body | cut -d, -f1; } > "$bad/nolength.csv"
expect_bad "nolength.csv:1: no column 'length'" --lengths "$bad/nolength.csv"
{ echo "curve,length"; echo "c0,1.5,7"; } > "$bad/fields.csv"
expect_bad "fields.csv:2: 3 fields, but the header has 2" --lengths "$bad/fields.csv"
: > "$bad/empty.csv"
expect_bad "empty.csv: the file is empty" --lengths "$bad/empty.csv"
{ echo "curve,s,U"; echo "c0,0.5,1.5"; } > "$bad/beyond.csv"
expect_bad "beyond.csv:2: column U: 1.5 is beyond the curve's end" --inverses "$bad/beyond.csv"
{ echo "curve,s,U"; echo "c0,99,0.5"; } > "$bad/far.csv"
expect_bad "far.csv:2: column s: 99 is beyond the length of curve 'c0'" --inverses "$bad/far.csv"
expect_bad "no-such.csv: cannot open" --lengths "$work/no-such.csv"
expect_bad "give --lengths FILE, --inverses FILE or both"
set +e
err=$("$bin" score --curves "$ext/curves.json" --lengths "$ext/lengths.csv" --name gl5-python --out "$work/scored" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] && grep -q "results already exist; pass --append" <<<"$err" || fail "an existing results file was not refused: $err"
err=$("$bin" score --curves "$ext/curves.json" --lengths "$ext/lengths.csv" --name gl5-python --out "$work/scored" --append 2>&1 >/dev/null); rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "already holds a result 'curves|arclength|gl5-python|-|double|external'" <<<"$err" || fail "a duplicate key was not refused: $err"
[ "$(md5sum < "$work/scored/results.jsonl")" = "$before" ] || fail "a refused score changed the results"
echo "score_test: all cases passed"
