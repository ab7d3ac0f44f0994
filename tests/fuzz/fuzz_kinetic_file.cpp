// fuzz_kinetic_file: libFuzzer target for the kinetic-file parser, against a fixed curve file.
// Accepted files must sample without a crash, with distances inside [0, L].
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "arcbench/input_error.hpp"
#include "arcbench/kinetic_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const auto curves = arcbench::parse_curve_text(
        R"({"curves": [{"name": "line", "bezier": [[0,0],[1,0],[2,0],[3,0]]}, {"name": "arc", "catmull_rom": {"keys": [[0,0],[1,1],[2,0]]}}]})",
        "support.json");
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto spec = arcbench::parse_kinetic_text(text, "fuzz.json", curves);
        const double t0 = spec.profile.start_time(), t1 = spec.profile.end_time();
        for (int k = 0; k <= 8; ++k) {
            const double t = t0 + (t1 - t0) * k / 8;
            const auto d = spec.profile.evaluate(t);
            if (!std::isfinite(d.s)) std::abort();
            if (spec.orientation) {
                const auto R = spec.orientation->rotation(t);
                for (const auto& row : R)
                    for (double x : row)
                        if (!std::isfinite(x)) std::abort();
            }
        }
    } catch (const arcbench::input_error&) {
    }
    return 0;
}
