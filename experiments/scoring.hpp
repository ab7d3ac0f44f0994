// scoring.hpp: how results are scored against the 50-digit reference, in one place for the
// runner's own configurations (runner.cpp) and for another program's results (score.cpp), so
// that both write the same record fields computed the same way:
//   lengths    |value - L_ref| (in long double: the reference is not rounded to double first),
//              its ratio to L_ref and in ulps of the precision; the estimate against that true
//              error (how many are below it, their ratio, and optionally the pairs themselves);
//   inverses   the true distance error |s_ref(U_ref, U)| (a 50-digit integral over the piece
//              between the answer and the reference inverse; the first-order |U - U_ref| |Q'|
//              reads 0 at a cusp), relative to L_ref, and the parameter error |U - U_ref|;
//   points     (evaluation) |p - p_ref| relative to the largest coefficient.
#pragma once

#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcbench/reference.hpp"
#include "arcbench/spline.hpp"
#include "experiment.hpp"

namespace arcbench {

// max, median, rms and 99th percentile of non-negative values.
nlohmann::json error_statistics(std::vector<double> values);

// The machine epsilon of a precision, the unit of the ulps statistics.
double epsilon_of(precision_kind precision);

class error_tally {
public:
    explicit error_tally(double epsilon) : epsilon_(epsilon) {}

    // A length against its reference; with an estimate (null: none), that against the true
    // error, and with keep_point the pair itself.
    void add_length(long double value, long double ref, const long double* estimate = nullptr, bool keep_point = false);
    void add_inverse(const spline<double, 3>& curve, const reference_real& U_ref, double U, const reference_real& L);
    void add_point(double error, double scale);

    // {"absolute", "relative", "ulps"}, with "parameter" for inverses and "estimate" for lengths
    // with estimates ({"below_true_error", "ratio", "curves_with_error", "proven_bound"[, "points"]}).
    nlohmann::json to_json(bool proven_bound) const;

private:
    double epsilon_;
    std::vector<double> abs_err_, rel_err_, ulps_, parameter_err_, estimate_ratio_;
    std::vector<std::pair<double, double>> estimate_points_;
    long long estimate_below_ = 0;
    bool estimates_ = false, inverses_ = false;
};

}  // namespace arcbench
