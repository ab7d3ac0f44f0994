#!/usr/bin/env bash
# experiment_test.sh ARCBENCH SMALL.toml CASE: end-to-end tests of `arcbench run`, `merge` and
# `report` on a small experiment.
#   report   the run produces every table and figure in every form, with the expected columns,
#            the recommended settings and costs recomputed, the PDFs' fonts embedded, the index
#   latex    the report's figures.tex compiles with pdflatex (exit 77, skipped, without pdflatex)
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
    # The headline tables, per curve set and precision, as Markdown and LaTeX (booktabs, siunitx).
    for s in random paths; do
      for p in float double; do
        for t in error_by_method cost_at_accuracy; do
          for ext in md tex; do [ -s "$r/$t-$s-$p.$ext" ] || fail "missing $r/$t-$s-$p.$ext"; done
          grep -q '\\toprule' "$r/$t-$s-$p.tex" && grep -q 'begin{tabular}{[lS]*S' "$r/$t-$s-$p.tex" || fail "$t-$s-$p.tex is not booktabs with S columns"
          grep -q '\\caption{.*revision .*machine .*device .*reference' "$r/$t-$s-$p.tex" || fail "$t-$s-$p.tex has no provenance caption"
        done
      done
      for ext in md tex; do [ -s "$r/estimate_calibration-$s.$ext" ] || fail "missing $r/estimate_calibration-$s.$ext"; done
    done
    # The full data, CSV only.
    head -1 "$r/error_by_configuration.csv" | grep -qx 'curve set,operation,method,parameter,precision,backend,max rel. error,median rel. error,p99 rel. error,max ulps,max |U - U_ref|,not converged,evaluations/item' || fail "error_by_configuration columns: $(head -1 "$r/error_by_configuration.csv")"
    head -1 "$r/throughput.csv" | grep -qx 'curve set,operation,method,parameter,precision,backend,items/s (median),min,max,set-up curves/s (median),queries alone/s (median)' || fail "throughput columns"
    head -1 "$r/cost_at_accuracy.csv" | grep -q '^curve set,operation,method,precision,backend,1e-3: setting,1e-3: evals/item,1e-3: ns/item,1e-6: setting' || fail "cost columns"
    head -1 "$r/error_by_method.csv" | grep -qx 'curve set,operation,method,precision,backend,setting,meets target,max rel. error,median rel. error,p99 rel. error,evaluations/item,ns/item' || fail "error_by_method columns"
    # The GPU rows (lavapipe here) have the same errors as the CPU rows of the same configuration:
    # the GPU computes the same bits.  Columns 1-5 name the configuration, 6 is the backend.
    if grep -q ',gpu,' "$r/error_by_configuration.csv"; then
      awk -F, 'NR > 1 { key = $1 FS $2 FS $3 FS $4 FS $5; rest = $7 FS $8 FS $9 FS $10 FS $11 FS $12 FS $13;
                        if ($6 == "gpu") gpu[key] = rest; else cpu[key] = rest }
               END { for (k in gpu) if (gpu[k] != cpu[k]) { print "differs: " k; bad = 1 } exit bad }' "$r/error_by_configuration.csv" \
        || fail "gpu and cpu errors differ"
    elif "$bin" devices >/dev/null 2>&1; then
      fail "no gpu rows in the report although a Vulkan device exists"
    fi
    # The recommended settings and the cost at accuracy, recomputed here from results.jsonl: per
    # method, the fastest configuration meeting the target (1e-9 double, 1e-5 float), else the
    # most accurate; the fastest meeting each of 1e-3 ... 1e-12.
    python3 - "$work/full/results.jsonl" "$r" <<'PY' || fail "recommended settings or cost at accuracy"
import csv, json, sys
from collections import defaultdict
groups = defaultdict(list)
for line in open(sys.argv[1]):
    r = json.loads(line)
    groups[(r["curve_set"], r["operation"], r["method"], r["precision"], r["backend"])].append(r)
def setting(r):
    return "-" if r["parameter_name"] == "-" else r["parameter_name"] + "=" + (str(int(r["parameter"])) if r["parameter_name"] == "n" else f'{r["parameter"]:.2e}')
def ns(r):
    return 1e9 / r["throughput"]["items_per_second"]
def evals(r):
    return r["work"]["evaluations_per_item"]
def fastest(rs, target):
    ok = [r for r in rs if r["error"]["relative"]["max"] <= target]
    return min(ok, key=lambda r: (ns(r), evals(r))) if ok else None
