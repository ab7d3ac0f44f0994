// report.hpp: renders an experiment's results into tables and figures, from results.jsonl alone
// (STYLE.md, principle 7: a table in a paper can always be regenerated from the data).
//
// DIR/report/ (or `out`) receives the tables (tables.hpp), the figures (figures.hpp), and
//   strategies.md  where each method of the run comes from
//   figures.tex    every figure and headline table in one LaTeX document that compiles on its own
//   README.md      the index: every table and figure with a line, the provenance, the figures
// `select` keeps the results whose fields match: "method=gauss,simpson", "set=random",
// "precision=double", "backend=cpu", "operation=arclength" (all filters must match).
#pragma once

#include <string>
#include <vector>

namespace arcbench {

struct report_options {
    std::string out;                  // default DIR/report
    std::vector<std::string> select;  // FIELD=VALUE[,VALUE...]
};

void write_report(const std::string& dir, const report_options& options = {});

}  // namespace arcbench
