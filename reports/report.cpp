// report.cpp: see report.hpp.
#include "report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "arcbench/input_error.hpp"
#include "figures.hpp"
#include "report_data.hpp"
#include "tables.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;
using namespace reports;

// Where each strategy comes from.
const std::map<std::string, std::string>& origins() {
    static const std::map<std::string, std::string> origin = {
        {"simpson", "Simpson's rule on the speed |Q'(u)| with n intervals (the seed document)."},
        {"simpson-quartic", "Simpson's rule on sqrt of the quartic speed polynomial (the seed document)."},
        {"chord", "The inscribed polygon's length with n chords (the seed document's chord sum)."},
        {"chord-richardson", "The chord sum with one Richardson extrapolation (order 4)."},
        {"gauss", "arcbench's adaptive Gauss-Kronrod, with a proven error bound per interval."},
        {"gauss-legendre-bounded", "arcbench's Gauss-Legendre panels and orders planned from the speed's complex zeros, with a "
                                   "proven error bound."},
        {"gauss-legendre", "One n-point Gauss-Legendre rule on the whole segment, no error control (the bezier-js library "
                           "uses n = 24)."},
        {"gauss-legendre-estimated", "kurbo's CubicBez::arclen: 8, 16 or 24 Gauss-Legendre points chosen from fitted "
                                     "estimates, bisection otherwise. Its accuracy argument is absolute (a relative "
                                     "tolerance is turned into one with the 8-point length) and its estimates are fits, "
                                     "not bounds."},
        {"romberg", "Geometric Tools' curve length: Romberg integration of the speed of order n (its default is 8)."},
        {"chord-wang", "Skia's and Rive's contour measures: the chord count from Wang's formula for a flatness, the "
                       "chords' lengths summed. The tolerance is the flatness (relative to the control polygon's "
                       "length), not the length's error."},
        {"bisection", "The seed document's binary search on the arclength, then linear interpolation."},
        {"newton", "Newton's method on s(u) - s, safeguarded by a bracket, from a 16-interval table."},
        {"itp", "kurbo's inv_arclen: ITP root finding (Oliveira and Takahashi 2020) on s(u) - s in the table's "
                "bracket, each step integrating only the piece from the nearer end."},
        {"wang-table", "Skia's and Rive's contour measures: a table of chords per segment, their count from Wang's "
                       "formula for a flatness, then binary search and linear interpolation on the cumulative chord "
                       "lengths; no quadrature. The tolerance is the flatness, not the distance's error."},
        {"table", "A table of (u, s) per segment with binary search and linear interpolation, its size from an a-priori bound."},
        {"bisection/gauss-legendre-bounded", "bisection with its lengths and pieces integrated on bounded Gauss-Legendre "
                                             "panels: each segment's plan is its node table, and a piece inherits its "
                                             "panel's zero-free ellipse, so its order follows from the panel's bound."},
        {"newton/gauss-legendre-bounded", "newton on bounded Gauss-Legendre panels: the node table is each segment's plan, "
                                          "the guess comes from the panel's partial lengths (no evaluations), each piece "
                                          "inherits its panel's zero-free ellipse, and a step whose Taylor remainder bound "
                                          "meets T/2 takes no piece."},
        {"table/gauss-legendre-bounded", "table with its (u, s) lengths integrated by bounded Gauss-Legendre."},
        {"itp/gauss-legendre-bounded", "itp with its lengths and pieces integrated on bounded Gauss-Legendre panels, as "
                                       "bisection's."},
        {"horner", "Evaluation of the power basis by Horner's rule."},
    };
    return origin;
}

// strategies.md: a note for every method of the run; methods scored from another program's
// results (arcbench score) are named by their files.
void write_strategies(const fs::path& out, const std::vector<json>& results) {
    std::map<std::string, std::set<std::string>> scored;
    for (const auto& r : results)
        if (r.contains("scored") && r["scored"].is_object())
            for (const auto& [field, name] : r["scored"].items())
                if (field != "curves" && name.is_string()) scored[r["method"]].insert(name.get<std::string>());
    std::ofstream md(out / "strategies.md");
    md << "# Where each strategy comes from\n\n";
    for (const auto& m : ordered_methods(results)) {
        const auto it = origins().find(m);
        std::string note = it == origins().end() ? std::string("(no note)") : it->second;
        if (scored.count(m)) {
            note = "Results of another program, scored against the reference by arcbench score from";
            for (const auto& f : scored[m]) note += " " + f;
            note += ".";
        }
        md << "- **" << m << "**: " << note << "\n";
    }
}

// The results a selection keeps: every field=values filter must match (input_error for an
// unknown field, a value no result has, or nothing left).
std::vector<json> select(std::vector<json> results, const std::vector<std::string>& filters) {
    static const std::map<std::string, std::string> fields = {
        {"method", "method"}, {"set", "curve_set"}, {"precision", "precision"}, {"backend", "backend"}, {"operation", "operation"}};
    for (const auto& f : filters) {
        const auto eq = f.find('=');
        const std::string name = f.substr(0, eq);
        if (eq == std::string::npos || !fields.count(name))
            throw input_error("option --select: '" + f + "': expected FIELD=VALUE[,VALUE...] with FIELD one of method, set, precision, "
                              "backend, operation");
        const std::string& field = fields.at(name);
        std::set<std::string> values;
        std::string rest = f.substr(eq + 1);
        for (std::size_t start = 0; start <= rest.size();) {
            const std::size_t end = std::min(rest.find(',', start), rest.size());
            values.insert(rest.substr(start, end - start));
            start = end + 1;
        }
        for (const auto& v : values) {
            const bool present = std::any_of(results.begin(), results.end(), [&](const json& r) { return r[field] == v; });
            if (!present) throw input_error("option --select: no result has " + name + " '" + v + "'");
        }
        std::vector<json> kept;
        for (auto& r : results)
            if (values.count(r[field].get<std::string>())) kept.push_back(std::move(r));
        results = std::move(kept);
    }
    if (results.empty()) throw input_error("option --select: the selection leaves no results");
    return results;
}

