// experiment.cpp: reading and expanding experiment files (see experiment.hpp).
#include "experiment.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "arcbench/input_error.hpp"
#include "arcbench/input_limits.hpp"

namespace arcbench {
namespace {

struct reader {
    const std::string& file;

    [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
        std::string where = file;
        if (at && at->source().begin.line > 0) where += ":" + std::to_string(at->source().begin.line);
        throw input_error(where + ": " + what);
    }

    void only(const toml::table& t, const std::string& section, std::initializer_list<const char*> allowed) const {
        for (auto&& [k, v] : t) {
            bool ok = false;
            for (const char* a : allowed) ok = ok || k.str() == a;
            if (!ok) {
                std::string list;
                for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
                fail(&v, "unknown key '" + std::string(k.str()) + "' in " + section + " (expected one of: " + list + ")");
            }
        }
    }

    std::string string(const toml::table& t, const char* key, const std::string& section, const std::string* fallback = nullptr) const {
        const toml::node* n = t.get(key);
        if (!n) {
            if (fallback) return *fallback;
            fail(&t, section + ": missing key '" + key + "'");
        }
        if (!n->is_string()) fail(n, section + "." + key + ": expected a string");
        return std::string(*n->value<std::string>());
    }

    long long integer(const toml::table& t, const char* key, const std::string& section, long long fallback, long long lo) const {
        const toml::node* n = t.get(key);
        if (!n) return fallback;
        if (!n->is_integer()) fail(n, section + "." + key + ": expected an integer");
        const long long v = *n->value<long long>();
        if (v < lo) fail(n, section + "." + key + ": must be at least " + std::to_string(lo));
        return v;
    }

    // "file:line" of a key, or of its table where the key is absent.
    std::string where(const toml::table& t, const char* key) const {
        const toml::node* n = t.get(key);
        const toml::node* at = n ? n : &t;
        return at->source().begin.line > 0 ? file + ":" + std::to_string(at->source().begin.line) : file;
    }

    // integer() within a size limit (input_limits.hpp).
    long long size(const toml::table& t, const char* key, const std::string& section, long long fallback, long long lo,
                   const size_limit& limit, double multiplier = 1) const {
        const long long v = integer(t, key, section, fallback, lo);
        check_size(where(t, key), section == "the experiment" ? std::string(key) : section + "." + key, v, limit, multiplier);
        return v;
    }

    double number(const toml::table& t, const char* key, const std::string& section, double fallback) const {
        const toml::node* n = t.get(key);
        if (!n) return fallback;
        if (!n->is_number()) fail(n, section + "." + key + ": expected a number");
        return *n->value<double>();
    }

    const toml::array* array(const toml::table& t, const char* key, const std::string& section, bool required) const {
        const toml::node* n = t.get(key);
        if (!n) {
            if (required) fail(&t, section + ": missing key '" + key + "'");
            return nullptr;
        }
        if (!n->is_array()) fail(n, section + "." + key + ": expected an array");
        if (n->as_array()->empty()) fail(n, section + "." + key + ": empty sweep");
        return n->as_array();
    }

    std::vector<std::string> strings(const toml::table& t, const char* key, const std::string& section,
                                     const std::vector<std::string>& allowed, std::vector<std::string> fallback) const {
        const toml::array* a = array(t, key, section, fallback.empty());
        if (!a) return fallback;
        std::vector<std::string> out;
        for (auto&& v : *a) {
            if (!v.is_string()) fail(&v, section + "." + key + ": expected strings");
            const std::string s(*v.value<std::string>());
            if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
                std::string list;
                for (const auto& x : allowed) list += (list.empty() ? "" : ", ") + x;
                fail(&v, section + "." + key + ": unknown value '" + s + "' (expected one of: " + list + ")");
            }
            out.push_back(s);
        }
        return out;
    }
};

}  // namespace

