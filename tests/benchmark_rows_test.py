#!/usr/bin/env python3
"""tests/benchmark_rows_test.py SMOKE.json: the rows the performance claims rest on exist in a
run of arcbench_benchmarks, with the counters that make them checkable, and
tools/performance_table.py turns the run into a table that names its baselines.

Checked, for the sets random and hard (and random2d for the Boost pairs):
- every Boost baseline (gauss_kronrod 15, 31, 61, tanh_sinh) at 1e-12 reports its true error and
  its unconverged count;
- every inversion row (queries alone, set-up alone, set-up plus 1, 16 and 256 queries per curve,
  Boost toms748 on each gauss_kronrod pair) reports its true distance error against the
  50-digit reference and how many answers miss the tolerance, and that error is a number in
  [0, 1];
- where a toms748 row meets the tolerance, the table names the fastest that does;
- a row whose answers miss the tolerance is marked in the table;
- the set-up rows report evaluations per curve, the table method its entries per curve.
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main(path):
    with open(path) as f:
        data = json.load(f)
    rows = {b["name"]: b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"}
    failures = []

    def need(name, *counters):
        b = rows.get(name)
        if b is None:
            failures.append(f"missing row {name}")
            return None
        if b.get("error_occurred"):
            failures.append(f"row {name} failed: {b.get('error_message')}")
            return None
        for c in counters:
            if c not in b:
                failures.append(f"row {name} lacks the counter {c}")
        return b

    def error_in_range(name, b):
        e = b.get("max_rel_error")
        if e is not None and not (isinstance(e, (int, float)) and math.isfinite(e) and 0 <= e <= 1):
            failures.append(f"row {name}: max_rel_error {e} is not a relative error")

    for s in ("random", "random2d", "hard"):
        for key in ("boost_gauss_kronrod15", "boost_gauss_kronrod31", "boost_gauss_kronrod61", "boost_tanh_sinh"):
            name = f"baseline/{key}/tol:1e-12/set:{s}"
            b = need(name, "max_rel_error", "unconverged", "evaluations_per_item")
            if b:
                error_in_range(name, b)
    inversion = []
    for s in ("random", "hard"):
        for m, tol in (("bisection", "1e-12"), ("newton", "1e-12"), ("table", "1e-08"), ("chebyshev", "1e-12")):
            inversion.append(f"invert/method:{m}/tol:{tol}/set:{s}/threads:1/real_time")
        for q in (1, 16, 256):
            tail = f"/tol:1e-12/queries_per_curve:{q}/set:{s}"
            inversion += [f"invert_with_setup/method:newton{tail}", f"invert_with_setup/method:bisection{tail}",
                          f"invert_with_setup/method:chebyshev{tail}", f"baseline/boost_toms748_gk15{tail}",
                          f"baseline/boost_toms748_gk31{tail}", f"baseline/boost_toms748_gk61{tail}",
                          f"invert_with_setup/method:newton/quadrature:gauss-legendre-bounded{tail}"]
        need(f"invert_setup/method:newton/tol:1e-12/set:{s}", "evaluations_per_item", "table_entries_per_curve")
        need(f"invert_setup/method:newton/quadrature:gauss-legendre-bounded/tol:1e-12/set:{s}", "evaluations_per_item", "table_entries_per_curve")
        need(f"invert_setup/method:table/tol:1e-08/set:{s}", "evaluations_per_item", "table_entries_per_curve")
        need(f"invert_setup/method:chebyshev/tol:1e-12/set:{s}", "evaluations_per_item", "table_entries_per_curve")
    for name in inversion:
        b = need(name, "max_rel_error", "tolerance_missed", "evaluations_per_item")
        if b:
            error_in_range(name, b)
            if not (b.get("tolerance_missed", -1) >= 0):
                failures.append(f"row {name}: tolerance_missed {b.get('tolerance_missed')}")

    table = subprocess.run([sys.executable, os.path.join(HERE, "..", "tools", "performance_table.py"), path],
                           capture_output=True, text=True)
    if table.returncode != 0:
        failures.append(f"performance_table.py failed: {table.stderr}")
    else:
        text = table.stdout
        lines = text.splitlines()
        for s in ("random", "random2d", "hard"):
            if not any("vs the fastest Boost that meets 1e-12, `" in l and f"`, {s}, 1 thread" in l for l in lines):
                failures.append(f"the table names no fastest Boost configuration for the set {s}")
        for s in ("random", "hard"):
            for q in (1, 16, 256):
                tail = f"/tol:1e-12/queries_per_curve:{q}/set:{s}"
                meets = [p for p in (15, 31, 61) if rows.get(f"baseline/boost_toms748_gk{p}{tail}", {}).get("tolerance_missed", 1) == 0]
                named = [l for l in lines if "newton on bounded panels vs the fastest Boost that meets 1e-12, `toms748`" in l and f"set-up + {q} queries per curve, {s} |" in l]
                if meets and len(named) != 1:
                    failures.append(f"toms748 meets 1e-12 at {q} queries per curve on {s} (gauss_kronrod {meets}) but the table names no fastest")
        # The set-up-included rows are all in the table: one that misses must be marked there.
        missed = sum(1 for n in inversion if "queries_per_curve" in n and rows.get(n, {}).get("tolerance_missed", 0) > 0)
        marked = text.count("answers miss the tolerance")
        if missed and not marked:
            failures.append(f"{missed} set-up-included rows miss their tolerance but the table marks none")

    for f in failures:
        print("FAIL:", f)
    print(f"{len(rows)} rows read, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: tests/benchmark_rows_test.py SMOKE.json")
    sys.exit(main(sys.argv[1]))
