"""The Python module against the command-line program and the reference.

Run by ctest (python_test) with PYTHONPATH at the build tree's package, ARCBENCH_CLI the
arcbench program and ARCBENCH_SOURCE the source tree.
"""
import csv
import io
import json
import os
import subprocess
import threading
from decimal import Decimal

import numpy as np
import pytest

import arcbench

CLI = os.environ.get("ARCBENCH_CLI", "arcbench")
SOURCE = os.environ.get("ARCBENCH_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE, "experiments", "curves", "examples.json")
KINETIC = os.path.join(SOURCE, "experiments", "curves", "ease_path.kinetic.json")


def cli(*args):
    out = subprocess.run([CLI, *args], check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def cli_error(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert p.returncode == 2, p
    return p.stderr


def random_points(n, d, seed=1, dtype=np.float64):
    return np.random.default_rng(seed).uniform(-1, 1, (n, 4, d)).astype(dtype)


def test_version_matches_the_program():
    out = subprocess.run([CLI, "--version"], check=True, capture_output=True, text=True).stdout
    assert out.startswith(f"arcbench {arcbench.__version__} ")


def test_shapes_and_dtypes():
    for d in (2, 3):
        for dtype, precision in ((np.float32, "float"), (np.float64, "double")):
            c = arcbench.bezier(random_points(5, d, dtype=dtype))
            assert len(c) == 5 and c.dimension == d and c.dtype == np.dtype(dtype).name
            r = arcbench.length(c, tol=1e-3 if precision == "float" else 1e-12)  # float32 rounding bounds near 1e-5
            assert r.length.shape == (5,) and r.length.dtype == dtype, precision
            assert r.error_estimate.dtype == dtype and r.evaluations.dtype == np.uint64
            assert list(r.status) == ["converged"] * 5
            e = arcbench.evaluate(c, np.linspace(0, 1, 7), derivative=1)
            assert e.shape == (5, 7, d) and e.dtype == dtype
            inv = arcbench.invert(c, [0.1, 0.2, 0.3])
            assert inv.U.shape == (5, 3) and inv.U.dtype == dtype and inv.status.shape == (5, 3)
    # Splines: three segments each, cumulative lengths as one (n, 4) array.
    keys = np.random.default_rng(2).uniform(-1, 1, (4, 4, 3))
    k = arcbench.kochanek_bartels(keys, tension=0.3, continuity=[0, 0.1, -0.1, 0], bias=-0.2)
    assert k.segments == [3] * 4
    cum = arcbench.cumulative_lengths(k)
    assert cum.shape == (4, 4) and np.all(np.diff(cum, axis=1) > 0)
    np.testing.assert_array_equal(cum[:, -1], arcbench.length(k).length)
    assert arcbench.catmull_rom(keys[0], closed=True).segments == [4]


def test_results_equal_the_programs():
    c = arcbench.read_curves(EXAMPLES)
    for method, extra in (("gauss", ["--tol", "1e-12"]), ("simpson", ["--n", "16"]), ("gauss-legendre-bounded", ["--tol", "1e-9"])):
        rows = cli("length", "--curves", EXAMPLES, "--method", method, *extra)
        r = arcbench.length(c, method=method, tol=1e-12 if method == "gauss" else 1e-9, n=16)
        assert [row["curve"] for row in rows] == c.names
        np.testing.assert_array_equal(r.length, [float(row["length"]) for row in rows])
        assert list(r.evaluations) == [int(row["evaluations"]) for row in rows]
        assert list(r.status) == [row["status"] for row in rows]
    rows = cli("length", "--curves", EXAMPLES, "--method", "gauss", "--precision", "float")
    r = arcbench.length(c, precision="float")
    np.testing.assert_array_equal(r.length, np.array([float(row["length"]) for row in rows], dtype=np.float32))
    # The reference: the same 40 digits.
    rows = cli("length", "--curves", EXAMPLES, "--method", "reference")
    ref = arcbench.reference_length(c)
    for row, d in zip(rows, ref.decimals):
        assert abs(Decimal(row["length"]) - d) <= Decimal("1e-38") * d
    # Evaluation and inversion of one curve.
    u = [0, 0.25, 0.5, 1]
    rows = cli("eval", "--curves", EXAMPLES, "--curve", "quarter_circle", "--u", ",".join(map(str, u)))
    q = c.select([c.names.index("quarter_circle")])
    e = arcbench.evaluate(q, u)[0]
    np.testing.assert_array_equal(e, [[float(row["x"]), float(row["y"])] for row in rows])
    s = [0.1, 0.5, 1.0]
    for method in ("newton", "chebyshev"):
        rows = cli("invert", "--curves", EXAMPLES, "--curve", "cusp", "--method", method, "--s", ",".join(map(str, s)))
        inv = arcbench.invert(c.select([c.names.index("cusp")]), s, method=method)
        np.testing.assert_array_equal(inv.U[0], [float(row["U"]) for row in rows])
        assert list(inv.iterations[0]) == [int(row["iterations"]) for row in rows]


def test_numpy_curves_equal_curve_file_curves(tmp_path):
    points = random_points(6, 3, seed=3)
    f = tmp_path / "curves.json"
    f.write_text(json.dumps({"curves": [{"name": f"c{i}", "bezier": p.tolist()} for i, p in enumerate(points)]}))
    a = arcbench.length(arcbench.bezier(points)).length
    b = arcbench.length(arcbench.read_curves(str(f))).length
    np.testing.assert_array_equal(a, b)
    # Hermite and power forms of the same curves.
    p0, p1, p2, p3 = (points[:, i] for i in range(4))
    h = arcbench.hermite(p0, p3, 3 * (p1 - p0), 3 * (p3 - p2))
    np.testing.assert_allclose(arcbench.length(h).length, a, rtol=1e-14)
    coefficients = np.stack([p0, 3 * (p1 - p0), 3 * (p0 - 2 * p1 + p2), p3 - p0 + 3 * (p1 - p2)], axis=1)
    np.testing.assert_allclose(arcbench.length(arcbench.power(coefficients)).length, a, rtol=1e-14)


def test_lengths_meet_their_tolerance_against_the_reference():
    c = arcbench.bezier(random_points(16, 2, seed=4))
    ref = arcbench.reference_length(c).float64
    for tol in (1e-6, 1e-10, 1e-13):
        r = arcbench.length(c, tol=tol)
        assert np.all(np.abs(r.length - ref) <= tol * ref), tol
        assert np.all(r.error_estimate >= np.abs(r.length - ref))


def test_the_gil_is_released_while_the_engine_runs():
    c = arcbench.bezier(random_points(40000, 3, seed=5))
    done = threading.Event()
    count = 0

    def work():
        arcbench.length(c, method="simpson", n=1024, threads=1)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        count += 1
    t.join()
    # With the GIL held for the whole call, this loop could not run until it returned.
    assert count > 1000, count


def test_bad_input_raises_with_the_programs_messages(tmp_path):
    with pytest.raises(arcbench.InputError, match=r"points\[0, 1, 0\] is NaN"):
        p = random_points(2, 2)
        p[0, 1, 0] = np.nan
        arcbench.bezier(p)
    with pytest.raises(arcbench.InputError, match=r"expected an array of shape \(n, 4, 2\) or \(n, 4, 3\)"):
        arcbench.bezier(np.zeros((3, 3, 2)))
    with pytest.raises(arcbench.InputError, match="expected float32 or float64"):
        arcbench.bezier(np.zeros((3, 4, 2), dtype=complex))
    c = arcbench.bezier(random_points(2, 2))
    with pytest.raises(ValueError) as e:
        arcbench.length(c, method="trapezoid")
    assert str(e.value) in cli_error("length", "--curves", EXAMPLES, "--method", "trapezoid")
    with pytest.raises(ValueError) as e:
        arcbench.length(c, method="simpson", n=7)
    assert "even" in str(e.value)
    with pytest.raises(arcbench.InputError) as e:
        arcbench.kochanek_bartels([[0, 0], [1, 1], [2, 0]], bias=[0, 1])
    assert "field 'kochanek_bartels.bias': expected one value per key (3), found 2" in str(e.value)
    bad = tmp_path / "bad.json"
    bad.write_text('{"curves": [{"name": "a", "bezier": [[0, 0], [1, 1]]}]}')
    with pytest.raises(arcbench.InputError) as e:
        arcbench.read_curves(str(bad))
    assert str(e.value) in cli_error("length", "--curves", str(bad))
    with pytest.raises(arcbench.InputError, match="NaN"):
        arcbench.invert(c, [np.nan])
    with pytest.raises(arcbench.InputError, match="outside the curve"):
        arcbench.invert(c, [100.0], out_of_range="error")
    with pytest.raises(arcbench.InputError, match="has no GPU twin"):
        arcbench.length(c, method="romberg", backend="gpu")
    with pytest.raises(arcbench.InputError, match="outside"):
        arcbench.evaluate(c, [1.5])


def test_animate_equals_the_program():
    c = arcbench.read_curves(EXAMPLES)
    rows = cli("animate", "--curves", EXAMPLES, "--kinetic", KINETIC, "--frames", "9")
    times = [float(r["t"]) for r in rows]
    m = arcbench.animate(c, KINETIC, times)
    np.testing.assert_array_equal(m["s"], [float(r["s"]) for r in rows])
    np.testing.assert_array_equal(m["position"], [[float(r[k]) for k in "xyz"] for r in rows])
    np.testing.assert_array_equal(m["angles"], [[float(r[k]) for k in ("a1", "a2", "a3")] for r in rows])
    with open(KINETIC) as f:
        spec = json.load(f)
    np.testing.assert_array_equal(arcbench.animate(c, spec, times)["U"], m["U"])
    assert m["rotation"].shape == (9, 3, 3) and m["quaternion"].shape == (9, 4)


def test_run_experiment_and_load_results(tmp_path):
    toml = tmp_path / "tiny.toml"
    toml.write_text('name = "tiny"\nrepetitions = 1\n[[curve_set]]\nname = "r"\nkind = "random_bezier"\nseed = 3\ncount = 2\n'
                    '[[operation]]\nkind = "arclength"\nmethods = ["gauss", "gauss-legendre-bounded"]\ntol = [1e-9]\n')
    out = tmp_path / "out"
    arcbench.run_experiment(str(toml), str(out), report=False)
    records = arcbench.load_results(out, dataframe=False)
    assert len(records) == 2 and {r["method"] for r in records} == {"gauss", "gauss-legendre-bounded"}
    assert all(r["error"]["relative"]["max"] <= 1e-9 for r in records)
    try:
        import pandas  # noqa: F401
    except ImportError:
        assert isinstance(arcbench.load_results(out), list)
    else:
        df = arcbench.load_results(out)
        assert len(df) == 2 and "error.relative.max" in df.columns
    with pytest.raises(arcbench.InputError, match="results already exist"):
        arcbench.run_experiment(str(toml), str(out), report=False)
    # A torn last line (an interrupted run) is dropped; a malformed line before it is an error.
    text = (out / "results.jsonl").read_text()
    (out / "results.jsonl").write_text(text + text[: len(text) // 3])
    assert len(arcbench.load_results(out, dataframe=False)) == 2
    (out / "results.jsonl").write_text("{not json\n" + text)
    with pytest.raises(arcbench.InputError, match=r"results.jsonl:1: not a JSON record"):
        arcbench.load_results(out, dataframe=False)


def test_the_docs_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(SOURCE, "docs", "examples", "python_example.py")
    p = subprocess.run(["python3" if not os.path.exists("/usr/bin/python3") else "/usr/bin/python3", script, str(tmp_path)],
                       capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "errors.png").stat().st_size > 0
    assert "gauss" in p.stdout and "simpson" in p.stdout


def test_docs_show_the_example_as_it_runs():
    with open(os.path.join(SOURCE, "docs", "python.md")) as f:
        doc = f.read()
    with open(os.path.join(SOURCE, "docs", "examples", "python_example.py")) as f:
        code = f.read()
    assert "```python\n" + code + "```" in doc


def test_cmake_install_puts_an_importable_package(tmp_path):
    build = os.environ.get("ARCBENCH_BUILD_DIR")
    if not build:
        pytest.skip("ARCBENCH_BUILD_DIR is not set")
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path)], check=True, capture_output=True)
    sites = list((tmp_path / "lib").glob("python3*/dist-packages"))
    assert len(sites) == 1, sites
    site = sites[0]
    p = subprocess.run(["/usr/bin/python3", "-c", "import arcbench, sys; print(arcbench.__file__, arcbench.__version__)"],
                       capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(site)}, cwd=str(tmp_path))
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith(str(site)) and p.stdout.split()[1] == arcbench.__version__


def test_the_gpu_backend_meets_the_same_tolerances():
    if subprocess.run([CLI, "devices"], capture_output=True).returncode != 0:
        pytest.skip("no Vulkan device")
    points = random_points(32, 3, seed=8)
    c = arcbench.bezier(points)
    ref = arcbench.reference_length(c).float64
    g = arcbench.length(c, tol=1e-10, backend="gpu")
    assert list(g.status) == ["converged"] * 32
    # Within the tolerance of the reference, whether or not the device rounds sqrt and division
    # correctly (on lavapipe it does, and the bits equal the CPU's).
    assert np.all(np.abs(g.length - ref) <= 1e-10 * ref)
    u = np.linspace(0, 1, 9)
    np.testing.assert_allclose(arcbench.evaluate(c, u, backend="gpu"), arcbench.evaluate(c, u), rtol=0, atol=1e-13)
    s = np.outer(ref, [0.25, 0.5, 0.75])
    inv = arcbench.invert(c, s, tol=1e-10, backend="gpu")
    assert np.all(inv.status == "ok")
    # The true distance of each U: the reference length of the Bezier cut at U (de Casteljau).
    left = []
    for i in range(len(c)):
        for t in inv.U[i]:
            p0, p1, p2, p3 = points[i]
            a, b, d = p0 + t * (p1 - p0), p1 + t * (p2 - p1), p2 + t * (p3 - p2)
            e, f = a + t * (b - a), b + t * (d - b)
            left.append([p0, a, e, e + t * (f - e)])
    true = arcbench.reference_length(arcbench.bezier(np.array(left))).float64.reshape(s.shape)
    # 1e-10 L, and the rounding of the cut control points (a few ulps of the unit-size points).
    assert np.all(np.abs(true - s) <= 1e-10 * ref[:, None] + 1e-14), np.max(np.abs(true - s) / ref[:, None])
