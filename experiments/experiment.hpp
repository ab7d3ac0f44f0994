// experiment.hpp: a declarative study, read from TOML, expanded into configurations.
//
//   name = "default"
//   repetitions = 3                      # timing repetitions per configuration (median, spread)
//   [[curve_set]]                        # one or more
//   name = "random"; kind = "random_bezier" | "catmull_rom" | "kochanek_bartels" | "hard" | "file"
//   seed = 1; count = 64                 # generated kinds;  box = 1.0 (random_bezier); keys = 6 (paths)
//   path = "curves.json"                 # kind = "file", relative to the experiment file
//   [[operation]]                        # one or more
//   kind = "arclength" | "inversion" | "evaluation"
//   methods = ["simpson", "gauss", ...]  # arclength: simpson, simpson-quartic, gauss,
//                                        # gauss-legendre-bounded, chord, chord-richardson;
//                                        # inversion: bisection, newton, table, itp, ...
//   n = [8, 16, 64]                      # Simpson and chord sums: intervals per segment
//   tol = [1e-6, 1e-12]                  # gauss, gauss-legendre-bounded, inversion: relative tolerance
//   quadratures = ["gauss", "gauss-legendre-bounded"]  # inversion: what integrates the pieces
//                                        # (bisection, newton, itp, table; default gauss; the gpu
//                                        # backend: gauss only); a method on another quadrature
//                                        # than gauss is named METHOD/QUADRATURE in the results
//   queries = 16                         # inversion: distances per curve;  evaluation: points per curve
//   precisions = ["float", "double"]; backends = ["cpu"]
//
// A configuration is one (curve set, operation, method, parameter, precision, backend); its key
// (a string of those) orders the configurations deterministically, which makes --shard K/N and
// --resume exact.  Unknown keys, wrong types, empty sweeps and unknown methods are input_errors
// naming the file and line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/engine.hpp"
#include "arcbench/inversion.hpp"

namespace arcbench {

enum class curve_set_kind { random_bezier, catmull_rom, kochanek_bartels, hard, file };
enum class operation_kind { arclength, inversion, evaluation };
enum class precision_kind { float32, float64 };
enum class parameter_kind { none, n, tol };  // what a configuration's parameter is

// The names of the experiment file and of the results ("float", "tol", ...).
std::string_view to_string(curve_set_kind k);
std::string_view to_string(operation_kind k);
std::string_view to_string(precision_kind p);
std::string_view to_string(parameter_kind p);

struct curve_set_spec {
    std::string name, path;
    curve_set_kind kind = curve_set_kind::random_bezier;
    unsigned long long seed = 1;
    long long count = 16, keys = 6;
    double box = 1.0;
};

struct operation_spec {
    operation_kind kind = operation_kind::arclength;
    std::vector<std::string> methods;  // names, valid for the kind
    std::vector<long long> n;
    std::vector<double> tol;
    std::vector<arclength_method> quadratures{arclength_method::gauss};  // inversion
    long long queries = 16;
    std::vector<precision_kind> precisions{precision_kind::float64};
    std::vector<backend> backends{backend::cpu};
};

struct configuration {
    std::string curve_set;  // its name
    operation_kind operation = operation_kind::arclength;
    std::string method;                                  // its name, as the results show it
    arclength_method length_method = arclength_method::gauss;  // for operation arclength
    inversion_method inverse_method = inversion_method::newton;  // for operation inversion
    arclength_method quadrature = arclength_method::gauss;       // for operation inversion
    precision_kind precision = precision_kind::float64;
    backend where = backend::cpu;
    double parameter = 0;  // n or tol
    parameter_kind parameter_name = parameter_kind::none;
    long long queries = 0;
    std::string key() const;
};

struct experiment {
    std::string file, name;
    long long repetitions = 3;
    std::vector<curve_set_spec> curve_sets;
    std::vector<operation_spec> operations;

    // All configurations, sorted by key.
    std::vector<configuration> configurations() const;
};

experiment load_experiment(const std::string& path);
// The same from text; `path` names the source in messages and anchors relative curve paths.
experiment parse_experiment_text(const std::string& text, const std::string& path);

}  // namespace arcbench
