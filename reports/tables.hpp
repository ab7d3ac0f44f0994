// tables.hpp: the report's tables.  The full data as CSV only; the headline tables, short
// enough for a paper, also as Markdown and as LaTeX (a booktabs table with siunitx S columns for
// the numbers and a caption naming the machine, device, revision and reference):
//   error_by_configuration.csv            every configuration: errors, work
//   throughput.csv                        every configuration: items per second (median, min, max)
//   cost_at_accuracy.csv                  per method, the fastest configuration reaching 1e-3,
//                                         1e-6, 1e-9 and 1e-12, named, with its cost
//   error_by_method.csv                   every method at its recommended setting (report_data.hpp)
//   error_by_method-SET-PRECISION         the same, one curve set and precision
//   cost_at_accuracy-SET-PRECISION        the fastest setting reaching each of the precision's
//                                         three targets, and its time per item
//   estimate_calibration.csv              every configuration that returns an error estimate:
//                                         how often it is below the true error, and its ratio
//   estimate_calibration-SET              the same per method, precision and backend
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report_data.hpp"

namespace arcbench::reports {

struct table {
    struct column {
        std::string name;
        bool numeric = false;  // an siunitx S column in LaTeX
    };
    std::vector<column> columns;
    std::vector<std::vector<std::string>> rows;

    void write_csv(const std::filesystem::path& file) const;
    void write_markdown(const std::filesystem::path& file, const std::string& caption) const;
    void write_latex(const std::filesystem::path& file, const std::string& caption, const std::string& label) const;
};

// LaTeX text for plain text: \ { } _ % & # ^ ~ $ escaped.
std::string tex_escape(const std::string& s);

// A file of the report and what it holds, for the index.
struct report_entry {
    std::string file, description;
};

// Writes every table into `out`; returns the headline tables (Markdown names) for the index and
// for figures.tex.
std::vector<report_entry> write_tables(const std::filesystem::path& out, const std::vector<json>& results);

}  // namespace arcbench::reports
