#!/usr/bin/env bash
# experiment_test.sh ARCBENCH SMALL.toml CASE: end-to-end tests of `arcbench run`, `merge` and
# `report` on a small experiment.
#   report   the run produces every table and plot, with the expected columns
#   resume   a run killed in the middle of writing a result, resumed, equals an uninterrupted run
#   shards   two shards merged equal the unsharded run
#   inversion (with inversion.toml) every configuration's max error is within its tolerance; a
#            run killed inside the inversion block and resumed, and three shards merged, equal
#            the uninterrupted run
# Results are compared without their "throughput" objects (timings differ from run to run).
set -euo pipefail
bin=$1 experiment=$2 case=$3
# Without any Vulkan device the experiment's gpu configurations would fail: run the CPU ones.
# The CPU part still runs and must pass; the test then exits 77, which ctest reports as skipped.
no_device=0
if ! "$bin" devices >/dev/null 2>&1; then
  no_device=1
  echo "no Vulkan device exists: the gpu configurations are left out"
  cpu_only=$(mktemp --suffix=.toml)
  sed 's/backends = \["cpu", "gpu"\]/backends = ["cpu"]/' "$experiment" > "$cpu_only"
  experiment=$cpu_only
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
strip() { sed -E -e 's/"throughput":\{[^}]*\}//' -e 's/"date":"[^"]*"//' "$1"; }
fail() { echo "FAIL: $*"; exit 1; }

"$bin" run "$experiment" --out "$work/full" >/dev/null
case "$case" in
  report)
    r="$work/full/report"
    for t in error_by_method throughput cost_at_accuracy; do
      for ext in md tex csv; do [ -s "$r/$t.$ext" ] || fail "missing $r/$t.$ext"; done
    done
    head -1 "$r/error_by_method.csv" | grep -qx 'curve set,operation,method,parameter,precision,backend,max rel. error,median rel. error,p99 rel. error,max ulps,max |U - U_ref|,not converged,evaluations/item' || fail "error_by_method columns: $(head -1 "$r/error_by_method.csv")"
    # The GPU rows (lavapipe here) have the same errors as the CPU rows of the same configuration:
    # the GPU computes the same bits.  Columns 1-5 name the configuration, 6 is the backend.
    if grep -q ',gpu,' "$r/error_by_method.csv"; then
      awk -F, 'NR > 1 { key = $1 FS $2 FS $3 FS $4 FS $5; rest = $7 FS $8 FS $9 FS $10 FS $11 FS $12 FS $13;
                        if ($6 == "gpu") gpu[key] = rest; else cpu[key] = rest }
               END { for (k in gpu) if (gpu[k] != cpu[k]) { print "differs: " k; bad = 1 } exit bad }' "$r/error_by_method.csv" \
        || fail "gpu and cpu errors differ"
    elif "$bin" devices >/dev/null 2>&1; then
      fail "no gpu rows in the report although a Vulkan device exists"
    fi
    head -1 "$r/throughput.csv" | grep -qx 'curve set,operation,method,parameter,precision,backend,items/s (median),min,max' || fail "throughput columns"
    head -1 "$r/cost_at_accuracy.csv" | grep -q '^curve set,operation,method,precision,backend,1e-6: evals/item' || fail "cost columns"
    grep -q '\\toprule' "$r/error_by_method.tex" || fail "LaTeX table is not booktabs"
    # Every method of the run has its origin note.
    for m in $(python3 -c 'import json,sys; print(" ".join(sorted({json.loads(l)["method"] for l in open(sys.argv[1])})))' "$work/full/results.jsonl"); do
      grep -q "^- \*\*$m\*\*: [^(]" "$r/strategies.md" || fail "strategies.md has no note for $m"
    done
    for p in convergence-random pareto-random convergence-paths pareto-paths throughput; do
      for ext in svg png; do [ -s "$r/$p.$ext" ] || fail "missing plot $r/$p.$ext"; done
    done
    # The calibration table: one row per configuration of a method whose estimate is a bound, its
    # counts and ratios those of results.jsonl, and no estimate below its true error.
    python3 - "$work/full/results.jsonl" "$r/estimate_calibration.csv" <<'PY' || fail "estimate calibration"
