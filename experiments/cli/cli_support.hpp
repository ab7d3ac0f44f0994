// cli_support.hpp: what every arcbench subcommand shares: number formatting for CSV, list
// parsing for options, and the set of curves a command works on.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "arcbench/curve_file.hpp"
#include "arcbench/input_error.hpp"

namespace arcbench::cli {

// 17 significant digits for double (enough to read back exactly), 9 for float.
inline std::string format_number(double x, int digits = 17) {
    char buf[64];
    if (x == 0) x = 0;  // print -0 as 0
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

// "0,0.5,1" -> {0, 0.5, 1}; throws input_error naming the option on anything else.
inline std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, end - start);
        char* stop = nullptr;
        const double x = std::strtod(item.c_str(), &stop);
        if (item.empty() || stop != item.c_str() + item.size() || !std::isfinite(x))
            throw input_error("option " + option + ": '" + item + "' is not a finite number");
        out.push_back(x);
        start = end + 1;
    }
    return out;
}

// The curves a command runs on: the one named by --curve, or all of the file's.
inline std::vector<const named_curve*> select_curves(const curve_set& set, const std::string& name) {
    std::vector<const named_curve*> out;
    if (!name.empty())
        out.push_back(&set.find(name));
    else
        for (const auto& c : set.curves) out.push_back(&c);
    return out;
}

}  // namespace arcbench::cli
