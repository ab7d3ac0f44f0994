// curve_file.hpp: the JSON format in which users bring their own curves.
//
//   {"curves": [ {"name": "quarter", "bezier": [[1,0], [1,0.55], [0.55,1], [0,1]]}, ... ]}
//
// Each entry has a unique, non-empty "name" and exactly one of
//   "bezier": [P0, P1, P2, P3]
//   "hermite": {"p0": P, "p1": P, "d0": D, "d1": D}
//   "power": [p0, p1, p2, p3]                       Q(u) = p0 + p1 u + p2 u^2 + p3 u^3
//   "kochanek_bartels": {"keys": [P, ...], "tension": x, "continuity": x, "bias": x, "ends": E, "closed": b}
//   "catmull_rom": {"keys": [...], "ends": E, "closed": b}
//   "cardinal": {"keys": [...], "tension": x, "ends": E, "closed": b}
// where x is a number for every key or an array with one number per key (default 0), E is
// "chord" (default), "parabola" or {"start": D, "end": D}, and b is a boolean (default false; a
// closed spline takes no "ends").  Points are arrays of 2 or 3 finite numbers, of one length
// throughout a curve.  Unknown fields are errors, so that a misspelt "tensoin" is not silently
// ignored.
//
// Every curve is held as a spline of 3D segments (a 2D curve has z = 0, which changes no result:
// the zero terms add exactly nothing) together with its dimension, for output.
#pragma once

#include <string>
#include <vector>

#include "arcbench/spline.hpp"

namespace arcbench {

struct named_curve {
    std::string name;
    std::string kind;  // "bezier", "hermite", "power", "kochanek_bartels", "catmull_rom", "cardinal"
    int dimension = 3;
    spline<double, 3> curve;
};

struct curve_set {
    std::string file;
    std::vector<named_curve> curves;

    // Throws input_error naming the file when there is no such curve.
    const named_curve& find(const std::string& name) const;
};

// Reads and validates a curve file; throws input_error with the file, curve, field and problem.
curve_set load_curve_file(const std::string& path);

// The same, from text; `file` names the source in messages.
curve_set parse_curve_text(const std::string& text, const std::string& file);

}  // namespace arcbench
