// score.hpp: results computed by another program, scored against the 50-digit reference and
// recorded in the runner's format, so that the report puts them beside arcbench's own methods.
//
// Inputs (CSV, one header line, comma-separated, no quoting):
//   lengths   curve,length[,ns_per_curve][,error_estimate][,evaluations]
//             exactly one row per curve of the curve file;
//   inverses  curve,s,U[,ns_per_query][,evaluations]
//             any number of rows per curve (at least one row in all): the global parameter U
//             that the program returned for the distance s, with 0 <= s <= L_ref (to 4 ulps)
//             and 0 <= U <= the number of segments.
// `curve` is a name of the curve file; the numbers are finite (ns and evaluations positive, the
// estimate non-negative); an optional column, when present, is filled on every row.
//
// Scores, as the runner computes them for its own configurations:
//   lengths   |length - L_ref| and its ratio to L_ref, in ulps of the precision; with an
//             error_estimate column, how many estimates are below the true error and their
//             ratio to it (the report's calibration table);
//   inverses  the true distance error |s_ref(U_ref, U)| (a 50-digit integral over the piece
//             between the answer and the reference inverse U_ref of s), relative to L_ref, and
//             the parameter error |U - U_ref|.
// The curves are scored as the file gives them (double); `precision` names the precision the
// program worked in, for the ulps.  Throughput: 1e9 / the median of the ns column (min and max
// from its extremes), or null when the program reported no time; evaluations per item likewise;
// not_converged is null (a scored program reports no convergence).
//
// Output: one record per input file in DIR/results.jsonl (operation arclength or inversion,
// method NAME, backend "external", the curve set named after the curve file unless given, the
// parameter tol=T or n=N when given, else "-"), with this program's provenance and the scored
// files named under "scored".  Every input is read and checked before anything is written; an
// existing results.jsonl is refused unless `append`, which refuses a record whose key is there
// already.  Any problem is an input_error naming the file, the line and the column.
#pragma once

#include <optional>
#include <string>

namespace arcbench {

struct score_options {
    std::string curves, lengths, inverses, name, out, set;
    std::string precision = "double";
    std::optional<double> tol;
    std::optional<long long> n;
    bool append = false;
};

// Scores and writes the records (file comment); returns how many were written.
int score_results(const score_options& options);

}  // namespace arcbench
