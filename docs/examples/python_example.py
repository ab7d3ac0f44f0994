# Simpson's rule and adaptive Gauss against the 50-digit reference, on 200 random Bezier curves,
# from Python: the error of each setting against the work it costs, plotted with matplotlib.
#   PYTHONPATH=build/release/python python3 docs/examples/python_example.py [OUT_DIR]
import sys
from decimal import Decimal

import matplotlib.pyplot as plt
import numpy as np

import arcbench

out = sys.argv[1] if len(sys.argv) > 1 else "."
rng = np.random.default_rng(7)
curves = arcbench.bezier(rng.uniform(-1, 1, size=(200, 4, 2)))  # (n, 4 control points, 2D)
reference = arcbench.reference_length(curves).decimals            # 45 digits, as Decimal


def max_relative_error(lengths):
    return float(max(abs(Decimal(float(x)) - r) / r for x, r in zip(lengths, reference)))


series = {
    "simpson": [dict(method="simpson", n=n) for n in (4, 8, 16, 32, 64, 128, 256)],
    "gauss": [dict(method="gauss", tol=t) for t in (1e-3, 1e-6, 1e-9, 1e-12)],
}
fig, ax = plt.subplots(figsize=(5, 3.5))
for name, settings in series.items():
    work, error = [], []
    for s in settings:
        r = arcbench.length(curves, **s)
        work.append(r.evaluations.mean())
        error.append(max(max_relative_error(r.length), 1e-17))
        print(f"{name:8} {s}: {work[-1]:7.1f} evaluations per curve, max relative error {error[-1]:.2e}")
    ax.loglog(work, error, marker="o", label=name)
ax.set_xlabel("speed evaluations per curve")
ax.set_ylabel("max relative error")
ax.legend()
fig.tight_layout()
fig.savefig(f"{out}/errors.png", dpi=120)
