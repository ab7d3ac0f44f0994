// invert_command.cpp: `arcbench invert`, the global parameter U at given distances.
//
//   arcbench invert --curves FILE [--curve NAME] --method bisection|newton|table|itp|wang-table|chebyshev|reference
//                   [--tol T | --abs-tol T] (--fractions LIST | --s LIST) [--precision float|double]
//                   [--out-of-range clamp|error] [--backend cpu|gpu] [--device INDEX|NAME]
//                   [--quadrature gauss|gauss-legendre-bounded]
// CSV: curve,method,precision,fraction,s,U,residual,iterations,evaluations,status,backend, where
// fraction = s / L, U is the global parameter and status is ok, clamped or tolerance_not_met.
// Either engine answers the queries from the CPU's set-up (length, node tables); on the GPU by
// the shader twin of the method (the same bits on lavapipe), which counts no iterations (empty).
#include <iostream>
#include <memory>

#include "arcbench/input_limits.hpp"
#include "arcbench/inversion.hpp"
#include "arcbench/reference.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace arcbench::cli {
namespace {

struct invert_options {
    std::string curves, curve, method = "newton", precision = "double", fractions, distances, out_of_range = "clamp";
    std::string backend = "cpu", device, quadrature = "gauss";
    double tol = 1e-12, abs_tol = 0;
};

template <class Real>
void print_inversions(const named_curve& c, const invert_options& o, const inversion_options<Real>& opt,
                      const std::vector<double>& queries, bool by_fraction, int digits, engine& e) {
    const arclength_inverse<Real, 3> inv(c.curve.template cast<Real>(), opt);
    const double L = double(inv.length());
    std::vector<Real> distances;
    for (double q : queries) distances.push_back(by_fraction ? Real(q) * inv.length() : Real(q));
    const std::vector<std::uint32_t> index(distances.size(), 0);
    const arclength_inverse<Real, 3>* one[1] = {&inv};
    std::vector<inversion_result<Real>> out(distances.size());
    e.invert(std::span<const arclength_inverse<Real, 3>* const>(one), index, distances, opt.method, out);
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto& r = out[k];
        if (r.invalid_input)
            throw input_error("option " + std::string(by_fraction ? "--fractions" : "--s") + ": " + format_number(queries[k]) +
                              " is outside the curve '" + c.name + "' (length " + format_number(L) + ") and --out-of-range is error");
        std::cout << c.name << ',' << o.method << ',' << o.precision << ','
                  << format_number(L > 0 ? double(r.s) / L : 0.0, digits) << ',' << format_number(double(r.s), digits) << ','
                  << format_number(double(r.U), digits) << ',' << format_number(double(r.residual), 3) << ','
                  << (r.iterations >= 0 ? std::to_string(r.iterations) : std::string()) << ',' << r.evaluations << ','
                  << status_word(r) << ',' << o.backend << '\n';
    }
}

void print_reference(const named_curve& c, const std::vector<double>& queries, bool by_fraction, bool clamp) {
    const reference_real L = reference_spline_length(c.curve);
    for (double q : queries) {
        reference_real s = by_fraction ? reference_real(q) * L : reference_real(q);
        bool clamped = false;
        if (s < 0 || s > L) {
            if (!clamp) throw input_error("option " + std::string(by_fraction ? "--fractions" : "--s") + ": " + format_number(q) + " is outside the curve '" + c.name + "'");
            s = s < 0 ? reference_real(0) : L;
            clamped = true;
        }
        const reference_real U = reference_spline_inverse(c.curve, s);
        std::cout << c.name << ",reference,cpp_bin_float_50," << to_string(L > 0 ? reference_real(s / L) : reference_real(0), 40)
                  << ',' << to_string(s, 40) << ',' << to_string(U, 40) << ",0,0,0," << (clamped ? "clamped" : "ok") << ",cpu\n";
    }
}

