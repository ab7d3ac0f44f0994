"""arcbench: arclength of parametric cubic curves, measured against 50-digit references.

numpy arrays in, numpy arrays out; every batch runs in C++ through the engine the command-line
program uses (the CPU batch engine, or Vulkan with backend="gpu"), with the GIL released.

Curves:      bezier, hermite, power (from arrays), catmull_rom, cardinal, kochanek_bartels
             (splines from keys), read_curves (a curve file)
Operations:  evaluate, length, cumulative_lengths, invert, reference_length, animate
Experiments: run_experiment, load_results
Errors:      InputError (a ValueError) with the messages the CLI prints, ValueError for an
             invalid option, GpuError for a failure of the Vulkan device.
See docs/python.md.
"""
import json
import os
from decimal import Decimal

import numpy as np

from . import _arcbench
from ._arcbench import Curves, GpuError, InputError, __version__, read_curves

__all__ = [
    "Curves", "InputError", "GpuError", "__version__",
    "bezier", "hermite", "power", "catmull_rom", "cardinal", "kochanek_bartels", "read_curves",
    "evaluate", "length", "cumulative_lengths", "invert", "reference_length", "animate",
    "LengthResult", "InversionResult", "ReferenceLengths", "run_experiment", "load_results",
]


def _array(x, what):
    a = np.asarray(x)
    if a.dtype not in (np.float32, np.float64):
        if a.dtype.kind in "iu":
            a = a.astype(np.float64)
        else:
            raise InputError(f"{what}: expected float32 or float64 values, got {a.dtype}")
    return a


def _names(names, n):
    return [] if names is None else [str(x) for x in names]


def bezier(points, names=None):
    """Cubic Beziers from control points of shape (n, 4, 2) or (n, 4, 3)."""
    a = _array(points, "points")
    return _arcbench.bezier(a, _names(names, len(a)))


def power(coefficients, names=None):
    """Cubics c0 + c1 u + c2 u^2 + c3 u^3 from coefficients of shape (n, 4, 2) or (n, 4, 3)."""
    a = _array(coefficients, "coefficients")
    return _arcbench.power(a, _names(names, len(a)))


def hermite(p0, p1, d0, d1, names=None):
    """Hermite cubics from end points p0, p1 and end tangents d0, d1, each of shape (n, d)."""
    parts = [_array(x, w) for x, w in ((p0, "p0"), (p1, "p1"), (d0, "d0"), (d1, "d1"))]
    return _arcbench.hermite(*parts, _names(names, len(parts[0])))


def _per_key(value, name):
    if value is None:
        return None
    v = np.asarray(value, dtype=np.float64)
    return float(v) if v.ndim == 0 else v.tolist()


def _spline(kind, keys, names, dtype, **fields):
    k = _array(keys, "keys")
    batch = k if k.ndim == 3 else k[np.newaxis] if k.ndim == 2 else None
    if batch is None:
        raise InputError(f"keys: expected an array of shape (k, d) or (n, k, d), got {k.shape}")
    entries = []
    for i, keys_i in enumerate(batch):
        spec = {"keys": keys_i.astype(np.float64).tolist()}
        for field, value in fields.items():
            if value is None:
                continue
            if field == "ends" and not isinstance(value, str):
                value = {"start": np.asarray(value[0], dtype=np.float64).tolist(), "end": np.asarray(value[1], dtype=np.float64).tolist()}
            elif field in ("tension", "continuity", "bias"):
                value = _per_key(value, field)
            spec[field] = value
        entries.append({"name": names[i] if names is not None else str(i), kind: spec})
    text = json.dumps({"curves": entries})
    return _arcbench.parse_curves(text, f"<{kind} keys>", str(dtype or k.dtype))


def catmull_rom(keys, ends=None, closed=None, names=None, dtype=None):
    """Catmull-Rom splines through keys of shape (k, d) or (n, k, d); ends: "chord" (default),
    "parabola" or (start tangent, end tangent); closed: a loop."""
    return _spline("catmull_rom", keys, names, dtype, ends=ends, closed=closed)


def cardinal(keys, tension, ends=None, closed=None, names=None, dtype=None):
    """Cardinal splines of the given tension (one number, or one per key)."""
    return _spline("cardinal", keys, names, dtype, tension=tension, ends=ends, closed=closed)


def kochanek_bartels(keys, tension=None, continuity=None, bias=None, ends=None, closed=None, names=None, dtype=None):
    """Kochanek-Bartels splines; tension, continuity and bias one number or one per key."""
    return _spline("kochanek_bartels", keys, names, dtype, tension=tension, continuity=continuity, bias=bias, ends=ends,
                   closed=closed)


def evaluate(curves, u, derivative=0, precision=None, backend="cpu", threads=0, device=""):
    """Derivative `derivative` (0: the position) of every curve at the global parameters u
    (0 <= U <= its number of segments): an array of shape (len(curves), len(u), dimension)."""
    u = np.asarray(u, dtype=np.float64).ravel()
    return _arcbench.evaluate(curves, u, derivative, precision or "", backend, threads, device)


class LengthResult:
    """The lengths of a batch: numpy arrays length, error_estimate, evaluations and status."""

    def __init__(self, d):
        self.length = d["length"]
        self.error_estimate = d["error_estimate"]
        self.evaluations = d["evaluations"]
        self.status = np.array(d["status"], dtype=str)

    def __len__(self):
        return len(self.length)

    def __repr__(self):
        return f"<arcbench.LengthResult: {len(self)} lengths>"


