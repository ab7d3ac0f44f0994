// score_command.cpp: `arcbench score`, results of another program scored against the reference.
//
//   arcbench score --curves FILE --name NAME --out DIR (--lengths R.csv | --inverses R.csv | both)
//                  [--set NAME] [--precision float|double] [--tol T | --n N] [--append] [--no-report]
// Writes DIR/results.jsonl in the runner's record format (score.hpp) and the report, so that
// `arcbench report` and `arcbench merge` put the program's results beside arcbench's methods.
#include <iostream>
#include <memory>

#include "../score.hpp"
#include "commands.hpp"
#include "report.hpp"

namespace arcbench::cli {

void add_score_command(CLI::App& app) {
    struct score_args {
        score_options options;
        double tol = 0;
        long long n = 0;
        bool no_report = false;
    };
    auto a = std::make_shared<score_args>();
    auto* sub = app.add_subcommand("score", "Score another program's lengths or inverses against the 50-digit reference");
    sub->add_option("--curves", a->options.curves, "Curve file (JSON) the results are for")->required();
    sub->add_option("--name", a->options.name, "The method's name in the tables")->required();
    sub->add_option("--out", a->options.out, "Results folder")->required();
    sub->add_option("--lengths", a->options.lengths, "CSV curve,length[,ns_per_curve][,error_estimate][,evaluations]");
    sub->add_option("--inverses", a->options.inverses, "CSV curve,s,U[,ns_per_query][,evaluations]");
    sub->add_option("--set", a->options.set, "Curve set name in the tables (default: the curve file's name)");
    sub->add_option("--precision", a->options.precision, "The precision the program worked in: float or double")->capture_default_str();
    auto* tol = sub->add_option("--tol", a->tol, "The tolerance the program was run at (its parameter in the tables)");
    auto* n = sub->add_option("--n", a->n, "The point or interval count the program was run with (its parameter in the tables)");
    tol->excludes(n);
    sub->add_flag("--append", a->options.append, "Add to the results already in --out");
    sub->add_flag("--no-report", a->no_report, "Do not render the report");
    sub->callback([a, tol, n] {
        if (tol->count()) a->options.tol = a->tol;
        if (n->count()) a->options.n = a->n;
        const int written = score_results(a->options);
        std::cout << "scored " << written << (written == 1 ? " result" : " results") << " into " << a->options.out
                  << "/results.jsonl\n";
        if (!a->no_report) write_report(a->options.out);
    });
}

}  // namespace arcbench::cli
