#!/usr/bin/env python3
"""An external arclength program, for `arcbench score` (docs/experiments.md, "Scoring another
program's results"): it writes its own curves, measures them with the n-point Gauss-Legendre
rule on the whole segment (n = 5 by default), inverts distances by bisection on that length, and
writes what it computed as CSV.

    python3 external_program.py OUT_DIR [--n N]

writes OUT_DIR/curves.json (random cubic Beziers in [-1, 1]^2), OUT_DIR/lengths.csv
(curve,length,ns_per_curve,evaluations) and OUT_DIR/inverses.csv (curve,s,U, at 1/4, 1/2 and 3/4 of each
length). Python's standard library only."""
import argparse
import json
import math
import os
import random
import time


def legendre_rule(n):
    """Nodes and weights of the n-point Gauss-Legendre rule on [-1, 1], by Newton's method on
    P_n from the Chebyshev-like first guesses cos(pi (i + 3/4) / (n + 1/2))."""
    nodes, weights = [], []
    for i in range(n):
        x = math.cos(math.pi * (i + 0.75) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1)
            step = p1 / dp
            x -= step
            if abs(step) < 1e-16:
                break
        nodes.append(x)
        weights.append(2 / ((1 - x * x) * dp * dp))
    return nodes, weights


def speed(p, u):
    """|Q'(u)| of the cubic Bezier with control points p."""
    v = 1 - u
    return math.hypot(*(3 * (v * v * (p[1][d] - p[0][d]) + 2 * u * v * (p[2][d] - p[1][d]) + u * u * (p[3][d] - p[2][d]))
                        for d in range(2)))


def length(p, rule, a=0.0, b=1.0):
    nodes, weights = rule
    h = (b - a) / 2
    return h * sum(w * speed(p, a + h * (x + 1)) for x, w in zip(nodes, weights))


def invert(p, rule, s):
    """u with length(0, u) = s, by bisection to a bracket of 1e-12."""
    lo, hi = 0.0, 1.0
    while hi - lo > 1e-12:
        mid = (lo + hi) / 2
        if length(p, rule, 0.0, mid) < s:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--n", type=int, default=5)
    ap.add_argument("--count", type=int, default=8)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rng = random.Random(1)
    curves = {f"c{i}": [[rng.uniform(-1, 1), rng.uniform(-1, 1)] for _ in range(4)] for i in range(args.count)}
    with open(os.path.join(args.out, "curves.json"), "w") as f:
        json.dump({"curves": [{"name": k, "bezier": p} for k, p in curves.items()]}, f, indent=1)
    rule = legendre_rule(args.n)
    with open(os.path.join(args.out, "lengths.csv"), "w") as lf, open(os.path.join(args.out, "inverses.csv"), "w") as inf:
        lf.write("curve,length,ns_per_curve,evaluations\n")
        inf.write("curve,s,U\n")
        for name, p in curves.items():
            t0 = time.perf_counter_ns()
            L = length(p, rule)
            ns = time.perf_counter_ns() - t0
            lf.write(f"{name},{L!r},{max(ns, 1)},{args.n}\n")
            for fraction in (0.25, 0.5, 0.75):
                inf.write(f"{name},{fraction * L!r},{invert(p, rule, fraction * L)!r}\n")


if __name__ == "__main__":
    main()
