// score.cpp: see score.hpp.
#include "score.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcbench/curve_file.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/input_limits.hpp"
#include "arcbench/reference.hpp"
#include "runner.hpp"
#include "scoring.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct csv_row {
    long line;
    std::vector<std::string> fields;
};

// A results file: its header and its rows, each with its line number.
struct csv_file {
    std::string path;
    std::vector<std::string> header;
    std::vector<csv_row> rows;

    int column(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : int(it - header.begin());
    }
    std::string at(const csv_row& r) const { return path + ":" + std::to_string(r.line); }
};

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = std::min(line.find(',', start), line.size());
        std::string f = line.substr(start, end - start);
        const auto first = f.find_first_not_of(" \t"), last = f.find_last_not_of(" \t");
        out.push_back(first == std::string::npos ? std::string() : f.substr(first, last - first + 1));
        if (end == line.size()) return out;
        start = end + 1;
    }
}

// Reads a CSV file whose header holds every `required` column and otherwise only `optional`
// ones, each once; every row has the header's number of fields.  Blank lines are skipped.
csv_file read_csv(const std::string& path, const std::vector<std::string>& required, const std::vector<std::string>& optional) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error(path + ": cannot open the results file");
    csv_file f{path, {}, {}};
    const std::string expected = "expected the columns " + join(required) + (optional.empty() ? "" : " and optionally " + join(optional));
    std::string line;
    long n = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (line.find('"') != std::string::npos)
            throw input_error(path + ":" + std::to_string(n) + ": quoted fields are not supported (curve names and numbers need none)");
        auto fields = split(line);
        if (!header) {
            header = true;
            std::set<std::string> seen;
            for (const auto& h : fields) {
                if (std::find(required.begin(), required.end(), h) == required.end() &&
                    std::find(optional.begin(), optional.end(), h) == optional.end())
                    throw input_error(path + ":" + std::to_string(n) + ": unknown column '" + h + "' (" + expected + ")");
                if (!seen.insert(h).second) throw input_error(path + ":" + std::to_string(n) + ": column '" + h + "' appears twice");
            }
            for (const auto& r : required)
                if (!seen.count(r)) throw input_error(path + ":" + std::to_string(n) + ": no column '" + r + "' (" + expected + ")");
            f.header = std::move(fields);
            continue;
        }
        if (fields.size() != f.header.size())
            throw input_error(path + ":" + std::to_string(n) + ": " + std::to_string(fields.size()) + " fields, but the header has " +
                              std::to_string(f.header.size()) + " (" + join(f.header) + ")");
        if (static_cast<long long>(f.rows.size()) >= distances_limit.maximum)
            check_size(path + ":" + std::to_string(n), "rows", static_cast<long long>(f.rows.size()) + 1, distances_limit);
        f.rows.push_back({n, std::move(fields)});
    }
    if (!header) throw input_error(path + ": the file is empty (" + expected + ", then one row per result)");
    if (f.rows.empty()) throw input_error(path + ": no rows after the header");
    return f;
}

// The number in a row's column: finite, and positive or non-negative where asked.
enum class sign { any, non_negative, positive };
double number(const csv_file& f, const csv_row& r, int column, sign s = sign::any) {
    const std::string& text = r.fields[std::size_t(column)];
    const std::string where = f.at(r) + ": column " + f.header[std::size_t(column)];
    if (text.empty()) throw input_error(where + " is empty (an optional column is filled on every row)");
    double x = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec == std::errc::result_out_of_range) throw input_error(where + ": '" + text + "' is out of the range of double");
    if (ec != std::errc() || end != text.data() + text.size()) throw input_error(where + ": '" + text + "' is not a number");
    if (!std::isfinite(x)) throw input_error(where + ": '" + text + "' is not a finite number");
    if (s == sign::non_negative && x < 0) throw input_error(where + ": " + text + " is negative");
    if (s == sign::positive && !(x > 0)) throw input_error(where + ": " + text + " is not positive");
    return x;
}

// The --precision the scored program ran in (checked before: float or double).
precision_kind precision_of(const std::string& precision) { return precision == "float" ? precision_kind::float32 : precision_kind::float64; }

// The record's throughput from the ns per item the program reported (none: null).
json throughput_of(std::vector<double> ns) {
    if (ns.empty())
        return json{{"items_per_second", nullptr}, {"min", nullptr}, {"max", nullptr}, {"repetitions", 0}, {"source", "not reported"}};
    std::sort(ns.begin(), ns.end());
    return json{{"items_per_second", 1e9 / ns[(ns.size() - 1) / 2]},
                {"min", 1e9 / ns.back()},
                {"max", 1e9 / ns.front()},
                {"repetitions", 1},
                {"source", "reported by the program: 1e9 / the median ns per item, min and max from its extremes"}};
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / double(v.size());
}

