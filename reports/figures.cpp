// figures.cpp: see figures.hpp.
#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace arcbench::reports {

namespace fs = std::filesystem;

namespace {

// Text for a gnuplot label in single quotes: '_' would start a subscript in enhanced text and
// is special in LaTeX; '\_' is a literal underscore in both.
std::string label(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '_') o += "\\_";
        else if (c == '\'') o += "''";
        else o += c;
    }
    return o;
}

std::string decades(const char* axis, bool latex) {
    return std::string("set format ") + axis + (latex ? " '$10^{%L}$'\n" : " '10^{%L}'\n");
}

struct figure {
    std::string name;
    double width, height;  // inches
    std::function<std::string(bool latex)> body;
};

void render(const fs::path& out, const figure& f, const std::string& linetypes) {
    const fs::path script = out / "data" / (f.name + ".gp");
    {
        std::ofstream gp(script);
        // Screens and PDF at the figure's size; the LaTeX form at a 6.5 in text width, its text in
        // the document's font (figures.tex sets it in \footnotesize).
        char size_px[64], size_in[64], size_tex[64];
        std::snprintf(size_px, sizeof size_px, "%d,%d", int(f.width * 110), int(f.height * 110));
        std::snprintf(size_in, sizeof size_in, "%.2fin,%.2fin", f.width, f.height);
        std::snprintf(size_tex, sizeof size_tex, "6.5in,%.2fin", f.height * 6.5 / f.width * 1.15);
        const struct {
            std::string ext, terminal;
            bool latex;
        } forms[] = {
            {".svg", std::string("svg size ") + size_px + " dynamic enhanced font 'sans,11' background rgb 'white'", false},
            {".png", std::string("pngcairo size ") + size_px + " enhanced font 'sans,10' background rgb 'white'", false},
            {".pdf", std::string("pdfcairo size ") + size_in + " enhanced font 'sans,7'", false},
            {"-latex.tex", std::string("cairolatex pdf size ") + size_tex + " color colortext", true},
        };
        for (const auto& form : forms) {
            gp << "reset\nset terminal " << form.terminal << "\nset output '" << f.name << form.ext << "'\n"
               << linetypes << f.body(form.latex) << "\nunset output\n";
        }
    }
    // gnuplot runs in the report folder, so that the LaTeX forms name their graphics relative to it.
    const fs::path dir = fs::absolute(out);
    const std::string log = (dir / "data" / (f.name + ".log")).string();
    auto quoted = [](const std::string& x) {  // for the shell, in single quotes
        std::string q = "'";
        for (char c : x) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    const std::string cmd = "cd " + quoted(dir.string()) + " && gnuplot " + quoted("data/" + f.name + ".gp") + " > " + quoted(log) + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        std::ifstream in(log);
        std::stringstream text;
        text << in.rdbuf();
        throw std::runtime_error("gnuplot failed on " + script.string() + ":\n" + text.str());
    }
}

// Panels side by side, one per precision, the key to the right of the last one.
struct panels {
    int count;
    std::string begin(const std::string& title) const {
        return "set multiplot layout 1," + std::to_string(count) + " margins 0.07,0.70,0.17,0.84 spacing 0.06,0 title '" + label(title) +
               "'\n";
    }
    static std::string key(bool last) {
        return last ? "set key at screen 0.715,0.84 left top Left reverse samplen 2.5 spacing 1.0 font ',8' maxrows 40 box opaque\n" : "unset key\n";
    }
};

using group_map = std::map<group_key, std::vector<const json*>>;

const std::vector<const json*>& configs_of(const group_map& g, const std::string& set, const std::string& op, const std::string& m,
                                           const std::string& p, const std::string& b) {
    static const std::vector<const json*> none;
    const auto it = g.find(group_key{set, op, m, p, b});
    return it == g.end() ? none : it->second;
}

// Whether two sets of configurations have the same max error at every setting.
bool same_errors(const std::vector<const json*>& a, const std::vector<const json*>& b) {
    if (a.size() != b.size()) return false;
    std::map<std::string, double> e;
    for (const json* r : a) e[setting(*r)] = max_error(*r);
    for (const json* r : b) {
        const auto it = e.find(setting(*r));
        if (it == e.end() || it->second != max_error(*r)) return false;
    }
    return true;
}

constexpr double error_floor = 1e-17;  // errors below it (exact results) drawn at it

// A series of a panel; one without a title is drawn as faint points, outside the key (a Pareto
// figure's dominated settings).
struct series {
    std::string file, title;
    int style;
    bool dashed;
};

