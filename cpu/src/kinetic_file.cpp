// kinetic_file.cpp: parsing and validation of kinetic files (see kinetic_file.hpp).
#include "arcbench/kinetic_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arcbench/input_error.hpp"
#include "arcbench/input_limits.hpp"
#include "json_fields.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;

struct context {
    const std::string& file;
    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        throw input_error(file + ": field '" + field + "': " + problem);
    }
};

double number(const context& ctx, const json& j, const std::string& field) { return detail::json_number(ctx, j, field); }

// Rows of `width` numbers, at least 2, with strictly increasing first entries.
std::vector<std::vector<double>> key_rows(const context& ctx, const json& j, const std::string& field, std::size_t width) {
    if (!j.is_array()) ctx.fail(field, std::string("expected an array of keys, found ") + j.type_name());
    if (j.size() < 2) ctx.fail(field, "needs at least 2 keys, found " + std::to_string(j.size()));
    check_size(ctx.file, "field '" + field + "'", static_cast<long long>(j.size()), keys_per_kinetic_file_limit);
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const std::string f = field + "[" + std::to_string(k) + "]";
        if (!j[k].is_array() || j[k].size() != width)
            ctx.fail(f, "expected an array of " + std::to_string(width) + " numbers");
        std::vector<double> row;
        for (std::size_t i = 0; i < width; ++i) row.push_back(number(ctx, j[k][i], f + "[" + std::to_string(i) + "]"));
        if (!rows.empty() && !(row[0] > rows.back()[0]))
            ctx.fail(f, "times must be strictly increasing (" + std::to_string(row[0]) + " after " + std::to_string(rows.back()[0]) + ")");
        rows.push_back(std::move(row));
    }
    return rows;
}

void only_fields(const context& ctx, const json& obj, const std::string& where, std::initializer_list<const char*> allowed) {
    detail::json_only_fields(ctx, obj, where, allowed);
}

std::string string_field(const context& ctx, const json& obj, const char* key, const std::string& fallback) {
    auto it = obj.find(key);
    if (it == obj.end()) return fallback;
    if (!it->is_string()) ctx.fail(key, std::string("expected a string, found ") + it->type_name());
    return it->get<std::string>();
}

}  // namespace

