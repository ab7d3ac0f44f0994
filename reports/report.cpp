// report.cpp: see report.hpp.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcbench/input_error.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// A number of a record, NaN where it is null (results scored from another program may report no
// time or evaluation count); NaN prints as "-" in tables and is skipped by gnuplot.
double num(const json& j) { return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

std::string sci(double x) {
    if (std::isnan(x)) return "-";
    if (x == 0) return "0";
    char b[32];
    std::snprintf(b, sizeof b, "%.2e", x);
    return b;
}

std::string fixed3(double x) {
    if (std::isnan(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", x);
    return b;
}

std::string parameter(const json& r) {
    const std::string name = r["parameter_name"];
    if (name == "-") return "-";
    return name + "=" + (name == "n" ? std::to_string(static_cast<long long>(r["parameter"].get<double>())) : sci(r["parameter"].get<double>()));
}

struct table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    void write(const fs::path& stem, const std::string& caption) const {
        std::ofstream md(stem.string() + ".md"), tex(stem.string() + ".tex"), csv(stem.string() + ".csv");
        md << caption << "\n\n";
        for (std::size_t i = 0; i < header.size(); ++i) md << "| " << header[i] << ' ';
        md << "|\n";
        for (std::size_t i = 0; i < header.size(); ++i) md << "|---";
        md << "|\n";
        for (const auto& r : rows) {
            for (const auto& c : r) md << "| " << c << ' ';
            md << "|\n";
        }
        auto tex_escape = [](std::string s) {
            std::string o;
            for (char c : s) {
                if (c == '_' || c == '%' || c == '&' || c == '#') o += '\\';
                o += c;
            }
            return o;
        };
        tex << "% " << caption << "\n\\begin{tabular}{" << std::string(header.size(), 'l') << "}\n\\toprule\n";
        for (std::size_t i = 0; i < header.size(); ++i) tex << (i ? " & " : "") << tex_escape(header[i]);
        tex << " \\\\\n\\midrule\n";
        for (const auto& r : rows) {
            for (std::size_t i = 0; i < r.size(); ++i) tex << (i ? " & " : "") << tex_escape(r[i]);
            tex << " \\\\\n";
        }
        tex << "\\bottomrule\n\\end{tabular}\n";
        for (std::size_t i = 0; i < header.size(); ++i) csv << (i ? "," : "") << header[i];
        csv << '\n';
        for (const auto& r : rows) {
            for (std::size_t i = 0; i < r.size(); ++i) csv << (i ? "," : "") << r[i];
            csv << '\n';
        }
    }
};

// Where the results came from: the distinct revisions, dates, machines and devices of their
// provenance records, for every table's caption.
std::string provenance_caption(const std::vector<json>& results) {
    std::set<std::string> revisions, machines, devices, references;
    std::string first_date, last_date;
    for (const auto& r : results) {
        if (!r.contains("provenance")) {
            revisions.insert("unrecorded");
            continue;
        }
        const auto& p = r["provenance"];
        revisions.insert(p.value("git_revision", std::string("?")) + (p.value("dirty", false) ? " (uncommitted changes)" : ""));
        machines.insert(p.value("machine", std::string("?")));
        devices.insert(p.value("device", std::string("?")));
        references.insert(p.value("reference", std::string("?")));
        const std::string d = p.value("date", std::string());
        if (!d.empty() && (first_date.empty() || d < first_date)) first_date = d;
        if (d > last_date) last_date = d;
    }
    auto join = [](const std::set<std::string>& v) {
        std::string o;
        for (const auto& x : v) o += (o.empty() ? "" : "; ") + x;
        return o;
    };
    std::string s = "Source: revision " + join(revisions);
    if (!first_date.empty()) s += ", " + (first_date == last_date ? first_date : first_date + " to " + last_date);
    s += "; machine " + join(machines) + "; device " + join(devices) + "; reference " + join(references) + ".";
    return s;
}

// NaN where the time was not measured or reported.
double ns_per_item(const json& r) {
    const double ips = num(r["throughput"]["items_per_second"]);
    return ips > 0 ? 1e9 / ips : std::numeric_limits<double>::quiet_NaN();
}

void gnuplot(const fs::path& script) {
    const std::string cmd = "gnuplot " + script.string() + " 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script.string());
}

// One plot as SVG and PNG; `body` is the plot command over data files in `data`.
void plot(const fs::path& dir, const std::string& name, const std::string& setup, const std::string& body) {
    const fs::path script = dir / "data" / (name + ".gp");
    std::ofstream gp(script);
    for (const char* term : {"svg size 960,760 font 'sans,12'", "pngcairo size 960,760 font 'sans,10'"}) {
        const bool svg = std::string(term).rfind("svg", 0) == 0;
        gp << "set terminal " << term << "\nset output '" << (dir / (name + (svg ? ".svg" : ".png"))).string() << "'\n"
           << setup << "\n" << body << "\n";
    }
    gp.close();
    gnuplot(script);
}

}  // namespace

void write_report(const std::string& dir_name) {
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
    const fs::path out = dir / "report";
    fs::create_directories(out / "data");

    table errors{{"curve set", "operation", "method", "parameter", "precision", "backend", "max rel. error", "median rel. error",
                  "p99 rel. error", "max ulps", "max |U - U_ref|", "not converged", "evaluations/item"}, {}};
    table speed{{"curve set", "operation", "method", "parameter", "precision", "backend", "items/s (median)", "min", "max"}, {}};
    for (const auto& r : results) {
        const auto& rel = r["error"]["relative"];
        errors.rows.push_back({r["curve_set"], r["operation"], r["method"], parameter(r), r["precision"], r["backend"], sci(rel["max"]),
                               sci(rel["median"]), sci(rel["p99"]), fixed3(num(r["error"]["ulps"]["max"])),
                               r["error"].contains("parameter") ? sci(r["error"]["parameter"]["max"]) : std::string("-"),
                               std::to_string(r.value("not_converged", 0LL)),
                               fixed3(num(r["work"]["evaluations_per_item"]))});
        const auto& t = r["throughput"];
        speed.rows.push_back({r["curve_set"], r["operation"], r["method"], parameter(r), r["precision"], r["backend"],
                              sci(num(t["items_per_second"])), sci(num(t["min"])), sci(num(t["max"]))});
    }
    const std::string source = provenance_caption(results);
    errors.write(out / "error_by_method",
                 "Relative error against the 50-digit reference (inversion: the true distance error |s_ref(U) - s| / L, "
                 "and the parameter error |U - U_ref| in its own column). " + source);
    speed.write(out / "throughput", "Throughput in items per second. " + source);

    // Cost at equal accuracy.
    table cost{{"curve set", "operation", "method", "precision", "backend", "1e-6: evals/item", "1e-6: ns/item", "1e-9: evals/item",
                "1e-9: ns/item", "1e-12: evals/item", "1e-12: ns/item"}, {}};
    std::map<std::vector<std::string>, std::vector<const json*>> groups;
    for (const auto& r : results)
        groups[{r["curve_set"], r["operation"], r["method"], r["precision"], r["backend"]}].push_back(&r);
    for (const auto& [g, rs] : groups) {
        std::vector<std::string> row = g;
        for (double target : {1e-6, 1e-9, 1e-12}) {
            // The fastest; an unmeasured time ranks after every measured one.
            auto time = [](const json* r) {
                const double t = ns_per_item(*r);
                return std::isnan(t) ? std::numeric_limits<double>::infinity() : t;
            };
            const json* best = nullptr;
            for (const json* r : rs)
                if ((*r)["error"]["relative"]["max"].get<double>() <= target && (!best || time(r) < time(best))) best = r;
            row.push_back(best ? fixed3(num((*best)["work"]["evaluations_per_item"])) : "-");
            row.push_back(best ? fixed3(ns_per_item(*best)) : "-");
        }
        cost.rows.push_back(row);
    }
    cost.write(out / "cost_at_accuracy", "Cheapest configuration reaching each accuracy. " + source);

    // Calibration: the returned error estimate against the true error, for the methods whose
    // estimate claims to bound it.
    table calibration{{"curve set", "method", "parameter", "precision", "backend", "curves", "estimate below true error",
                       "estimate / error: min", "median", "max"}, {}};
    for (const auto& r : results) {
        if (!r["error"].contains("estimate")) continue;
        const auto& e = r["error"]["estimate"];
        auto ratio = [&](const char* k) { return e["ratio"][k].is_number() ? sci(e["ratio"][k].get<double>()) : std::string("-"); };
        calibration.rows.push_back({r["curve_set"], r["method"], parameter(r), r["precision"], r["backend"],
                                    std::to_string(r["items"].get<long long>()), std::to_string(e["below_true_error"].get<long long>()),
                                    ratio("min"), ratio("median"), ratio("max")});
    }
    if (!calibration.rows.empty())
        calibration.write(out / "estimate_calibration",
                          "Error estimates against the true error (50-digit reference), for the methods whose estimate is a proven "
                          "bound: how many curves have an estimate below their true error (0 where the bound holds), and the ratio "
                          "estimate / true error over the curves with a nonzero error (1 would be exact; larger is more pessimistic). " +
                              source);

    // Where each strategy comes from, for the methods of this run.
    {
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
            {"horner", "Evaluation of the power basis by Horner's rule."},
        };
        // Methods scored from another program's results (arcbench score) are named by their files.
        std::map<std::string, std::set<std::string>> scored;
        std::set<std::string> methods;
        for (const auto& r : results) {
            methods.insert(r["method"].get<std::string>());
            if (r.contains("scored") && r["scored"].is_object())
                for (const auto& [field, name] : r["scored"].items())
                    if (field != "curves" && name.is_string()) scored[r["method"]].insert(name.get<std::string>());
        }
        std::ofstream md(out / "strategies.md");
        md << "# Where each strategy comes from\n\n";
        for (const auto& m : methods) {
            const auto it = origin.find(m);
            std::string note = it == origin.end() ? std::string("(no note)") : it->second;
            if (scored.count(m)) {
                note = "Results of another program, scored against the reference by arcbench score from";
                for (const auto& f : scored[m]) note += " " + f;
                note += ".";
            }
            md << "- **" << m << "**: " << note << "\n";
        }
    }

    // Plots: convergence and Pareto per curve set (arclength, every method and precision).
    std::map<std::string, std::map<std::string, std::vector<const json*>>> series;  // set -> method/precision -> points
    for (const auto& r : results)
        if (r["operation"] == "arclength") series[r["curve_set"]][std::string(r["method"]) + " (" + std::string(r["precision"]) + ", " + std::string(r["backend"]) + ")"].push_back(&r);
    for (const auto& [set, by_method] : series) {
        std::string conv = "plot ", pareto = "plot ";
        int k = 0;
        for (const auto& [label, pts] : by_method) {
            const fs::path dat = out / "data" / ("arclength-" + set + "-" + std::to_string(k++) + ".dat");
            std::ofstream d(dat);
            std::vector<const json*> sorted = pts;
            std::sort(sorted.begin(), sorted.end(), [](const json* a, const json* b) {
                auto evals = [](const json* r) {
                    const double e = num((*r)["work"]["evaluations_per_item"]);
                    return std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
                };
                return evals(a) < evals(b);
            });
            bool evaluations = false, times = false;  // a series without either (scored results) is left out of that plot
            for (const json* r : sorted) {
                const double e = num((*r)["work"]["evaluations_per_item"]), t = ns_per_item(*r);
                evaluations = evaluations || !std::isnan(e);
                times = times || !std::isnan(t);
                d << e << ' ' << std::max(1e-18, (*r)["error"]["relative"]["max"].get<double>()) << ' ' << t << '\n';
            }
            if (evaluations) conv += std::string(conv.size() > 5 ? ", " : "") + "'" + dat.string() + "' using 1:2 with linespoints title '" + label + "'";
            if (times) pareto += std::string(pareto.size() > 5 ? ", " : "") + "'" + dat.string() + "' using 3:2 with linespoints title '" + label + "'";
        }
        const std::string common = "set logscale xy\nset grid\nset key outside right\nset ylabel 'max relative error'\n";
        if (conv.size() > 5)
            plot(out, "convergence-" + set, common + "set xlabel 'integrand evaluations per curve'\nset title 'Arclength convergence, " + set + "'", conv);
        if (pareto.size() > 5)
            plot(out, "pareto-" + set, common + "set xlabel 'time per curve (ns)'\nset title 'Error against time, " + set + "'", pareto);
    }
    {
        const fs::path dat = out / "data" / "throughput.dat";
        std::ofstream d(dat);
        int i = 0;
        for (const auto& r : results)
            d << i++ << " \"" << std::string(r["method"]) << ' ' << parameter(r) << ' ' << std::string(r["precision"]) << ' '
              << std::string(r["curve_set"]) << "\" " << num(r["throughput"]["items_per_second"]) << ' '
              << std::string(r["backend"]) << '\n';
        d.close();
        plot(out, "throughput",
             "set logscale y\nset grid y\nset ylabel 'items per second'\nset style fill solid 0.6\nset boxwidth 0.8\n"
             "set xtics rotate by 90 right font ',6'\nset bmargin 16\nset title 'Throughput by configuration and backend'",
             "plot '" + dat.string() + "' using 1:3:xtic(2) with boxes title 'cpu'");
    }
    if (fs::exists(dir / "kinetic.csv")) {
        const std::string k = (dir / "kinetic.csv").string();
        plot(out, "kinetic",
             "set datafile separator ','\nset grid\nset xlabel 't'\nset ylabel 'distance s'\nset y2label 'speed ds/dt'\n"
             "set ytics nomirror\nset y2tics\nset key top left\nset title 'Kinetic control: distance and speed along the path'",
             "plot '" + k + "' using 1:2 every ::1 with lines title 's(t)', '' using 1:10 every ::1 axes x1y2 with lines title 'speed'");
    }
}

}  // namespace arcbench