// figures.tex: every figure (its LaTeX form) and every headline table, compilable on its own
// (pdflatex figures.tex in the report folder).
void write_latex_document(const fs::path& out, const std::vector<report_entry>& figures, const std::vector<report_entry>& tables,
                          const std::string& source) {
    std::ofstream tex(out / "figures.tex");
    tex << "% The report's figures and headline tables; compile in this folder with pdflatex figures.tex.\n"
        << "\\documentclass[10pt]{article}\n\\usepackage[T1]{fontenc}\n\\usepackage{graphicx}\n\\usepackage{xcolor}\n"
        << "\\usepackage{booktabs}\n\\usepackage{siunitx}\n"
        << "\\setlength{\\textwidth}{6.5in}\\setlength{\\oddsidemargin}{0in}\\setlength{\\evensidemargin}{0in}\n"
        << "\\setlength{\\textheight}{9in}\\setlength{\\topmargin}{-0.5in}\n"
        << "\\begin{document}\n\\section*{arcbench report}\n" << tex_escape(source) << "\n";
    for (const auto& f : figures) {
        const std::string stem = f.file.substr(0, f.file.size() - 4);
        tex << "\\begin{figure}[p]\n\\centering\n{\\footnotesize\\input{" << stem << "-latex.tex}}\n\\caption{"
            << tex_escape(f.description) << "}\n\\end{figure}\n\\clearpage\n";
    }
    int n = 0;
    for (const auto& t : tables) {
        tex << "\\input{" << t.file.substr(0, t.file.size() - 3) << ".tex}\n";
        if (++n % 2 == 0) tex << "\\clearpage\n";
    }
    tex << "\\end{document}\n";
}

// README.md: the index, every table and figure with a line, the provenance, the figures shown.
void write_index(const fs::path& out, const std::vector<report_entry>& figures, const std::vector<report_entry>& tables,
                 const std::vector<json>& results, const std::vector<std::string>& filters) {
    std::ofstream md(out / "README.md");
    md << "# arcbench report\n\n" << provenance_caption(results) << " " << results.size() << " configurations";
    if (!filters.empty()) {
        md << ", selected by";
        for (const auto& f : filters) md << " `" << f << "`";
    }
    md << ".\n\n## Tables\n\n"
       << "Headline tables as Markdown (`.md`) and LaTeX (`.tex`, booktabs and siunitx); the full data as CSV.\n\n";
    for (const auto& t : tables) md << "- [" << t.file << "](" << t.file << "): " << t.description << "\n";
    md << "- [error_by_method.csv](error_by_method.csv): every method at its recommended setting, all sets and precisions.\n"
       << "- [error_by_configuration.csv](error_by_configuration.csv): errors and work of every configuration.\n"
       << "- [throughput.csv](throughput.csv): items per second of every configuration (median, min, max).\n"
       << "- [cost_at_accuracy.csv](cost_at_accuracy.csv): the fastest setting of every method at 1e-3, 1e-6, 1e-9 and 1e-12.\n";
    if (fs::exists(out / "estimate_calibration.csv"))
        md << "- [estimate_calibration.csv](estimate_calibration.csv): error estimates against true errors, per configuration.\n";
    md << "- [strategies.md](strategies.md): where each strategy comes from.\n"
       << "- [figures.tex](figures.tex): every figure and headline table in one LaTeX document.\n\n## Figures\n\n"
       << "Each as SVG, PNG, PDF (vector, fonts embedded) and `NAME-latex.tex` (gnuplot cairolatex: `\\input` it, its text set "
          "in the paper's fonts). One color and marker per method in every figure.\n\n";
    for (const auto& f : figures) {
        const std::string stem = f.file.substr(0, f.file.size() - 4);
        md << "### " << stem << "\n\n" << f.description << " ([pdf](" << stem << ".pdf), [svg](" << stem << ".svg), [LaTeX](" << stem
           << "-latex.tex))\n\n![" << stem << "](" << f.file << ")\n\n";
    }
}

}  // namespace

void write_report(const std::string& dir_name, const report_options& options) {
    const fs::path dir(dir_name), file = dir / "results.jsonl";
    std::ifstream in(file);
    if (!in) throw input_error(file.string() + ": no results to report");
    std::vector<json> results;
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) {
            json j = json::parse(line, nullptr, false);
            if (j.is_object() && j.contains("key")) results.push_back(std::move(j));
        }
    if (results.empty()) throw input_error(file.string() + ": no results to report");
    results = select(std::move(results), options.select);
    const fs::path out = options.out.empty() ? dir / "report" : fs::path(options.out);
    std::error_code ec;
    fs::create_directories(out / "data", ec);
    if (ec) throw input_error("cannot create the report folder " + out.string() + ": " + ec.message());

    const auto tables = write_tables(out, results);
    write_strategies(out, results);
    const auto figures = write_figures(out, results, dir / "kinetic.csv");
    write_latex_document(out, figures, tables, provenance_caption(results));
    write_index(out, figures, tables, results, options.select);
}

}  // namespace arcbench
