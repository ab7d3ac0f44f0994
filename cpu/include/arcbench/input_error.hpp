// input_error.hpp: the one exception type for bad user input (files and options).
//
// Its message names the file, the item (curve, key, line) and the field, and states the problem;
// the programs print it and exit with code 2 (exit_code_bad_input), so scripts can tell bad input
// (2) from failures of arcbench itself (1).
#pragma once

#include <stdexcept>
#include <string>

namespace arcbench {

inline constexpr int exit_code_bad_input = 2;

class input_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace arcbench