// The plot command of one panel: its series, then invisible entries for the titles of the other
// panels, so that the one key names every series of the figure.
std::string plot_command(const std::vector<series>& here, const std::vector<series>& everywhere, const std::string& using_,
                         const std::string& with, bool last) {
    std::string cmd = "plot ";
    bool first = true;
    std::set<std::string> titled;
    for (const auto& s : here) {
        cmd += std::string(first ? "" : ", ") + "'" + s.file + "' using " + using_;
        if (s.title.empty()) {
            cmd += " with points pt 6 ps 0.6 lc rgb '#A0" + color_of(s.style).substr(1) + "' notitle";
        } else {
            cmd += " with " + with + " lt " + std::to_string(s.style) + (s.dashed ? " dt 2" : " dt 1") + " title '" + label(s.title) + "'";
            titled.insert(s.title);
        }
        first = false;
    }
    if (last)
        for (const auto& s : everywhere)
            if (titled.insert(s.title).second) {
                cmd += std::string(first ? "" : ", ") + "NaN with " + with + " lt " + std::to_string(s.style) +
                       (s.dashed ? " dt 2" : " dt 1") + " title '" + label(s.title) + "'";
                first = false;
            }
    if (first) cmd += "NaN notitle";
    return cmd + "\n";
}

// The body of a log-log figure with one panel per precision: the axes labelled by decade, the
// key beside the last panel; panel_setup(precision) adds a panel's own settings and
// plot_suffix is appended to every panel's plot command.
std::string log_panels(const std::vector<std::string>& precs, bool latex, const std::string& title, const std::string& xlabel,
                       const std::string& ylabel, const std::string& setup, const std::map<std::string, std::vector<series>>& per,
                       const std::vector<series>& all, const std::string& with,
                       const std::function<std::string(const std::string&)>& panel_setup = {}, const std::string& plot_suffix = "") {
    static const std::vector<series> none;
    const int n = int(precs.size());
    std::string s = "set logscale xy\nset grid xtics ytics lc rgb '#dddddd'\n" + decades("x", latex) + decades("y", latex) +
                    "set xlabel '" + label(xlabel) + "'\n" + setup + panels{n}.begin(title);
    for (int i = 0; i < n; ++i) {
        s += "set title '" + precs[i] + "'\n" + (i == 0 ? "set ylabel '" + label(ylabel) + "'\n" : std::string("unset ylabel\n"));
        s += panels::key(i + 1 == n);
        if (panel_setup) s += panel_setup(precs[i]);
        const auto it = per.find(precs[i]);
        std::string cmd = plot_command(it == per.end() ? none : it->second, all, "1:2", with, i + 1 == n);
        cmd.pop_back();
        s += cmd + plot_suffix + "\n";
    }
    return s + "unset multiplot\n";
}

}  // namespace