void run_invert(const invert_options& o, bool tol_given, bool abs_given, bool by_fraction) {
    if (!(o.tol >= 0) || !std::isfinite(o.tol)) throw input_error("option --tol: must be a finite number >= 0");
    if (!(o.abs_tol >= 0) || !std::isfinite(o.abs_tol)) throw input_error("option --abs-tol: must be a finite number >= 0");
    if (o.precision != "double" && o.precision != "float")
        throw input_error("option --precision: expected float or double, got '" + o.precision + "'");
    const bool reference = o.method == "reference";
    inversion_options<double> opt;
    try {
        opt.out_of_range = parse_out_of_range(o.out_of_range);
    } catch (const std::invalid_argument& e) {
        throw input_error(std::string("option --out-of-range: ") + e.what());
    }
    try {
        if (!reference) opt.method = parse_option("--method", [&] { return parse_inversion_method(o.method); });
    } catch (const std::invalid_argument& e) {
        throw input_error(std::string("option --method: ") + e.what());
    }
    if (!reference && !has_gpu_twin(opt.method) && o.backend != "cpu")
        throw input_error("option --backend: " + o.method + " has no GPU twin (it runs on the cpu backend only)");
    if (o.quadrature != "gauss" && o.quadrature != "gauss-legendre-bounded")
        throw input_error("option --quadrature: expected gauss or gauss-legendre-bounded, got '" + o.quadrature + "'");
    opt.quadrature = parse_arclength_method(o.quadrature);
    if (opt.quadrature != arclength_method::gauss && o.backend != "cpu")
        throw input_error("option --quadrature: the gpu backend integrates inversion pieces by gauss only");
    opt.tol = {abs_given && !tol_given ? 0.0 : o.tol, o.abs_tol};
    if (opt.tol.relative == 0 && opt.tol.absolute == 0) throw input_error("option --tol: the tolerance must be positive");
    if (reference && o.backend != "cpu") throw input_error("option --backend: the reference runs on the CPU only");
    const auto backend = open_backend(o.backend, o.device);
    const auto queries = parse_number_list(by_fraction ? o.fractions : o.distances, by_fraction ? "--fractions" : "--s");
    check_size("", by_fraction ? "option --fractions" : "option --s", static_cast<long long>(queries.size()), distances_limit);

    const auto set = load_curve_file(o.curves);
    const auto selected = select_curves(set, o.curve);
    std::cout << "curve,method,precision,fraction,s,U,residual,iterations,evaluations,status,backend\n";
    for (const named_curve* c : selected) {
        if (reference) {
            print_reference(*c, queries, by_fraction, opt.out_of_range == out_of_range_policy::clamp);
        } else if (o.precision == "float") {
            inversion_options<float> f;
            f.method = opt.method;
            f.quadrature = opt.quadrature;
            f.tol = {float(opt.tol.relative), float(opt.tol.absolute)};
            f.out_of_range = opt.out_of_range;
            print_inversions<float>(*c, o, f, queries, by_fraction, 9, *backend);
        } else {
            print_inversions<double>(*c, o, opt, queries, by_fraction, 17, *backend);
        }
    }
}

}  // namespace

void add_invert_command(CLI::App& app) {
    auto o = std::make_shared<invert_options>();
    auto* sub = app.add_subcommand("invert", "Global parameter U at given distances along each curve");
    add_curve_options(sub, o->curves, o->curve);
    sub->add_option("--method", o->method, "bisection, newton, table, itp (kurbo's root finder; cpu), wang-table (Skia's chord table; --tol is its flatness "
                    "relative to the control polygon; cpu), chebyshev (Newton on each panel's integrated Chebyshev interpolant, no quadrature per query; cpu) or reference")->capture_default_str();
    auto* tol = sub->add_option("--tol", o->tol, "Tolerance on the distance, relative to the length")->capture_default_str();
    auto* abs_tol = sub->add_option("--abs-tol", o->abs_tol, "Absolute tolerance on the distance");
    auto* fr = sub->add_option("--fractions", o->fractions, "Comma-separated distances as fractions of the length");
    auto* s = sub->add_option("--s", o->distances, "Comma-separated distances in length units");
    fr->excludes(s);
    sub->add_option("--precision", o->precision, "float or double")->capture_default_str();
    sub->add_option("--quadrature", o->quadrature,
                    "How the set-up and the pieces are integrated: gauss or gauss-legendre-bounded (cpu backend)")
        ->capture_default_str();
    sub->add_option("--out-of-range", o->out_of_range, "clamp (default) or error, for distances outside [0, L]");
    add_backend_options(sub, o->backend, o->device);
    sub->callback([o, tol, abs_tol, fr, s] {
        if (fr->count() == 0 && s->count() == 0) throw input_error("invert: give --fractions LIST or --s LIST");
        run_invert(*o, tol->count() > 0, abs_tol->count() > 0, fr->count() > 0);
    });
}

}  // namespace arcbench::cli
