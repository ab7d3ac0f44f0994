// figures.hpp: the report's figures, drawn by gnuplot, each in four forms: NAME.svg and NAME.png
// (for screens), NAME.pdf (vector, fonts embedded) and NAME-latex.tex with NAME-latex.pdf
// (gnuplot's cairolatex: the text set by LaTeX in the paper's fonts; \input it).
//
// Every figure uses one color and point type per method, the same in all of them
// (report_data.hpp), small multiples (one panel per precision), log axes labelled by decade and
// the legend beside the panels:
//   convergence-SET   arclength: max relative error against evaluations per curve; a GPU series
//                     whose errors equal the CPU's, configuration by configuration, is merged into
//                     it ("cpu = gpu"), one that differs is drawn dashed beside it
//   pareto-SET        arclength: max relative error against time per curve; each method's and
//                     backend's non-dominated configurations joined by a line, the dominated ones
//                     faint
//   throughput-SET    items per second of every method at its recommended setting, CPU (solid)
//                     and GPU (hatched) side by side
//   calibration-SET   the returned error estimate against the true error, curve by curve, for the
//                     methods that stop on their estimate or bound their error; the diagonal drawn
//   kinetic           from DIR/kinetic.csv: the path (projected on x-y) with a mark at every
//                     tenth frame of equal time steps (close marks: slow), s(t), the speed and,
//                     with orientation keys, the three angles
#pragma once

#include <filesystem>
#include <vector>

#include "tables.hpp"

namespace arcbench::reports {

// Draws every figure into `out` (data and scripts in out/data); `kinetic_csv` may not exist.
// Returns the figures (their PNG names) for the index and figures.tex.
std::vector<report_entry> write_figures(const std::filesystem::path& out, const std::vector<json>& results,
                                        const std::filesystem::path& kinetic_csv);

}  // namespace arcbench::reports
