// runner.cpp: see runner.hpp.
#include "runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arcbench/batch.hpp"
#include "arcbench/curve_file.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/gpu/gpu_batch.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/reference.hpp"

#ifndef ARCBENCH_GIT_REVISION
#define ARCBENCH_GIT_REVISION "unknown"
#endif

namespace arcbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The Vulkan device of this run, opened at the first configuration with backend "gpu" (the
// device arcbench picks; ARCBENCH_VULKAN_DEVICE overrides).  A machine without one makes such a
// configuration fail with gpu_error: a clear message and exit code 2.
gpu::gpu_batch& gpu_engine() {
    static std::unique_ptr<gpu::vulkan_context> context;
    static std::unique_ptr<gpu::gpu_batch> batch;
    if (!batch) {
        context = std::make_unique<gpu::vulkan_context>("");
        batch = std::make_unique<gpu::gpu_batch>(*context);
    }
    return *batch;
}

std::string gpu_device_name() {
    try {
        return gpu::vulkan_context("").info().name;
    } catch (const gpu::gpu_error& e) {
        return std::string("none (") + e.what() + ")";
    }
}

std::vector<spline<double, 3>> materialize(const curve_set_spec& cs) {
    std::vector<spline<double, 3>> out;
    if (cs.kind == "random_bezier") {
        for (const auto& c : random_beziers(cs.seed, std::size_t(cs.count), cs.box)) out.push_back(spline<double, 3>{{c}});
    } else if (cs.kind == "catmull_rom" || cs.kind == "kochanek_bartels") {
        for (auto& p : random_paths(cs.seed, std::size_t(cs.count), std::size_t(cs.keys), cs.kind == "kochanek_bartels")) out.push_back(p.curve);
    } else if (cs.kind == "hard") {
        for (auto& h : hard_curves()) out.push_back(h.curve);
    } else {
        for (auto& c : load_curve_file(cs.path).curves) out.push_back(c.curve);
    }
    return out;
}

// max, median, rms and 99th percentile of non-negative values.
json statistics(std::vector<double> v) {
    if (v.empty()) return json{{"max", 0.0}, {"median", 0.0}, {"rms", 0.0}, {"p99", 0.0}};
    std::sort(v.begin(), v.end());
    double ss = 0;
    for (double x : v) ss += x * x;
    auto pct = [&](double p) { return v[std::min(v.size() - 1, std::size_t(std::ceil(p * double(v.size()))) - (p > 0 ? 1 : 0))]; };
    return json{{"max", v.back()}, {"median", v[(v.size() - 1) / 2]}, {"rms", std::sqrt(ss / double(v.size()))}, {"p99", pct(0.99)}};
}

struct measurement {
    std::vector<double> abs_err, rel_err, ulps;
    double evaluations = 0, iterations = 0;
    long long items = 0, not_converged = 0;
};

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

double epsilon_of(const std::string& precision) {
    return precision == "float" ? double(std::numeric_limits<float>::epsilon()) : std::numeric_limits<double>::epsilon();
}

template <class Real>
json run_arclength(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads, measurement& m) {
    arclength_options<Real> o;
    o.method = parse_arclength_method(c.method);
    if (c.parameter_name == "n") o.n = int(c.parameter);
    else o.tol = {Real(c.parameter), Real(0)};
    std::vector<curve_record<Real>> records;
    std::vector<std::size_t> owner;
    for (std::size_t i = 0; i < curves.size(); ++i)
        for (const auto& s : curves[i].segments) records.push_back(curve_record<Real>::from(s.template cast<Real>())), owner.push_back(i);
    std::vector<scalar_result<Real>> out(records.size());
    auto body = [&] {
        if (c.backend == "gpu") gpu_engine().arclength<Real>(records, o, out);
        else batch_arclength<Real>(records, o, out, threads);
    };
    body();
    std::vector<double> length(curves.size(), 0.0);
    for (std::size_t k = 0; k < out.size(); ++k) {
        length[owner[k]] += double(out[k].value);
        m.evaluations += double(out[k].evaluations);
        m.not_converged += out[k].status != Real(0);
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        // The reference in long double, not rounded to double first (that alone is half an ulp).
        const long double ref = static_cast<long double>(reference_spline_length(curves[i].template cast<Real>().template cast<double>()));
        const double e = double(std::fabs(static_cast<long double>(length[i]) - ref));
        m.abs_err.push_back(e);
        m.rel_err.push_back(ref > 0 ? double(e / ref) : e);
        m.ulps.push_back(ref > 0 ? double(e / ref) / epsilon_of(c.precision) : 0);
    }
    m.items = (long long)curves.size();
    return time_it(body, reps, m.items);
}

// Reference inverses, cached across configurations of one run: (curve set, curve, query) -> U.
std::map<std::tuple<std::string, std::size_t, long long>, double>& inverse_cache() {
    static std::map<std::tuple<std::string, std::size_t, long long>, double> c;
    return c;
}

template <class Real>
json run_inversion(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads, measurement& m) {
    inversion_options<Real> o;
    o.method = parse_inversion_method(c.method);
    o.tol = {Real(c.parameter), Real(0)};
    std::vector<arclength_inverse<Real, 3>> inv;
    for (const auto& s : curves) inv.emplace_back(s.template cast<Real>(), o);
    const long long q = c.queries;
    std::vector<inversion_result<Real>> out(curves.size() * std::size_t(q));
    // The GPU answers the same queries from the same set-up (gpu_batch::invert); it reports no
    // iteration count, so iterations_per_item is 0 for gpu configurations.
    std::vector<const arclength_inverse<Real, 3>*> views;
    std::vector<std::uint32_t> index;
    std::vector<Real> distances;
    for (std::size_t k = 0; k < out.size(); ++k) {
        const std::size_t i = k / std::size_t(q);
        if (k % std::size_t(q) == 0) views.push_back(&inv[i]);
        index.push_back(std::uint32_t(i));
        distances.push_back(Real((double(k % std::size_t(q)) + 0.5) / double(q)) * inv[i].length());
    }
    std::vector<scalar_result<Real>> device_out(c.backend == "gpu" ? out.size() : 0);
    auto body = [&] {
        if (c.backend == "gpu") {
            gpu_engine().invert<Real>(std::span<const arclength_inverse<Real, 3>* const>(views), index, distances,
                                      o.method, device_out);
            for (std::size_t k = 0; k < out.size(); ++k) {
                out[k].U = device_out[k].value;
                out[k].s = distances[k];
                out[k].residual = device_out[k].error_estimate;
                out[k].evaluations = std::size_t(device_out[k].evaluations);
                out[k].iterations = 0;
                out[k].met_tolerance = device_out[k].status == Real(0);
            }
            return;
        }
        const std::ptrdiff_t n = std::ptrdiff_t(out.size());
#pragma omp parallel for schedule(dynamic, 16) num_threads(batch_threads(threads))
        for (std::ptrdiff_t k = 0; k < n; ++k) out[k] = inv[index[k]](distances[k]);
    };
    body();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto widened = curves[i].template cast<Real>().template cast<double>();
        const reference_real L = reference_spline_length(widened);
        for (long long j = 0; j < q; ++j) {
            const auto& r = out[i * std::size_t(q) + std::size_t(j)];
            const auto key = std::make_tuple(c.curve_set + "/" + c.precision, i, j);
            auto& cache = inverse_cache();
            auto it = cache.find(key);
            if (it == cache.end()) it = cache.emplace(key, double(reference_spline_inverse(widened, reference_real(double(r.s))))).first;
            const double U_ref = it->second;
            const double speed = norm(widened.evaluate(U_ref, 1).first);
            const double e = std::fabs(double(r.U) - U_ref) * speed;  // distance error, to first order
            m.abs_err.push_back(e);
            m.rel_err.push_back(L > 0 ? e / double(L) : e);
            m.ulps.push_back(std::fabs(double(r.U) - U_ref) / (epsilon_of(c.precision) * std::max(1.0, U_ref)));
            m.evaluations += double(r.evaluations);
            m.iterations += double(r.iterations);
            m.not_converged += !r.met_tolerance;
        }
    }
    m.items = (long long)out.size();
    return time_it(body, reps, m.items);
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
    auto body = [&] {
        if (c.backend == "gpu") gpu_engine().evaluate<Real>(records, index, u, 0, out);
        else batch_evaluate<Real>(records, index, u, 0, out, threads);
    };
    body();
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto seg = records[index[k]].to_cubic().template cast<double>().template cast<reference_real>();
        const auto p = seg.position(reference_real(double(u[k])));
        double scale = 0;
        for (const auto& q : records[index[k]].p)
            for (int d = 0; d < 3; ++d) scale = std::max(scale, std::fabs(double(q[d])));
        const double e = std::sqrt(std::pow(double(p[0]) - double(out[k].x), 2) + std::pow(double(p[1]) - double(out[k].y), 2) +
                                   std::pow(double(p[2]) - double(out[k].z), 2));
        m.abs_err.push_back(e);
        m.rel_err.push_back(scale > 0 ? e / scale : e);
        m.ulps.push_back(scale > 0 ? e / scale / epsilon_of(c.precision) : 0);
    }
    m.evaluations = double(out.size());
    m.items = (long long)out.size();
    return time_it(body, reps, m.items);
}

