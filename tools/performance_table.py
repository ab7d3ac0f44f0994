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
        e = med.get(name, {}).get("max_rel_error")
        return "-" if e is None else f"{e:.3g}"

    rows = []

    def row(label, a, b=None, kind="x", note=""):
        ra, rb = rate(a), rate(b) if b else None
        if ra is None or (b and rb is None):
            return
        ratio = f"{ra / rb:.2f}{kind}" if b else ""
        ea, eb = err(a), err(b) if b else "-"
        rows.append((label, si(ra) + (f" vs {si(rb)}" if b else ""), ratio + note, ea + (f" vs {eb}" if eb not in ("-", ea) else "")))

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
    boost = "baseline/boost_gauss_kronrod15/tol:1e-12/set:"
    for pair, stem in (("(30, 61)", "arclength/method:gauss/tol:1e-12"), ("(15, 31)", "arclength/method:gauss/rule:31/tol:1e-12"),
                       ("(7, 15)", "arclength/method:gauss/rule:15/tol:1e-12")):
        for s in ("random", "hard"):
            if pair == "(7, 15)" and s == "hard":
                continue
            row(f"gauss 1e-12 {pair} vs Boost `gauss_kronrod<double, 15>` 1e-12, {s}, 1 thread",
                f"{stem}/set:{s}/threads:1{rt}", boost + s)
    for s in ("random", "hard"):
        row(f"newton vs bisection, 1e-12, {s}, 1 thread", f"invert/method:newton/tol:1e-12/set:{s}/threads:1{rt}",
            f"invert/method:bisection/tol:1e-12/set:{s}/threads:1{rt}")
        row(f"newton vs Boost `toms748` on Boost-integrated s(u), {s}", f"invert/method:newton/tol:1e-12/set:{s}/threads:1{rt}",
            f"baseline/boost_toms748/tol:1e-12/set:{s}")
    gpu = ["gpu/evaluate/precision:double/time:kernel/manual_time", "gpu/stream_write/precision:double/time:kernel/manual_time"]
    device = next((med[g].get("label") for g in gpu if g in med), None)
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
