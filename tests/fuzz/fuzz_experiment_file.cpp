// fuzz_experiment_file: libFuzzer target for the experiment-file parser; accepted experiments
// must expand into configurations without a crash.
#include <cstdint>
#include <string>

#include "arcbench/input_error.hpp"
#include "experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto ex = arcbench::parse_experiment_text(text, "fuzz.toml");
        std::size_t sweep = 1;
        for (const auto& op : ex.operations) sweep += op.methods.size() * op.quadratures.size() * (op.n.size() + op.tol.size() + 1);
        if (sweep < 100000) (void)ex.configurations();
    } catch (const arcbench::input_error&) {
    }
    return 0;
}
