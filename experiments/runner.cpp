// runner.cpp: see runner.hpp.
#include "runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <exception>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arcbench/batch.hpp"
#include "arcbench/curve_file.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/engine.hpp"
#include "arcbench/gpu/vulkan_engine.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/reference.hpp"
#include "scoring.hpp"

#include "arcbench_provenance.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The engine of a backend for this run (shared_engine): the CPU one with the run's threads; the
// Vulkan one on the device arcbench picks, ARCBENCH_VULKAN_DEVICE overrides.  A machine without
// a Vulkan device makes a configuration with backend "gpu" fail with gpu_error: a clear message
// and exit code 2.
engine& engine_of(backend b, int threads) { return shared_engine(b, "", threads); }

std::string gpu_device_name() {
    try {
        return gpu::vulkan_context("").info().name;
    } catch (const gpu::gpu_error& e) {
        return std::string("none (") + e.what() + ")";
    }
}

std::vector<spline<double, 3>> materialize(const curve_set_spec& cs) {
    std::vector<spline<double, 3>> out;
    if (cs.kind == curve_set_kind::random_bezier) {
        for (const auto& c : random_beziers(cs.seed, std::size_t(cs.count), cs.box)) out.push_back(spline<double, 3>{{c}});
    } else if (cs.kind == curve_set_kind::catmull_rom || cs.kind == curve_set_kind::kochanek_bartels) {
        for (auto& p : random_paths(cs.seed, std::size_t(cs.count), std::size_t(cs.keys), cs.kind == curve_set_kind::kochanek_bartels))
            out.push_back(p.curve);
    } else if (cs.kind == curve_set_kind::hard) {
        for (auto& h : hard_curves()) out.push_back(h.curve);
    } else {
        for (auto& c : load_curve_file(cs.path).curves) out.push_back(c.curve);
    }
    return out;
}

}  // namespace

namespace {

struct measurement {
    explicit measurement(precision_kind p) : errors(epsilon_of(p)) {}
    error_tally errors;  // scoring.hpp
    double evaluations = 0, iterations = 0;
    long long items = 0, not_converged = 0;
};

// The methods whose estimates the report's calibration figure draws curve by curve: those that
// stop on their estimate (sized by a tolerance) and those whose estimate is a proven bound.
bool calibrated(arclength_method m) { return takes_tolerance(m) || returns_error_bound(m); }

template <class F>
json time_it(F&& body, long long repetitions, long long items) {
    std::vector<double> rates;
    for (long long r = 0; r < repetitions; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rates.push_back(s > 0 ? double(items) / s : 0.0);
    }
    std::sort(rates.begin(), rates.end());
    return json{{"items_per_second", rates[(rates.size() - 1) / 2]}, {"min", rates.front()}, {"max", rates.back()},
                {"repetitions", repetitions}};
}

template <class Real>
json run_arclength(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads, measurement& m) {
    arclength_options<Real> o;
    o.method = c.length_method;
    if (c.parameter_name == parameter_kind::n) o.n = int(c.parameter);
    else o.tol = {Real(c.parameter), Real(0)};
    std::vector<spline<Real, 3>> splines;
    for (const auto& sp : curves) splines.push_back(sp.template cast<Real>());
    engine& device = engine_of(c.where, threads);
    std::vector<quadrature_result<Real>> out;
    auto body = [&] { out = spline_lengths<Real>(device, splines, o); };
    body();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        m.evaluations += double(out[i].evaluations);
        m.not_converged += severity(out[i].status) > 0;
        const long double ref = static_cast<long double>(reference_spline_length(splines[i].template cast<double>()));
        const long double estimate = static_cast<long double>(out[i].error_estimate);
        m.errors.add_length(static_cast<long double>(out[i].value), ref, &estimate, calibrated(o.method));
    }
    m.items = (long long)curves.size();
    return time_it(body, reps, m.items);
}

