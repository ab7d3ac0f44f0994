// curve_file_test: the curve file format; every kind of malformed file is rejected with its own
// message (the exit code 2 of the program is checked by the bad-input corpus in tests/bad_input).
#include <gtest/gtest.h>

#include "arcbench/curve_file.hpp"
#include "arcbench/input_error.hpp"

using namespace arcbench;

namespace {
// Parses `text` and expects an input_error whose message contains every one of `parts`.
void expect_rejected(const std::string& text, std::initializer_list<std::string> parts) {
    try {
        parse_curve_text(text, "test.json");
        ADD_FAILURE() << "accepted: " << text;
    } catch (const input_error& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind("test.json", 0), 0u) << msg;
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "expected '" << p << "' in: " << msg;
    }
}
}  // namespace

TEST(curve_file_test, reads_every_kind) {
    const auto set = parse_curve_text(R"({"curves": [
        {"name": "b", "bezier": [[0,0],[1,0],[1,1],[0,1]]},
        {"name": "h", "hermite": {"p0": [0,0,0], "p1": [1,0,0], "d0": [0,1,0], "d1": [0,-1,0]}},
        {"name": "p", "power": [[0,0],[1,0],[0,1],[0,0]]},
        {"name": "kb", "kochanek_bartels": {"keys": [[0,0],[1,1],[2,0]], "tension": [0, 0.5, 0], "continuity": 0.1, "bias": -0.2, "ends": "parabola"}},
        {"name": "cr", "catmull_rom": {"keys": [[0,0],[1,1],[2,0],[3,1]], "closed": true}},
        {"name": "card", "cardinal": {"keys": [[0,0,0],[1,1,1]], "tension": 0.5, "ends": {"start": [1,0,0], "end": [0,1,0]}}}
    ]})", "test.json");
    ASSERT_EQ(set.curves.size(), 6u);
    EXPECT_EQ(set.find("b").dimension, 2);
    EXPECT_EQ(set.find("h").dimension, 3);
    EXPECT_EQ(set.find("kb").curve.size(), 2u);
    EXPECT_EQ(set.find("cr").curve.size(), 4u);  // closed: one more segment
    EXPECT_EQ(set.find("p").curve.segments[0].p[1][0], 1.0);
    EXPECT_THROW(set.find("nope"), input_error);
}

TEST(curve_file_test, invalid_json_reports_line_and_column) {
    expect_rejected("{\"curves\": [\n  {\"name\": \"a\",, }\n]}", {"test.json:2:", "invalid JSON"});
}
TEST(curve_file_test, missing_curves) { expect_rejected("{}", {"field 'curves': missing"}); }
TEST(curve_file_test, empty_curves) { expect_rejected(R"({"curves": []})", {"holds no curves"}); }
TEST(curve_file_test, unknown_top_level_field) { expect_rejected(R"({"curves": [], "extra": 1})", {"'extra'", "unknown field"}); }
TEST(curve_file_test, missing_name) { expect_rejected(R"({"curves": [{"bezier": [[0,0],[1,0],[1,1],[0,1]]}]})", {"curve #0", "field 'name': missing"}); }
TEST(curve_file_test, duplicate_names) {
    expect_rejected(R"({"curves": [{"name": "a", "power": [[0,0],[1,0],[0,0],[0,0]]}, {"name": "a", "power": [[0,0],[1,0],[0,0],[0,0]]}]})",
                    {"curve 'a' (#1)", "duplicate name"});
}
TEST(curve_file_test, no_curve_kind) { expect_rejected(R"({"curves": [{"name": "a"}]})", {"curve 'a' (#0)", "no curve"}); }
TEST(curve_file_test, two_curve_kinds) {
    expect_rejected(R"({"curves": [{"name": "a", "power": [[0,0],[1,0],[0,0],[0,0]], "bezier": [[0,0],[1,0],[0,0],[0,0]]}]})", {"exactly one of"});
}
TEST(curve_file_test, unknown_field) {
    expect_rejected(R"({"curves": [{"name": "a", "kochanek_bartels": {"keys": [[0,0],[1,1]], "tensoin": 1}}]})", {"kochanek_bartels.tensoin", "unknown field"});
}
TEST(curve_file_test, wrong_point_dimension) {
    expect_rejected(R"({"curves": [{"name": "a", "bezier": [[0,0],[1,0,0,0],[1,1],[0,1]]}]})", {"bezier[1]", "2 or 3 coordinates, found 4"});
}
TEST(curve_file_test, mixed_point_dimensions) {
    expect_rejected(R"({"curves": [{"name": "a", "bezier": [[0,0],[1,0,0],[1,1],[0,1]]}]})", {"bezier[1]", "has 3 coordinates but the curve's first point has 2"});
}
TEST(curve_file_test, wrong_number_of_control_points) {
    expect_rejected(R"({"curves": [{"name": "a", "bezier": [[0,0],[1,0],[1,1]]}]})", {"field 'bezier'", "exactly 4 points, found 3"});
}
TEST(curve_file_test, fewer_than_two_keys) {
    expect_rejected(R"({"curves": [{"name": "a", "catmull_rom": {"keys": [[0,0]]}}]})", {"catmull_rom.keys", "at least 2 keys"});
}
TEST(curve_file_test, non_numeric_coordinate) {
    expect_rejected(R"({"curves": [{"name": "a", "power": [[0,"x"],[1,0],[0,0],[0,0]]}]})", {"power[0][1]", "expected a number, found string"});
}
TEST(curve_file_test, infinite_value) {
    // JSON has no NaN or infinity literals; a number too large for a double reads as infinity.
    expect_rejected(R"({"curves": [{"name": "a", "power": [[0,1e999],[1,0],[0,0],[0,0]]}]})", {"not finite", "1e999"});
}
TEST(curve_file_test, nan_literal_is_invalid_json) {
    expect_rejected(R"({"curves": [{"name": "a", "power": [[0,NaN],[1,0],[0,0],[0,0]]}]})", {"invalid JSON"});
}
TEST(curve_file_test, tension_array_of_wrong_length) {
    expect_rejected(R"({"curves": [{"name": "a", "kochanek_bartels": {"keys": [[0,0],[1,1],[2,0]], "bias": [0, 1]}}]})",
                    {"kochanek_bartels.bias", "one value per key (3), found 2"});
}
TEST(curve_file_test, unknown_end_condition) {
    expect_rejected(R"({"curves": [{"name": "a", "catmull_rom": {"keys": [[0,0],[1,1]], "ends": "natural"}}]})", {"catmull_rom.ends", "unknown end condition 'natural'"});
}
TEST(curve_file_test, closed_spline_with_ends) {
    expect_rejected(R"({"curves": [{"name": "a", "catmull_rom": {"keys": [[0,0],[1,1],[2,0]], "closed": true, "ends": "chord"}}]})", {"no ends"});
}
TEST(curve_file_test, missing_hermite_tangent) {
    expect_rejected(R"({"curves": [{"name": "a", "hermite": {"p0": [0,0], "p1": [1,0], "d0": [0,1]}}]})", {"hermite.d1", "missing"});
}
TEST(curve_file_test, overflowing_coefficients) {
    expect_rejected(R"({"curves": [{"name": "a", "bezier": [[1.7e308,0],[-1.7e308,0],[1.7e308,0],[0,0]]}]})", {"overflow"});
}