std::vector<report_entry> write_figures(const fs::path& out, const std::vector<json>& results, const fs::path& kinetic_csv) {
    const auto methods = ordered_methods(results);
    const std::string linetypes = linetype_definitions(methods);
    const auto grouped = group_results(results);
    const auto precs = precisions(results);
    std::vector<report_entry> index;
    const fs::path data = out / "data";

    for (const auto& set : curve_sets(results)) {
        // Convergence and Pareto series, per precision.
        std::map<std::string, std::vector<series>> conv, pareto;
        std::vector<series> conv_all, pareto_all;
        std::string merged_note;
        for (const auto& p : precs)
            for (const auto& m : methods) {
                const auto& cpu = configs_of(grouped, set, "arclength", m, p, "cpu");
                const auto& gpu = configs_of(grouped, set, "arclength", m, p, "gpu");
                const auto& ext = configs_of(grouped, set, "arclength", m, p, "external");
                const bool merged = !cpu.empty() && !gpu.empty() && same_errors(cpu, gpu);
                const int style = style_of(m, methods);
                for (const auto& [backend, configs] : {std::pair<std::string, const std::vector<const json*>*>{"cpu", &cpu},
                                                       {"gpu", &gpu},
                                                       {"external", &ext}}) {
                    if (configs->empty()) continue;
                    const bool both = !cpu.empty() && !gpu.empty();
                    const std::string title = m + (backend == "gpu" ? " (gpu)" : merged ? " (cpu = gpu)" : both ? " (cpu)" : "");
                    const std::string stem = "arclength-" + set + "-" + p + "-" + m + "-" + backend;
                    // Convergence: every configuration, by evaluations (the GPU's only where it differs).
                    if (!(backend == "gpu" && merged)) {
                        std::vector<std::pair<double, double>> pts;
                        for (const json* r : *configs) {
                            const double e = num((*r)["work"]["evaluations_per_item"]);
                            if (!std::isnan(e)) pts.emplace_back(e, std::max(error_floor, max_error(*r)));
                        }
                        std::sort(pts.begin(), pts.end());
                        if (!pts.empty()) {
                            std::ofstream d(data / (stem + ".conv.dat"));
                            for (const auto& [x, y] : pts) d << x << ' ' << y << '\n';
                            series s{"data/" + stem + ".conv.dat", title, style, backend == "gpu"};
                            conv[p].push_back(s);
                            conv_all.push_back(s);
                        }
                    }
                    // Pareto: by time; the frontier joined, the dominated faint.
                    std::vector<std::pair<double, double>> pts;
                    for (const json* r : *configs) {
                        const double t = ns_per_item(*r);
                        if (!std::isnan(t)) pts.emplace_back(t, std::max(error_floor, max_error(*r)));
                    }
                    if (pts.empty()) continue;
                    std::sort(pts.begin(), pts.end());
                    std::ofstream front(data / (stem + ".front.dat")), dominated(data / (stem + ".dominated.dat"));
                    double best = INFINITY;
                    for (const auto& [t, e] : pts) {
                        if (e < best) {
                            front << t << ' ' << e << '\n';
                            best = e;
                        } else {
                            dominated << t << ' ' << e << '\n';
                        }
                    }
                    dominated << "NaN NaN\n";  // never empty
                    const std::string pareto_title = m + (backend == "gpu" ? " (gpu)" : both ? " (cpu)" : "");
                    series s{"data/" + stem + ".front.dat", pareto_title, style, backend == "gpu"};
                    pareto[p].push_back(s);
                    pareto_all.push_back(s);
                    pareto[p].push_back({"data/" + stem + ".dominated.dat", "", style, backend == "gpu"});
                }
                if (merged) merged_note = "cpu = gpu: the GPU's errors equal the CPU's at every setting, drawn once";
            }
        if (!conv_all.empty()) {
            const int n = int(precs.size());
            figure f{"convergence-" + set, 4.2 + 2.6 * n, 4.2, [&](bool latex) {
                         const std::string note =
                             merged_note.empty() ? "" : "set label 99 '" + label(merged_note) + "' at screen 0.07,0.025 font ',8'\n";
                         return log_panels(precs, latex, "Arclength convergence, set " + set, "speed evaluations per curve",
                                           "max relative error", note, conv, conv_all, "linespoints");
                     }};
            render(out, f, linetypes);
            index.push_back({f.name + ".png", "Arclength: max relative error against speed evaluations per curve, set " + set +
                                                  ", one panel per precision."});
        }
        if (!pareto_all.empty()) {
            const int n = int(precs.size());
            figure f{"pareto-" + set, 4.2 + 2.6 * n, 4.6, [&](bool latex) {
                         return log_panels(precs, latex, "Error against time, set " + set + ": each method's frontier; faint, its dominated settings",
                                           "median time per curve (ns)", "max relative error", "", pareto, pareto_all, "linespoints");
                     }};
            render(out, f, linetypes);
            index.push_back({f.name + ".png", "Arclength: max relative error against median time per curve, set " + set +
                                                  "; each method's non-dominated settings joined, the dominated ones faint."});
        }

        // Throughput at the recommended setting: CPU and GPU side by side.
        {
            std::map<std::string, std::vector<std::string>> tics;  // precision -> method labels
            bool any = false;
            for (const auto& p : precs) {
                std::ofstream cpu_d(data / ("throughput-" + set + "-" + p + "-cpu.dat")), gpu_d(data / ("throughput-" + set + "-" + p + "-gpu.dat"));
                int x = 0;
                for (const char* op : {"arclength", "inversion", "evaluation"})
                    for (const auto& m : methods) {
                        bool placed = false;
                        for (const char* b : {"cpu", "gpu"}) {
                            const auto& configs = configs_of(grouped, set, op, m, p, b);
                            if (configs.empty()) continue;
                            bool meets = false;
                            const json* r = recommended(configs, p, meets);
                            const double ips = num((*r)["throughput"]["items_per_second"]);
                            if (std::isnan(ips) || ips <= 0) continue;
                            (std::string(b) == "cpu" ? cpu_d : gpu_d) << (std::string(b) == "cpu" ? x - 0.2 : x + 0.2) << ' ' << ips << ' '
                                                                      << style_of(m, methods) << '\n';
                            placed = any = true;
                        }
                        if (placed) {
                            tics[p].push_back(m + (std::string(op) == "inversion" ? " (s->U)" : std::string(op) == "evaluation" ? " (eval)" : ""));
                            ++x;
                        }
                    }
                cpu_d << "NaN NaN 1\n";
                gpu_d << "NaN NaN 1\n";
            }
            if (any) {
                const int n = int(precs.size());
                // Room below the plots for the longest method label, rotated by `angle` degrees at
                // 8 points (about 0.06 in a character, in every terminal), so that none is cut off:
                // the plots keep their height and the figure grows.
                constexpr int angle = 50;
                std::size_t longest = 0;
                for (const auto& [p, t] : tics)
                    for (const auto& l : t) longest = std::max(longest, l.size());
                const double plots = 2.27, above = 0.67, below = 0.35 + 0.06 * std::sin(angle * std::numbers::pi / 180) * double(longest);
                const double height = std::max(4.2, plots + above + below);
                char margins[64];
                std::snprintf(margins, sizeof margins, "0.07,0.84,%.3f,%.3f", below / height, 1 - above / height);
                figure f{"throughput-" + set, 4.2 + 3.2 * n, height, [&, n, margins = std::string(margins)](bool latex) {
                             std::string s = "set logscale y\nset grid ytics lc rgb '#dddddd'\n" + decades("y", latex) +
                                             "set boxwidth 0.38 absolute\nset style fill solid 0.75 noborder\n";
                             s += "set multiplot layout 1," + std::to_string(n) + " margins " + margins + " spacing 0.06,0 title '" +
                                  label("Throughput at each method's recommended setting, set " + set) + "'\n";
                             for (int i = 0; i < n; ++i) {
                                 const auto& t = tics[precs[i]];
                                 std::string xt = "set xtics (";
                                 for (std::size_t k = 0; k < t.size(); ++k)
                                     xt += std::string(k ? ", " : "") + "'" + label(t[k]) + "' " + std::to_string(k);
                                 s += xt + ") rotate by " + std::to_string(angle) + " right font ',8'\n";
                                 s += "set xrange [-0.7:" + std::to_string(double(t.size()) - 0.3) + "]\n";
                                 s += "set title '" + precs[i] + "'\n" +
                                      (i == 0 ? "set ylabel 'items per second (curves or queries)'\n" : "unset ylabel\n");
                                 s += (i + 1 == n ? "set key at screen 0.855,0.84 left top Left reverse box opaque\n" : "unset key\n");
                                 const std::string base = "'data/throughput-" + set + "-" + precs[i];
                                 s += "plot " + base + "-cpu.dat' using 1:2:3 with boxes lc variable fs solid 0.8 noborder notitle, " + base +
                                      "-gpu.dat' using 1:2:3 with boxes lc variable fs pattern 2 border notitle";
                                 if (i + 1 == n)
                                     s += ", NaN with boxes fs solid 0.8 noborder lc rgb '#777777' title 'cpu', NaN with boxes fs pattern 2 "
                                          "border lc rgb '#777777' title 'gpu'";
                                 s += "\n";
                             }
                             return s + "unset multiplot\n";
                         }};
                render(out, f, linetypes);
                index.push_back({f.name + ".png", "Items per second of every method at its recommended setting, set " + set +
                                                      ", CPU (solid) and GPU (hatched) side by side."});
            }
        }

        // Calibration: the estimate against the true error, curve by curve.
        {
            std::map<std::string, std::vector<series>> cal;
            std::map<std::string, std::pair<double, double>> range;  // per precision, over both axes
            std::vector<series> cal_all;
            for (const auto& p : precs)
                for (const auto& m : methods) {
                    const auto& configs = configs_of(grouped, set, "arclength", m, p, "cpu");
                    std::vector<std::pair<double, double>> pts;
                    for (const json* r : configs) {
                        const json& e = (*r)["error"];
                        if (!e.contains("estimate") || !e["estimate"].contains("points")) continue;
                        for (const auto& q : e["estimate"]["points"]) {
                            const double t = num(q[0]), est = num(q[1]);
                            if (!(t > 0 && est > 0)) continue;
                            pts.emplace_back(t, est);
                            auto& [lo, hi] = range.try_emplace(p, INFINITY, 0.0).first->second;
                            lo = std::min({lo, t, est});
                            hi = std::max({hi, t, est});
                        }
                    }
                    if (pts.empty()) continue;
                    const std::string file = "data/calibration-" + set + "-" + p + "-" + m + ".dat";
                    std::ofstream d(out / file);
                    for (const auto& [t, est] : pts) d << t << ' ' << est << '\n';
                    series s{file, m, style_of(m, methods), false};
                    cal[p].push_back(s);
                    cal_all.push_back(s);
                }
            if (!cal_all.empty()) {
                const int n = int(precs.size());
                figure f{"calibration-" + set, 4.2 + 2.6 * n, 3.8, [&](bool latex) {
                             // The same decades on both axes, so that the diagonal is the diagonal.
                             auto same_decades = [&](const std::string& p) -> std::string {
                                 if (!range.count(p)) return "";
                                 const auto [lo, hi] = range.at(p);
                                 const int a = int(std::floor(std::log10(lo))), b = int(std::ceil(std::log10(hi)));
                                 const int step = std::max(1, (b - a + 5) / 6);  // at most about 7 labelled decades
                                 char cmd[160];
                                 std::snprintf(cmd, sizeof cmd, "set xrange [1e%d:1e%d]\nset yrange [1e%d:1e%d]\nset xtics 1e%d\nset ytics 1e%d\n", a, b, a,
                                               b, step, step);
                                 return cmd;
                             };
                             return log_panels(precs, latex, "Error estimates against the true error, set " + set + " (above the diagonal: a bound)",
                                               "true error |L - L_ref|", "returned error estimate", "set size square\n", cal, cal_all, "points",
                                               same_decades, ", x with lines lc rgb '#555555' dt 3 lw 1 title 'estimate = true error'");
                         }};
                render(out, f, linetypes);
                index.push_back({f.name + ".png", "The returned error estimate against the true error, curve by curve, set " + set +
                                                      "; points above the diagonal are bounds, below it underestimates."});
            }
        }
    }

    // Kinetic control.
    if (fs::exists(kinetic_csv)) {
        std::ifstream in(kinetic_csv);
        std::string header;
        std::getline(in, header);
        std::map<std::string, int> col;
        {
            std::stringstream h(header);
            std::string c;
            int i = 1;
            while (std::getline(h, c, ',')) col[c] = i++;
        }
        const bool angles = col.count("a1") && col.count("a2") && col.count("a3");
        if (col.count("t") && col.count("s") && col.count("x") && col.count("y") && col.count("speed")) {
            std::string k;  // the path in a gnuplot single-quoted string: ' doubled
            for (char ch : fs::absolute(kinetic_csv).string()) k += ch == '\'' ? std::string("''") : std::string(1, ch);
            auto c = [&](const char* name) { return std::to_string(col[name]); };
            figure f{"kinetic", 9.0, angles ? 6.6 : 3.6, [&](bool latex) {
                         (void)latex;
                         std::string s = "set datafile separator ','\nset grid lc rgb '#dddddd'\n";
                         s += std::string("set multiplot layout ") + (angles ? "2,2" : "1,3") +
                              " title 'Kinetic control: the path at equal time steps, distance, speed and orientation'\n";
                         s += "set title 'path (x-y), a mark every 10 frames'\nset xlabel 'x'\nset ylabel 'y'\nset size ratio -1\nunset key\n";
                         s += "plot '" + k + "' using " + c("x") + ":" + c("y") + " every ::1 with lines lc rgb '#999999', '' using " + c("x") +
                              ":" + c("y") + " every 10::1 with points pt 7 ps 0.5 lc rgb '#0072B2'\n";
                         s += "set size noratio\nset xlabel 't'\nset title 'distance s(t)'\nset ylabel 's'\n";
                         s += "plot '" + k + "' using " + c("t") + ":" + c("s") + " every ::1 with lines lw 1.6 lc rgb '#0072B2'\n";
                         s += "set title 'speed ds/dt'\nset ylabel 'speed'\n";
                         s += "plot '" + k + "' using " + c("t") + ":" + c("speed") + " every ::1 with lines lw 1.6 lc rgb '#D55E00'\n";
                         if (angles) {
                             s += "set title 'orientation angles'\nset ylabel 'degrees'\nset key top left\n";
                             s += "plot '" + k + "' using " + c("t") + ":" + c("a1") + " every ::1 with lines lw 1.6 lc rgb '#009E73' title 'a1', '' using " +
                                  c("t") + ":" + c("a2") + " every ::1 with lines lw 1.6 lc rgb '#CC79A7' title 'a2', '' using " + c("t") + ":" +
                                  c("a3") + " every ::1 with lines lw 1.6 lc rgb '#E69F00' title 'a3'\n";
                         }
                         return s + "unset multiplot\n";
                     }};
            render(out, f, linetypes);
            index.push_back({"kinetic.png", std::string("Kinetic control: the path with a mark every tenth frame of equal time steps "
                                                        "(ease-in and ease-out show as spacing), s(t), the speed") +
                                                (angles ? " and the three orientation angles." : ".")});
        }
    }
    return index;
}

}  // namespace arcbench::reports
