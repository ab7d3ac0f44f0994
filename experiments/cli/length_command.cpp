// length_command.cpp: `arcbench length`, the arclength of each curve by one method.
//
//   arcbench length --curves FILE [--curve NAME] --method M [--n N] [--tol T | --abs-tol T]
//                   [--precision float|double] [--backend cpu|gpu] [--device INDEX|NAME]
// CSV: curve,method,precision,length,error_estimate,evaluations,status,backend.  Either engine
// measures the segments (on the GPU by the shader twin of the same method, the same bits on
// lavapipe) and spline_lengths adds them (segment_sum: the status is the worst segment's).  Double
// results carry 17 significant digits, float 9, the 50-digit reference 40 (its error estimate is
// the difference between its two rules).
#include <iostream>
#include <memory>

#include "arcbench/arclength.hpp"
#include "arcbench/engine.hpp"
#include "arcbench/reference.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace arcbench::cli {
namespace {

struct length_options {
    std::string curves, curve, method = "gauss", precision = "double", backend = "cpu", device;
    int n = 64;
    double tol = 1e-12, abs_tol = 0;
    int max_depth = default_max_depth;
};

template <class Real>
void print_length(const named_curve& c, const length_options& o, const arclength_options<Real>& opt, int digits, engine& e) {
    const spline<Real, 3> sp = c.curve.template cast<Real>();
    const auto r = spline_lengths<Real>(e, std::span(&sp, 1), opt).front();
    std::cout << c.name << ',' << o.method << ',' << o.precision << ',' << format_number(double(r.value), digits) << ','
              << format_number(double(r.error_estimate), 3) << ',' << r.evaluations << ',' << to_string(r.status) << ','
              << o.backend << '\n';
}

void run_length(const length_options& o, bool tol_given, bool abs_given) {
    const bool reference = o.method == "reference";
    arclength_options<double> opt;
    if (!reference) opt.method = parse_option("--method", [&] { return parse_arclength_method(o.method); });
    const bool fixed_rule = !reference && !takes_tolerance(opt.method);
    if (fixed_rule && (opt.method == arclength_method::simpson || opt.method == arclength_method::simpson_quartic ||
                       opt.method == arclength_method::chord_richardson) && o.n % 2 != 0)
        throw input_error("option --n: " + o.method + " needs an even number of intervals, got " + std::to_string(o.n));
    if (!reference && opt.method == arclength_method::gauss_legendre && o.n > gauss_legendre_max_fixed_order)
        throw input_error("option --n: gauss-legendre takes at most " + std::to_string(gauss_legendre_max_fixed_order) + " points, got " +
                          std::to_string(o.n));
    if (!reference && opt.method == arclength_method::romberg && (o.n < 1 || o.n > romberg_max_order))
        throw input_error("option --n: romberg takes an order from 1 to " + std::to_string(romberg_max_order) + ", got " + std::to_string(o.n));
    if (!reference && !has_gpu_twin(opt.method) && o.backend != "cpu")
        throw input_error("option --backend: " + o.method + " has no GPU twin (it runs on the cpu backend only)");
    if (!(o.tol >= 0) || !std::isfinite(o.tol)) throw input_error("option --tol: must be a finite number >= 0");
    if (!(o.abs_tol >= 0) || !std::isfinite(o.abs_tol)) throw input_error("option --abs-tol: must be a finite number >= 0");
    opt.n = o.n;
    opt.max_depth = o.max_depth;
    // --abs-tol alone means an absolute tolerance only.
    opt.tol = {abs_given && !tol_given ? 0.0 : o.tol, o.abs_tol};
    if (takes_tolerance(opt.method) && !reference && opt.tol.relative == 0 && opt.tol.absolute == 0)
        throw input_error("option --tol: the adaptive method needs a positive tolerance");
    if (o.precision != "double" && o.precision != "float")
        throw input_error("option --precision: expected float or double, got '" + o.precision + "'");
    if (reference && o.precision != "double") throw input_error("option --precision: the reference has its own precision (50 digits)");
    if (reference && o.backend != "cpu") throw input_error("option --backend: the reference runs on the CPU only");
    const auto backend = open_backend(o.backend, o.device);

    const auto set = load_curve_file(o.curves);
    const auto selected = select_curves(set, o.curve);
    std::cout << "curve,method,precision,length,error_estimate,evaluations,status,backend\n";
    for (const named_curve* c : selected) {
        if (reference) {
            reference_real total = 0, err = 0;
            std::size_t evals = 0;
            double digits = 50;
            for (const auto& seg : c->curve.segments) {
                const auto r = reference_arclength(seg);
                total += r.value;
                err += abs(r.gauss_kronrod_value - r.tanh_sinh_value);
                evals += r.evaluations;
                digits = std::min(digits, r.agreement_digits);
            }
            std::cout << c->name << ",reference,cpp_bin_float_50," << to_string(total, 40) << ','
                      << format_number(double(err), 3) << ',' << evals << ','
                      << (digits >= 40 ? "converged" : "rules_disagree") << ",cpu\n";
        } else if (o.precision == "float") {
            arclength_options<float> f{opt.method, opt.n, {float(opt.tol.relative), float(opt.tol.absolute)}, opt.max_depth};
            print_length<float>(*c, o, f, 9, *backend);
        } else {
            print_length<double>(*c, o, opt, 17, *backend);
        }
    }
}

}  // namespace

void add_length_command(CLI::App& app) {
    auto o = std::make_shared<length_options>();
    auto* sub = app.add_subcommand("length", "Arclength of each curve by one method");
    add_curve_options(sub, o->curves, o->curve);
    sub->add_option("--method", o->method,
                    "simpson, simpson-quartic, gauss, gauss-legendre-bounded, gauss-legendre (fixed, --n points), chord, chord-richardson, "
                    "gauss-legendre-estimated (kurbo's), romberg (order --n, 8 if not given), chord-wang (Skia's; --tol is the "
                    "flatness) or reference")
        ->capture_default_str();
    auto* n = sub->add_option("--n", o->n, "Intervals (Simpson, even), chords (chord sums), points (gauss-legendre) or order (romberg) per segment")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    auto* tol = sub->add_option("--tol", o->tol, "Relative tolerance (adaptive Gauss)")->capture_default_str();
    auto* abs_tol = sub->add_option("--abs-tol", o->abs_tol, "Absolute tolerance (adaptive Gauss)");
    sub->add_option("--max-depth", o->max_depth, "Maximum subdivision depth (adaptive Gauss)")
        ->check(CLI::Range(0, gauss_kronrod_stack_size - 8))
        ->capture_default_str();
    sub->add_option("--precision", o->precision, "float or double")->capture_default_str();
    add_backend_options(sub, o->backend, o->device);
    sub->callback([o, n, tol, abs_tol] {
        if (o->method == "romberg" && n->count() == 0) o->n = 8;  // Geometric Tools' order
        run_length(*o, tol->count() > 0, abs_tol->count() > 0);
    });
}

}  // namespace arcbench::cli
