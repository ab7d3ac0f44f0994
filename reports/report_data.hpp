// report_data.hpp: what the tables and the figures read from result records, in one place:
// numbers that may be null (a scored program may report no time), a configuration's setting,
// the groups of configurations of one method, the targets of accuracy and the recommended
// setting, one style per method, and the provenance caption.
//
// The recommended setting of a method (per curve set, operation, precision and backend) is its
// fastest configuration whose max relative error meets the precision's target (1e-9 in double,
// 1e-5 in float); a method that never meets it is shown at its most accurate configuration, and
// the tables say so.  "Fastest" is by the median time per item, and by evaluations where no time
// was measured.
#pragma once

#include <compare>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace arcbench::reports {

using json = nlohmann::json;

double num(const json& j);             // NaN where null or absent
std::string sci(double x);             // "1.23e-05", "0", "-" for NaN
std::string fixed3(double x);          // "%.3g", "-" for NaN
std::string setting(const json& r);    // "tol=1.00e-06", "n=24" or "-"
double ns_per_item(const json& r);     // NaN where not measured
double max_error(const json& r);       // max relative error

// The configurations of one method on one curve set, operation, precision and backend.
struct group_key {
    std::string set, operation, method, precision, backend;
    auto operator<=>(const group_key&) const = default;
};
group_key key_of(const json& r);
std::map<group_key, std::vector<const json*>> group_results(const std::vector<json>& results);

std::vector<double> accuracy_targets(const std::string& precision);  // the cost table's columns
double recommended_target(const std::string& precision);

// The fastest configuration meeting the target, or nullptr.
const json* cheapest_meeting(const std::vector<const json*>& configs, double target);
// The recommended configuration (file comment); `meets` says whether it meets the target.
const json* recommended(const std::vector<const json*>& configs, const std::string& precision, bool& meets);

// Names in a fixed order: arcbench's and the field's methods first (a method added later goes
// last, so that the others keep their colors), any other name (a scored program) after them,
// alphabetically.
std::vector<std::string> ordered_methods(const std::vector<json>& results);
// The same index in every figure: 1-based gnuplot linetype of a method.
int style_of(const std::string& method, const std::vector<std::string>& ordered);
// The color of a style ("#RRGGBB").
std::string color_of(int style);
// gnuplot `set linetype` lines for the methods: one color and point type each.
std::string linetype_definitions(const std::vector<std::string>& ordered);

// Sets and precisions present, in their natural order (the run's sets as first seen; float, double).
std::vector<std::string> curve_sets(const std::vector<json>& results);
std::vector<std::string> precisions(const std::vector<json>& results);

// The distinct revisions, dates, machines, devices and references of the results.
std::string provenance_caption(const std::vector<json>& results);

}  // namespace arcbench::reports