rec = {tuple(row[k] for k in ("curve set", "operation", "method", "precision", "backend")): row for row in csv.DictReader(open(f"{sys.argv[2]}/error_by_method.csv"))}
assert len(rec) == len(groups), (len(rec), len(groups))
for k, rs in groups.items():
    target = 1e-5 if k[3] == "float" else 1e-9
    best = fastest(rs, target)
    meets = best is not None
    if best is None:
        best = min(rs, key=lambda r: (r["error"]["relative"]["max"], ns(r), evals(r)))
    row = rec[k]
    assert row["setting"] == setting(best) and row["meets target"] == ("yes" if meets else "no"), (k, row, setting(best))
cost = {tuple(row[k] for k in ("curve set", "operation", "method", "precision", "backend")): row for row in csv.DictReader(open(f"{sys.argv[2]}/cost_at_accuracy.csv"))}
for k, rs in groups.items():
    for t in ("1e-3", "1e-6", "1e-9", "1e-12"):
        best = fastest(rs, float(t))
        assert cost[k][f"{t}: setting"] == (setting(best) if best else "-"), (k, t)
print(f"{len(groups)} recommended settings and cost rows recomputed")
PY
    # The Pareto frontiers drawn, recomputed: per method, precision and backend, the settings by
    # time whose error is below that of every faster one (errors below 1e-17 drawn at 1e-17).
    python3 - "$work/full/results.jsonl" "$r/data" <<'PY' || fail "Pareto frontiers"
import json, os, sys
from collections import defaultdict
groups = defaultdict(list)
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r["operation"] == "arclength":
        groups[(r["curve_set"], r["precision"], r["method"], r["backend"])].append(r)
checked = 0
for (cs, p, m, b), rs in groups.items():
    pts = sorted((1e9 / r["throughput"]["items_per_second"], max(1e-17, r["error"]["relative"]["max"])) for r in rs)
    front, best = [], float("inf")
    for t, e in pts:
        if e < best:
            front.append((t, e))
            best = e
    drawn = [tuple(map(float, l.split())) for l in open(os.path.join(sys.argv[2], f"arclength-{cs}-{p}-{m}-{b}.front.dat"))]
    assert len(drawn) == len(front) and all(abs(a - c) <= 1e-5 * c and abs(e - f) <= 1e-5 * f for (a, e), (c, f) in zip(drawn, front)), (cs, p, m, b)
    checked += 1