// Reference inverses U_ref with s_ref(0, U_ref) = s, cached across the configurations of one run
// by their exact inputs: every coefficient of the spline and the distance, never by a position
// in a list (so the order in which configurations run, resumed or sharded, cannot change them).
using inverse_key = std::pair<std::vector<double>, double>;
const reference_real& reference_inverse_of(const spline<double, 3>& curve, double s) {
    static std::map<inverse_key, reference_real> cache;
    inverse_key key;
    for (const auto& seg : curve.segments)
        for (const auto& p : seg.p) key.first.insert(key.first.end(), {p[0], p[1], p[2]});
    key.second = s;
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(std::move(key), reference_spline_inverse(curve, reference_real(s))).first;
    return it->second;
}

// The distances every inversion configuration of a curve answers, whatever its method and
// tolerance: s_j = f_j L_ref, f_j = (j + 1/2) / q, with L_ref the 50-digit length of the curve as
// the configuration's precision holds it, rounded once to that precision.
template <class Real>
std::vector<Real> query_distances(const reference_real& L, long long q) {
    std::vector<Real> out(static_cast<std::size_t>(q));
    for (long long j = 0; j < q; ++j)
        out[std::size_t(j)] = Real(static_cast<double>(L * (reference_real(j) + reference_real(0.5)) / reference_real(q)));
    return out;
}

// Each answer U to the distance s_j is scored by its true distance error |s_ref(U_ref, U)|
// (s_ref(0, U_ref) = s_j to 45 digits) and its parameter error (error_tally, scoring.hpp).  What a
// user pays for the answers is counted in full: the timed work is every curve's set-up (in
// parallel over the run's threads, as the queries are) and then the queries, so items per second
// are queries per second with the set-up amortized over the configuration's queries per curve;
// the set-up's and the queries' own rates are recorded beside it.  Evaluations per item include
// the set-up's, likewise amortized.
template <class Real>
json run_inversion(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads, measurement& m) {
    inversion_options<Real> o;
    o.method = c.inverse_method;
    o.quadrature = c.quadrature;
    o.tol = {Real(c.parameter), Real(0)};
    std::vector<spline<Real, 3>> cast;
    std::vector<spline<double, 3>> widened;
    std::vector<reference_real> lengths;  // L_ref of each curve as this precision holds it
    for (const auto& s : curves) {
        cast.push_back(s.template cast<Real>());
        widened.push_back(cast.back().template cast<double>());
        lengths.push_back(reference_spline_length(widened.back()));
    }
    const long long q = c.queries;
    std::vector<inversion_result<Real>> out(curves.size() * std::size_t(q));
    std::vector<std::uint32_t> index;
    std::vector<Real> distances;
    for (std::size_t i = 0; i < curves.size(); ++i)
        for (Real s : query_distances<Real>(lengths[i], q)) {
            index.push_back(std::uint32_t(i));
            distances.push_back(s);
        }
    std::vector<std::optional<arclength_inverse<Real, 3>>> inv(curves.size());
    std::vector<const arclength_inverse<Real, 3>*> views(curves.size());
    const int team = batch_threads(threads);
    // (an exception must not leave the OpenMP region, which would end the program: the first
    // curve's that failed is rethrown after it)
    std::vector<std::exception_ptr> failed(curves.size());
    auto setup = [&] {
#pragma omp parallel for num_threads(team) schedule(dynamic)
        for (std::size_t i = 0; i < curves.size(); ++i) {
            try {
                inv[i].emplace(cast[i], o);
            } catch (...) {
                failed[i] = std::current_exception();
            }
        }
        for (const auto& e : failed)
            if (e) std::rethrow_exception(e);
        for (std::size_t i = 0; i < curves.size(); ++i) views[i] = &*inv[i];
    };
    // Either engine answers the same queries from the same set-up; the Vulkan engine counts no
    // iterations (-1), so iterations_per_item is 0 for gpu configurations.
    engine& device = engine_of(c.where, threads);
    auto answer = [&] { device.invert(std::span<const arclength_inverse<Real, 3>* const>(views), index, distances, o.method, out); };
    setup();
    answer();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const reference_real& L = lengths[i];
        m.evaluations += double(inv[i]->setup_evaluations());
        for (long long j = 0; j < q; ++j) {
            const std::size_t k = i * std::size_t(q) + std::size_t(j);
            const auto& r = out[k];
            m.errors.add_inverse(widened[i], reference_inverse_of(widened[i], double(distances[k])), double(r.U), L);
            m.evaluations += double(r.evaluations);
            m.iterations += double(std::max(0, r.iterations));
            m.not_converged += !r.met_tolerance;
        }
    }
    m.items = (long long)out.size();
    std::vector<double> setup_rates, query_rates;
    const auto seconds = [](auto&& body) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    json timing = time_it(
        [&] {
            const double a = seconds(setup), b = seconds(answer);
            setup_rates.push_back(a > 0 ? double(curves.size()) / a : 0.0);
            query_rates.push_back(b > 0 ? double(m.items) / b : 0.0);
        },
        reps, m.items);
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[(v.size() - 1) / 2];
    };
    timing["setup_curves_per_second"] = median(setup_rates);
    timing["queries_alone_per_second"] = median(query_rates);
    return timing;
}