kinetic_spec parse_kinetic_text(const std::string& text, const std::string& file, const curve_set& curves) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw input_error(file + ": invalid JSON: " + e.what());
    }
    const context ctx{file};
    if (!doc.is_object()) throw input_error(file + ": expected a JSON object");
    only_fields(ctx, doc, "", {"curve", "distance_keys", "velocity_keys", "unit", "interpolation", "orientation"});

    kinetic_spec spec;
    spec.file = file;
    if (!doc.contains("curve")) ctx.fail("curve", "missing");
    spec.curve = string_field(ctx, doc, "curve", "");
    const named_curve* curve = nullptr;
    for (const auto& c : curves.curves)
        if (c.name == spec.curve) curve = &c;
    if (!curve) ctx.fail("curve", "no curve named '" + spec.curve + "' in " + curves.file);
    const double length = spline_arclength(curve->curve, arclength_options<double>{}).total;

    const bool has_d = doc.contains("distance_keys"), has_v = doc.contains("velocity_keys");
    if (has_d == has_v) ctx.fail("distance_keys", "give exactly one of distance_keys and velocity_keys");
    if (has_d) {
        const std::string unit = string_field(ctx, doc, "unit", "length");
        if (unit != "length" && unit != "fraction") ctx.fail("unit", "expected \"length\" or \"fraction\", found \"" + unit + "\"");
        const std::string mode = string_field(ctx, doc, "interpolation", "monotone");
        kinetic_interpolation m;
        if (mode == "monotone") m = kinetic_interpolation::monotone;
        else if (mode == "linear") m = kinetic_interpolation::linear;
        else if (mode == "ease_in_out") m = kinetic_interpolation::ease_in_out;
        else ctx.fail("interpolation", "expected monotone, linear or ease_in_out, found \"" + mode + "\"");
        const auto rows = key_rows(ctx, doc["distance_keys"], "distance_keys", 2);
        std::vector<double> t, s;
        // A relative slack of 1e-12 at the top end, the accuracy of the length computed here.
        const double top = unit == "fraction" ? 1.0 : length;
        for (std::size_t k = 0; k < rows.size(); ++k) {
            double d = rows[k][1];
            if (d < 0 || d > top * (1 + 1e-12))
                ctx.fail("distance_keys[" + std::to_string(k) + "][1]",
                         "distance " + std::to_string(d) + " is outside [0, " + (unit == "fraction" ? std::string("1") : std::to_string(length)) +
                             "] of curve '" + spec.curve + "'");
            t.push_back(rows[k][0]);
            s.push_back(std::min(unit == "fraction" ? d * length : d, length));
        }
        spec.profile = distance_profile::from_distance_keys(std::move(t), std::move(s), m);
    } else {
        if (doc.contains("unit") || doc.contains("interpolation")) ctx.fail(doc.contains("unit") ? "unit" : "interpolation", "applies to distance_keys only");
        const auto rows = key_rows(ctx, doc["velocity_keys"], "velocity_keys", 2);
        std::vector<double> t, v;
        for (const auto& r : rows) t.push_back(r[0]), v.push_back(r[1]);
        spec.profile = distance_profile::from_velocity_keys(std::move(t), std::move(v));
        const auto [lo, hi] = spec.profile.range();
        if (lo < 0 || hi > length * (1 + 1e-12))
            ctx.fail("velocity_keys", "the velocities integrate to distances in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                          "], outside [0, " + std::to_string(length) + "] of curve '" + spec.curve + "'");
    }

    if (auto it = doc.find("orientation"); it != doc.end()) {
        const json& o = *it;
        if (!o.is_object()) ctx.fail("orientation", "expected an object");
        only_fields(ctx, o, "orientation", {"axes", "keys", "degrees", "interpolation"});
        if (!o.contains("axes")) ctx.fail("orientation.axes", "missing");
        if (!o["axes"].is_string()) ctx.fail("orientation.axes", "expected a string such as \"ZYX\"");
        const std::string axes = o["axes"].get<std::string>();
        if (!valid_axis_order(axes))
            ctx.fail("orientation.axes", "unknown axis order \"" + axes + "\" (three of X, Y, Z, neighbours different, such as \"ZYX\")");
        bool degrees = true;
        if (auto d = o.find("degrees"); d != o.end()) {
            if (!d->is_boolean()) ctx.fail("orientation.degrees", "expected true or false");
            degrees = d->get<bool>();
        }
        std::string mode = "euler";
        if (auto m = o.find("interpolation"); m != o.end()) {
            if (!m->is_string()) ctx.fail("orientation.interpolation", "expected \"euler\" or \"slerp\"");
            mode = m->get<std::string>();
        }
        if (mode != "euler" && mode != "slerp") ctx.fail("orientation.interpolation", "expected \"euler\" or \"slerp\", found \"" + mode + "\"");
        if (!o.contains("keys")) ctx.fail("orientation.keys", "missing");
        const auto rows = key_rows(ctx, o["keys"], "orientation.keys", 4);
        const double scale = degrees ? M_PI / 180 : 1.0;
        std::vector<double> t;
        std::vector<std::array<double, 3>> a;
        for (const auto& r : rows) t.push_back(r[0]), a.push_back({r[1] * scale, r[2] * scale, r[3] * scale});
        spec.orientation.emplace(axes, std::move(t), std::move(a),
                                 mode == "slerp" ? orientation_interpolation::slerp : orientation_interpolation::euler);
    }
    return spec;
}

kinetic_spec load_kinetic_file(const std::string& path, const curve_set& curves) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error(path + ": cannot open the kinetic file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_kinetic_text(ss.str(), path, curves);
}

}  // namespace arcbench