assert checked > 0
print(f"{checked} Pareto frontiers recomputed")
PY
    # Every method of the run has its origin note.
    for m in $(python3 -c 'import json,sys; print(" ".join(sorted({json.loads(l)["method"] for l in open(sys.argv[1])})))' "$work/full/results.jsonl"); do
      grep -q "^- \*\*$m\*\*: [^(]" "$r/strategies.md" || fail "strategies.md has no note for $m"
    done
    # Every figure in its four forms; the PDFs with every font embedded.
    for p in convergence-random pareto-random convergence-paths pareto-paths throughput-random throughput-paths calibration-random calibration-paths; do
      for ext in .svg .png .pdf -latex.tex -latex.pdf; do [ -s "$r/$p$ext" ] || fail "missing figure $r/$p$ext"; done
      fonts=$(pdffonts "$r/$p.pdf" | tail -n +3)
      [ -n "$fonts" ] || fail "$p.pdf has no fonts"
      awk '{ if ($(NF-4) != "yes") bad = 1 } END { exit bad }' <<<"$fonts" || fail "$p.pdf has a font that is not embedded: $fonts"
    done
    # The index lists every headline table and figure, and every link in it resolves.
    for f in "$r"/error_by_method-*.md "$r"/cost_at_accuracy-*.md "$r"/estimate_calibration-*.md; do
      grep -qF "[$(basename "$f")]" "$r/README.md" || fail "README.md does not list $(basename "$f")"
    done
    for f in "$r"/*.png; do grep -qF "($(basename "$f"))" "$r/README.md" || fail "README.md does not show $(basename "$f")"; done
    for link in $(grep -o '](\([^)]*\))' "$r/README.md" | sed 's/^](//; s/)$//'); do
      [ -s "$r/$link" ] || fail "README.md links to a missing $link"
    done
    grep -q '\\input{convergence-random-latex.tex}' "$r/figures.tex" || fail "figures.tex does not include the figures"
    # A selection for a paper: only its methods, set and precision, into another folder; a field
    # or value that does not exist is refused (exit 2).
    "$bin" report "$work/full" --select method=gauss,simpson --select set=random --select precision=double --out "$work/sel" >/dev/null
    [ "$(tail -n +2 "$work/sel/error_by_configuration.csv" | cut -d, -f1,3,5 | sort -u | tr '\n' ' ')" = "random,gauss,double random,simpson,double " ] \
      || fail "the selection kept $(tail -n +2 "$work/sel/error_by_configuration.csv" | cut -d, -f1,3,5 | sort -u | tr '\n' ' ')"
    [ -s "$work/sel/convergence-random.pdf" ] && [ ! -e "$work/sel/convergence-paths.pdf" ] || fail "the selection's figures"
    for bad in "method=trapezoid" "colour=red" "method"; do
      set +e; err=$("$bin" report "$work/full" --select "$bad" --out "$work/sel2" 2>&1); rc=$?; set -e
      [ "$rc" -eq 2 ] && grep -q "option --select" <<<"$err" || fail "--select $bad: exit $rc: $err"
    done
    # The calibration table: one row per configuration that returns an estimate, its counts and
    # ratios those of results.jsonl, and no estimate below its true error where it is a proven
    # bound; the curve-by-curve points of the methods the figure draws.
    python3 - "$work/full/results.jsonl" "$r/estimate_calibration.csv" <<'PY' || fail "estimate calibration"
import csv, json, sys
rows = {(r["curve set"], r["method"], r["parameter"], r["precision"], r["backend"]): r for r in csv.DictReader(open(sys.argv[2]))}
seen = 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r["operation"] != "arclength":
        assert "estimate" not in r["error"], r["key"]
        continue
    e = r["error"]["estimate"]
    p = f'tol={r["parameter"]:.2e}' if r["parameter_name"] == "tol" else f'n={int(r["parameter"])}'
    row = rows[(r["curve_set"], r["method"], p, r["precision"], r["backend"])]
    assert int(row["estimate below true error"]) == e["below_true_error"], (r["key"], e)
    assert int(row["curves"]) == r["items"]
    assert row["proven bound"] == ("yes" if e["proven_bound"] else "no")
    if e["proven_bound"]:
        assert e["below_true_error"] == 0, (r["key"], e)
        if e["curves_with_error"]:
            assert e["ratio"]["min"] >= 1, (r["key"], e)
    if r["parameter_name"] == "tol" or e["proven_bound"]:
        assert len(e["points"]) == r["items"] and all(len(q) == 2 for q in e["points"]), r["key"]
        assert sum(q[1] < q[0] for q in e["points"]) == e["below_true_error"], r["key"]
    if e["curves_with_error"]:
        assert float(row["median"]) == float(f'{e["ratio"]["median"]:.2e}'), (r["key"], e)
    seen += 1
assert seen == len(rows) > 0, (seen, len(rows))
PY
    n=$(wc -l < "$work/full/results.jsonl")
    # 64 CPU configurations (2 sets x (12 fixed-rule + 8 gauss and bounded Gauss-Legendre + 2
    # field strategies by tolerance + 4 inversion + 2 field inversions + 2 inversions on bounded
    # panels + 2 evaluation)), and 28 GPU twins of the adaptive, inversion and evaluation ones
    # when there is a device.
    expected=64
    grep -q '"gpu"' "$experiment" && expected=92
    [ "$n" -eq "$expected" ] || fail "expected $expected configurations, found $n"
    grep -q '"git_revision"' "$work/full/run.json" || fail "run.json lacks the git revision"
    # Running again without --resume refuses to touch the results.
    if "$bin" run "$experiment" --out "$work/full" 2>/dev/null; then fail "a second run overwrote results"; fi
    ;;
  latex)
    command -v pdflatex >/dev/null || {
      echo "skipped: pdflatex is not installed (Debian texlive-latex-base, texlive-latex-recommended, texlive-science)"; exit 77; }
    r="$work/full/report"
    (cd "$r" && pdflatex -interaction=nonstopmode -halt-on-error figures.tex > latex.log 2>&1) || {
      tail -40 "$r/latex.log"; fail "figures.tex does not compile"; }
    pages=$(pdfinfo "$r/figures.pdf" | awk '/^Pages:/ { print $2 }')
    [ "$pages" -ge 8 ] || fail "figures.pdf has $pages pages"
    fonts=$(pdffonts "$r/figures.pdf" | tail -n +3)
    awk '{ if ($(NF-4) != "yes") bad = 1 } END { exit bad }' <<<"$fonts" || fail "figures.pdf has a font that is not embedded: $fonts"
    echo "figures.tex compiles: $pages pages"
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
    [ -s "$work/merged/report/error_by_method.csv" ] || fail "merge did not report"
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
    # The timed work is the set-up and then the queries, every repetition: its rate is below the
    # queries' alone in each, so in their medians too.
    t = r["throughput"]
    if not 0 < t["items_per_second"] < t["queries_alone_per_second"] or not t["setup_curves_per_second"] > 0:
        print("  the set-up is not in the timed work:", t)
        bad = 1
    # Methods that answer from their set-up alone count its evaluations, amortized per query.
    if r["method"] in ("table", "chebyshev") and not r["work"]["evaluations_per_item"] > 0:
        print("  the set-up's evaluations are not counted:", r["work"])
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
