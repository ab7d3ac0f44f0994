// runner.hpp: runs an experiment's configurations and records their results as JSON Lines.
//
// DIR/results.jsonl  one line per configuration, appended and flushed as each finishes, so that
//                    an interrupted run loses at most the configuration in progress;
// DIR/run.json       the experiment, machine, device, date and the program's provenance.
// Every result carries its provenance: the git revision and whether the tree had uncommitted
// changes, the version, compiler and flags, the reference version, the date, machine and device.
// A resumed run refuses results of another program (revision, dirty flag, compiler, flags or
// reference version differ) unless rerun_stale, which moves them to results.stale.jsonl and
// recomputes them; merge refuses shards of different programs.
// With resume, configurations already in results.jsonl are skipped (a torn last line from a
// killed run is dropped and recomputed), so the final file equals an uninterrupted run's, timing
// fields aside (each record keeps them in its "throughput" object).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcbench/engine.hpp"
#include "experiment.hpp"

namespace arcbench {

struct run_options {
    std::string out = "results";
    bool resume = false;
    bool rerun_stale = false;  // with resume: recompute results of another program
    int shard = 1, shards = 1;  // run configurations i with i % shards == shard - 1
    int threads = 0;
};

void run_experiment(const experiment& ex, const run_options& opt);

// The engine of a backend, opened on first use and kept for the life of the program, one per
// backend, device and (CPU) thread count: what the runner and the Python module run on.
// Thread-safe.
engine& shared_engine(backend b, const std::string& device, int threads);

// The provenance of this program on this machine now, as every record carries it (device: the
// one arcbench picks, or `device` where given); results scored from another program
// (score.cpp) carry it too.
nlohmann::json current_provenance(const std::string& device = "");

// Joins the results of shard folders into `out` (sorted by configuration key, duplicates refused).
void merge_results(const std::vector<std::string>& shard_dirs, const std::string& out);

}  // namespace arcbench
