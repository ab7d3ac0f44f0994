// cli_support.hpp: what every arcbench subcommand shares: number formatting for CSV, list
// parsing for options, the set of curves a command works on, and the backend it runs on.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arcbench/curve_file.hpp"
#include "arcbench/gpu/vulkan_engine.hpp"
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

// The value of an option as parsed by the library (a method name, say): the library's
// std::invalid_argument becomes an input_error naming the option, exit code 2.
template <class Parse>
auto parse_option(const std::string& option, Parse&& parse) {
    try {
        return parse();
    } catch (const std::invalid_argument& e) {
        throw input_error("option " + option + ": " + e.what());
    }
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

// --backend cpu|gpu, --device and --threads: the engine a command runs on (engine.hpp).
inline std::unique_ptr<engine> open_backend(const std::string& backend, const std::string& device, int threads = 0) {
    return gpu::open_engine(parse_option("--backend", [&] { return parse_backend(backend); }), device, threads);
}

// Adds --curves FILE (required) and --curve NAME to a command.
inline void add_curve_options(CLI::App* sub, std::string& curves, std::string& curve) {
    sub->add_option("--curves", curves, "Curve file (JSON)")->required();
    sub->add_option("--curve", curve, "Only the curve with this name");
}

// Adds --backend and --device to a command.
inline void add_backend_options(CLI::App* sub, std::string& backend, std::string& device) {
    sub->add_option("--backend", backend, "cpu or gpu (Vulkan)")->capture_default_str();
    sub->add_option("--device", device, "Vulkan device index or name (default: ARCBENCH_VULKAN_DEVICE, else the best)");
}

}  // namespace arcbench::cli
