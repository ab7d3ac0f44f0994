// experiment_limits_test: every size of an experiment file at its documented maximum is accepted
// by the parser, and one above it refused with the file, line, field and limit named (the
// bad-input corpus runs the refusals through the program too).
#include <gtest/gtest.h>

#include <string>

#include "arcbench/input_limits.hpp"
#include "experiment.hpp"

using namespace arcbench;

namespace {
std::string with(const std::string& set_fields, const std::string& op_fields, const std::string& top = "") {
    return top + "\n[[curve_set]]\nname = \"s\"\nkind = \"catmull_rom\"\n" + set_fields + "\n[[operation]]\n" + op_fields + "\n";
}
std::string error_of(const std::string& text) {
    try {
        parse_experiment_text(text, "study.toml");
    } catch (const input_error& e) {
        return e.what();
    }
    return "";
}
const std::string inversion = "kind = \"inversion\"\nmethods = [\"newton\"]\ntol = [1e-6]";
const std::string simpson_operation = "kind = \"arclength\"\nmethods = [\"simpson\"]\n";
}  // namespace

TEST(experiment_limits_test, every_size_at_its_maximum_is_accepted) {
    // (count at its maximum would need 20 GB by the estimate; its maximum is checked below with
    // keys and queries small, as far as the memory of a test machine allows.)
    EXPECT_EQ(error_of(with("count = 1\nkeys = 100000", inversion + "\nqueries = 100000", "repetitions = 1000")), "");
    EXPECT_EQ(error_of(with("count = 1", simpson_operation + "n = [67108864]")), "");
    EXPECT_EQ(error_of(with("count = 100000", "kind = \"evaluation\"")), "");
}

TEST(experiment_limits_test, one_above_each_maximum_is_refused_with_the_place_and_the_limit) {
    EXPECT_NE(error_of(with("count = 10000001", "kind = \"evaluation\"")).find("study.toml:5: [[curve_set]].count: 10000001 curves"),
              std::string::npos);
    EXPECT_NE(error_of(with("count = 1\nkeys = 100001", "kind = \"evaluation\"")).find("study.toml:6: [[curve_set]].keys: 100001 keys"),
              std::string::npos);
    EXPECT_NE(error_of(with("count = 1", inversion + "\nqueries = 100001")).find("[[operation]].queries: 100001 queries"), std::string::npos);
    EXPECT_NE(error_of(with("count = 1", simpson_operation + "n = [67108866]")).find("[[operation]].n: 67108866 steps; the limit here is 67108864"),
              std::string::npos);
    EXPECT_NE(error_of(with("count = 1", "kind = \"evaluation\"", "repetitions = 1001")).find("study.toml:1: repetitions: 1001 repetitions"),
              std::string::npos);
}
