#!/usr/bin/env python3
"""tools/performance_table.py BENCH.json: the README's "Performance" table from one run of
arcbench_benchmarks with --benchmark_repetitions (and --benchmark_out_format=json).

Every number is the median over the repetitions of that one run (Google Benchmark's `median`
aggregate), every ratio is between two such medians, so that one noisy repetition moves
nothing.  Rows missing from the JSON (a run with a filter, or without a Vulkan device) are
left out.
"""
import json
import sys


def si(x):
    for scale, unit in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if x >= scale:
            return f"{x / scale:.3g} {unit}"
    return f"{x:.3g}"


def main(path):
    with open(path) as f:
        data = json.load(f)
    med = {}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                med[b["run_name"]] = b
        else:  # a run without repetitions: its one measurement
            med.setdefault(b.get("run_name", b["name"]), b)

    def rate(name):
        return med[name]["items_per_second"] if name in med else None

    def err(name):
        b = med.get(name, {})
        e = b.get("max_rel_error")
        if e is None:
            return "-"
        # An inversion row whose answers miss their tolerance (true distance error against the
        # 50-digit reference) is marked, with how many.
        missed = b.get("tolerance_missed", 0)
        return f"{e:.3g}" + (f" (**{missed:.0f} answers miss the tolerance**)" if missed else "")

    rows = []

    def row(label, a, b=None, kind="x", note=""):
        ra, rb = rate(a), rate(b) if b else None
        if ra is None or (b and rb is None):
            return
        ratio = f"{ra / rb:.2f}{kind}" if b else ""
        ea, eb = err(a), err(b) if b else "-"
        rows.append((label, si(ra) + (f" vs {si(rb)}" if b else ""), ratio + note, ea + (f" vs {eb}" if eb not in ("-", ea) else "")))

    def fastest(met):
        # Of the (label, row) pairs whose true error meets the tolerance, the fastest, or None.
        return max(met, key=lambda m: rate(m[1]), default=None)

    rt = "/real_time"
    for p in ("double", "float"):
        for t in (1, 2):
            row(f"evaluate, {p}, {t} thread{'s' if t > 1 else ''}, vs the streaming write",
                f"evaluate/precision:{p}/threads:{t}{rt}", f"stream_write/precision:{p}/threads:{t}{rt}", " of the roofline")
    row("evaluate, double, 2^14 points (512 KiB out), vs the streaming write of the same",
        f"evaluate/precision:double/points:16384/threads:1{rt}", f"stream_write/precision:double/points:16384/threads:1{rt}", " of the roofline")
    scaling = [
        ("gauss 1e-12 (30, 61), random", "arclength/method:gauss/tol:1e-12/set:random"),
        ("gauss 1e-12 (30, 61), hard", "arclength/method:gauss/tol:1e-12/set:hard"),
        ("gauss-legendre-bounded 1e-12, random", "arclength/method:gauss-legendre-bounded/tol:1e-12/set:random"),
        ("simpson n=64, random", "arclength/method:simpson/n:64/set:random"),
        ("simpson n=16, random", "arclength/method:simpson/n:16/set:random"),
        ("cumulative table, gauss 1e-12, 16 steps, random", "cumulative/method:gauss/steps:16/tol:1e-12/set:random"),
        ("newton 1e-12, random", "invert/method:newton/tol:1e-12/set:random"),
        ("newton 1e-12, hard", "invert/method:newton/tol:1e-12/set:hard"),
        ("bisection 1e-12, random", "invert/method:bisection/tol:1e-12/set:random"),
    ]
    for label, stem in scaling:
        row(f"{label}, 2 threads vs 1", f"{stem}/threads:2{rt}", f"{stem}/threads:1{rt}")
    # Every arclength, cumulative and inversion row with both thread counts: the least and the
    # greatest ratio, so that no row is chosen to flatter.
    ratios = []
    for name in med:
        if name.endswith(f"/threads:1{rt}") and name.split("/")[0] in ("arclength", "cumulative", "invert"):
            two = name.replace(f"/threads:1{rt}", f"/threads:2{rt}")
            if two in med:
                ratios.append((rate(two) / rate(name), name.replace(f"/threads:1{rt}", "")))
    if ratios:
        lo, hi = min(ratios), max(ratios)
        rows.append((f"all {len(ratios)} arclength, cumulative and inversion rows, 2 threads vs 1", "",
                     f"{lo[0]:.2f}x to {hi[0]:.2f}x (least: {lo[1]})", ""))
    # Against Boost: for each set, the fastest Boost configuration whose true error (against the
    # 50-digit reference) meets the accuracy asked of both, 1e-12 relative, named in the row;
    # every Boost configuration is listed too, with its error, evaluations and the number of
    # curves whose own estimate stayed above the tolerance (unconverged).
    boost_configs = (("gauss_kronrod<double, 15>", "boost_gauss_kronrod15"), ("gauss_kronrod<double, 31>", "boost_gauss_kronrod31"),
                     ("gauss_kronrod<double, 61>", "boost_gauss_kronrod61"), ("tanh_sinh<double>", "boost_tanh_sinh"))
    for s in ("random", "random2d", "hard"):
        met = []
        for label, key in boost_configs:
            name = f"baseline/{key}/tol:1e-12/set:{s}"
            if name not in med:
                continue
            b = med[name]
            ok = b.get("max_rel_error", 1) <= 1e-12
            evals = b.get("evaluations_per_item")
            unconverged = b.get("unconverged", 0) / 5 if b.get("aggregate_name") == "median" else b.get("unconverged", 0)
            depth = "" if "tanh_sinh" in key else " (depth 30)"
            rows.append((f"Boost `{label}` 1e-12, {s}, 1 thread{depth}", si(rate(name)), "meets 1e-12" if ok else "**misses 1e-12**",
                         err(name) + (f", {evals:.0f} evaluations" if evals else "") + f", {b.get('unconverged', 0):.0f} unconverged"))
            if ok:
                met.append((label, name))
        best = fastest(met)
        if best is None:
            continue
        for pair, stem in (("(30, 61)", "arclength/method:gauss/tol:1e-12"), ("(15, 31)", "arclength/method:gauss/rule:31/tol:1e-12"),
                           ("(7, 15)", "arclength/method:gauss/rule:15/tol:1e-12")):
            a = f"{stem}/set:{s}/threads:1{rt}"
            if s == "random2d" and pair == "(30, 61)":
                a = f"arclength/method:gauss/rule:61/tol:1e-12/set:{s}/threads:1{rt}"
            row(f"gauss 1e-12 {pair} vs the fastest Boost that meets 1e-12, `{best[0]}`, {s}, 1 thread", a, best[1])
        gl = f"arclength/method:gauss-legendre-bounded/tol:1e-12/set:{s}/threads:1{rt}"
        row(f"gauss-legendre-bounded 1e-12 vs the fastest Boost that meets 1e-12, `{best[0]}`, {s}, 1 thread", gl, best[1])
        gk = f"arclength/method:gauss/tol:1e-12/set:{s}/threads:1{rt}"
        if s == "random2d":
            gk = f"arclength/method:gauss/rule:61/tol:1e-12/set:{s}/threads:1{rt}"
        row(f"gauss-legendre-bounded 1e-12 vs adaptive Gauss (30, 61), {s}, 1 thread", gl, gk)
    for s in ("random", "hard"):
        row(f"newton vs bisection, 1e-12, queries alone, {s}, 1 thread", f"invert/method:newton/tol:1e-12/set:{s}/threads:1{rt}",
            f"invert/method:bisection/tol:1e-12/set:{s}/threads:1{rt}")
        row(f"chebyshev vs newton, 1e-12, queries alone, {s}, 1 thread", f"invert/method:chebyshev/tol:1e-12/set:{s}/threads:1{rt}",
            f"invert/method:newton/tol:1e-12/set:{s}/threads:1{rt}")
        name = f"invert_setup/method:chebyshev/tol:1e-12/set:{s}"
        if name in med:
            b = med[name]
            rows.append((f"chebyshev 1e-12 set-up alone, {s} (curves/s)", si(rate(name)), f"{1e6 / rate(name):.3g} us per curve",
                         f"{b.get('table_entries_per_curve', 0):.1f} panels, {b.get('evaluations_per_item', 0):.0f} evaluations per curve"))
        name = f"invert_setup/method:newton/tol:1e-12/set:{s}"
        if name in med:
            rows.append((f"newton 1e-12 set-up alone, {s} (curves/s)", si(rate(name)), "",
                         f"{med[name].get('evaluations_per_item', 0):.0f} evaluations per curve"))
        name = f"invert_setup/method:newton/quadrature:gauss-legendre-bounded/tol:1e-12/set:{s}"
        if name in med:
            rows.append((f"newton on bounded panels 1e-12 set-up alone, {s} (curves/s)", si(rate(name)), f"{1e6 / rate(name):.3g} us per curve",
                         f"{med[name].get('table_entries_per_curve', 0):.1f} panels, {med[name].get('evaluations_per_item', 0):.0f} evaluations per curve"))
        name = f"invert_setup/method:table/tol:1e-08/set:{s}"
        if name in med:
            b = med[name]
            rows.append((f"table 1e-8 build alone, {s} (curves/s)", si(rate(name)), f"{1e6 / rate(name):.3g} us per curve",
                         f"{b.get('table_entries_per_curve', 0):.0f} entries, {b.get('evaluations_per_item', 0):.0f} evaluations per curve"))
        for q in (1, 16, 256):
            tail = f"/tol:1e-12/queries_per_curve:{q}/set:{s}"
            row(f"newton vs bisection, 1e-12, set-up + {q} queries per curve, {s}", f"invert_with_setup/method:newton{tail}",
                f"invert_with_setup/method:bisection{tail}")
            # Boost's toms748 on each gauss_kronrod pair, and the fastest of them whose answers
            # all meet the tolerance (true distance error against the reference), named in the row.
            met = []
            for p in (15, 31, 61):
                name = f"baseline/boost_toms748_gk{p}{tail}"
                if name not in med:
                    continue
                ok = med[name].get("tolerance_missed", 1) == 0
                rows.append((f"Boost `toms748` on `gauss_kronrod<double, {p}>` s(u), set-up + {q} queries per curve, {s}", si(rate(name)),
                             "meets 1e-12" if ok else "**misses 1e-12**", err(name)))
                if ok:
                    met.append((f"`toms748` on `gauss_kronrod<double, {p}>`", name))
            toms = fastest(met)
            if toms:
                row(f"newton vs the fastest Boost that meets 1e-12, {toms[0]}, set-up + {q} queries per curve, {s}",
                    f"invert_with_setup/method:newton{tail}", toms[1])
            panels = f"invert_with_setup/method:newton/quadrature:gauss-legendre-bounded{tail}"
            # (and against gauss_kronrod<double, 61>, the pair the inversion target names)
            row(f"newton on bounded panels vs Boost `toms748` on `gauss_kronrod<double, 61>` s(u), set-up + {q} queries per curve, {s}",
                panels, f"baseline/boost_toms748_gk61{tail}")
            if toms:
                row(f"newton on bounded panels vs the fastest Boost that meets 1e-12, {toms[0]}, set-up + {q} queries per curve, {s}",
                    panels, toms[1])
            row(f"newton on bounded panels vs newton, 1e-12, set-up + {q} queries per curve, {s}", panels, f"invert_with_setup/method:newton{tail}")
            row(f"newton on bounded panels vs bisection, 1e-12, set-up + {q} queries per curve, {s}", panels,
                f"invert_with_setup/method:bisection{tail}")
            row(f"chebyshev vs newton, 1e-12, set-up + {q} queries per curve, {s}", f"invert_with_setup/method:chebyshev{tail}",
                f"invert_with_setup/method:newton{tail}")
            if toms:
                row(f"chebyshev vs the fastest Boost that meets 1e-12, {toms[0]}, set-up + {q} queries per curve, {s}",
                    f"invert_with_setup/method:chebyshev{tail}", toms[1])
    gpu = ["gpu/evaluate/precision:double/time:kernel/manual_time", "gpu/stream_write/precision:double/time:kernel/manual_time"]
    device = next((med[g].get("label") for g in gpu if g in med), None) or \
        next((v.get("label") for k, v in sorted(med.items()) if k.startswith("gpu/") and v.get("label")), None)
    for p in ("double", "float"):
        row(f"GPU evaluate, {p}, vs the CPU engine on 2 threads", f"gpu/evaluate/precision:{p}/time:kernel/manual_time",
            f"evaluate/precision:{p}/threads:2{rt}")
        row(f"GPU streaming write (no evaluation), {p}, vs the CPU engine's evaluation on 2 threads",
            f"gpu/stream_write/precision:{p}/time:kernel/manual_time", f"evaluate/precision:{p}/threads:2{rt}")
        row(f"GPU evaluate, {p}, vs the GPU streaming write", f"gpu/evaluate/precision:{p}/time:kernel/manual_time",
            f"gpu/stream_write/precision:{p}/time:kernel/manual_time", " of its roofline")
    for label, g, c in (("simpson n=64, random", "gpu/arclength/method:simpson/n:64/set:random", "arclength/method:simpson/n:64/set:random"),
                        ("simpson n=64, hard", "gpu/arclength/method:simpson/n:64/set:hard", "arclength/method:simpson/n:64/set:hard"),
                        ("gauss 1e-12, random", "gpu/arclength/method:gauss/tol:1e-12/set:random", "arclength/method:gauss/tol:1e-12/set:random"),
                        ("gauss-legendre-bounded 1e-12, random (kernel: the panels alone; the CPU's plan is in end to end)",
                         "gpu/arclength/method:gauss-legendre-bounded/tol:1e-12/set:random",
                         "arclength/method:gauss-legendre-bounded/tol:1e-12/set:random"),
                        ("newton 1e-12, random", "gpu/invert/method:newton/tol:1e-12/set:random", "invert/method:newton/tol:1e-12/set:random")):
        row(f"GPU {label}, vs the CPU engine on 2 threads", f"{g}/time:kernel/manual_time", f"{c}/threads:2{rt}")
        row(f"GPU {label}, end to end, vs the CPU engine on 2 threads", f"{g}/time:end_to_end/manual_time", f"{c}/threads:2{rt}")

    ctx = data.get("context", {})
    print(f"<!-- {ctx.get('date', '')}, {ctx.get('num_cpus', '?')} CPUs, GPU rows on: {device or 'no device'} -->")
    print("| benchmark | items/s (median) | ratio of medians | max relative error |")
    print("|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: tools/performance_table.py BENCH.json")
    main(sys.argv[1])
