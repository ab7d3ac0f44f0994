// chord_sum.hpp: arclength as the length of an inscribed polygon (seed, "Approximated arclength").
//
//   C_n = sum_{j=1}^{n} |Q(u_j) - Q(u_{j-1})|,  u_j = a + j (b - a) / n.
//
// Each chord is at most the arc it spans, so C_n <= L and C_n increases to L.  For a smooth
// curve the chord of a piece of length l with curvature k is l (1 - k^2 l^2 / 24 + O(l^4)), so
// L - C_n = c2 h^2 + c4 h^4 + ... and Richardson's extrapolation
//   R_n = (4 C_n - C_{n/2}) / 3,   n even,
// removes the h^2 term (order 4).  The points of C_{n/2} are every other point of C_n, so R_n
// costs no extra evaluations.  Estimates: err(C_n) ~ (C_n - C_{n/2}) / 3; err(R_n) ~ |R_n - R_{n/2}|
// / 15 when 4 divides n, else |R_n - C_n| (an overestimate).
//
// Wang's chord count (chord_sum_wang), the strategy of Skia's and Rive's contour measures: for a
// Bezier curve of degree d with control points P_i, the polygon through n + 1 equally spaced
// parameters lies within d (d - 1) / 8 max_i |P_i - 2 P_(i+1) + P_(i+2)| / n^2 of the curve (Wang
// Guozhao, 1984; stated and proved in Filip, Magedson and Markot, "Surface algorithms using bounds
// on derivatives", CAGD 3, 1986: |f - linear interpolant| <= (t1 - t0)^2 sup |f''| / 8, and
// sup |B''| <= d (d - 1) max |P_i - 2 P_(i+1) + P_(i+2)|), so
//   n = ceil(sqrt(d (d - 1) / 8 max |P_i - 2 P_(i+1) + P_(i+2)| / tol)),  d = 3,
// chords keep the polygon within the flatness tol of the curve; their lengths are then summed.
// The tolerance is a distance (the flatness), not the length's error: the chords still
// underestimate the length by about the sum of 8 delta^2 / (3 l) over chords of length l and
// sag delta.  The count is rounded up to even and capped at wang_max_chords (status max_depth when
// the cap binds, else not_adaptive); the error estimate is C_n - C_(n/2) over 3 as for the plain sum.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "arcbench/bases.hpp"
#include "arcbench/cubic.hpp"
#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// The chord sum's precondition: n positive, and even when extrapolated (std::invalid_argument).
inline void check_chord_count(int n, bool richardson) {
    if (n <= 0) throw std::invalid_argument("a chord sum needs a positive number of chords");
    if (richardson && n % 2 != 0) throw std::invalid_argument("the extrapolated chord sum needs an even number of chords");
}

// The polygon sums over [a, b] with n chords at u_j = a + j (b - a) / n: of all n chords (fine),
// of every other point (coarse) and of every fourth (quarter), each compensated; every chord's
// length also goes to on_chord(j, length), j = 1..n, for a caller that keeps the polygon (the
// wang-table inversion's table).
template <class Real>
struct polygon_sums {
    Real fine, coarse, quarter;
};

template <class Real, int Dim, class OnChord>
polygon_sums<Real> sum_chords(const cubic<Real, Dim>& c, const Real& a, const Real& b, int n, OnChord&& on_chord) {
    const Real h = (b - a) / Real(n);
    compensated_sum<Real> fine, coarse, quarter;
    auto prev = c.position(a);
    auto prev2 = prev, prev4 = prev;
    for (int j = 1; j <= n; ++j) {
        const auto q = c.position(j == n ? b : a + h * Real(j));
        const Real chord = norm(q - prev);
        fine.add(chord);
        on_chord(j, chord);
        prev = q;
        if (j % 2 == 0) {
            coarse.add(norm(q - prev2));
            prev2 = q;
        }
        if (j % 4 == 0) {
            quarter.add(norm(q - prev4));
            prev4 = q;
        }
    }
    return {fine.value(), coarse.value(), quarter.value()};
}

template <class Real, int Dim>
quadrature_result<Real> chord_sum(const cubic<Real, Dim>& c, const Real& a, const Real& b, int n,
                                  bool richardson = false) {
    using std::abs;
    check_chord_count(n, richardson);
    const auto sums = sum_chords(c, a, b, n, [](int, const Real&) {});
    quadrature_result<Real> r;
    r.evaluations = static_cast<std::size_t>(n) + 1;
    r.status = quadrature_status::not_adaptive;
    const Real cn = sums.fine;
    if (!richardson) {
        r.value = cn;
        r.error_estimate = n % 2 == 0 ? abs(cn - sums.coarse) / Real(3) : Real(0);
        return r;
    }
    const Real rn = (Real(4) * cn - sums.coarse) / Real(3);
    r.value = rn;
    if (n % 4 == 0) {
        const Real rhalf = (Real(4) * sums.coarse - sums.quarter) / Real(3);
        r.error_estimate = abs(rn - rhalf) / Real(15);
    } else {
        r.error_estimate = abs(rn - cn);
    }
    return r;
}

// At most this many chords from Wang's count (a maximal second difference of 1 at flatness 1e-12
// needs sqrt(0.75e12), 8.7e5).
inline constexpr int wang_max_chords = 1 << 22;

// Wang's count for the piece [a, b] of c at flatness tol (file comment), before the cap.
template <class Real, int Dim>
Real wang_chord_count(const cubic<Real, Dim>& c, const Real& a, const Real& b, const Real& tol) {
    using std::ceil;
    using std::sqrt;
    const auto& p = bezier_piece(c, a, b).points;
    const Real m0 = norm(p[0] - p[1] * Real(2) + p[2]), m1 = norm(p[1] - p[2] * Real(2) + p[3]);
    const Real m = m0 > m1 ? m0 : m1;
    const Real n = ceil(sqrt(Real(3 * 2) / Real(8) * m / tol));
    return n >= Real(1) ? n : Real(1);
}

// The count used: Wang's, rounded up to even (the error estimate compares with the sum of every
// other point), capped.
template <class Real>
int wang_chords_used(const Real& count) {
    if (!(count <= Real(wang_max_chords))) return wang_max_chords;
    const int n = int(count);
    return n % 2 == 0 ? n : n + 1;
}

// The chord sum with Wang's count for flatness tol on [a, b].
template <class Real, int Dim>
quadrature_result<Real> chord_sum_wang(const cubic<Real, Dim>& c, const Real& a, const Real& b, const Real& tol) {
    if (!(tol > Real(0))) throw std::invalid_argument("chord-wang needs a positive flatness tolerance");
    const Real n = wang_chord_count(c, a, b, tol);
    const bool capped = !(n <= Real(wang_max_chords));
    auto r = chord_sum(c, a, b, wang_chords_used(n));
    if (capped) r.status = quadrature_status::max_depth;
    return r;
}

}  // namespace arcbench