template <class Real>
json run_evaluation(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads, measurement& m) {
    std::vector<curve_record<Real>> records;
    std::vector<std::uint32_t> index;
    std::vector<Real> u;
    std::vector<std::size_t> first(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i) {
        first[i] = records.size();
        for (const auto& s : curves[i].segments) records.push_back(curve_record<Real>::from(s.template cast<Real>()));
        const std::size_t n = curves[i].size();
        for (long long j = 0; j < c.queries; ++j) {
            const double U = double(n) * double(j) / double(std::max<long long>(1, c.queries - 1));
            const auto at = locate(U, n);
            index.push_back(std::uint32_t(first[i] + at.segment));
            u.push_back(Real(at.u));
        }
    }
    std::vector<point_record<Real>> out(u.size());
    engine& device = engine_of(c.where, threads);
    auto body = [&] { device.evaluate(std::span<const curve_record<Real>>(records), index, u, 0, out); };
    body();
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto seg = records[index[k]].to_cubic().template cast<double>().template cast<reference_real>();
        const auto p = seg.position(reference_real(double(u[k])));
        double scale = 0;
        for (const auto& q : records[index[k]].p)
            for (int d = 0; d < 3; ++d) scale = std::max(scale, std::fabs(double(q[d])));
        const double e = std::sqrt(std::pow(double(p[0]) - double(out[k].x), 2) + std::pow(double(p[1]) - double(out[k].y), 2) +
                                   std::pow(double(p[2]) - double(out[k].z), 2));
        m.errors.add_point(e, scale);
    }
    m.evaluations = double(out.size());
    m.items = (long long)out.size();
    return time_it(body, reps, m.items);
}

json run_one(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads) {
    measurement m(c.precision);
    json timing;
    const bool f = c.precision == precision_kind::float32;
    if (c.operation == operation_kind::arclength) timing = f ? run_arclength<float>(c, curves, reps, threads, m) : run_arclength<double>(c, curves, reps, threads, m);
    else if (c.operation == operation_kind::inversion) timing = f ? run_inversion<float>(c, curves, reps, threads, m) : run_inversion<double>(c, curves, reps, threads, m);
    else timing = f ? run_evaluation<float>(c, curves, reps, threads, m) : run_evaluation<double>(c, curves, reps, threads, m);
    const double items = double(std::max<long long>(1, m.items));
    const json error = m.errors.to_json(c.operation == operation_kind::arclength && returns_error_bound(c.length_method));
    return json{{"key", c.key()},
                {"curve_set", c.curve_set},
                {"operation", to_string(c.operation)},
                {"method", c.method},
                {"parameter_name", to_string(c.parameter_name)},
                {"parameter", c.parameter},
                {"precision", to_string(c.precision)},
                {"backend", to_string(c.where)},
                {"items", m.items},
                {"error", error},
                {"work", {{"evaluations_per_item", m.evaluations / items}, {"iterations_per_item", m.iterations / items}}},
                {"not_converged", m.not_converged},
                {"throughput", timing}};
}

