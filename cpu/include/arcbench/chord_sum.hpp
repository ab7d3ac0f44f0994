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
#pragma once

#include <cmath>
#include <stdexcept>

#include "arcbench/cubic.hpp"
#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// The chord sum's precondition: n positive, and even when extrapolated (std::invalid_argument).
inline void check_chord_count(int n, bool richardson) {
    if (n <= 0) throw std::invalid_argument("a chord sum needs a positive number of chords");
    if (richardson && n % 2 != 0) throw std::invalid_argument("the extrapolated chord sum needs an even number of chords");
}

template <class Real, int Dim>
quadrature_result<Real> chord_sum(const cubic<Real, Dim>& c, const Real& a, const Real& b, int n,
                                  bool richardson = false) {
    using std::abs;
    check_chord_count(n, richardson);
    const Real h = (b - a) / Real(n);
    compensated_sum<Real> fine, coarse, quarter;
    auto prev = c.position(a);
    auto prev2 = prev, prev4 = prev;
    for (int j = 1; j <= n; ++j) {
        const auto q = c.position(j == n ? b : a + h * Real(j));
        fine.add(norm(q - prev));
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
    quadrature_result<Real> r;
    r.evaluations = static_cast<std::size_t>(n) + 1;
    r.status = quadrature_status::not_adaptive;
    const Real cn = fine.value();
    if (!richardson) {
        r.value = cn;
        r.error_estimate = n % 2 == 0 ? abs(cn - coarse.value()) / Real(3) : Real(0);
        return r;
    }
    const Real rn = (Real(4) * cn - coarse.value()) / Real(3);
    r.value = rn;
    if (n % 4 == 0) {
        const Real rhalf = (Real(4) * coarse.value() - quarter.value()) / Real(3);
        r.error_estimate = abs(rn - rhalf) / Real(15);
    } else {
        r.error_estimate = abs(rn - cn);
    }
    return r;
}

}  // namespace arcbench
