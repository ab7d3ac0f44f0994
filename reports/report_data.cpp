// report_data.cpp: see report_data.hpp.
#include "report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <set>

namespace arcbench::reports {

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

std::string setting(const json& r) {
    const std::string name = r.value("parameter_name", std::string("-"));
    if (name == "-") return "-";
    const double p = num(r["parameter"]);
    return name + "=" + (name == "n" ? std::to_string(static_cast<long long>(p)) : sci(p));
}

double ns_per_item(const json& r) {
    const double ips = r.contains("throughput") ? num(r["throughput"]["items_per_second"]) : std::nan("");
    return ips > 0 ? 1e9 / ips : std::numeric_limits<double>::quiet_NaN();
}

double max_error(const json& r) { return num(r["error"]["relative"]["max"]); }

group_key key_of(const json& r) {
    return {r["curve_set"], r["operation"], r["method"], r["precision"], r["backend"]};
}

std::map<group_key, std::vector<const json*>> group_results(const std::vector<json>& results) {
    std::map<group_key, std::vector<const json*>> g;
    for (const auto& r : results) g[key_of(r)].push_back(&r);
    return g;
}

std::vector<double> accuracy_targets(const std::string& precision) {
    if (precision == "float") return {1e-3, 1e-5, 1e-6};
    return {1e-6, 1e-9, 1e-12};
}

double recommended_target(const std::string& precision) { return precision == "float" ? 1e-5 : 1e-9; }

namespace {
// Time first; where none was measured, after every timed one, by evaluations.
bool faster(const json* a, const json* b) {
    const double ta = ns_per_item(*a), tb = ns_per_item(*b);
    if (std::isnan(ta) != std::isnan(tb)) return !std::isnan(ta);
    if (!std::isnan(ta) && ta != tb) return ta < tb;
    const double ea = num((*a)["work"]["evaluations_per_item"]), eb = num((*b)["work"]["evaluations_per_item"]);
    if (std::isnan(ea) != std::isnan(eb)) return !std::isnan(ea);
    return !std::isnan(ea) && ea < eb;
}
}  // namespace

const json* cheapest_meeting(const std::vector<const json*>& configs, double target) {
    const json* best = nullptr;
    for (const json* r : configs)
        if (max_error(*r) <= target && (!best || faster(r, best))) best = r;
    return best;
}

const json* recommended(const std::vector<const json*>& configs, const std::string& precision, bool& meets) {
    if (const json* r = cheapest_meeting(configs, recommended_target(precision))) {
        meets = true;
        return r;
    }
    meets = false;
    const json* best = nullptr;
    for (const json* r : configs)
        if (!best || max_error(*r) < max_error(*best) || (max_error(*r) == max_error(*best) && faster(r, best))) best = r;
    return best;
}

namespace {
const std::vector<std::string>& known_methods() {
    static const std::vector<std::string> m = {
        "simpson", "simpson-quartic", "chord", "chord-richardson", "gauss", "gauss-legendre-bounded", "gauss-legendre",
        "gauss-legendre-estimated", "romberg", "chord-wang", "bisection", "newton", "table", "itp", "wang-table", "horner", "bisection/gauss-legendre-bounded",
        "newton/gauss-legendre-bounded", "table/gauss-legendre-bounded", "itp/gauss-legendre-bounded", "chebyshev"};
    return m;
}
}  // namespace

std::vector<std::string> ordered_methods(const std::vector<json>& results) {
    std::set<std::string> present, others;
    for (const auto& r : results) present.insert(r["method"].get<std::string>());
    std::vector<std::string> out;
    for (const auto& m : known_methods())
        if (present.count(m)) out.push_back(m);
    for (const auto& m : present)
        if (std::find(known_methods().begin(), known_methods().end(), m) == known_methods().end()) others.insert(m);
    out.insert(out.end(), others.begin(), others.end());
    return out;
}

int style_of(const std::string& method, const std::vector<std::string>& ordered) {
    // Known methods keep their place in the known list whatever else the run holds, so that a
    // method has the same style in every report; other names follow.
    const auto& k = known_methods();
    const auto it = std::find(k.begin(), k.end(), method);
    if (it != k.end()) return int(it - k.begin()) + 1;
    int extra = 0;
    for (const auto& m : ordered)
        if (std::find(k.begin(), k.end(), m) == k.end()) {
            ++extra;
            if (m == method) break;
        }
    return int(k.size()) + extra;
}

namespace {
// Okabe and Ito's colour-blind-safe palette, then Tol's muted scheme, then greys, then one of
// Tol's vibrant scheme: one per known method (report_data_test).
const char* const colors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#882255", "#117733",
                              "#332288", "#999933", "#AA4499", "#44AA99", "#CC6677", "#DDAA33", "#666666", "#BBBBBB", "#444444",
                              "#88CCEE", "#DDCC77", "#EE3377"};
const int points[] = {7, 5, 9, 11, 13, 6, 4, 8, 10, 12, 1, 2, 3, 7, 5, 9, 11, 13, 4, 6, 8};
static_assert(std::size(colors) == std::size(points));
}  // namespace

std::string color_of(int style) { return colors[(style - 1) % int(std::size(colors))]; }

std::string linetype_definitions(const std::vector<std::string>& ordered) {
    int last = int(known_methods().size());
    for (const auto& m : ordered) last = std::max(last, style_of(m, ordered));
    std::string s;
    for (int i = 1; i <= last; ++i) {
        const int c = (i - 1) % int(std::size(colors));
        s += "set linetype " + std::to_string(i) + " lc rgb '" + colors[c] + "' lw 1.6 pt " + std::to_string(points[c]) + " ps 0.7\n";
    }
    return s;
}

std::vector<std::string> curve_sets(const std::vector<json>& results) {
    std::vector<std::string> out;
    for (const auto& r : results) {
        const std::string s = r["curve_set"];
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
    return out;
}

std::vector<std::string> precisions(const std::vector<json>& results) {
    std::vector<std::string> out;
    for (const char* p : {"float", "double"})
        for (const auto& r : results)
            if (r["precision"] == p) {
                out.push_back(p);
                break;
            }
    return out;
}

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

}  // namespace arcbench::reports
