// scoring.cpp: see scoring.hpp.
#include "scoring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcbench {

using json = nlohmann::json;

json error_statistics(std::vector<double> v) {
    if (v.empty()) return json{{"max", 0.0}, {"median", 0.0}, {"rms", 0.0}, {"p99", 0.0}};
    std::sort(v.begin(), v.end());
    double ss = 0;
    for (double x : v) ss += x * x;
    auto pct = [&](double p) { return v[std::min(v.size() - 1, std::size_t(std::ceil(p * double(v.size()))) - (p > 0 ? 1 : 0))]; };
    return json{{"max", v.back()}, {"median", v[(v.size() - 1) / 2]}, {"rms", std::sqrt(ss / double(v.size()))}, {"p99", pct(0.99)}};
}

double epsilon_of(precision_kind precision) {
    return precision == precision_kind::float32 ? double(std::numeric_limits<float>::epsilon()) : std::numeric_limits<double>::epsilon();
}

void error_tally::add_length(long double value, long double ref, const long double* estimate, bool keep_point) {
    const long double e = std::fabs(value - ref);
    abs_err_.push_back(double(e));
    rel_err_.push_back(ref > 0 ? double(e / ref) : double(e));
    ulps_.push_back(ref > 0 ? double(e / ref) / epsilon_ : 0);
    if (!estimate) return;
    estimates_ = true;
    estimate_below_ += *estimate < e;
    if (e > 0) estimate_ratio_.push_back(double(*estimate / e));
    if (keep_point) estimate_points_.emplace_back(double(e), double(*estimate));
}

void error_tally::add_inverse(const spline<double, 3>& curve, const reference_real& U_ref, double U, const reference_real& L) {
    inverses_ = true;
    const reference_real u(U);
    const double e = static_cast<double>(abs(reference_spline_length_between(curve, U_ref, u)));
    const double du = static_cast<double>(abs(u - U_ref));
    abs_err_.push_back(e);
    rel_err_.push_back(L > 0 ? static_cast<double>(e / L) : e);
    ulps_.push_back(du / (epsilon_ * std::max(1.0, static_cast<double>(U_ref))));
    parameter_err_.push_back(du);
}

void error_tally::add_point(double error, double scale) {
    abs_err_.push_back(error);
    rel_err_.push_back(scale > 0 ? error / scale : error);
    ulps_.push_back(scale > 0 ? error / scale / epsilon_ : 0);
}

json error_tally::to_json(bool proven_bound) const {
    json error{{"absolute", error_statistics(abs_err_)}, {"relative", error_statistics(rel_err_)}, {"ulps", error_statistics(ulps_)}};
    if (inverses_) error["parameter"] = error_statistics(parameter_err_);
    if (estimates_) {
        std::vector<double> v = estimate_ratio_;
        std::sort(v.begin(), v.end());
        const json ratio = v.empty() ? json{{"min", nullptr}, {"median", nullptr}, {"max", nullptr}}
                                     : json{{"min", v.front()}, {"median", v[(v.size() - 1) / 2]}, {"max", v.back()}};
        error["estimate"] = json{{"below_true_error", estimate_below_},
                                 {"ratio", ratio},
                                 {"curves_with_error", (long long)v.size()},
                                 {"proven_bound", proven_bound}};
        if (!estimate_points_.empty()) {
            json points = json::array();
            for (const auto& [e, est] : estimate_points_) points.push_back({e, est});
            error["estimate"]["points"] = std::move(points);  // [true error, estimate] per curve
        }
    }
    return error;
}

}  // namespace arcbench
