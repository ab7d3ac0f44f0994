// kinetic_file.hpp: the JSON file that describes a motion along a curve of a curve file.
//
//   {"curve": NAME,
//    "distance_keys": [[t, s], ...],             or "velocity_keys": [[t, v], ...]
//    "unit": "length" | "fraction",              (distance keys; default "length")
//    "interpolation": "monotone" | "linear" | "ease_in_out",   (distance keys; default monotone)
//    "orientation": {"axes": "ZYX", "keys": [[t, a1, a2, a3], ...], "degrees": true,
//                    "interpolation": "euler" | "slerp"}}     (optional; degrees default true)
// Times strictly increase; distances (and the distances velocity keys integrate to) stay in
// [0, L] of the named curve.  Violations are input_errors naming the file, the field and the key.
#pragma once

#include <optional>
#include <string>

#include "arcbench/curve_file.hpp"
#include "arcbench/kinetic.hpp"
#include "arcbench/orientation.hpp"

namespace arcbench {

struct kinetic_spec {
    std::string file;
    std::string curve;
    distance_profile profile;
    std::optional<orientation_track> orientation;
};

// Reads a kinetic file against the curves of `curves` (the named curve's length, by adaptive
// Gauss at 1e-12, checks and scales the distances).
kinetic_spec load_kinetic_file(const std::string& path, const curve_set& curves);
kinetic_spec parse_kinetic_text(const std::string& text, const std::string& file, const curve_set& curves);

}  // namespace arcbench
