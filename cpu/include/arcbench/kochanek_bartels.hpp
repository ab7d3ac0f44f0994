// kochanek_bartels.hpp: interpolating splines through keys, built from Hermite segments whose
// tangents are estimated from the neighbouring keys (seed, "Cardinal splines" to "External points").
//
// With D+ = P_{i+1} - P_i and D- = P_i - P_{i-1}, and tension t, continuity c, bias b at key i:
//
//   DS_i = (1-t)(1+c)(1-b)/2 D+ + (1-t)(1-c)(1+b)/2 D-     tangent arriving at key i
//   DD_i = (1-t)(1-c)(1-b)/2 D+ + (1-t)(1+c)(1+b)/2 D-     tangent leaving key i
//
// Segment i -> i+1 is the Hermite cubic (P_i, P_{i+1}, DD_i, DS_{i+1}).  Special cases:
//   Catmull-Rom: t = c = b = 0, DS_i = DD_i = (P_{i+1} - P_{i-1}) / 2;
//   cardinal:    c = b = 0,     DS_i = DD_i = (1-t)/2 (P_{i+1} - P_{i-1});
//   c = 0 gives DS_i = DD_i, so the spline is C1 at the keys.
//
// End conditions for an open spline (seed, "External points: use what you prefer"):
//   chord:     DD_0 = P_1 - P_0,  DS_n = P_n - P_{n-1};
//   parabola:  the tangent at the end of the parabola through the three outer keys at
//              parameters 0, 1, 2: DD_0 = 3/2 (P_1 - P_0) - 1/2 (P_2 - P_1), and symmetrically
//              DS_n = 3/2 (P_n - P_{n-1}) - 1/2 (P_{n-1} - P_{n-2});  with two keys it is the chord;
//   explicit:  DD_0 and DS_n as given.
// Chord and parabola tangents are scaled by (1 - t) of their key, like every other tangent, so
// that tension means the same thing at every key; explicit tangents are used as given.
// A closed spline wraps the key indices and adds the segment n -> 0; it has no end condition.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include "arcbench/bases.hpp"
#include "arcbench/spline.hpp"

namespace arcbench {

// Tension, continuity and bias of one key.
template <class Real>
struct tcb {
    Real tension{0}, continuity{0}, bias{0};
};

enum class end_kind { chord, parabola, explicit_tangents };

template <class Real, int Dim>
struct end_condition {
    end_kind kind = end_kind::chord;
    vec<Real, Dim> start{};  // DD_0, for explicit_tangents
    vec<Real, Dim> end{};    // DS_n, for explicit_tangents
};

// The two tangents at one key.
template <class Real, int Dim>
struct key_tangents {
    vec<Real, Dim> arriving;  // DS_i
    vec<Real, Dim> leaving;   // DD_i
};

// DS_i and DD_i from D- = P_i - P_{i-1}, D+ = P_{i+1} - P_i and the key's parameters.
template <class Real, int Dim>
key_tangents<Real, Dim> kochanek_bartels_tangents(const vec<Real, Dim>& d_minus, const vec<Real, Dim>& d_plus,
                                                  const tcb<Real>& k) {
    const Real one(1), half = Real(1) / Real(2);
    const Real t = one - k.tension, cp = one + k.continuity, cm = one - k.continuity;
    const Real bp = one + k.bias, bm = one - k.bias;
    key_tangents<Real, Dim> r;
    r.arriving = (t * cp * bm * half) * d_plus + (t * cm * bp * half) * d_minus;
    r.leaving = (t * cm * bm * half) * d_plus + (t * cp * bp * half) * d_minus;
    return r;
}

// The Kochanek-Bartels spline through `keys` (at least 2; at least 3 when closed), with one tcb
// per key.  Throws std::invalid_argument on a precondition violation.
template <class Real, int Dim>
spline<Real, Dim> kochanek_bartels_spline(const std::vector<vec<Real, Dim>>& keys, const std::vector<tcb<Real>>& params,
                                          const end_condition<Real, Dim>& ends = {}, bool closed = false) {
    const std::size_t m = keys.size();
    if (m < 2) throw std::invalid_argument("a spline needs at least 2 keys");
    if (closed && m < 3) throw std::invalid_argument("a closed spline needs at least 3 keys");
    if (params.size() != m) throw std::invalid_argument("one tension/continuity/bias per key is required");

    std::vector<key_tangents<Real, Dim>> tangents(m);
    for (std::size_t i = 0; i < m; ++i) {
        const bool first = i == 0, last = i + 1 == m;
        if (closed || (!first && !last)) {
            const auto& prev = keys[first ? m - 1 : i - 1];
            const auto& next = keys[last ? 0 : i + 1];
            tangents[i] = kochanek_bartels_tangents(keys[i] - prev, next - keys[i], params[i]);
            continue;
        }
        vec<Real, Dim> d;
        const Real scale = Real(1) - params[i].tension;
        if (ends.kind == end_kind::explicit_tangents) {
            d = first ? ends.start : ends.end;
        } else if (ends.kind == end_kind::parabola && m >= 3) {
            const Real a = Real(3) / Real(2), b = Real(1) / Real(2);
            d = first ? a * (keys[1] - keys[0]) - b * (keys[2] - keys[1])
                      : a * (keys[m - 1] - keys[m - 2]) - b * (keys[m - 2] - keys[m - 3]);
            d *= scale;
        } else {
            d = first ? keys[1] - keys[0] : keys[m - 1] - keys[m - 2];
            d *= scale;
        }
        tangents[i] = {d, d};
    }

    spline<Real, Dim> s;
    const std::size_t n = closed ? m : m - 1;
    s.segments.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % m;
        s.segments.push_back(to_power(hermite_form<Real, Dim>{keys[i], keys[j], tangents[i].leaving, tangents[j].arriving}));
    }
    return s;
}

// Catmull-Rom: every key with t = c = b = 0.
template <class Real, int Dim>
spline<Real, Dim> catmull_rom_spline(const std::vector<vec<Real, Dim>>& keys, const end_condition<Real, Dim>& ends = {},
                                     bool closed = false) {
    return kochanek_bartels_spline(keys, std::vector<tcb<Real>>(keys.size()), ends, closed);
}

// Cardinal: one tension for every key, c = b = 0.
template <class Real, int Dim>
spline<Real, Dim> cardinal_spline(const std::vector<vec<Real, Dim>>& keys, const Real& tension,
                                  const end_condition<Real, Dim>& ends = {}, bool closed = false) {
    return kochanek_bartels_spline(keys, std::vector<tcb<Real>>(keys.size(), tcb<Real>{tension, Real(0), Real(0)}), ends,
                                   closed);
}

}  // namespace arcbench
