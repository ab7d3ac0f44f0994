// curve_file.cpp: parsing and validation of curve files (see curve_file.hpp).
#include "arcbench/curve_file.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arcbench/bases.hpp"
#include "arcbench/input_error.hpp"
#include "arcbench/input_limits.hpp"
#include "arcbench/kochanek_bartels.hpp"
#include "json_fields.hpp"

namespace arcbench {
namespace {

using json = nlohmann::json;

// Where in the file a value sits, for messages: "FILE: curve 'NAME' (#I): field 'F': problem".
struct context {
    const std::string& file;
    std::string curve;  // "curve 'a' (#2)" or "curve #2"

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        std::string msg = file + ": ";
        if (!curve.empty()) msg += curve + ": ";
        if (!field.empty()) msg += "field '" + field + "': ";
        throw input_error(msg + problem);
    }
};

std::string type_name(const json& j) { return j.type_name(); }

double number(const context& ctx, const json& j, const std::string& field) { return detail::json_number(ctx, j, field); }

// A point of 2 or 3 numbers; *dimension is set by the first point and enforced afterwards.
vec<double, 3> point(const context& ctx, const json& j, const std::string& field, int* dimension) {
    if (!j.is_array()) ctx.fail(field, "expected a point (an array of 2 or 3 numbers), found " + type_name(j));
    if (j.size() != 2 && j.size() != 3)
        ctx.fail(field, "a point has 2 or 3 coordinates, found " + std::to_string(j.size()));
    const int d = static_cast<int>(j.size());
    if (*dimension == 0) *dimension = d;
    if (d != *dimension)
        ctx.fail(field, "this point has " + std::to_string(d) + " coordinates but the curve's first point has " +
                            std::to_string(*dimension));
    vec<double, 3> p{};
    for (int i = 0; i < d; ++i) p[i] = number(ctx, j[i], field + "[" + std::to_string(i) + "]");
    return p;
}

std::vector<vec<double, 3>> point_list(const context& ctx, const json& j, const std::string& field, int* dimension,
                                       std::size_t exact = 0) {
    if (!j.is_array()) ctx.fail(field, "expected an array of points, found " + type_name(j));
    if (exact != 0 && j.size() != exact)
        ctx.fail(field, "expected exactly " + std::to_string(exact) + " points, found " + std::to_string(j.size()));
    std::vector<vec<double, 3>> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(point(ctx, j[i], field + "[" + std::to_string(i) + "]", dimension));
    return out;
}

void only_fields(const context& ctx, const json& obj, const std::string& where, std::initializer_list<const char*> allowed) {
    detail::json_only_fields(ctx, obj, where, allowed);
}

const json& required(const context& ctx, const json& obj, const std::string& where, const char* key) {
    auto it = obj.find(key);
    if (it == obj.end()) ctx.fail(where + "." + key, "missing");
    return *it;
}

// A per-key parameter: a number for every key or an array with one number per key.
std::vector<double> per_key(const context& ctx, const json& obj, const std::string& where, const char* key, std::size_t n) {
    auto it = obj.find(key);
    if (it == obj.end()) return std::vector<double>(n, 0.0);
    const std::string field = where + "." + key;
    if (it->is_number()) return std::vector<double>(n, number(ctx, *it, field));
    if (!it->is_array()) ctx.fail(field, "expected a number or an array of numbers, found " + type_name(*it));
    if (it->size() != n)
        ctx.fail(field, "expected one value per key (" + std::to_string(n) + "), found " + std::to_string(it->size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(number(ctx, (*it)[i], field + "[" + std::to_string(i) + "]"));
    return v;
}

spline<double, 3> key_spline(const context& ctx, const json& obj, const std::string& kind, int* dimension) {
    if (!obj.is_object()) ctx.fail(kind, "expected an object with \"keys\", found " + type_name(obj));
    if (kind == "kochanek_bartels")
        only_fields(ctx, obj, kind, {"keys", "tension", "continuity", "bias", "ends", "closed"});
    else if (kind == "cardinal")
        only_fields(ctx, obj, kind, {"keys", "tension", "ends", "closed"});
    else
        only_fields(ctx, obj, kind, {"keys", "ends", "closed"});

    const auto keys = point_list(ctx, required(ctx, obj, kind, "keys"), kind + ".keys", dimension);
    bool closed = false;
    if (auto it = obj.find("closed"); it != obj.end()) {
        if (!it->is_boolean()) ctx.fail(kind + ".closed", "expected true or false, found " + type_name(*it));
        closed = it->get<bool>();
    }
    if (keys.size() < 2) ctx.fail(kind + ".keys", "a spline needs at least 2 keys, found " + std::to_string(keys.size()));
    if (closed && keys.size() < 3) ctx.fail(kind + ".keys", "a closed spline needs at least 3 keys");

    const std::size_t n = keys.size();
    std::vector<tcb<double>> params(n);
    if (kind == "kochanek_bartels" || kind == "cardinal") {
        const auto t = per_key(ctx, obj, kind, "tension", n);
        for (std::size_t i = 0; i < n; ++i) params[i].tension = t[i];
    }
    if (kind == "kochanek_bartels") {
        const auto c = per_key(ctx, obj, kind, "continuity", n);
        const auto b = per_key(ctx, obj, kind, "bias", n);
        for (std::size_t i = 0; i < n; ++i) params[i].continuity = c[i], params[i].bias = b[i];
    }

    end_condition<double, 3> ends;
    if (auto it = obj.find("ends"); it != obj.end()) {
        const std::string field = kind + ".ends";
        if (closed) ctx.fail(field, "a closed spline has no ends");
        if (it->is_string()) {
            const auto s = it->get<std::string>();
            if (s == "chord")
                ends.kind = end_kind::chord;
            else if (s == "parabola")
                ends.kind = end_kind::parabola;
            else
                ctx.fail(field, "unknown end condition '" + s + "' (expected \"chord\", \"parabola\" or {\"start\": D, \"end\": D})");
        } else if (it->is_object()) {
            only_fields(ctx, *it, field, {"start", "end"});
            ends.kind = end_kind::explicit_tangents;
            ends.start = point(ctx, required(ctx, *it, field, "start"), field + ".start", dimension);
            ends.end = point(ctx, required(ctx, *it, field, "end"), field + ".end", dimension);
        } else {
            ctx.fail(field, "expected \"chord\", \"parabola\" or {\"start\": D, \"end\": D}, found " + type_name(*it));
        }
    }
    return kochanek_bartels_spline(keys, params, ends, closed);
}

named_curve parse_curve(const context& ctx, const json& entry) {
    static const char* kinds[] = {"bezier", "hermite", "power", "kochanek_bartels", "catmull_rom", "cardinal"};
    named_curve c;
    c.dimension = 0;
    std::string kind;
    for (const char* k : kinds) {
        if (!entry.contains(k)) continue;
        if (!kind.empty()) ctx.fail(k, "a curve has exactly one of bezier, hermite, power, kochanek_bartels, catmull_rom, cardinal; this one also has " + kind);
        kind = k;
    }
    only_fields(ctx, entry, "", {"name", "bezier", "hermite", "power", "kochanek_bartels", "catmull_rom", "cardinal"});
    if (kind.empty()) ctx.fail("", "no curve: expected one of bezier, hermite, power, kochanek_bartels, catmull_rom, cardinal");
    c.kind = kind;
    const json& body = entry.at(kind);
    if (kind == "bezier") {
        const auto p = point_list(ctx, body, kind, &c.dimension, 4);
        c.curve.segments.push_back(to_power(bezier_form<double, 3>{{p[0], p[1], p[2], p[3]}}));
    } else if (kind == "power") {
        const auto p = point_list(ctx, body, kind, &c.dimension, 4);
        cubic<double, 3> q;
        for (int k = 0; k < 4; ++k) q.p[k] = p[k];
        c.curve.segments.push_back(q);
    } else if (kind == "hermite") {
        if (!body.is_object()) ctx.fail(kind, "expected an object with p0, p1, d0, d1, found " + type_name(body));
        only_fields(ctx, body, kind, {"p0", "p1", "d0", "d1"});
        hermite_form<double, 3> h;
        h.p0 = point(ctx, required(ctx, body, kind, "p0"), kind + ".p0", &c.dimension);
        h.p1 = point(ctx, required(ctx, body, kind, "p1"), kind + ".p1", &c.dimension);
        h.d0 = point(ctx, required(ctx, body, kind, "d0"), kind + ".d0", &c.dimension);
        h.d1 = point(ctx, required(ctx, body, kind, "d1"), kind + ".d1", &c.dimension);
        c.curve.segments.push_back(to_power(h));
    } else {
        c.curve = key_spline(ctx, body, kind, &c.dimension);
    }
    // A curve whose coefficients overflow although its points are finite (points near the
    // largest double): reject rather than compute with infinities.
    for (const auto& s : c.curve.segments)
        for (const auto& p : s.p)
            for (int d = 0; d < 3; ++d)
                if (!std::isfinite(p[d])) ctx.fail(kind, "the curve's power-basis coefficients overflow (points too close to the largest double)");
    return c;
}

std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
        if (text[i] == '\n') ++line, col = 1;
        else ++col;
    }
    return {line, col};
}

}  // namespace