struct scoring {
    const score_options& o;
    const curve_set& curves;
    std::map<std::string, std::size_t> index;  // curve name -> position in the file
    std::vector<std::optional<reference_real>> lengths;

    const reference_real& length_of(std::size_t i) {
        if (!lengths[i]) lengths[i] = reference_spline_length(curves.curves[i].curve);
        return *lengths[i];
    }

    std::size_t curve_of(const csv_file& f, const csv_row& r) const {
        const std::string& name = r.fields[std::size_t(f.column("curve"))];
        const auto it = index.find(name);
        if (it == index.end()) throw input_error(f.at(r) + ": column curve: unknown curve '" + name + "' (not in " + o.curves + ")");
        return it->second;
    }

    json record(const std::string& operation, const std::string& file, long long items, json error, std::vector<double> ns,
                const std::vector<double>& evaluations) const {
        std::string name = "-", key_parameter = "-";
        double value = 0;
        char b[64];
        if (o.tol) {
            name = "tol", value = *o.tol;
            std::snprintf(b, sizeof b, "tol=%.17g", value);
            key_parameter = b;
        } else if (o.n) {
            name = "n", value = double(*o.n);
            key_parameter = "n=" + std::to_string(*o.n);
        }
        const std::string set = o.set.empty() ? fs::path(o.curves).stem().string() : o.set;
        json provenance = current_provenance("external program");
        return json{{"key", set + "|" + operation + "|" + o.name + "|" + key_parameter + "|" + o.precision + "|external"},
                    {"curve_set", set},
                    {"operation", operation},
                    {"method", o.name},
                    {"parameter_name", name},
                    {"parameter", value},
                    {"precision", o.precision},
                    {"backend", "external"},
                    {"items", items},
                    {"error", std::move(error)},
                    {"work", {{"evaluations_per_item", evaluations.empty() ? json(nullptr) : json(mean(evaluations))},
                              {"iterations_per_item", nullptr}}},
                    {"not_converged", nullptr},  // another program's results carry no convergence flag
                    {"throughput", throughput_of(std::move(ns))},
                    {"scored", {{"curves", o.curves}, {operation == "arclength" ? "lengths" : "inverses", file}}},
                    {"provenance", std::move(provenance)}};
    }

    json score_lengths() {
        const csv_file f = read_csv(o.lengths, {"curve", "length"}, {"ns_per_curve", "error_estimate", "evaluations"});
        const int c_len = f.column("length"), c_ns = f.column("ns_per_curve"), c_est = f.column("error_estimate"),
                  c_ev = f.column("evaluations");
        std::vector<long> first(curves.curves.size(), 0);
        std::vector<double> value(curves.curves.size()), estimate_of(curves.curves.size()), ns, evaluations;
        for (const auto& r : f.rows) {
            const std::size_t i = curve_of(f, r);
            if (first[i])
                throw input_error(f.at(r) + ": curve '" + curves.curves[i].name + "' again (its row is line " + std::to_string(first[i]) +
                                  "; one row per curve)");
            first[i] = r.line;
            value[i] = number(f, r, c_len);
            if (c_ns >= 0) ns.push_back(number(f, r, c_ns, sign::positive));
            if (c_est >= 0) estimate_of[i] = number(f, r, c_est, sign::non_negative);
            if (c_ev >= 0) evaluations.push_back(number(f, r, c_ev, sign::positive));
        }
        std::vector<std::string> missing;
        for (std::size_t i = 0; i < first.size(); ++i)
            if (!first[i]) missing.push_back("'" + curves.curves[i].name + "'");
        if (!missing.empty()) {
            const std::size_t shown = std::min<std::size_t>(missing.size(), 5);
            std::string names;
            for (std::size_t k = 0; k < shown; ++k) names += (k ? ", " : "") + missing[k];
            if (shown < missing.size()) names += " and " + std::to_string(missing.size() - shown) + " more";
            throw input_error(o.lengths + ": no row for curve " + names + " of " + o.curves + " (one row per curve)");
        }
        error_tally errors(epsilon_of(precision_of(o.precision)));
        for (std::size_t i = 0; i < curves.curves.size(); ++i) {
            const long double estimate = estimate_of[i];
            errors.add_length(static_cast<long double>(value[i]), static_cast<long double>(length_of(i)), c_est >= 0 ? &estimate : nullptr,
                              c_est >= 0);
        }
        json error = errors.to_json(false);
        return record("arclength", o.lengths, (long long)curves.curves.size(), std::move(error), std::move(ns), evaluations);
    }