std::string_view to_string(curve_set_kind k) {
    switch (k) {
        case curve_set_kind::random_bezier: return "random_bezier";
        case curve_set_kind::catmull_rom: return "catmull_rom";
        case curve_set_kind::kochanek_bartels: return "kochanek_bartels";
        case curve_set_kind::hard: return "hard";
        default: return "file";
    }
}
std::string_view to_string(operation_kind k) {
    switch (k) {
        case operation_kind::arclength: return "arclength";
        case operation_kind::inversion: return "inversion";
        default: return "evaluation";
    }
}
std::string_view to_string(precision_kind p) { return p == precision_kind::float32 ? "float" : "double"; }
std::string_view to_string(parameter_kind p) { return p == parameter_kind::n ? "n" : (p == parameter_kind::tol ? "tol" : "-"); }

std::string configuration::key() const {
    char p[64];
    std::snprintf(p, sizeof p, "%.17g", parameter);
    return curve_set + "|" + std::string(to_string(operation)) + "|" + method + "|" + std::string(to_string(parameter_name)) + "=" + p +
           "|" + std::string(to_string(precision)) + "|" + std::string(to_string(where));
}

std::vector<configuration> experiment::configurations() const {
    std::vector<configuration> out;
    // One configuration per value of the operation's parameter (n or tol), or one without.
    const auto emit = [&](const operation_spec& op, configuration c) {
        const bool by_n = op.kind == operation_kind::arclength && !takes_tolerance(c.length_method);
        const bool by_tol = (op.kind == operation_kind::arclength && takes_tolerance(c.length_method)) || op.kind == operation_kind::inversion;
        if (by_n) {
            for (long long n : op.n) {
                c.parameter = double(n), c.parameter_name = parameter_kind::n;
                out.push_back(c);
            }
        } else if (by_tol) {
            for (double t : op.tol) {
                c.parameter = t, c.parameter_name = parameter_kind::tol;
                out.push_back(c);
            }
        } else {
            out.push_back(c);
        }
    };
    for (const auto& cs : curve_sets)
        for (const auto& op : operations)
            for (const auto& m : op.methods)
                for (const auto quadrature : op.quadratures)
                    for (const auto prec : op.precisions)
                        for (const auto be : op.backends) {
                            configuration c;
                            c.curve_set = cs.name, c.operation = op.kind, c.method = m, c.precision = prec, c.where = be;
                            c.queries = op.queries;
                            if (op.kind == operation_kind::arclength) c.length_method = parse_arclength_method(m);
                            if (op.kind == operation_kind::inversion) {
                                c.inverse_method = parse_inversion_method(m);
                                c.quadrature = quadrature;
                                if (quadrature != arclength_method::gauss) c.method = m + "/" + std::string(to_string(quadrature));
                            }
                            emit(op, c);
                        }
    std::sort(out.begin(), out.end(), [](const configuration& a, const configuration& b) { return a.key() < b.key(); });
    return out;
}

