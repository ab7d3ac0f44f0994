// report.hpp: renders an experiment's results into tables and plots, from results.jsonl alone
// (STYLE.md, principle 7: a table in a paper can always be regenerated from the data).
//
// DIR/report/ receives, each as Markdown (.md), LaTeX booktabs (.tex) and CSV (.csv):
//   error_by_method      relative error (max, median, p99), max ulps and work, per configuration
//   throughput           items per second (median, and the min-max spread) by method and backend
//   cost_at_accuracy     per method, the cheapest configuration that reaches 1e-6, 1e-9, 1e-12
//                        (max relative error), in evaluations per item and nanoseconds per item
// and, drawn by gnuplot as SVG and PNG:
//   convergence-SET      arclength error against integrand evaluations, log-log, per method
//   pareto-SET           arclength error against time per item
//   throughput           items per second per configuration and backend (CPU only in this build)
//   kinetic              distance and speed against time, from DIR/kinetic.csv when present
#pragma once

#include <string>

namespace arcbench {

void write_report(const std::string& dir);

}  // namespace arcbench
