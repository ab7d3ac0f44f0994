// tables.cpp: see tables.hpp.
#include "tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace arcbench::reports {

namespace fs = std::filesystem;

std::string tex_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '\\': o += "\\textbackslash{}"; break;
            case '^': o += "\\textasciicircum{}"; break;
            case '~': o += "\\textasciitilde{}"; break;
            case '{': case '}': case '_': case '%': case '&': case '#': case '$':
                o += '\\';
                o += c;
                break;
            case '|': o += "\\textbar{}"; break;
            case '<': o += "\\textless{}"; break;
            case '>': o += "\\textgreater{}"; break;
            default: o += c;
        }
    }
    return o;
}

void table::write_csv(const fs::path& file) const {
    std::ofstream csv(file);
    for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i].name;
    csv << '\n';
    for (const auto& r : rows) {
        for (std::size_t i = 0; i < r.size(); ++i) csv << (i ? "," : "") << r[i];
        csv << '\n';
    }
}

void table::write_markdown(const fs::path& file, const std::string& caption) const {
    std::ofstream md(file);
    md << caption << "\n\n";
    for (const auto& c : columns) md << "| " << c.name << ' ';
    md << "|\n";
    for (const auto& c : columns) md << (c.numeric ? "|--:" : "|---");
    md << "|\n";
    for (const auto& r : rows) {
        for (const auto& c : r) md << "| " << c << ' ';
        md << "|\n";
    }
}

void table::write_latex(const fs::path& file, const std::string& caption, const std::string& label) const {
    std::ofstream tex(file);
    tex << "% Needs \\usepackage{booktabs} and \\usepackage{siunitx}.\n\\begin{table}[htbp]\n\\centering\\footnotesize\\setlength{\\tabcolsep}{4pt}\n"
        << "\\caption{" << tex_escape(caption) << "}\n\\label{" << label << "}\n"
        << "\\resizebox{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}{!}{%  at most the line's width\n"
        << "\\begin{tabular}{";
    for (const auto& c : columns) tex << (c.numeric ? "S" : "l");
    tex << "}\n\\toprule\n";
    for (std::size_t i = 0; i < columns.size(); ++i) tex << (i ? " & " : "") << "{" << tex_escape(columns[i].name) << "}";
    tex << " \\\\\n\\midrule\n";
    for (const auto& r : rows) {
        for (std::size_t i = 0; i < r.size(); ++i) {
            tex << (i ? " & " : "");
            // A number goes into its S column as it is; anything else (a dash) braced.
            const bool number = columns[i].numeric && !r[i].empty() && r[i] != "-";
            if (columns[i].numeric && !number) tex << '{' << tex_escape(r[i].empty() ? std::string("-") : r[i]) << '}';
            else tex << tex_escape(r[i]);
        }
        tex << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}}\n\\end{table}\n";
}

namespace {

// Rows in a fixed order: operation, then the methods' order, then backend.
int operation_rank(const std::string& op) { return op == "arclength" ? 0 : op == "inversion" ? 1 : 2; }

struct ordering {
    std::vector<std::string> methods;
    bool operator()(const group_key& a, const group_key& b) const {
        auto rank = [&](const group_key& k) {
            return std::make_tuple(k.set, operation_rank(k.operation), style_of(k.method, methods), k.precision, k.backend);
        };
        return rank(a) < rank(b);
    }
};

// "1e-06" -> "1e-6", "2.5e-07" -> "2.5e-7".
std::string compact(double t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1e", t);
    std::string s = b;
    const auto dot = s.find(".0e");
    if (dot != std::string::npos) s.erase(dot, 2);
    for (const char* z : {"e-0", "e+0"}) {
        const auto m = s.find(z);
        if (m != std::string::npos) s.erase(m + 2, 1);
    }
    return s;
}
std::string target_name(double t) { return compact(t); }

// The setting in a headline table: "n=24", or the tolerance alone ("1e-12").
std::string short_setting(const json& r) {
    const std::string name = r.value("parameter_name", std::string("-"));
    if (name == "tol") return compact(num(r["parameter"]));
    return setting(r);
}

}  // namespace

