// speed_minima.hpp: where the speed of a cubic has its interior minima.
//
// The arclength integrand |Q'(u)| is analytic except where Q'(u) = 0 (a cusp: the speed has a
// kink, |Q'| ~ k |u - u0|), and it is nearly singular where the speed has a small minimum (its
// complex singularities approach the real axis at distance ~ min speed / |Q''|).  Splitting the
// integral at the minima of |Q'|^2 puts those points at the ends of the pieces, where every rule
// here is at its best (a standard device, see e.g. Piessens et al., QUADPACK, 1983,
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

#include "arcbench/batch_contract.h"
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
// relative, the next one lands within roundoff of the root: it is taken and the loop ends (x is
// kept where that step would leave the bracket or not shrink, or rounds to x itself).  It also
// ends when a Newton correction rounds to zero, when the bracket is 4 ulps wide or after 200
// iterations, and it terminates because every step either bisects or is at most half of an
// earlier step.
//
// stop(x_is_lo), if given, is asked after each bracket update (x became lo when x_is_lo); when it
// returns true the search is abandoned and the result is NaN (speed_splits: the minimum in the
// bracket can no longer matter).
struct never_stop {
    constexpr bool operator()(bool) const { return false; }
};

template <class Real, class FdF, class Stop = never_stop>
Real safeguarded_root(FdF&& fdf, Real lo, Real hi, Stop&& stop = Stop{}) {
    using std::abs;
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real small = sqrt(eps);
    Real x = (lo + hi) / Real(2);
    Real step_before = hi - lo, step = step_before;
    bool last = false;
    for (int it = 0; it < ARCBENCH_ROOT_MAX_ITERATIONS; ++it) {
        auto [fx, dfx] = fdf(x);
        if (fx == Real(0)) return x;
        if (fx < Real(0)) lo = x; else hi = x;
        if (stop(fx < Real(0))) return std::numeric_limits<Real>::quiet_NaN();
        if (hi - lo <= Real(4) * eps * std::max(abs(lo), abs(hi))) break;
        Real next = dfx > Real(0) ? x - fx / dfx : lo;  // lo forces the bisection below
        // A Newton correction that rounds away is below half an ulp of x: x is the root to
        // working precision.  (x is now lo or hi, so that step would fail the test below and
        // bisect away from the root.)
        if (dfx > Real(0) && next == x) break;
        const bool newton = next > lo && next < hi && abs(next - x) <= step_before / Real(2);
        // After the small step, x is within roundoff of the root: a step that is not Newton's
        // would only move it away.
        if (!newton && last) break;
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

namespace detail {

// |Q'|^2, g = Q'.Q'' and |Q''|^2 at u: what the tangent bound of speed_splits needs at a bracket end.
template <class Real>
struct speed_sample {
    Real u, p, g, a2;
};

template <class Real, int Dim>
speed_sample<Real> sample_speed(const cubic<Real, Dim>& c, const Real& u) {
    const auto v = c.velocity(u), acc = c.acceleration(u);
    return {u, dot(v, v), dot(v, acc), dot(acc, acc)};
}

// The interior minima of |Q'|^2 on (a, b) (q: c's speed quartic) for which keep(lo, hi) stays
// true, where lo and hi are the ends of the bracket around the minimum (samples with g(lo) < 0 <
// g(hi)); a minimum whose bracket keep rejects is dropped without being located further.
template <class Real, int Dim, class Keep>
int speed_minima_where(const cubic<Real, Dim>& c, const speed_quartic<Real>& q, const Real& a, const Real& b,
                       std::array<Real, 2>& out, Keep&& keep) {
    std::array<Real, 2> turns{};
    const int nt = quadratic_roots_in(Real(12) * q.A, Real(6) * q.B, Real(2) * q.C, a, b, turns);
    std::array<Real, 4> knots{};
    int nk = 0;
    knots[nk++] = a;
    for (int i = 0; i < nt; ++i) knots[nk++] = turns[i];
    knots[nk++] = b;

    int n = 0;
    speed_sample<Real> s_lo = sample_speed(c, knots[0]);
    for (int k = 0; k + 1 < nk; ++k) {
        const speed_sample<Real> s_hi = sample_speed(c, knots[k + 1]);
        if (s_lo.g < Real(0) && s_hi.g > Real(0) && n < 2 && keep(s_lo, s_hi)) {
            // g and g' from Q', Q'' and Q''' (not the quartic's expanded derivative, which is
            // cheaper per step but cancels: with it, the 50-digit reference, which splits at these
            // minima, recursed so deep that inversion_test timed out after 300 s instead of
            // passing in 7 s; not analysed further).
            speed_sample<Real> lo = s_lo, hi = s_hi, last{};
            const Real root = safeguarded_root(
                [&](const Real& u) {
                    const auto j = c.evaluate(u, 3);
                    last = {u, dot(j.first, j.first), dot(j.first, j.second), dot(j.second, j.second)};
                    return std::array<Real, 2>{last.g, last.a2 + dot(j.first, j.third)};
                },
                knots[k], knots[k + 1],
                [&](bool x_is_lo) {
                    (x_is_lo ? lo : hi) = last;
                    return !keep(lo, hi);
                });
            if (root > a && root < b) out[n++] = root;  // false for the NaN of an abandoned search
        } else if (s_hi.g == Real(0) && k + 2 < nk && s_lo.g < Real(0)) {
            // An exact zero at an interior knot with g rising through it.
            if (n < 2) out[n++] = knots[k + 1];
        }
        s_lo = s_hi;
    }
    return n;
}

}  // namespace detail

// Interior local minima of |Q'(u)|^2 on (a, b), ascending.  At most 2 (g is a cubic); returns
// the count.
template <class Real, int Dim>
int speed_minima(const cubic<Real, Dim>& c, const Real& a, const Real& b, std::array<Real, 2>& out) {
    return detail::speed_minima_where(c, c.quartic(), a, b, out, [](const auto&, const auto&) { return true; });
}

// The interior speed minima m of (a, b) at which adaptive Gauss splits:
//   speed(m) < ratio (b - a) |Q''(m)|,
// ascending; the same as filtering speed_minima's result by that test, but a minimum that cannot
// pass it is not located to full precision.  Two lower bounds of P = |Q'|^2 on a bracket
// [lo, hi] with g(lo) < 0 < g(hi) (P' = 2 g) decide that:
// - P is convex there (g' >= 0 between the turns of g), so it lies above its tangents T_lo and
//   T_hi at lo and hi.  T_lo falls and T_hi rises, so at any t the smaller of the two is at most
//   their value where they cross, a lower bound of P on the bracket, whatever the rounding of t;
// - where P'' = 2 g' >= 2 m > 0 on the bracket, P(y) >= P(x) + 2 g(x) (y - x) + m (y - x)^2 >=
//   P(x) - g(x)^2 / m for a sample x at either end.  g' = 6 A u^2 + 3 B u + C is a quadratic
//   with A >= 0; m is its least value on the bracket (at the clamped vertex) less a bound on the
//   rounding of A, B, C and of the evaluation (32 eps times the same sums in absolute values).
// |Q''| is affine in u, so its norm is at most max(|Q''(lo)|, |Q''(hi)|).  When the larger bound,
// less its own roundoff allowance (16 eps times the magnitudes it is computed from, using
// |g| <= |Q'| |Q''| <= (|Q'|^2 + |Q''|^2) / 2), exceeds twice (ratio (b - a) max|Q''|)^2, no
// point of the bracket can pass the test and the search stops.
template <class Real, int Dim>
int speed_splits(const cubic<Real, Dim>& c, const Real& a, const Real& b, const Real& ratio,
                 std::array<Real, 2>& out) {
    using std::abs;
    const Real w = ratio * (b - a);
    const Real eps = std::numeric_limits<Real>::epsilon();
    const auto q = c.quartic();
    const Real c2 = Real(6) * q.A, c1 = Real(3) * q.B, c0 = q.C;  // g' = c2 u^2 + c1 u + c0
    // The same sums in absolute values: what the rounding of c2, c1, c0 is relative to.
    Real aa(0), ab(0), ac(0), bb(0);
    for (int i = 0; i < Dim; ++i) {
        aa += c.p[3][i] * c.p[3][i];
        ab += abs(c.p[3][i] * c.p[2][i]);
        ac += abs(c.p[3][i] * c.p[1][i]);
        bb += c.p[2][i] * c.p[2][i];
    }
    const Real m2 = Real(54) * aa, m1 = Real(36) * ab, m0 = Real(6) * ac + Real(4) * bb;
    auto could_split = [&](const detail::speed_sample<Real>& lo, const detail::speed_sample<Real>& hi) {
        const Real d = hi.u - lo.u;
        Real t = (lo.p - hi.p + Real(2) * hi.g * d) / (Real(2) * (hi.g - lo.g));
        t = t < Real(0) ? Real(0) : (t > d ? d : t);
        const Real t_lo = lo.p + Real(2) * lo.g * t, t_hi = hi.p - Real(2) * hi.g * (d - t);
        Real bound = (t_lo < t_hi ? t_lo : t_hi) -
                     Real(16) * eps * (lo.p + hi.p + d * (lo.p + lo.a2 + hi.p + hi.a2));
        // c2 >= 0: the vertex, clamped to the bracket, is where g' is least.
        Real v = c2 > Real(0) ? -c1 / (Real(2) * c2) : (c1 > Real(0) ? lo.u : hi.u);
        v = v < lo.u ? lo.u : (v > hi.u ? hi.u : v);
        const Real m = (c2 * v + c1) * v + c0 - Real(32) * eps * ((m2 * abs(v) + m1) * abs(v) + m0);
        if (m > Real(0)) {
            for (const auto* s : {&lo, &hi}) {
                const Real b2 = s->p - s->g * s->g / m - Real(16) * eps * (s->p + s->p * s->a2 / m);
                if (b2 > bound) bound = b2;
            }
        }
        const Real a2 = lo.a2 > hi.a2 ? lo.a2 : hi.a2;
        return !(bound >= Real(2) * (w * w) * a2);  // a NaN keeps searching
    };
    std::array<Real, 2> m{};
    const int nm = detail::speed_minima_where(c, q, a, b, m, could_split);
    int n = 0;
    for (int i = 0; i < nm; ++i)
        if (c.speed(m[i]) < ratio * (b - a) * norm(c.acceleration(m[i]))) out[n++] = m[i];
    return n;
}

}  // namespace arcbench
