// run_command.cpp: `arcbench run`, `arcbench merge` and `arcbench report`.
//
//   arcbench run EXPERIMENT.toml [--out DIR] [--resume [--rerun-stale]] [--shard K/N] [--threads T] [--no-report]
//   arcbench merge --out DIR SHARD_DIR...      (then reports DIR)
//   arcbench report DIR [--select FIELD=VALUE[,VALUE...]]... [--out REPORT_DIR]
#include <memory>

#include "report.hpp"
#include "../experiment.hpp"
#include "../runner.hpp"
#include "arcbench/input_error.hpp"
#include "commands.hpp"

namespace arcbench::cli {

void add_run_commands(CLI::App& app) {
    struct run_args {
        std::string file, out = "results", shard = "1/1";
        bool resume = false, rerun_stale = false, no_report = false;
        int threads = 0;
    };
    auto o = std::make_shared<run_args>();
    auto* run = app.add_subcommand("run", "Run an experiment (TOML) and write its results and report");
    run->add_option("experiment", o->file, "Experiment file (TOML)")->required();
    run->add_option("--out", o->out, "Results folder")->capture_default_str();
    run->add_flag("--resume", o->resume, "Continue an interrupted run in --out");
    run->add_flag("--rerun-stale", o->rerun_stale,
                  "With --resume: recompute results of another revision, compiler or reference (kept in results.stale.jsonl)");
    run->add_option("--shard", o->shard, "Run the K-th of N deterministic shards, K/N")->capture_default_str();
    run->add_option("--threads", o->threads, "Threads (default: all cores)")->check(CLI::Range(0, 1024));
    run->add_flag("--no-report", o->no_report, "Do not render the report at the end");
    run->callback([o] {
        run_options r;
        r.out = o->out;
        r.resume = o->resume;
        r.rerun_stale = o->rerun_stale;
        r.threads = o->threads;
        if (std::sscanf(o->shard.c_str(), "%d/%d", &r.shard, &r.shards) != 2)
            throw input_error("option --shard: expected K/N, got '" + o->shard + "'");
        if (r.shards < 1 || r.shard < 1 || r.shard > r.shards)
            throw input_error("option --shard: expected K/N with 1 <= K <= N, got '" + o->shard + "'");
        const auto ex = load_experiment(o->file);
        run_experiment(ex, r);
        if (!o->no_report && r.shards == 1) write_report(r.out);
    });

    struct merge_args {
        std::string out;
        std::vector<std::string> dirs;
    };
    auto m = std::make_shared<merge_args>();
    auto* merge = app.add_subcommand("merge", "Join the results of shards into one folder and report it");
    merge->add_option("--out", m->out, "Merged results folder")->required();
    merge->add_option("shards", m->dirs, "Shard results folders")->required();
    merge->callback([m] {
        merge_results(m->dirs, m->out);
        write_report(m->out);
    });

    struct report_args {
        std::string dir;
        report_options options;
    };
    auto ra = std::make_shared<report_args>();
    auto* report = app.add_subcommand("report", "Render tables and figures from a results folder");
    report->add_option("dir", ra->dir, "Results folder")->required();
    report->add_option("--select", ra->options.select,
                       "Keep only results with FIELD=VALUE[,VALUE...] (method, set, precision, backend, operation); repeatable");
    report->add_option("--out", ra->options.out, "Report folder (default DIR/report)");
    report->callback([ra] { write_report(ra->dir, ra->options); });
}

}  // namespace arcbench::cli
