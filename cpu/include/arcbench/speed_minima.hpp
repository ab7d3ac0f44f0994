// speed_minima.hpp: where the speed of a cubic has its interior minima.
//
// The arclength integrand |Q'(u)| is analytic except where Q'(u) = 0 (a cusp: the speed has a
// kink, |Q'| ~ k |u - u0|), and it is nearly singular where the speed has a small minimum (its
// complex singularities approach the real axis at distance ~ min speed / |Q''|).  Splitting the
// integral at the minima of |Q'|^2 puts those points at the ends of the pieces, where every rule
// here is at its best (issue 3; a standard device, see e.g. Piessens et al., QUADPACK, 1983,
// the "points" variant qagp).
//
// The minima are the roots of g(u) = Q'(u).Q''(u) = (|Q'|^2)'/2 where g goes from negative to
// positive.  g is a cubic; its monotone pieces are delimited by the roots of
//   g'(u) = |Q''|^2 + Q'.Q''' = (12 A u^2 + 6 B u + 2 C) / 2
// (from the seed's quartic).  On each piece with a sign change, the root is found by Newton's
// method kept inside the bracket, falling back to bisection (safeguarded_root).  g itself is
// evaluated from Q' and Q'' directly, not from the expanded quartic, so the minimum is located
// to full precision even where the quartic cancels.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arcbench/cubic.hpp"

namespace arcbench {

// Roots of a u^2 + b u + c in (lo, hi), ascending, without cancellation (the stable form
// q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2, roots q/a and c/q).  Returns the count.
template <class Real>
int quadratic_roots_in(const Real& a, const Real& b, const Real& c, const Real& lo, const Real& hi,
                       std::array<Real, 2>& out) {
    using std::sqrt;
    int n = 0;
    auto keep = [&](const Real& r) {
        if (r > lo && r < hi) out[n++] = r;
    };
    if (a == Real(0)) {
        if (b != Real(0)) keep(-c / b);
        return n;
    }
    const Real disc = b * b - Real(4) * a * c;
    if (disc < Real(0)) return 0;
    const Real q = -(b + (b < Real(0) ? -sqrt(disc) : sqrt(disc))) / Real(2);
    if (q != Real(0)) {
        keep(q / a);
        keep(c / q);
    } else {
        keep(Real(0));  // b = 0 and c = 0: double root at 0
    }
    if (n == 2 && out[1] < out[0]) std::swap(out[0], out[1]);
    if (n == 2 && out[0] == out[1]) n = 1;
    return n;
}

// Root of f in [lo, hi] with f(lo) < 0 < f(hi), by Newton steps kept inside the bracket and
// bisection whenever a step would leave it, the derivative is not positive, or the step is not
// at most half the step before the last one (the safeguard of rtsafe: Press, Teukolsky,
// Vetterling and Flannery, Numerical Recipes, 3rd ed., 2007, section 9.4).  fdf(x) returns
// {f(x), f'(x)}.  Newton converges quadratically, so once a Newton step is below sqrt(eps)
// relative, the next one lands within roundoff of the root: it is taken and the loop ends.  It
// also ends when the bracket is 4 ulps wide or after 200 iterations, and it terminates because
// every step either bisects or is at most half of an earlier step.
template <class Real, class FdF>
Real safeguarded_root(FdF&& fdf, Real lo, Real hi) {
    using std::abs;
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real small = sqrt(eps);
    Real x = (lo + hi) / Real(2);
    Real step_before = hi - lo, step = step_before;
    bool last = false;
    for (int it = 0; it < 200; ++it) {
        auto [fx, dfx] = fdf(x);
        if (fx == Real(0)) return x;
        if (fx < Real(0)) lo = x; else hi = x;
        if (hi - lo <= Real(4) * eps * std::max(abs(lo), abs(hi))) break;
        Real next = dfx > Real(0) ? x - fx / dfx : lo;  // lo forces the bisection below
        const bool newton = next > lo && next < hi && abs(next - x) <= step_before / Real(2);
        if (!newton) next = (lo + hi) / Real(2);
        step_before = step;
        step = abs(next - x);
        if (next == x) break;
        x = next;
        if (last) break;
        last = newton && step <= small * std::max(abs(x), hi - lo);
    }
    return x;
}

// Interior local minima of |Q'(u)|^2 on (a, b), ascending.  At most 2 (g is a cubic); returns
// the count.
template <class Real, int Dim>
int speed_minima(const cubic<Real, Dim>& c, const Real& a, const Real& b, std::array<Real, 2>& out) {
    auto g = [&](const Real& u) { return dot(c.velocity(u), c.acceleration(u)); };
    const auto q = c.quartic();
    std::array<Real, 2> turns{};
    const int nt = quadratic_roots_in(Real(12) * q.A, Real(6) * q.B, Real(2) * q.C, a, b, turns);
    std::array<Real, 4> knots{};
    int nk = 0;
    knots[nk++] = a;
    for (int i = 0; i < nt; ++i) knots[nk++] = turns[i];
    knots[nk++] = b;

    int n = 0;
    Real g_lo = g(knots[0]);
    for (int k = 0; k + 1 < nk; ++k) {
        const Real g_hi = g(knots[k + 1]);
        if (g_lo < Real(0) && g_hi > Real(0) && n < 2) {
            // g and g' from Q', Q'' and Q''' (not the quartic's expanded derivative, which is
            // cheaper per step but cancels: with it, the 50-digit reference, which splits at these
            // minima, recursed so deep that inversion_test timed out after 300 s instead of
            // passing in 7 s; not analysed further).
            const Real root = safeguarded_root(
                [&](const Real& u) {
                    const auto j = c.evaluate(u, 3);
                    return std::array<Real, 2>{dot(j.first, j.second), dot(j.second, j.second) + dot(j.first, j.third)};
                },
                knots[k], knots[k + 1]);
            if (root > a && root < b) out[n++] = root;
        } else if (g_hi == Real(0) && k + 2 < nk && g_lo < Real(0)) {
            // An exact zero at an interior knot with g rising through it.
            if (n < 2) out[n++] = knots[k + 1];
        }
        g_lo = g_hi;
    }
    return n;
}

}  // namespace arcbench