def length(curves, method="gauss", n=None, tol=1e-12, abs_tol=0.0, precision=None, backend="cpu", threads=0, device="",
           max_depth=None):
    """The length of every curve by one method (as `arcbench length`): n intervals, chords,
    points or order for the fixed rules (64; romberg 8), tol the relative tolerance."""
    if n is None:
        n = 8 if method == "romberg" else 64
    kwargs = {} if max_depth is None else {"max_depth": max_depth}
    return LengthResult(_arcbench.length(curves, method, n, tol, abs_tol, precision or "", backend, threads, device, **kwargs))


def cumulative_lengths(curves, method="gauss", n=None, tol=1e-12, abs_tol=0.0, precision=None, backend="cpu", threads=0, device=""):
    """Per curve, the distance at every key, from 0 to the length: an array of shape
    (len(curves), segments + 1) when every curve has as many segments, else a list of arrays."""
    if n is None:
        n = 8 if method == "romberg" else 64
    out = _arcbench.cumulative_lengths(curves, method, n, tol, abs_tol, precision or "", backend, threads, device)
    return np.stack(out) if len({len(a) for a in out}) == 1 else out


class InversionResult:
    """U at the distances s: arrays U, s (after clamping), residual, iterations, evaluations and
    status ("ok", "clamped" or "tolerance_not_met"), each of shape (len(curves), m)."""

    def __init__(self, d):
        for k in ("U", "s", "residual", "iterations", "evaluations"):
            setattr(self, k, d[k])
        self.status = np.array(d["status"], dtype=str).reshape(self.U.shape)

    def __repr__(self):
        return f"<arcbench.InversionResult: {self.U.shape[0]} curves x {self.U.shape[1]} distances>"


def invert(curves, s, method="newton", tol=1e-12, abs_tol=0.0, quadrature="gauss", out_of_range="clamp", precision=None,
           backend="cpu", threads=0, device=""):
    """The global parameter U with s(U) = s (as `arcbench invert`): s of shape (m,) for the same
    distances on every curve, or (len(curves), m)."""
    a = np.asarray(s, dtype=np.float64)
    if a.ndim == 1:
        a = np.broadcast_to(a, (len(curves), a.size))
    a = np.ascontiguousarray(a)
    return InversionResult(_arcbench.invert(curves, a, method, tol, abs_tol, quadrature, out_of_range, precision or "", backend,
                                            threads, device))


class ReferenceLengths:
    """The 50-digit reference lengths: `strings` (45 significant digits), `decimals`
    (decimal.Decimal, from those strings) and `float64` (the nearest double)."""

    def __init__(self, strings):
        self.strings = list(strings)
        self.decimals = [Decimal(x) for x in self.strings]
        self.float64 = np.array([float(x) for x in self.strings], dtype=np.float64)

    def __len__(self):
        return len(self.strings)


def reference_length(curves):
    """The 50-digit reference length of every curve (two independent rules that agree to 40
    digits, as `arcbench length --method reference`)."""
    return ReferenceLengths(_arcbench.reference_length(curves))


def animate(curves, kinetic, times, inversion="newton", tol=1e-12):
    """The motion of a kinetic specification along the curve it names (`kinetic`: a dict in the
    kinetic-file format, or a path to one) at the given times: a dict of arrays t, s, U,
    position, velocity, acceleration, speed and, with orientation keys, rotation (m, 3, 3),
    quaternion (m, 4) and angles (m, 3, degrees)."""
    if isinstance(kinetic, (str, os.PathLike)):
        source = os.fspath(kinetic)
        try:
            with open(source, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise InputError(f"{source}: cannot open the kinetic file ({e.strerror})") from None
    else:
        source, text = "<kinetic dict>", json.dumps(kinetic)
    t = np.asarray(times, dtype=np.float64).ravel().tolist()
    return _arcbench.animate(curves, text, source, t, inversion, tol)


def run_experiment(toml_path, out_dir, resume=False, rerun_stale=False, threads=0, report=True):
    """Run an experiment file as `arcbench run` does (results.jsonl, run.json, the report)."""
    _arcbench.run_experiment(os.fspath(toml_path), os.fspath(out_dir), resume, rerun_stale, threads, report)


def load_results(out_dir, dataframe=None):
    """The records of out_dir/results.jsonl: a pandas DataFrame (nested fields flattened, e.g.
    "error.relative.max") when pandas is installed, else a list of dicts; dataframe=False
    always gives the list."""
    path = os.path.join(os.fspath(out_dir), "results.jsonl")
    try:
        with open(path, encoding="utf-8") as f:
            lines = [(n, line) for n, line in enumerate(f, 1) if line.strip()]
    except OSError as e:
        raise InputError(f"{path}: no results ({e.strerror})") from None
    records = []
    for k, (n, line) in enumerate(lines):
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError as e:
            if k + 1 == len(lines):
                break  # the torn last line of an interrupted run, as `arcbench run --resume` drops it
            raise InputError(f"{path}:{n}: not a JSON record ({e.msg})") from None
    if dataframe is False:
        return records
    try:
        import pandas
    except ImportError:
        if dataframe:
            raise
        return records
    return pandas.json_normalize(records)