    json score_inverses() {
        const csv_file f = read_csv(o.inverses, {"curve", "s", "U"}, {"ns_per_query", "evaluations"});
        const int c_s = f.column("s"), c_u = f.column("U"), c_ns = f.column("ns_per_query"), c_ev = f.column("evaluations");
        struct query {
            std::size_t curve;
            double s, U;
            const csv_row* row;
        };
        std::vector<query> queries;
        std::vector<double> ns, evaluations;
        for (const auto& r : f.rows) {
            const std::size_t i = curve_of(f, r);
            const double s = number(f, r, c_s, sign::non_negative), U = number(f, r, c_u, sign::non_negative);
            const std::size_t segments = curves.curves[i].curve.size();
            if (U > double(segments))
                throw input_error(f.at(r) + ": column U: " + r.fields[std::size_t(c_u)] + " is beyond the curve's end (U is at most " +
                                  std::to_string(segments) + ", its number of segments)");
            if (c_ns >= 0) ns.push_back(number(f, r, c_ns, sign::positive));
            if (c_ev >= 0) evaluations.push_back(number(f, r, c_ev, sign::positive));
            queries.push_back({i, s, U, &r});
        }
        error_tally errors(epsilon_of(precision_of(o.precision)));
        for (const auto& q : queries) {
            const auto& sp = curves.curves[q.curve].curve;
            const reference_real& L = length_of(q.curve);
            reference_real s(q.s);
            if (s > L) {
                // A distance computed as f * L in double may round past L_ref by a few ulps.
                if (s > L * (1 + 4 * std::numeric_limits<double>::epsilon()))
                    throw input_error(f.at(*q.row) + ": column s: " + q.row->fields[std::size_t(c_s)] + " is beyond the length of curve '" +
                                      curves.curves[q.curve].name + "' (" + to_string(L, 17) + ")");
                s = L;
            }
            errors.add_inverse(sp, reference_spline_inverse(sp, s), q.U, L);
        }
        json error = errors.to_json(false);
        return record("inversion", o.inverses, (long long)queries.size(), std::move(error), std::move(ns), evaluations);
    }
};

}  // namespace

int score_results(const score_options& o) {
    if (o.name.empty() || o.name.find_first_of("|,\"\n") != std::string::npos)
        throw input_error("option --name: give the method's name (not empty, without '|', ',' or quotes)");
    if (o.set.find_first_of("|,\"\n") != std::string::npos) throw input_error("option --set: a set name has no '|', ',' or quotes");
    if (o.precision != "float" && o.precision != "double")
        throw input_error("option --precision: expected float or double, got '" + o.precision + "'");
    if (o.lengths.empty() && o.inverses.empty()) throw input_error("score: give --lengths FILE, --inverses FILE or both");
    if (o.tol && !(*o.tol > 0 && std::isfinite(*o.tol))) throw input_error("option --tol: must be a finite number > 0");
    if (o.n && *o.n <= 0) throw input_error("option --n: must be positive");
    const fs::path dir(o.out), results_file = dir / "results.jsonl";
    std::set<std::string> existing;
    if (fs::exists(results_file)) {
        if (!o.append)
            throw input_error(results_file.string() + ": results already exist; pass --append to add these to them, or another --out");
        std::ifstream in(results_file);
        std::string line;
        while (std::getline(in, line)) {
            const json j = json::parse(line, nullptr, false);
            if (j.is_object() && j.contains("key") && j["key"].is_string()) existing.insert(j["key"].get<std::string>());
        }
    }
    const curve_set file = load_curve_file(o.curves);
    scoring s{o, file, {}, std::vector<std::optional<reference_real>>(file.curves.size())};
    for (std::size_t i = 0; i < file.curves.size(); ++i) s.index.emplace(file.curves[i].name, i);
    std::vector<json> records;
    if (!o.lengths.empty()) records.push_back(s.score_lengths());
    if (!o.inverses.empty()) records.push_back(s.score_inverses());
    for (const auto& r : records)
        if (existing.count(r["key"].get<std::string>()))
            throw input_error(results_file.string() + ": already holds a result '" + r["key"].get<std::string>() +
                              "' (another --name, --set, --tol or --n, or another --out)");

    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw input_error("option --out: cannot create " + dir.string() + ": " + ec.message());
    {
        std::ofstream out(results_file, std::ios::app);
        for (const auto& r : records) out << r.dump() << '\n';
        out.flush();
        if (!out) throw input_error(results_file.string() + ": cannot write the results");
    }
    if (!fs::exists(dir / "run.json")) {
        json meta{{"name", o.name}, {"scored", records.front()["scored"]}, {"provenance", records.front()["provenance"]}};
        std::ofstream(dir / "run.json") << meta.dump(2) << '\n';
    }
    return int(records.size());
}

}  // namespace arcbench