std::string machine_description() {
    std::ifstream cpu("/proc/cpuinfo");
    std::string line, model = "unknown";
    while (std::getline(cpu, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    char host[256] = "unknown";
    gethostname(host, sizeof host);
    return std::string(host) + ", " + model + ", " + std::to_string(omp_get_num_procs()) + " cores";
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

// What produced a result.  The fields that decide whether results are comparable (identity)
// exclude the date, the machine and the device, which the report shows but which do not change
// what the code computes.
json identity() {
    return json{{"git_revision", ARCBENCH_GIT_REVISION}, {"dirty", ARCBENCH_GIT_DIRTY},   {"version", ARCBENCH_VERSION},
                {"compiler", ARCBENCH_COMPILER},        {"flags", ARCBENCH_COMPILE_FLAGS}, {"reference", reference_version}};
}

std::string describe_identity(const json& id) {
    if (!id.is_object()) return "an unrecorded revision";
    std::string s = "revision " + id.value("git_revision", std::string("?"));
    if (id.value("dirty", false)) s += " (with uncommitted changes)";
    return s + ", " + id.value("compiler", std::string("?")) + ", reference '" + id.value("reference", std::string("?")) + "'";
}

json identity_of(const json& result) {
    if (!result.contains("provenance") || !result["provenance"].is_object()) return json();
    json id = result["provenance"];
    for (const char* k : {"date", "machine", "device"}) id.erase(k);
    return id;
}

// Valid result lines of a results file (a torn last line is dropped).
std::vector<json> read_results(const fs::path& file) {
    std::vector<json> out;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        try {
            json j = json::parse(line);
            if (j.contains("key")) out.push_back(std::move(j));
        } catch (const json::exception&) {
        }
    }
    return out;
}

void write_results(const fs::path& file, const std::vector<json>& results) {
    const fs::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp);
        for (const auto& r : results) out << r.dump() << '\n';
    }
    fs::rename(tmp, file);
}

}  // namespace

engine& shared_engine(backend b, const std::string& device, int threads) {
    static std::mutex m;
    static std::map<std::tuple<backend, std::string, int>, std::unique_ptr<engine>> open;
    const std::lock_guard<std::mutex> lock(m);
    auto& e = open[{b, b == backend::cpu ? std::string() : device, b == backend::cpu ? threads : 0}];
    if (!e) e = gpu::open_engine(b, device, threads);
    return *e;
}

json current_provenance(const std::string& device) {
    json p = identity();
    p["machine"] = machine_description();
    p["device"] = device.empty() ? gpu_device_name() : device;
    p["date"] = utc_now();
    return p;
}

