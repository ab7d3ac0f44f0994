// eval_command.cpp: `arcbench eval`, positions or derivatives at global parameters.
//
//   arcbench eval --curves FILE [--curve NAME] (--u LIST | --samples N) [--derivative K]
// CSV on stdout: curve,U,x,y,z (z empty for 2D curves); with K in 1..3 the columns hold the K-th
// derivative with respect to the global parameter (equal to the local one: dU = du).
#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "commands.hpp"

namespace arcbench::cli {
namespace {

struct eval_options {
    std::string curves, curve, u_list;
    int samples = 0;
    int derivative = 0;
};

void run_eval(const eval_options& o) {
    const auto set = load_curve_file(o.curves);
    const auto selected = select_curves(set, o.curve);
    std::vector<double> us;
    if (!o.u_list.empty()) us = parse_number_list(o.u_list, "--u");
    if (o.samples == 1) throw input_error("option --samples: needs at least 2 samples (both ends)");
    std::cout << "curve,U,x,y,z\n";
    for (const named_curve* c : selected) {
        const std::size_t n = c->curve.size();
        std::vector<double> params = us;
        if (o.samples >= 2)
            for (int j = 0; j < o.samples; ++j)
                params.push_back(j + 1 == o.samples ? double(n) : double(n) * j / (o.samples - 1));
        for (double U : params) {
            if (!(U >= 0 && U <= double(n)))
                throw input_error("option --u: U = " + format_number(U) + " is outside [0, " + std::to_string(n) +
                                  "] for curve '" + c->name + "'");
            const auto v = c->curve.evaluate(U, o.derivative).derivative(o.derivative);
            std::cout << c->name << ',' << format_number(U) << ',' << format_number(v[0]) << ',' << format_number(v[1])
                      << ',' << (c->dimension == 3 ? format_number(v[2]) : std::string()) << '\n';
        }
    }
}

}  // namespace

void add_eval_command(CLI::App& app) {
    auto o = std::make_shared<eval_options>();
    auto* sub = app.add_subcommand("eval", "Evaluate positions or derivatives at global parameters U");
    sub->add_option("--curves", o->curves, "Curve file (JSON)")->required();
    sub->add_option("--curve", o->curve, "Only the curve with this name");
    auto* u = sub->add_option("--u", o->u_list, "Comma-separated global parameters, 0 <= U <= segments");
    auto* s = sub->add_option("--samples", o->samples, "N evenly spaced U from 0 to the number of segments")
                  ->check(CLI::Range(2, 100000000));
    u->excludes(s);
    sub->add_option("--derivative", o->derivative, "Derivative order K (0 = position)")->check(CLI::Range(0, 3));
    sub->callback([o, u, s] {
        if (u->count() == 0 && s->count() == 0) throw input_error("eval: give --u LIST or --samples N");
        run_eval(*o);
    });
}

}  // namespace arcbench::cli
