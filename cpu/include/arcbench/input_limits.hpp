// input_limits.hpp: the largest size that an input file or option may set, and the memory check
// that a size passes before anything is allocated or run, so that a small input can neither
// exhaust memory nor run without bound by accident.  docs/file-formats.md lists the limits.
//
// A size is refused, with input_error (exit code 2), when it exceeds its documented maximum, or
// when the memory it needs (its count times a per-item estimate) exceeds the memory available
// now (MemAvailable of /proc/meminfo, where there is one).  The message names the place (file
// and line, or the option), the field, the value, what it needs and the limit, and why.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "arcbench/input_error.hpp"

namespace arcbench {

struct size_limit {
    const char* unit;         // what is counted ("curves")
    long long maximum;        // the documented maximum
    double bytes_per_unit;    // the memory one unit needs (an estimate; 0 for none)
    const char* reason;       // why the maximum is where it is
};

// The limits, one per size an input can set (docs/file-formats.md).
inline constexpr size_limit curves_per_set_limit{"curves", 10'000'000, 2048, "each curve is measured by every configuration"};
inline constexpr size_limit keys_per_path_limit{"keys", 100'000, 256, "a path's segments are measured one by one"};
inline constexpr size_limit queries_per_curve_limit{"queries", 100'000, 64, "each query is scored against a 50-digit reference"};
inline constexpr size_limit steps_per_segment_limit{"steps", 1 << 26, 0, "a fixed rule evaluates the curve n + 1 times per segment"};
inline constexpr size_limit repetitions_limit{"repetitions", 1000, 0, "every configuration is timed this many times"};
inline constexpr size_limit curves_per_file_limit{"curves", 10'000'000, 2048, "every curve of a file is parsed and kept"};
inline constexpr size_limit keys_per_kinetic_file_limit{"keys", 1'000'000, 128, "every key is parsed and kept"};
inline constexpr size_limit samples_limit{"samples", 10'000'000'000LL, 0, "samples are streamed, but each is written out"};
inline constexpr size_limit frames_limit{"frames", 100'000'000, 64, "every frame is computed and kept"};
inline constexpr size_limit distances_limit{"distances", 10'000'000, 64, "every distance is inverted and kept"};

// The memory available to this process now, in bytes: MemAvailable from /proc/meminfo; 0 where
// that is not known (then only the maxima apply).
inline std::uint64_t available_memory_bytes() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return 0;
}

// "1.2 GB": bytes in decimal units, three digits.
inline std::string format_bytes(double bytes) {
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    while (bytes >= 1000 && u < 6) bytes /= 1000, ++u;
    char b[48];
    std::snprintf(b, sizeof b, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
    return b;
}

// Throws input_error unless 0 <= value <= limit.maximum and value units fit in the memory
// available.  `where` is the file and line ("study.toml:5"; empty for an option), `field` the
// field ("[[curve_set]].count", "option --samples").  `multiplier` scales the memory per unit (e.g. the curves that each
// key count applies to).
inline void check_size(const std::string& where, const std::string& field, long long value, const size_limit& limit,
                       double multiplier = 1) {
    const double need = double(value) * limit.bytes_per_unit * multiplier;
    std::ostringstream m;
    if (!where.empty()) m << where << ": ";
    m << field << ": " << value << " " << limit.unit;
    if (value > limit.maximum) {
        if (need > 0) m << " need about " << format_bytes(need);
        m << "; the limit here is " << limit.maximum << " " << limit.unit << " (" << limit.reason << ")";
        throw input_error(m.str());
    }
    const std::uint64_t available = available_memory_bytes();
    if (available > 0 && need > double(available)) {
        m << " need about " << format_bytes(need) << ", more than the " << format_bytes(double(available))
          << " of memory available now; use fewer";
        throw input_error(m.str());
    }
}

}  // namespace arcbench