void run_experiment(const experiment& ex, const run_options& opt) {
    if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards) throw input_error("option --shard: expected K/N with 1 <= K <= N");
    const fs::path dir(opt.out);
    const fs::path results_file = dir / "results.jsonl";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw input_error("option --out: cannot create " + dir.string() + ": " + ec.message());
    std::vector<json> done;
    const json current = identity();
    if (fs::exists(results_file)) {
        if (!opt.resume)
            throw input_error(results_file.string() + ": results already exist; pass --resume to continue them, or another --out");
        done = read_results(results_file);
        // Results of another revision, compiler, flags or reference are never mixed with this
        // one's: refused, or with --rerun-stale moved to results.stale.jsonl and recomputed.
        std::vector<json> fresh, stale;
        for (auto& r : done) (identity_of(r) == current ? fresh : stale).push_back(std::move(r));
        if (!stale.empty()) {
            if (!opt.rerun_stale)
                throw input_error(results_file.string() + ": " + std::to_string(stale.size()) + " of its results were computed by " +
                                  describe_identity(identity_of(stale.front())) + ", not by this program (" +
                                  describe_identity(current) +
                                  "); pass --rerun-stale to set them aside in results.stale.jsonl and recompute them, or use another --out");
            std::ofstream keep(dir / "results.stale.jsonl", std::ios::app);
            for (const auto& r : stale) keep << r.dump() << '\n';
        }
        done = std::move(fresh);
        write_results(results_file, done);  // drops a torn last line (and stale ones) before appending
    }
    std::set<std::string> finished;
    for (const auto& r : done) finished.insert(r["key"].get<std::string>());
    if (const char* env = std::getenv("ARCBENCH_REFERENCE_CACHE"))
        set_reference_cache_file(env);
    else
        set_reference_cache_file((dir / "reference-cache.txt").string());

    json provenance = current_provenance();
    json meta{{"experiment", ex.file},
              {"name", ex.name},
              {"machine", provenance["machine"]},
              {"device", provenance["device"]},
              {"date", provenance["date"]},
              {"provenance", current},
              {"shard", std::to_string(opt.shard) + "/" + std::to_string(opt.shards)},
              {"threads", batch_threads(opt.threads)}};
    std::ofstream(dir / "run.json") << meta.dump(2) << '\n';

    const auto all = ex.configurations();
    std::vector<configuration> todo;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (int(i % std::size_t(opt.shards)) == opt.shard - 1 && !finished.count(all[i].key())) todo.push_back(all[i]);

    std::map<std::string, std::vector<spline<double, 3>>> sets;
    for (const auto& cs : ex.curve_sets) sets[cs.name] = materialize(cs);

    std::ofstream out(results_file, std::ios::app);
    const bool tty = isatty(STDERR_FILENO);
    // Fault injection for the resume test: ARCBENCH_CRASH_AFTER=N writes N results and half of
    // the next line, then exits at once, as a kill -9 in the middle of a write would.
    const char* crash_env = std::getenv("ARCBENCH_CRASH_AFTER");
    const long crash_after = crash_env ? std::strtol(crash_env, nullptr, 10) : -1;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < todo.size(); ++i) {
        json r = run_one(todo[i], sets.at(todo[i].curve_set), ex.repetitions, opt.threads);
        provenance["date"] = utc_now();
        r["provenance"] = provenance;
        if (crash_after >= 0 && long(i) == crash_after) {
            const std::string text = r.dump();
            out << text.substr(0, text.size() / 2);
            out.flush();
            std::_Exit(137);
        }
        out << r.dump() << '\n';
        out.flush();
        if (tty) {
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double left = elapsed / double(i + 1) * double(todo.size() - i - 1);
            const int width = 30, filled = int(width * double(i + 1) / double(todo.size()));
            std::fprintf(stderr, "\r[%s%s] %zu/%zu configurations, %.0f s left   ", std::string(filled, '#').c_str(),
                         std::string(width - filled, '.').c_str(), i + 1, todo.size(), left);
        }
    }
    if (tty) std::fprintf(stderr, "\n");
}

void merge_results(const std::vector<std::string>& shard_dirs, const std::string& out) {
    std::map<std::string, json> by_key;
    json meta;
    for (const auto& d : shard_dirs) {
        const fs::path file = fs::path(d) / "results.jsonl";
        if (!fs::exists(file)) throw input_error(file.string() + ": no results to merge");
        for (auto& r : read_results(file)) {
            const std::string k = r["key"];
            if (by_key.count(k)) throw input_error(file.string() + ": configuration '" + k + "' is in two shards");
            if (!by_key.empty() && identity_of(r) != identity_of(by_key.begin()->second))
                throw input_error(file.string() + ": configuration '" + k + "' was computed by " + describe_identity(identity_of(r)) +
                                  ", another configuration by " + describe_identity(identity_of(by_key.begin()->second)) +
                                  "; shards of different programs are not merged");
            by_key.emplace(k, std::move(r));
        }
        if (meta.is_null()) {
            std::ifstream m(fs::path(d) / "run.json");
            if (m) meta = json::parse(m, nullptr, false);
        }
    }
    fs::create_directories(out);
    std::vector<json> results;
    for (auto& [k, r] : by_key) results.push_back(r);
    write_results(fs::path(out) / "results.jsonl", results);
    if (meta.is_object()) {
        meta["shard"] = "merged from " + std::to_string(shard_dirs.size()) + " shards";
        std::ofstream(fs::path(out) / "run.json") << meta.dump(2) << '\n';
    }
}

}  // namespace arcbench
