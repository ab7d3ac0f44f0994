// report_data_test: every method an experiment can name has its own place in the report's fixed
// order, ahead of any other name (a scored program's), and its own color and marker, the same
// in every figure: the report's promise of one color and marker per method.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcbench/arclength.hpp"
#include "arcbench/inversion.hpp"
#include "report_data.hpp"

using namespace arcbench;
using arcbench::reports::json;

namespace {

// Every name a result's "method" can take: the arclength methods, the inversion methods, those
// on bounded panels (experiment.cpp: METHOD/QUADRATURE for a quadrature other than gauss), and
// the evaluation's.
std::vector<std::string> method_names() {
    std::vector<std::string> names;
    for (const auto& t : arclength_methods) names.emplace_back(t.name);
    for (const auto m : inversion_methods) {
        names.emplace_back(to_string(m));
        if (takes_quadrature(m)) names.push_back(std::string(to_string(m)) + "/" + std::string(to_string(arclength_method::gauss_legendre_bounded)));
    }
    names.emplace_back("horner");
    return names;
}

// The color and point type of each gnuplot linetype that linetype_definitions sets.
std::map<int, std::pair<std::string, int>> linetypes(const std::string& definitions) {
    std::map<int, std::pair<std::string, int>> out;
    const std::regex line(R"(set linetype (\d+) lc rgb '(#[0-9A-Fa-f]{6})' lw [0-9.]+ pt (\d+) ps [0-9.]+)");
    std::istringstream in(definitions);
    for (std::string s; std::getline(in, s);) {
        std::smatch m;
        EXPECT_TRUE(std::regex_match(s, m, line)) << s;
        if (!m.empty()) out[std::stoi(m[1])] = {m[2], std::stoi(m[3])};
    }
    return out;
}

}  // namespace

TEST(report_data_test, every_method_is_known_and_ordered_before_other_names) {
    json results = json::array();
    const std::string scored = "a-scored-program";
    results.push_back({{"method", scored}});
    for (const auto& n : method_names()) results.push_back({{"method", n}});
    const auto ordered = reports::ordered_methods(std::vector<json>(results.begin(), results.end()));
    ASSERT_EQ(ordered.size(), method_names().size() + 1);
    EXPECT_EQ(ordered.back(), scored) << "a method of arcbench's own is missing from the report's known methods";
}

TEST(report_data_test, every_method_has_its_own_color_and_marker) {
    const auto names = method_names();
    const auto ordered = reports::ordered_methods([&] {
        std::vector<json> r;
        for (const auto& n : names) r.push_back({{"method", n}});
        return r;
    }());
    const auto types = linetypes(reports::linetype_definitions(ordered));
    std::set<int> styles;
    std::set<std::string> colors;
    std::set<std::pair<std::string, int>> pairs;
    for (const auto& n : names) {
        const int style = reports::style_of(n, ordered);
        EXPECT_TRUE(styles.insert(style).second) << n << " shares style " << style;
        ASSERT_TRUE(types.count(style)) << n << ": no linetype " << style << " is defined";
        const auto& [color, point] = types.at(style);
        EXPECT_EQ(color, reports::color_of(style)) << n;
        EXPECT_TRUE(colors.insert(color).second) << n << " shares the color " << color;
        EXPECT_TRUE(pairs.insert(types.at(style)).second) << n << " shares its color and marker";
    }
    // The style does not depend on which other methods a run holds.
    for (const auto& n : names) EXPECT_EQ(reports::style_of(n, {n}), reports::style_of(n, ordered)) << n;
}