const named_curve& curve_set::find(const std::string& name) const {
    for (const auto& c : curves)
        if (c.name == name) return c;
    throw input_error(file + ": no curve named '" + name + "'");
}

curve_set parse_curve_text(const std::string& text, const std::string& file) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        auto [line, col] = line_and_column(text, e.byte);
        std::string what = e.what();
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        throw input_error(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": invalid JSON: " + what);
    } catch (const json::exception& e) {
        // nlohmann reports a number beyond the range of double (1e999) this way, without a position.
        std::string what = e.what();
        if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        throw input_error(file + ": a number is not finite (" + what + ")");
    }
    const context top{file, ""};
    if (!doc.is_object()) top.fail("", "expected an object {\"curves\": [...]}, found " + type_name(doc));
    only_fields(top, doc, "", {"curves"});
    if (!doc.contains("curves")) top.fail("curves", "missing");
    const json& list = doc["curves"];
    if (!list.is_array()) top.fail("curves", "expected an array of curves, found " + type_name(list));
    if (list.empty()) top.fail("curves", "the file holds no curves");
    check_size(file, "field 'curves'", static_cast<long long>(list.size()), curves_per_file_limit);

    curve_set set;
    set.file = file;
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const json& entry = list[i];
        context ctx{file, "curve #" + std::to_string(i)};
        if (!entry.is_object()) ctx.fail("", "expected an object, found " + type_name(entry));
        auto it = entry.find("name");
        if (it == entry.end()) ctx.fail("name", "missing");
        if (!it->is_string()) ctx.fail("name", "expected a string, found " + type_name(*it));
        const std::string name = it->get<std::string>();
        if (name.empty()) ctx.fail("name", "empty");
        ctx.curve = "curve '" + name + "' (#" + std::to_string(i) + ")";
        if (!names.insert(name).second) ctx.fail("name", "duplicate name: another curve is already called '" + name + "'");
        named_curve c = parse_curve(ctx, entry);
        c.name = name;
        set.curves.push_back(std::move(c));
    }
    return set;
}

curve_set load_curve_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error(path + ": cannot open the curve file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_curve_text(ss.str(), path);
}

}  // namespace arcbench