std::vector<report_entry> write_tables(const fs::path& out, const std::vector<json>& results) {
    const std::string source = provenance_caption(results);
    const auto methods = ordered_methods(results);
    const auto grouped = group_results(results);
    std::vector<group_key> keys;
    for (const auto& [k, v] : grouped) keys.push_back(k);
    std::sort(keys.begin(), keys.end(), ordering{methods});
    std::vector<report_entry> index;

    // The full data, CSV only.
    table all{{{"curve set"}, {"operation"}, {"method"}, {"parameter"}, {"precision"}, {"backend"}, {"max rel. error"},
               {"median rel. error"}, {"p99 rel. error"}, {"max ulps"}, {"max |U - U_ref|"}, {"not converged"}, {"evaluations/item"}},
              {}};
    table speed{{{"curve set"}, {"operation"}, {"method"}, {"parameter"}, {"precision"}, {"backend"}, {"items/s (median)"}, {"min"}, {"max"},
                 {"set-up curves/s (median)"}, {"queries alone/s (median)"}}, {}};
    for (const auto& k : keys)
        for (const json* p : grouped.at(k)) {
            const json& r = *p;
            const auto& rel = r["error"]["relative"];
            all.rows.push_back({k.set, k.operation, k.method, setting(r), k.precision, k.backend, sci(num(rel["max"])),
                                sci(num(rel["median"])), sci(num(rel["p99"])), fixed3(num(r["error"]["ulps"]["max"])),
                                r["error"].contains("parameter") ? sci(num(r["error"]["parameter"]["max"])) : std::string("-"),
                                (r.contains("not_converged") && r["not_converged"].is_number() ? std::to_string(r["not_converged"].get<long long>()) : std::string("-")), fixed3(num(r["work"]["evaluations_per_item"]))});
            const auto& t = r["throughput"];
            speed.rows.push_back({k.set, k.operation, k.method, setting(r), k.precision, k.backend, sci(num(t["items_per_second"])),
                                  sci(num(t["min"])), sci(num(t["max"])),
                                  t.contains("setup_curves_per_second") ? sci(num(t["setup_curves_per_second"])) : std::string("-"),
                                  t.contains("queries_alone_per_second") ? sci(num(t["queries_alone_per_second"])) : std::string("-")});
        }
    all.write_csv(out / "error_by_configuration.csv");
    speed.write_csv(out / "throughput.csv");

    table cost{{{"curve set"}, {"operation"}, {"method"}, {"precision"}, {"backend"}}, {}};
    const std::vector<double> all_targets = {1e-3, 1e-6, 1e-9, 1e-12};
    for (double t : all_targets)
        for (const char* c : {": setting", ": evals/item", ": ns/item"}) cost.columns.push_back({target_name(t) + c});
    for (const auto& k : keys) {
        std::vector<std::string> row = {k.set, k.operation, k.method, k.precision, k.backend};
        for (double t : all_targets) {
            const json* best = cheapest_meeting(grouped.at(k), t);
            row.push_back(best ? setting(*best) : "-");
            row.push_back(best ? fixed3(num((*best)["work"]["evaluations_per_item"])) : "-");
            row.push_back(best ? fixed3(ns_per_item(*best)) : "-");
        }
        cost.rows.push_back(row);
    }
    cost.write_csv(out / "cost_at_accuracy.csv");

    // Headline tables, per curve set and precision.
    table recommended_all{{{"curve set"}, {"operation"}, {"method"}, {"precision"}, {"backend"}, {"setting"}, {"meets target"},
                           {"max rel. error"}, {"median rel. error"}, {"p99 rel. error"}, {"evaluations/item"}, {"ns/item"}},
                          {}};
    for (const auto& set : curve_sets(results))
        for (const auto& prec : precisions(results)) {
            const std::vector<double> targets = accuracy_targets(prec);
            const double target = recommended_target(prec);
            table err{{{"operation"}, {"method"}, {"backend"}, {"setting"}, {"max rel. error", true}, {"median rel. error", true},
                       {"evaluations/item", true}, {"ns/item", true}},
                      {}};
            table c{{{"operation"}, {"method"}, {"backend"}}, {}};
            for (double t : targets) {
                c.columns.push_back({target_name(t) + ": setting"});
                c.columns.push_back({target_name(t) + ": ns/item", true});
            }
            bool missed = false;
            for (const auto& k : keys) {
                if (k.set != set || k.precision != prec) continue;
                bool meets = false;
                const json* r = recommended(grouped.at(k), prec, meets);
                missed = missed || !meets;
                const auto& rel = (*r)["error"]["relative"];
                err.rows.push_back({k.operation, k.method + (meets ? "" : " *"), k.backend, short_setting(*r), sci(num(rel["max"])),
                                    sci(num(rel["median"])), fixed3(num((*r)["work"]["evaluations_per_item"])), fixed3(ns_per_item(*r))});
                recommended_all.rows.push_back({k.set, k.operation, k.method, k.precision, k.backend, setting(*r), meets ? "yes" : "no",
                                                sci(num(rel["max"])), sci(num(rel["median"])), sci(num(rel["p99"])),
                                                fixed3(num((*r)["work"]["evaluations_per_item"])), fixed3(ns_per_item(*r))});
                std::vector<std::string> row = {k.operation, k.method, k.backend};
                for (double t : targets) {
                    const json* best = cheapest_meeting(grouped.at(k), t);
                    row.push_back(best ? short_setting(*best) : "-");
                    row.push_back(best ? fixed3(ns_per_item(*best)) : "-");
                }
                c.rows.push_back(row);
            }
            if (err.rows.empty()) continue;
            const std::string stem = set + "-" + prec;
            const std::string what = "set " + set + ", " + prec;
            const std::string err_caption =
                "Relative error against the 50-digit reference, " + what + ", each method at its recommended setting: the fastest "
                "configuration whose max relative error meets " + sci(target) +
                (missed ? " (* : never met; its most accurate configuration)" : "") +
                ". Setting: n = points or intervals, or the tolerance. Inversion: the true distance error |s_ref(U) - s| / L, and "
                "evaluations and time per query with the set-up's amortized over the run's queries per curve. " + source;
            err.write_markdown(out / ("error_by_method-" + stem + ".md"), err_caption);
            err.write_latex(out / ("error_by_method-" + stem + ".tex"), err_caption, "tab:error-" + stem);
            index.push_back({"error_by_method-" + stem + ".md", "Error of every method at its recommended setting, " + what + "."});
            const std::string cost_caption = "Cost at accuracy, " + what + ": per method and backend, the fastest setting whose max "
                                             "relative error meets each target (n = points or intervals, or the tolerance), and its median time per item (ns; an "
                                             "inversion's with its set-up amortized over the run's queries per curve). " + source;
            c.write_markdown(out / ("cost_at_accuracy-" + stem + ".md"), cost_caption);
            c.write_latex(out / ("cost_at_accuracy-" + stem + ".tex"), cost_caption, "tab:cost-" + stem);
            index.push_back({"cost_at_accuracy-" + stem + ".md", "The fastest setting of each method at three target accuracies, " + what + "."});
        }
    recommended_all.write_csv(out / "error_by_method.csv");

    // Calibration of the error estimates.
    table cal_all{{{"curve set"}, {"method"}, {"parameter"}, {"precision"}, {"backend"}, {"proven bound"}, {"curves"},
                   {"estimate below true error"}, {"estimate / error: min"}, {"median"}, {"max"}},
                  {}};
    for (const auto& k : keys)
        for (const json* p : grouped.at(k)) {
            const json& r = *p;
            if (!r["error"].contains("estimate")) continue;
            const auto& e = r["error"]["estimate"];
            cal_all.rows.push_back({k.set, k.method, setting(r), k.precision, k.backend, e.value("proven_bound", false) ? "yes" : "no",
                                    std::to_string(r["items"].get<long long>()), std::to_string(e["below_true_error"].get<long long>()),
                                    sci(num(e["ratio"]["min"])), sci(num(e["ratio"]["median"])), sci(num(e["ratio"]["max"]))});
        }
    if (!cal_all.rows.empty()) cal_all.write_csv(out / "estimate_calibration.csv");
    for (const auto& set : curve_sets(results)) {
        table cal{{{"method"}, {"precision"}, {"backend"}, {"proven bound"}, {"configurations", true}, {"curves", true},
                   {"estimate below true error", true}, {"estimate / error: min", true}, {"max", true}},
                  {}};
        for (const auto& k : keys) {
            if (k.set != set || k.operation != "arclength") continue;
            long long configs = 0, curves = 0, below = 0;
            double lo = std::nan(""), hi = std::nan("");
            bool proven = false, drawn = false;
            for (const json* p : grouped.at(k)) {
                const json& r = *p;
                if (!r["error"].contains("estimate")) continue;
                const auto& e = r["error"]["estimate"];
                proven = e.value("proven_bound", false);
                drawn = drawn || e.contains("points") || proven;
                ++configs;
                curves += r["items"].get<long long>();
                below += e["below_true_error"].get<long long>();
                const double mn = num(e["ratio"]["min"]), mx = num(e["ratio"]["max"]);
                if (!std::isnan(mn)) lo = std::isnan(lo) ? mn : std::min(lo, mn);
                if (!std::isnan(mx)) hi = std::isnan(hi) ? mx : std::max(hi, mx);
            }
            if (!drawn) continue;
            cal.rows.push_back({k.method, k.precision, k.backend, proven ? "yes" : "no", std::to_string(configs), std::to_string(curves),
                                std::to_string(below), sci(lo), sci(hi)});
        }
        if (cal.rows.empty()) continue;
        const std::string caption =
            "Error estimates against the true error (50-digit reference), set " + set +
            ", for the methods that stop on their estimate or whose estimate is a proven bound, over all their settings: how many "
            "curves have an estimate below their true error (0 wherever a bound holds), and the range of estimate / true error "
            "(1 would be exact; larger is more pessimistic). " + source;
        cal.write_markdown(out / ("estimate_calibration-" + set + ".md"), caption);
        cal.write_latex(out / ("estimate_calibration-" + set + ".tex"), caption, "tab:calibration-" + set);
        index.push_back({"estimate_calibration-" + set + ".md", "How often each method's error estimate is below the true error, set " + set + "."});
    }
    return index;
}

}  // namespace arcbench::reports
