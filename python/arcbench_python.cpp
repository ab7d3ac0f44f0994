// arcbench_python.cpp: the compiled part of the Python module arcbench (arcbench._arcbench),
// with pybind11.  numpy arrays in, numpy arrays out; every batch runs through the same engine
// interface as the CLI (engine.hpp), with the GIL released while it runs.  The pure-Python part
// (arcbench/__init__.py) adds the spline constructors, the reference as decimal.Decimal, and
// the results as a pandas DataFrame.
//
// Errors: arcbench.InputError (a ValueError) for bad input, with the messages of the library
// and of the curve-file parser that the CLI prints; ValueError for an invalid option
// (std::invalid_argument); arcbench.GpuError for a Vulkan failure.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "arcbench/bases.hpp"
#include "arcbench/curve_file.hpp"
#include "arcbench/engine.hpp"
#include "arcbench/gpu/vulkan_engine.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/inversion.hpp"
#include "arcbench/kinetic_file.hpp"
#include "arcbench/reference.hpp"
#include "experiment.hpp"
#include "report.hpp"
#include "runner.hpp"

namespace py = pybind11;
using namespace arcbench;

namespace binding {

// A batch of curves: a curve set (names, kinds, dimensions) and the dtype it came in.
struct curves {
    curve_set set;
    std::string dtype = "float64";  // the default precision of operations on them
    int dimension = 3;
};

std::string default_precision(const curves& c, const std::string& precision) {
    if (precision.empty()) return c.dtype == "float32" ? "float" : "double";
    if (precision != "float" && precision != "double") throw input_error("precision: expected float or double, got '" + precision + "'");
    return precision;
}

// The engine of a backend ("cpu" or "gpu"), as the runner opens and keeps it.
engine& engine_for(const std::string& backend, const std::string& device, int threads) {
    return shared_engine(parse_backend(backend), device, threads);
}

// An array of shape (n, 4, d) with d = 2 or 3, float32 or float64, every value finite: the
// four rows of each curve as doubles (float32 values widen exactly).
struct rows4 {
    std::vector<std::array<vec<double, 3>, 4>> rows;
    int dimension;
    std::string dtype;
};

std::string dtype_name(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

void check_dtype(const py::array& a, const std::string& what) {
    const std::string dt = dtype_name(a);
    if (dt != "float32" && dt != "float64") throw input_error(what + ": expected float32 or float64 values, got " + dt);
}

template <class T>
double at(const py::array& a, py::ssize_t i, py::ssize_t j, py::ssize_t k) {
    const auto* base = static_cast<const char*>(a.data());
    return double(*reinterpret_cast<const T*>(base + i * a.strides(0) + j * a.strides(1) + k * a.strides(2)));
}

rows4 read_rows(const py::array& a, const std::string& what) {
    check_dtype(a, what);
    if (a.ndim() != 3 || a.shape(1) != 4 || (a.shape(2) != 2 && a.shape(2) != 3))
        throw input_error(what + ": expected an array of shape (n, 4, 2) or (n, 4, 3), got " + std::string(py::str(py::tuple(py::cast(
                                                                                                    std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
    rows4 r{std::vector<std::array<vec<double, 3>, 4>>(std::size_t(a.shape(0))), int(a.shape(2)), dtype_name(a)};
    const bool f32 = r.dtype == "float32";
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        for (py::ssize_t j = 0; j < 4; ++j)
            for (py::ssize_t k = 0; k < a.shape(2); ++k) {
                const double x = f32 ? at<float>(a, i, j, k) : at<double>(a, i, j, k);
                if (!std::isfinite(x))
                    throw input_error(what + "[" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + "] is " +
                                      (std::isnan(x) ? "NaN" : "infinite"));
                r.rows[std::size_t(i)][std::size_t(j)][int(k)] = x;
            }
    return r;
}

curves make_curves(const std::vector<cubic<double, 3>>& segs, int dimension, const std::string& dtype, const std::string& kind,
                   const std::vector<std::string>& names) {
    if (!names.empty() && names.size() != segs.size())
        throw input_error("names: " + std::to_string(names.size()) + " names for " + std::to_string(segs.size()) + " curves");
    curves c;
    c.dtype = dtype;
    c.dimension = dimension;
    c.set.file = "<numpy>";
    for (std::size_t i = 0; i < segs.size(); ++i)
        c.set.curves.push_back({names.empty() ? std::to_string(i) : names[i], kind, dimension, spline<double, 3>{{segs[i]}}});
    return c;
}

curves bezier(const py::array& points, const std::vector<std::string>& names) {
    const auto r = read_rows(points, "points");
    std::vector<cubic<double, 3>> segs;
    for (const auto& p : r.rows) segs.push_back(to_power(bezier_form<double, 3>{{p[0], p[1], p[2], p[3]}}));
    return make_curves(segs, r.dimension, r.dtype, "bezier", names);
}

curves power(const py::array& coefficients, const std::vector<std::string>& names) {
    const auto r = read_rows(coefficients, "coefficients");
    std::vector<cubic<double, 3>> segs;
    for (const auto& p : r.rows) {
        cubic<double, 3> c;
        for (int k = 0; k < 4; ++k) c.p[k] = p[std::size_t(k)];
        segs.push_back(c);
    }
    return make_curves(segs, r.dimension, r.dtype, "power", names);
}

curves hermite(const py::array& p0, const py::array& p1, const py::array& d0, const py::array& d1, const std::vector<std::string>& names) {
    const py::array* parts[4] = {&p0, &p1, &d0, &d1};
    const char* what[4] = {"p0", "p1", "d0", "d1"};
    for (int k = 0; k < 4; ++k) {
        check_dtype(*parts[k], what[k]);
        if (parts[k]->ndim() != 2 || (parts[k]->shape(1) != 2 && parts[k]->shape(1) != 3))
            throw input_error(std::string(what[k]) + ": expected an array of shape (n, 2) or (n, 3)");
        if (parts[k]->shape(0) != p0.shape(0) || parts[k]->shape(1) != p0.shape(1))
            throw input_error(std::string(what[k]) + ": its shape differs from p0's");
    }
    // Stack as (n, 4, d) and read as rows.
    const py::ssize_t n = p0.shape(0), d = p0.shape(1);
    py::array_t<double> stacked({n, py::ssize_t(4), d});
    auto s = stacked.mutable_unchecked<3>();
    for (int k = 0; k < 4; ++k) {
        const py::array_t<double, py::array::forcecast> a(*parts[k]);
        auto v = a.unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i)
            for (py::ssize_t j = 0; j < d; ++j) s(i, k, j) = v(i, j);
    }
    const auto r = read_rows(stacked, "hermite");
    std::vector<cubic<double, 3>> segs;
    for (const auto& p : r.rows) segs.push_back(to_power(hermite_form<double, 3>{p[0], p[1], p[2], p[3]}));
    return make_curves(segs, int(d), dtype_name(p0), "hermite", names);
}

// A batch of a curve set: its dimension the largest of its curves'.
curves of_set(curve_set set, const std::string& dtype) {
    curves c;
    c.set = std::move(set);
    c.dtype = dtype;
    c.dimension = 2;
    for (const auto& nc : c.set.curves) c.dimension = std::max(c.dimension, nc.dimension);
    return c;
}

curves parse_curves(const std::string& text, const std::string& source, const std::string& dtype) {
    return of_set(parse_curve_text(text, source), dtype);
}

curves read_curves(const std::string& path) { return of_set(load_curve_file(path), "float64"); }

template <class Real>
std::vector<spline<Real, 3>> cast_all(const curves& c) {
    std::vector<spline<Real, 3>> out;
    for (const auto& nc : c.set.curves) out.push_back(nc.curve.template cast<Real>());
    return out;
}

// evaluate: (n, m, dimension) values of derivative `derivative` at the global parameters u.
template <class Real>
py::array evaluate_as(const curves& c, const std::vector<double>& u, int derivative, engine& e) {
    std::vector<curve_record<Real>> records;
    std::vector<std::uint32_t> index;
    std::vector<Real> local;
    for (const auto& nc : c.set.curves) {
        const std::size_t first = records.size(), n = nc.curve.size();
        for (const auto& s : nc.curve.segments) records.push_back(curve_record<Real>::from(s.template cast<Real>()));
        for (double U : u) {
            if (!(U >= 0 && U <= double(n)))
                throw input_error("u: " + std::to_string(U) + " is outside [0, " + std::to_string(n) + "] of curve '" + nc.name + "'");
            const auto at = locate(U, n);
            index.push_back(std::uint32_t(first + at.segment));
            local.push_back(Real(at.u));
        }
    }
    std::vector<point_record<Real>> out(local.size());
    {
        py::gil_scoped_release release;
        e.evaluate(records, index, local, derivative, out);
    }
    const py::ssize_t n = py::ssize_t(c.set.curves.size()), m = py::ssize_t(u.size()), d = c.dimension;
    py::array_t<Real> result({n, m, d});
    auto r = result.template mutable_unchecked<3>();
    for (py::ssize_t i = 0; i < n; ++i)
        for (py::ssize_t j = 0; j < m; ++j) {
            const auto& p = out[std::size_t(i * m + j)];
            const Real v[3] = {p.x, p.y, p.z};
            for (py::ssize_t k = 0; k < d; ++k) r(i, j, k) = v[k];
        }
    return result;
}

py::array evaluate(const curves& c, const std::vector<double>& u, int derivative, const std::string& precision, const std::string& backend,
                   int threads, const std::string& device) {
    if (derivative < 0 || derivative > 3) throw input_error("derivative: expected 0, 1, 2 or 3, got " + std::to_string(derivative));
    engine& e = engine_for(backend, device, threads);
    return default_precision(c, precision) == "float" ? evaluate_as<float>(c, u, derivative, e) : evaluate_as<double>(c, u, derivative, e);
}

template <class Real>
arclength_options<Real> length_options(const std::string& method, int n, double tol, double abs_tol, int max_depth) {
    arclength_options<Real> o;
    o.method = parse_arclength_method(method);
    o.n = n;
    o.tol = {Real(tol), Real(abs_tol)};
    o.max_depth = max_depth;
    if (!(tol >= 0 && std::isfinite(tol))) throw input_error("tol: must be a finite number >= 0");
    if (!(abs_tol >= 0 && std::isfinite(abs_tol))) throw input_error("abs_tol: must be a finite number >= 0");
    check_options(o);
    return o;
}

// length: a dict of numpy arrays (length, error_estimate, evaluations, status).
template <class Real>
py::dict length_as(const curves& c, const arclength_options<Real>& o, engine& e) {
    const auto splines = cast_all<Real>(c);
    std::vector<quadrature_result<Real>> r;
    {
        py::gil_scoped_release release;
        r = spline_lengths<Real>(e, splines, o);
    }
    const py::ssize_t n = py::ssize_t(r.size());
    py::array_t<Real> value(n), estimate(n);
    py::array_t<std::uint64_t> evaluations(n);
    py::list status;
    for (py::ssize_t i = 0; i < n; ++i) {
        value.mutable_at(i) = r[std::size_t(i)].value;
        estimate.mutable_at(i) = r[std::size_t(i)].error_estimate;
        evaluations.mutable_at(i) = r[std::size_t(i)].evaluations;
        status.append(std::string(to_string(r[std::size_t(i)].status)));
    }
    py::dict d;
    d["length"] = value;
    d["error_estimate"] = estimate;
    d["evaluations"] = evaluations;
    d["status"] = status;
    return d;
}

py::dict length(const curves& c, const std::string& method, int n, double tol, double abs_tol, const std::string& precision,
                const std::string& backend, int threads, const std::string& device, int max_depth) {
    if (backend != "cpu" && !has_gpu_twin(parse_arclength_method(method)))
        throw input_error("backend: " + method + " has no GPU twin (it runs on the cpu backend only)");
    engine& e = engine_for(backend, device, threads);
    if (default_precision(c, precision) == "float") return length_as<float>(c, length_options<float>(method, n, tol, abs_tol, max_depth), e);
    return length_as<double>(c, length_options<double>(method, n, tol, abs_tol, max_depth), e);
}

// cumulative_lengths: per curve, s at every key (spline_cumulative_lengths, engine.hpp).
template <class Real>
std::vector<py::array> cumulative_as(const curves& c, const arclength_options<Real>& o, engine& e) {
    const auto splines = cast_all<Real>(c);
    std::vector<std::vector<Real>> sums;
    {
        py::gil_scoped_release release;
        sums = spline_cumulative_lengths<Real>(e, splines, o);
    }
    std::vector<py::array> out;
    for (const auto& s : sums) out.push_back(py::array_t<Real>(py::ssize_t(s.size()), s.data()));
    return out;
}

std::vector<py::array> cumulative_lengths(const curves& c, const std::string& method, int n, double tol, double abs_tol,
                                          const std::string& precision, const std::string& backend, int threads,
                                          const std::string& device) {
    engine& e = engine_for(backend, device, threads);
    if (default_precision(c, precision) == "float")
        return cumulative_as<float>(c, length_options<float>(method, n, tol, abs_tol, default_max_depth), e);
    return cumulative_as<double>(c, length_options<double>(method, n, tol, abs_tol, default_max_depth), e);
}

// invert: s of shape (n, m); a dict of (n, m) arrays U, s, residual, iterations, evaluations and
// a list of n lists of statuses.
template <class Real>
py::dict invert_as(const curves& c, const py::array_t<double>& s, const inversion_options<Real>& o, engine& e) {
    const auto splines = cast_all<Real>(c);
    const py::ssize_t n = s.shape(0), m = s.shape(1);
    std::vector<Real> distances;
    std::vector<std::uint32_t> index;
    auto sv = s.unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i)
        for (py::ssize_t j = 0; j < m; ++j) {
            if (std::isnan(sv(i, j))) throw input_error("s[" + std::to_string(i) + ", " + std::to_string(j) + "] is NaN");
            distances.push_back(Real(sv(i, j)));
            index.push_back(std::uint32_t(i));
        }
    std::vector<arclength_inverse<Real, 3>> inverses;
    std::vector<const arclength_inverse<Real, 3>*> views;
    std::vector<inversion_result<Real>> out(distances.size());
    {
        py::gil_scoped_release release;
        inverses.reserve(splines.size());
        for (const auto& sp : splines) inverses.emplace_back(sp, o);
        for (const auto& inv : inverses) views.push_back(&inv);
        e.invert(std::span<const arclength_inverse<Real, 3>* const>(views), index, distances, o.method, out);
    }
    py::array_t<Real> U({n, m}), sd({n, m}), residual({n, m});
    py::array_t<std::int64_t> iterations({n, m});
    py::array_t<std::uint64_t> evaluations({n, m});
    auto u = U.template mutable_unchecked<2>();
    auto so = sd.template mutable_unchecked<2>();
    auto re = residual.template mutable_unchecked<2>();
    auto it = iterations.mutable_unchecked<2>();
    auto ev = evaluations.mutable_unchecked<2>();
    py::list status;
    for (py::ssize_t i = 0; i < n; ++i) {
        py::list row;
        for (py::ssize_t j = 0; j < m; ++j) {
            const auto& r = out[std::size_t(i * m + j)];
            if (r.invalid_input)
                throw input_error("s[" + std::to_string(i) + ", " + std::to_string(j) + "]: " + std::to_string(double(sv(i, j))) +
                                  " is outside the curve '" + c.set.curves[std::size_t(i)].name + "' (length " +
                                  std::to_string(double(inverses[std::size_t(i)].length())) + ") and out_of_range is 'error'");
            u(i, j) = r.U;
            so(i, j) = r.s;
            re(i, j) = r.residual;
            it(i, j) = r.iterations;
            ev(i, j) = r.evaluations;
            row.append(status_word(r));
        }
        status.append(row);
    }
    py::dict d;
    d["U"] = U;
    d["s"] = sd;
    d["residual"] = residual;
    d["iterations"] = iterations;
    d["evaluations"] = evaluations;
    d["status"] = status;
    return d;
}

py::dict invert(const curves& c, const py::array_t<double, py::array::forcecast>& s, const std::string& method, double tol, double abs_tol,
                const std::string& quadrature, const std::string& out_of_range, const std::string& precision, const std::string& backend,
                int threads, const std::string& device) {
    if (s.ndim() != 2 || s.shape(0) != py::ssize_t(c.set.curves.size()))
        throw input_error("s: expected an array of shape (m,) or (" + std::to_string(c.set.curves.size()) + ", m)");
    const inversion_method im = parse_inversion_method(method);
    if (backend != "cpu" && !has_gpu_twin(im)) throw input_error("backend: " + method + " has no GPU twin (it runs on the cpu backend only)");
    if (quadrature != "gauss" && quadrature != "gauss-legendre-bounded")
        throw input_error("quadrature: expected gauss or gauss-legendre-bounded, got '" + quadrature + "'");
    out_of_range_policy policy;
    try {
        policy = parse_out_of_range(out_of_range);
    } catch (const std::invalid_argument& e) {
        throw input_error(std::string("out_of_range: ") + e.what());
    }
    if (!(tol >= 0 && std::isfinite(tol)) || !(abs_tol >= 0 && std::isfinite(abs_tol)) || (tol == 0 && abs_tol == 0))
        throw input_error("tol: the tolerance must be a finite positive number");
    engine& e = engine_for(backend, device, threads);
    auto fill = [&](auto& o) {
        o.method = im;
        o.quadrature = parse_arclength_method(quadrature);
        o.out_of_range = policy;
    };
    if (default_precision(c, precision) == "float") {
        inversion_options<float> o;
        fill(o);
        o.tol = {float(tol), float(abs_tol)};
        return invert_as<float>(c, s, o, e);
    }
    inversion_options<double> o;
    fill(o);
    o.tol = {tol, abs_tol};
    return invert_as<double>(c, s, o, e);
}

// reference_length: the 50-digit length of every curve, as 45-digit strings.
std::vector<std::string> reference_length(const curves& c) {
    std::vector<std::string> out(c.set.curves.size());
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = to_string(reference_spline_length(c.set.curves[i].curve), 45);
    return out;
}

// animate: the motion of a kinetic specification (JSON text) along the curve it names.
py::dict animate(const curves& c, const std::string& kinetic_text, const std::string& source, const std::vector<double>& times,
                 const std::string& inversion, double tol) {
    const auto spec = parse_kinetic_text(kinetic_text, source, c.set);
    const auto& curve = c.set.find(spec.curve);
    inversion_options<double> opt;
    opt.method = parse_inversion_method(inversion);
    if (!(tol > 0 && std::isfinite(tol))) throw input_error("tol: must be a positive number");
    opt.tol = {tol, 0};
    const py::ssize_t m = py::ssize_t(times.size());
    py::array_t<double> t(m), s(m), U(m), speed(m), position({m, py::ssize_t(3)}), velocity({m, py::ssize_t(3)}),
        acceleration({m, py::ssize_t(3)});
    py::array_t<double> rotation({m, py::ssize_t(3), py::ssize_t(3)}), quaternion({m, py::ssize_t(4)}), angles({m, py::ssize_t(3)});
    {
        py::gil_scoped_release release;
        const arclength_inverse<double, 3> inv(curve.curve, opt);
        std::size_t hint = 0;
        auto P = position.mutable_unchecked<2>(), V = velocity.mutable_unchecked<2>(), A = acceleration.mutable_unchecked<2>();
        auto R = rotation.mutable_unchecked<3>();
        auto Q = quaternion.mutable_unchecked<2>(), G = angles.mutable_unchecked<2>();
        for (py::ssize_t k = 0; k < m; ++k) {
            const auto ms = sample_motion(inv, spec.profile, times[std::size_t(k)], opt.method, &hint);
            t.mutable_at(k) = ms.t;
            s.mutable_at(k) = ms.s;
            U.mutable_at(k) = ms.U;
            speed.mutable_at(k) = ms.speed;
            for (int d = 0; d < 3; ++d) P(k, d) = ms.position[d], V(k, d) = ms.velocity[d], A(k, d) = ms.acceleration[d];
            if (spec.orientation) {
                const auto rot = spec.orientation->rotation(ms.t);
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) R(k, i, j) = rot[i][j];
                const auto q = quaternion_from_matrix(rot);
                for (int i = 0; i < 4; ++i) Q(k, i) = q[i];
                const auto a = spec.orientation->angles(ms.t);
                for (int i = 0; i < 3; ++i) G(k, i) = radians_to_degrees(a[i]);
            }
        }
    }
    py::dict d;
    d["t"] = t, d["s"] = s, d["U"] = U, d["position"] = position, d["velocity"] = velocity, d["acceleration"] = acceleration,
    d["speed"] = speed;
    if (spec.orientation) d["rotation"] = rotation, d["quaternion"] = quaternion, d["angles"] = angles;
    return d;
}

void run(const std::string& toml, const std::string& out, bool resume, bool rerun_stale, int threads, bool report) {
    const auto ex = load_experiment(toml);
    run_options r;
    r.out = out;
    r.resume = resume;
    r.rerun_stale = rerun_stale;
    r.threads = threads;
    py::gil_scoped_release release;
    run_experiment(ex, r);
    if (report) write_report(out);
}

}  // namespace binding

PYBIND11_MODULE(_arcbench, m) {
    using namespace binding;
    m.doc() = "arcbench: arclength of parametric cubics, measured against 50-digit references (compiled part)";
    m.attr("__version__") = ARCBENCH_VERSION;
    static py::exception<input_error> input_exc(m, "InputError", PyExc_ValueError);
    static py::exception<gpu::gpu_error> gpu_exc(m, "GpuError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const input_error& e) {
            PyErr_SetString(input_exc.ptr(), e.what());
        } catch (const reference_error& e) {
            PyErr_SetString(input_exc.ptr(), e.what());
        } catch (const gpu::gpu_error& e) {
            PyErr_SetString(gpu_exc.ptr(), e.what());
        }
    });

    py::class_<binding::curves>(m, "Curves", "A batch of curves (each a spline of one or more cubic segments)")
        .def("__len__", [](const curves& c) { return c.set.curves.size(); })
        .def_property_readonly("names", [](const curves& c) {
            std::vector<std::string> n;
            for (const auto& x : c.set.curves) n.push_back(x.name);
            return n;
        })
        .def_property_readonly("segments", [](const curves& c) {
            std::vector<std::size_t> n;
            for (const auto& x : c.set.curves) n.push_back(x.curve.size());
            return n;
        })
        .def_property_readonly("dimension", [](const curves& c) { return c.dimension; })
        .def_property_readonly("dtype", [](const curves& c) { return c.dtype; })
        .def("select", [](const curves& c, const std::vector<std::size_t>& which) {
            curve_set picked{c.set.file, {}};
            for (std::size_t i : which) {
                if (i >= c.set.curves.size()) throw py::index_error("curve index " + std::to_string(i) + " out of range");
                picked.curves.push_back(c.set.curves[i]);
            }
            return of_set(std::move(picked), c.dtype);
        })
        .def("__repr__", [](const curves& c) {
            return "<arcbench.Curves: " + std::to_string(c.set.curves.size()) + " curves, " + std::to_string(c.dimension) + "D, " + c.dtype + ">";
        });

    m.def("bezier", &binding::bezier, py::arg("points"), py::arg("names") = std::vector<std::string>{});
    m.def("power", &binding::power, py::arg("coefficients"), py::arg("names") = std::vector<std::string>{});
    m.def("hermite", &binding::hermite, py::arg("p0"), py::arg("p1"), py::arg("d0"), py::arg("d1"), py::arg("names") = std::vector<std::string>{});
    m.def("parse_curves", &binding::parse_curves, py::arg("text"), py::arg("source"), py::arg("dtype") = "float64");
    m.def("read_curves", &binding::read_curves, py::arg("path"));
    m.def("evaluate", &binding::evaluate, py::arg("curves"), py::arg("u"), py::arg("derivative") = 0, py::arg("precision") = "",
          py::arg("backend") = "cpu", py::arg("threads") = 0, py::arg("device") = "");
    m.def("length", &binding::length, py::arg("curves"), py::arg("method") = "gauss", py::arg("n") = 64, py::arg("tol") = 1e-12,
          py::arg("abs_tol") = 0.0, py::arg("precision") = "", py::arg("backend") = "cpu", py::arg("threads") = 0,
          py::arg("device") = "", py::arg("max_depth") = default_max_depth);
    m.def("cumulative_lengths", &binding::cumulative_lengths, py::arg("curves"), py::arg("method") = "gauss", py::arg("n") = 64,
          py::arg("tol") = 1e-12, py::arg("abs_tol") = 0.0, py::arg("precision") = "", py::arg("backend") = "cpu",
          py::arg("threads") = 0, py::arg("device") = "");
    m.def("invert", &binding::invert, py::arg("curves"), py::arg("s"), py::arg("method") = "newton", py::arg("tol") = 1e-12,
          py::arg("abs_tol") = 0.0, py::arg("quadrature") = "gauss", py::arg("out_of_range") = "clamp", py::arg("precision") = "",
          py::arg("backend") = "cpu", py::arg("threads") = 0, py::arg("device") = "");
    m.def("reference_length", &binding::reference_length, py::arg("curves"));
    m.def("animate", &binding::animate, py::arg("curves"), py::arg("kinetic"), py::arg("source"), py::arg("times"), py::arg("inversion") = "newton",
          py::arg("tol") = 1e-12);
    m.def("run_experiment", &binding::run, py::arg("toml"), py::arg("out"), py::arg("resume") = false, py::arg("rerun_stale") = false,
          py::arg("threads") = 0, py::arg("report") = true);
}
