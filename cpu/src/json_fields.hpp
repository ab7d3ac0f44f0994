// json_fields.hpp: the field checks shared by the curve-file and kinetic-file parsers.  Context
// is any type with `[[noreturn]] void fail(const std::string& field, const std::string& problem)`
// that turns a problem into an input_error naming the file (and, for curves, the curve).
#pragma once

#include <cmath>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace arcbench::detail {

// A finite number, or the context's error naming `field`.
template <class Context>
double json_number(const Context& ctx, const nlohmann::json& j, const std::string& field) {
    if (!j.is_number()) ctx.fail(field, std::string("expected a number, found ") + j.type_name());
    const double x = j.get<double>();
    if (!std::isfinite(x)) ctx.fail(field, "the value is not finite");
    return x;
}

// Rejects any key of `obj` not in `allowed`, naming it as `where.key` and listing the allowed ones.
template <class Context>
void json_only_fields(const Context& ctx, const nlohmann::json& obj, const std::string& where,
                      std::initializer_list<const char*> allowed) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || it.key() == a;
        if (ok) continue;
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        ctx.fail(where.empty() ? it.key() : where + "." + it.key(), "unknown field (expected one of: " + list + ")");
    }
}

}  // namespace arcbench::detail