experiment load_experiment(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error(path + ": cannot open the experiment file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_experiment_text(text.str(), path);
}

experiment parse_experiment_text(const std::string& text, const std::string& path) {
    toml::table doc;
    try {
        doc = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw input_error(path + ":" + std::to_string(e.source().begin.line) + ": invalid TOML: " + std::string(e.description()));
    }
    const reader r{path};
    r.only(doc, "the experiment", {"name", "repetitions", "curve_set", "operation"});
    experiment ex;
    ex.file = path;
    const std::string unnamed = "experiment";
    ex.name = r.string(doc, "name", "the experiment", &unnamed);
    ex.repetitions = r.size(doc, "repetitions", "the experiment", 3, 1, repetitions_limit);

    const toml::node* sets = doc.get("curve_set");
    if (!sets) r.fail(nullptr, "no [[curve_set]]: the experiment measures nothing");
    if (!sets->is_array_of_tables()) r.fail(sets, "curve_set: expected [[curve_set]] tables");
    std::set<std::string> names;
    for (auto&& node : *sets->as_array()) {
        const auto& t = *node.as_table();
        const std::string sec = "[[curve_set]]";
        r.only(t, sec, {"name", "kind", "seed", "count", "box", "keys", "path"});
        curve_set_spec cs;
        cs.name = r.string(t, "name", sec);
        if (!names.insert(cs.name).second) r.fail(&t, sec + ": duplicate name '" + cs.name + "'");
        const std::string kind = r.string(t, "kind", sec);
        bool known = false;
        for (auto k : {curve_set_kind::random_bezier, curve_set_kind::catmull_rom, curve_set_kind::kochanek_bartels, curve_set_kind::hard,
                       curve_set_kind::file})
            if (kind == to_string(k)) cs.kind = k, known = true;
        if (!known)
            r.fail(t.get("kind"), sec + ".kind: unknown kind '" + kind + "' (expected random_bezier, catmull_rom, kochanek_bartels, hard or file)");
        cs.seed = static_cast<unsigned long long>(r.integer(t, "seed", sec, 1, 0));
        cs.count = r.size(t, "count", sec, 16, 1, curves_per_set_limit);
        cs.keys = r.size(t, "keys", sec, 6, 2, keys_per_path_limit, double(cs.count));
        cs.box = r.number(t, "box", sec, 1.0);
        if (cs.kind == curve_set_kind::file) {
            cs.path = r.string(t, "path", sec);
            const auto slash = path.find_last_of('/');
            if (!cs.path.empty() && cs.path[0] != '/' && slash != std::string::npos) cs.path = path.substr(0, slash + 1) + cs.path;
        }
        ex.curve_sets.push_back(cs);
    }

    const toml::node* ops = doc.get("operation");
    if (!ops) r.fail(nullptr, "no [[operation]]: the experiment measures nothing");
    if (!ops->is_array_of_tables()) r.fail(ops, "operation: expected [[operation]] tables");
    for (auto&& node : *ops->as_array()) {
        const auto& t = *node.as_table();
        const std::string sec = "[[operation]]";
        r.only(t, sec, {"kind", "methods", "n", "tol", "quadratures", "queries", "precisions", "backends"});
        operation_spec op;
        const std::string kind = r.string(t, "kind", sec);
        std::vector<std::string> methods;
        if (kind == "arclength") {
            op.kind = operation_kind::arclength;
            for (const auto& m : arclength_methods) methods.emplace_back(m.name);
        } else if (kind == "inversion") {
            op.kind = operation_kind::inversion;
            for (const auto m : inversion_methods) methods.emplace_back(to_string(m));
        } else if (kind == "evaluation") op.kind = operation_kind::evaluation, methods = {"horner"};
        else r.fail(t.get("kind"), sec + ".kind: unknown operation '" + kind + "' (expected arclength, inversion or evaluation)");
        const bool evaluation = op.kind == operation_kind::evaluation, arclength = op.kind == operation_kind::arclength;
        op.methods = r.strings(t, "methods", sec, methods, evaluation ? std::vector<std::string>{"horner"} : std::vector<std::string>{});
        op.precisions.clear();
        for (const auto& p : r.strings(t, "precisions", sec, {"float", "double"}, {"double"}))
            op.precisions.push_back(p == "float" ? precision_kind::float32 : precision_kind::float64);
        op.backends.clear();
        for (const auto& b : r.strings(t, "backends", sec, {"cpu", "gpu"}, {"cpu"})) op.backends.push_back(parse_backend(b));
        if (std::find(op.backends.begin(), op.backends.end(), backend::gpu) != op.backends.end())
            for (const auto& m : op.methods) {
                const bool twin = arclength ? has_gpu_twin(parse_arclength_method(m))
                                            : evaluation || has_gpu_twin(parse_inversion_method(m));
                if (!twin) r.fail(t.get("backends"), sec + ".backends: " + m + " has no GPU twin (it runs on the cpu backend only)");
            }
        if (const toml::node* q = t.get("quadratures")) {
            if (op.kind != operation_kind::inversion)
                r.fail(q, sec + ".quadratures: only an inversion takes quadratures (an arclength's method is its quadrature)");
            op.quadratures.clear();
            for (const auto& name : r.strings(t, "quadratures", sec, {"gauss", "gauss-legendre-bounded"}, {})) {
                const arclength_method m = parse_arclength_method(name);
                if (std::find(op.quadratures.begin(), op.quadratures.end(), m) != op.quadratures.end())
                    r.fail(q, sec + ".quadratures: " + name + " is named twice");
                op.quadratures.push_back(m);
            }
            const bool only_gauss = op.quadratures == std::vector<arclength_method>{arclength_method::gauss};
            for (const auto& m : op.methods)
                if (!only_gauss && !takes_quadrature(parse_inversion_method(m)))
                    r.fail(q, sec + ".quadratures: " + m + " integrates nothing by quadrature (quadratures apply to bisection, newton, " +
                                  "table and itp)");
            if (!only_gauss && std::find(op.backends.begin(), op.backends.end(), backend::gpu) != op.backends.end())
                r.fail(q, sec + ".quadratures: the gpu backend integrates inversion pieces by gauss only (gauss-legendre-bounded " +
                              "runs on the cpu backend only)");
        }
        long long most_curves = 1;
        for (const auto& cs : ex.curve_sets) most_curves = std::max(most_curves, cs.count);
        op.queries = r.size(t, "queries", sec, 16, 1, queries_per_curve_limit, double(most_curves));
        const auto adaptive = [](const std::string& m) { return takes_tolerance(parse_arclength_method(m)); };
        const bool needs_n = arclength && !std::all_of(op.methods.begin(), op.methods.end(), adaptive);
        const bool needs_tol = op.kind == operation_kind::inversion || (arclength && std::any_of(op.methods.begin(), op.methods.end(), adaptive));
        if (const toml::array* a = r.array(t, "n", sec, needs_n)) {
            for (auto&& v : *a) {
                if (!v.is_integer() || *v.value<long long>() < 1) r.fail(&v, sec + ".n: expected positive integers");
                const long long n = *v.value<long long>();
                check_size(v.source().begin.line > 0 ? path + ":" + std::to_string(v.source().begin.line) : path, sec + ".n", n,
                           steps_per_segment_limit);
                if (n > gauss_legendre_max_fixed_order && std::find(op.methods.begin(), op.methods.end(), "gauss-legendre") != op.methods.end())
                    r.fail(&v, sec + ".n: " + std::to_string(n) + " points; gauss-legendre takes at most " +
                                   std::to_string(gauss_legendre_max_fixed_order));
                if (n > romberg_max_order && std::find(op.methods.begin(), op.methods.end(), "romberg") != op.methods.end())
                    r.fail(&v, sec + ".n: order " + std::to_string(n) + "; romberg takes at most " + std::to_string(romberg_max_order));
                if (n % 2 != 0 && std::any_of(op.methods.begin(), op.methods.end(), [](const std::string& m) { return m == "simpson" || m == "simpson-quartic" || m == "chord-richardson"; }))
                    r.fail(&v, sec + ".n: " + std::to_string(n) + " is odd; Simpson and the extrapolated chord sum need even n");
                op.n.push_back(n);
            }
        }
        if (const toml::array* a = r.array(t, "tol", sec, needs_tol)) {
            for (auto&& v : *a) {
                if (!v.is_number() || !(*v.value<double>() > 0)) r.fail(&v, sec + ".tol: expected positive numbers");
                op.tol.push_back(*v.value<double>());
            }
        }
        ex.operations.push_back(op);
    }
    return ex;
}

}  // namespace arcbench