json run_one(const configuration& c, const std::vector<spline<double, 3>>& curves, long long reps, int threads) {
    measurement m;
    json timing;
    const bool f = c.precision == "float";
    if (c.operation == "arclength") timing = f ? run_arclength<float>(c, curves, reps, threads, m) : run_arclength<double>(c, curves, reps, threads, m);
    else if (c.operation == "inversion") timing = f ? run_inversion<float>(c, curves, reps, threads, m) : run_inversion<double>(c, curves, reps, threads, m);
    else timing = f ? run_evaluation<float>(c, curves, reps, threads, m) : run_evaluation<double>(c, curves, reps, threads, m);
    const double items = double(std::max<long long>(1, m.items));
    return json{{"key", c.key()},
                {"curve_set", c.curve_set},
                {"operation", c.operation},
                {"method", c.method},
                {"parameter_name", c.parameter_name},
                {"parameter", c.parameter},
                {"precision", c.precision},
                {"backend", c.backend},
                {"items", m.items},
                {"error", {{"absolute", statistics(m.abs_err)}, {"relative", statistics(m.rel_err)}, {"ulps", statistics(m.ulps)}}},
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

void run_experiment(const experiment& ex, const run_options& opt) {
    if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards) throw input_error("option --shard: expected K/N with 1 <= K <= N");
    const fs::path dir(opt.out);
    const fs::path results_file = dir / "results.jsonl";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw input_error("option --out: cannot create " + dir.string() + ": " + ec.message());
    std::vector<json> done;
    if (fs::exists(results_file)) {
        if (!opt.resume)
            throw input_error(results_file.string() + ": results already exist; pass --resume to continue them, or another --out");
        done = read_results(results_file);
        write_results(results_file, done);  // drops a torn last line before appending
    }
    std::set<std::string> finished;
    for (const auto& r : done) finished.insert(r["key"].get<std::string>());
    if (const char* env = std::getenv("ARCBENCH_REFERENCE_CACHE"))
        set_reference_cache_file(env);
    else
        set_reference_cache_file((dir / "reference-cache.txt").string());

    json meta{{"experiment", ex.file},
              {"name", ex.name},
              {"machine", machine_description()},
              {"device", gpu_device_name()},
              {"compiler", std::string("g++ ") + __VERSION__},
              {"git_revision", ARCBENCH_GIT_REVISION},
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
        const json r = run_one(todo[i], sets.at(todo[i].curve_set), ex.repetitions, opt.threads);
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