import csv, json, sys
rows = {(r["curve set"], r["method"], r["parameter"], r["precision"], r["backend"]): r for r in csv.DictReader(open(sys.argv[2]))}
seen = 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r["operation"] != "arclength" or r["method"] not in ("gauss", "gauss-legendre-bounded"):
        assert "estimate" not in r["error"], r["key"]
        continue
    e = r["error"]["estimate"]
    row = rows[(r["curve_set"], r["method"], f'tol={r["parameter"]:.2e}', r["precision"], r["backend"])]
    assert int(row["estimate below true error"]) == e["below_true_error"] == 0, (r["key"], e)
    assert int(row["curves"]) == r["items"]
    if e["curves_with_error"]:
        assert float(row["median"]) == float(f'{e["ratio"]["median"]:.2e}') and e["ratio"]["min"] >= 1, (r["key"], e)
    seen += 1
assert seen == len(rows) > 0, (seen, len(rows))
PY
    n=$(wc -l < "$work/full/results.jsonl")
    # 60 CPU configurations (2 sets x (12 fixed-rule + 8 gauss and bounded Gauss-Legendre + 2
    # field strategies by tolerance + 4 inversion + 2 field inversions + 2 evaluation)), and 28
    # GPU twins of the adaptive, inversion and evaluation ones when there is a device.
    expected=60
    grep -q '"gpu"' "$experiment" && expected=88
    [ "$n" -eq "$expected" ] || fail "expected $expected configurations, found $n"
    grep -q '"git_revision"' "$work/full/run.json" || fail "run.json lacks the git revision"
    # Running again without --resume refuses to touch the results.
    if "$bin" run "$experiment" --out "$work/full" 2>/dev/null; then fail "a second run overwrote results"; fi
    ;;
  resume)
    set +e
    ARCBENCH_CRASH_AFTER=5 "$bin" run "$experiment" --out "$work/killed" --no-report >/dev/null 2>&1
    rc=$?
    set -e
    [ "$rc" -eq 137 ] || fail "the injected crash did not happen (rc $rc)"
    [ "$(wc -l < "$work/killed/results.jsonl")" -eq 5 ] || fail "expected 5 complete lines before the crash"
    "$bin" run "$experiment" --out "$work/killed" --resume >/dev/null
    diff <(strip "$work/full/results.jsonl") <(strip "$work/killed/results.jsonl") >/dev/null || fail "resumed results differ"
    ;;
  shards)
    "$bin" run "$experiment" --out "$work/s1" --shard 1/2 >/dev/null
    "$bin" run "$experiment" --out "$work/s2" --shard 2/2 >/dev/null
    "$bin" merge --out "$work/merged" "$work/s1" "$work/s2" >/dev/null
    diff <(strip "$work/full/results.jsonl") <(strip "$work/merged/results.jsonl") >/dev/null || fail "merged shards differ"
    [ -s "$work/merged/report/error_by_method.md" ] || fail "merge did not report"
    ;;
  inversion)
    # Every double configuration meets its tolerance on the true distance error |s_ref(U) - s| / L.
    python3 - "$work/full/results.jsonl" <<'PY' || fail "an inversion configuration misses its tolerance"
import json, sys
bad = 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    err, tol = r["error"]["relative"]["max"], r["parameter"]
    print(f'{r["key"]}: max rel. error {err:.3g}, tolerance {tol:g}, not converged {r["not_converged"]}')
    if not err <= tol or r["not_converged"] != 0:
        bad = 1
sys.exit(bad)
PY
    set +e
    ARCBENCH_CRASH_AFTER=4 "$bin" run "$experiment" --out "$work/killed" --no-report >/dev/null 2>&1
    rc=$?
    set -e
    [ "$rc" -eq 137 ] || fail "the injected crash did not happen (rc $rc)"
    "$bin" run "$experiment" --out "$work/killed" --resume >/dev/null
    diff <(strip "$work/full/results.jsonl") <(strip "$work/killed/results.jsonl") >/dev/null || fail "resumed results differ"
    for k in 1 2 3; do "$bin" run "$experiment" --out "$work/s$k" --shard $k/3 --no-report >/dev/null; done
    "$bin" merge --out "$work/merged" "$work/s1" "$work/s2" "$work/s3" >/dev/null
    diff <(strip "$work/full/results.jsonl") <(strip "$work/merged/results.jsonl") >/dev/null || fail "merged shards differ"
    ;;
esac
echo "ok: $case"
if [ "$no_device" -eq 1 ]; then echo "skipped: the gpu configurations (no Vulkan device)"; exit 77; fi
