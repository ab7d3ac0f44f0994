// eval_command.cpp: `arcbench eval`, positions or derivatives at global parameters.
//
//   arcbench eval --curves FILE [--curve NAME] (--u LIST | --samples N) [--derivative K]
//                 [--threads T] [--backend cpu|gpu] [--device INDEX|NAME]
// CSV on stdout: curve,U,x,y,z,backend (z empty for 2D curves); with K in 1..3 the columns hold
// the K-th derivative with respect to the global parameter (equal to the local one: dU = du).
// Both backends give the same bits (no fused multiply-adds on either side).
#include <iostream>
#include <memory>

#include "arcbench/input_limits.hpp"
#include "arcbench/batch.hpp"

#include "cli_support.hpp"
#include "commands.hpp"

namespace arcbench::cli {
namespace {

struct eval_options {
    std::string curves, curve, u_list;
    long long samples = 0;
    int derivative = 0;
    int threads = 0;
    std::string backend = "cpu", device;
};

// Streams the output in chunks of batch_chunk_size points, each computed by the parallel batch
// engine, so that memory stays bounded however many samples are asked for.
void run_eval(const eval_options& o) {
    const auto set = load_curve_file(o.curves);
    const auto selected = select_curves(set, o.curve);
    std::vector<double> us;
    if (!o.u_list.empty()) us = parse_number_list(o.u_list, "--u");
    const auto backend = open_backend(o.backend, o.device, o.threads);
    std::cout << "curve,U,x,y,z,backend\n";
    std::vector<std::uint32_t> index;
    std::vector<double> local, global;
    std::vector<point_record<double>> out;
    for (const named_curve* c : selected) {
        const std::size_t n = c->curve.size();
        std::vector<cubic<double, 3>> segments(c->curve.segments.begin(), c->curve.segments.end());
        const auto records = to_records(segments);
        for (double U : us)
            if (!(U >= 0 && U <= double(n)))
                throw input_error("option --u: U = " + format_number(U) + " is outside [0, " + std::to_string(n) +
                                  "] for curve '" + c->name + "'");
        if (o.samples >= 2) check_size("", "option --samples", o.samples, samples_limit);
        const long long total = o.samples >= 2 ? o.samples : static_cast<long long>(us.size());
        for (long long start = 0; start < total; start += static_cast<long long>(batch_chunk_size)) {
            const long long stop = std::min(total, start + static_cast<long long>(batch_chunk_size));
            index.clear(), local.clear(), global.clear();
            for (long long j = start; j < stop; ++j) {
                const double U = o.samples >= 2 ? (j + 1 == o.samples ? double(n) : double(n) * double(j) / double(o.samples - 1))
                                                : us[static_cast<std::size_t>(j)];
                const auto at = locate(U, n);
                index.push_back(static_cast<std::uint32_t>(at.segment));
                local.push_back(at.u);
                global.push_back(U);
            }
            out.resize(local.size());
            backend->evaluate(std::span<const curve_record<double>>(records), index, local, o.derivative, out);
            for (std::size_t i = 0; i < out.size(); ++i)
                std::cout << c->name << ',' << format_number(global[i]) << ',' << format_number(out[i].x) << ','
                          << format_number(out[i].y) << ',' << (c->dimension == 3 ? format_number(out[i].z) : std::string())
                          << ',' << o.backend << '\n';
        }
    }
}

}  // namespace

void add_eval_command(CLI::App& app) {
    auto o = std::make_shared<eval_options>();
    auto* sub = app.add_subcommand("eval", "Evaluate positions or derivatives at global parameters U");
    add_curve_options(sub, o->curves, o->curve);
    auto* u = sub->add_option("--u", o->u_list, "Comma-separated global parameters, 0 <= U <= segments");
    auto* s = sub->add_option("--samples", o->samples, "N evenly spaced U from 0 to the number of segments")
                  ->check(CLI::Range(2LL, 1LL << 40));
    sub->add_option("--threads", o->threads, "Threads (default: all cores)")->check(CLI::Range(0, 1024));
    add_backend_options(sub, o->backend, o->device);
    u->excludes(s);
    sub->add_option("--derivative", o->derivative, "Derivative order K (0 = position)")->check(CLI::Range(0, 3));
    sub->callback([o, u, s] {
        if (u->count() == 0 && s->count() == 0) throw input_error("eval: give --u LIST or --samples N");
        run_eval(*o);
    });
}

}  // namespace arcbench::cli
