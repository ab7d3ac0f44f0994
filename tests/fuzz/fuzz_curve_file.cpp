// fuzz_curve_file: libFuzzer target for the curve-file parser.  A file is either rejected with an
// input_error or accepted; an accepted curve must then evaluate and measure without a crash and
// with finite results (its coefficients are finite by the parser's contract).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_file.hpp"
#include "arcbench/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto set = arcbench::parse_curve_text(text, "fuzz.json");
        arcbench::arclength_options<double> o;
        o.tol = {1e-8, 0};
        o.max_depth = 12;
        for (const auto& c : set.curves) {
            if (c.curve.size() > 64) continue;  // keep an input's work small
            const auto t = arcbench::spline_arclength(c.curve, o);
            if (!std::isfinite(t.total) || t.total < 0) std::abort();
            const auto p = c.curve.evaluate(double(c.curve.size()) / 2, 3);
            (void)p;
        }
    } catch (const arcbench::input_error&) {
    }
    return 0;
}
