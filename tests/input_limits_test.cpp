// input_limits_test: a size beyond its documented maximum, or one whose memory exceeds what the
// machine has, is refused with a message that names the place, the field, the value, the need
// and the limit; sizes within both pass.
#include <gtest/gtest.h>

#include <string>

#include "arcbench/input_limits.hpp"

using namespace arcbench;

namespace {
std::string message_of(const std::string& where, const std::string& field, long long value, const size_limit& limit,
                       double multiplier = 1) {
    try {
        check_size(where, field, value, limit, multiplier);
    } catch (const input_error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(input_limits_test, a_size_above_its_maximum_is_refused_with_the_limit_named) {
    EXPECT_EQ(message_of("study.toml:5", "[[curve_set]].count", 1000000000000LL, curves_per_set_limit),
              "study.toml:5: [[curve_set]].count: 1000000000000 curves need about 2.05 PB; the limit here is 10000000 curves "
              "(each curve is measured by every configuration)");
    EXPECT_EQ(message_of("", "option --samples", 10000000001LL, samples_limit),
              "option --samples: 10000000001 samples; the limit here is 10000000000 samples (samples are streamed, but each is written out)");
}

TEST(input_limits_test, a_size_that_needs_more_memory_than_available_is_refused) {
    ASSERT_GT(available_memory_bytes(), 0u) << "no /proc/meminfo";
    // Within the maximum of keys, but 1e7 curves of 1e5 keys need 256 TB.
    const std::string m = message_of("f.toml:3", "[[curve_set]].keys", 100000, keys_per_path_limit, 1e7);
    EXPECT_NE(m.find("f.toml:3: [[curve_set]].keys: 100000 keys need about 256 TB, more than the "), std::string::npos) << m;
    EXPECT_NE(m.find(" of memory available now"), std::string::npos) << m;
}

TEST(input_limits_test, sizes_within_the_limits_pass) {
    EXPECT_EQ(message_of("f.toml:1", "[[curve_set]].count", curves_per_set_limit.maximum / 100, curves_per_set_limit), "");
    EXPECT_EQ(message_of("", "option --frames", 200, frames_limit), "");
    EXPECT_EQ(message_of("", "option --samples", samples_limit.maximum, samples_limit), "");  // streamed: no memory
}

TEST(input_limits_test, bytes_are_printed_in_decimal_units) {
    EXPECT_EQ(format_bytes(512), "512 bytes");
    EXPECT_EQ(format_bytes(2.048e15), "2.05 PB");
    EXPECT_EQ(format_bytes(64e9), "64 GB");
}
