// gauss_legendre_pieces.hpp: the length of a piece [x, y] of a bounded Gauss-Legendre panel
// [a, b] (gauss_legendre.hpp) with a proven bound and no plan of its own, by the panel's ellipse
// (piece_gauss_legendre); and the panel's partial lengths from the speed at its nodes, for a
// guess (panel_partials).  What an inversion on bounded panels integrates (inversion.hpp).
//
// The panel's ellipse (panel_ellipse_of).  The speed f = sqrt(P) is analytic in the open
// Bernstein ellipse E_A of [a, b] (foci a and b, semi-major axis A h, h = (b - a) / 2) that no
// certified disk of P's zeros meets: A is below every zero's axis (|z - a| + |z - b|) / (b - a)
// less radius / h (the axis is 2-Lipschitz in z, over b - a), lowered by 8 eps for its own
// rounding, as in speed_error_bound.hpp's variation bound.  On E_A, with z = c + h w and |w| <= A,
// each coordinate of Q'(z) is at most |Q'_i(c)| + h A |Q''_i(c)| + (h A)^2 |d3_i| in modulus, so
// |P(z)| <= sum_i |Q'_i(z)|^2 and, by Minkowski's inequality,
//   M = |Q'(c)| + h A |Q''(c)| + (h A)^2 |d3| >= sup |f| on E_A
// (speed_sup_bound at the half-width h A), raised by 8 eps and by 4 eps times the sizes of Q'(c)'s
// terms for its rounding (Q'(c) may cancel).
//
// A piece inherits it.  For [x, y] inside [a, b], |z - a| + |z - b| <= |z - x| + |z - y| + (b - a)
// - (y - x) (the triangle inequality at each end), so the piece's ellipse of axis
//   A' = 1 + (A - 1) (b - a) / (y - x)
// lies inside E_A: f is analytic there with |f| <= M, and the n-point Gauss-Legendre rule on the
// piece errs by at most
//   k 64 M / (15 (1 - rho^-2) rho^2n),  k = (y - x) / 2,  rho = A' + sqrt(A'^2 - 1)
// (L. N. Trefethen, "Is Gauss quadrature better than Clenshaw-Curtis?", SIAM Review 50 (2008),
// Theorem 4.5, for n >= 2, the ladder's least order).  A short piece has a large rho, so two or
// three nodes bound it where the panel needed twenty.  The least order of the ladder whose bound
// meets the piece's allowance, less its rounding bound, is taken (rho lowered, the bound raised,
// for their rounding; rho at most 2^16, which only lowers it); where none does, the piece is
// halved (each half's rho is larger), to depth piece_max_depth, after every candidate of the
// bound on the piece itself (the variation bound, which allows a zero at the piece's end, and the
// factored bounds, which allow zeros that could not be separated: speed_bound_terms_of) has been
// tried at its least order; past that depth, or where the panel has no ellipse (a zero on it or
// at its end, or radii that could not be certified) and no candidate meets the allowance, the
// piece is planned on its own (bounded_gauss_legendre).  Where the panel has no ellipse but a
// small bound for every rule of degree 2 or more (flat_rate), a piece takes it in proportion to
// its width, at two nodes.  The estimate is the bound plus the rounding bound: speed_rounding_bound
// and the 5 eps of resabs of piece_sum's plain lanes, the smaller of that with resabs at its
// largest, (y - x) sup |f| (M, or sup |f| on the piece), which the order's choice assumes, and
// with the computed sum, raised by 8 eps (its terms are all >= 0); so it bounds the true error
// of the computed value.
//
// The partials (panel_partials).  The n speeds at a panel's nodes, already computed for its
// length, define the polynomial p of degree n - 1 through them; its integrals from a to
// a + (b - a) j / m and its values there, j = 0 .. m, are fixed linear combinations of the
// speeds: with the Legendre polynomials P_k and the rule's discrete orthogonality (exact for
// degree 2n - 1), the Lagrange basis is l_i(t) = w_i sum_(k < n) (k + 1/2) P_k(x_i) P_k(t), and
// the integral of P_k from -1 to t is (P_(k+1)(t) - P_(k-1)(t)) / (2k + 1) (k >= 1).  Computed
// once per order in long double.  They are a guess only, never part of a bound.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "arcbench/gauss_legendre.hpp"

namespace arcbench {

// A panel [a, b] and its ellipse: q = A - 1 (a lower bound; 0 when the panel has none) and M
// (where it has none and flat_rate is asked for, sup |f| on the panel itself).
// Where it has none and the plan's other bound of every rule of degree 2 or more is small (the
// speed within a known distance of a quadratic: a straight line, a Pythagorean-hodograph
// cubic), that bound per unit width, which a piece inherits in proportion to its width.
template <class Real>
struct panel_ellipse {
    Real a{0}, b{0}, q{0}, M{0};
    Real flat_rate{std::numeric_limits<Real>::infinity()};
    bool usable() const { return q > Real(0); }
};

// At most this many halvings of a piece that no order bounds on the panel's ellipse.
inline constexpr int piece_max_depth = 4;

// The panel's ellipse (file comment); with `flat_rate`, where it has none, the rate of the bound
// for rules of degree 2 or more (speed_bound_terms::flat: the factored quadratic's 4 h ||f - g||,
// or 2 h sup f, both of which a piece's own are at most in proportion to its width, being sups
// over the panel times h).
template <class Real, int Dim>
panel_ellipse<Real> panel_ellipse_of(const speed_function<Real, Dim>& f, const Real& a, const Real& b, bool flat_rate = false) {
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    panel_ellipse<Real> e{a, b, Real(0), Real(0)};
    if (!(b > a)) return e;
    if (flat_rate) {
        e = panel_ellipse_of(f, a, b);
        if (!e.usable()) {
            static const Real cap = rho_cap<Real>(2 * gauss_legendre_max_order - 1);
            const auto t = speed_bound_terms_of<Real, Dim>(f.d1, f.d2, f.d3, f.zeros, a, b, cap);
            e.flat_rate = t.flat / (b - a) * (Real(1) + Real(4) * eps);
            e.M = t.sup_bound / (b - a);  // sup |f| on the panel, for the rounding bound only
        }
        return e;
    }
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    // The cap keeps rho^-2n representable; A = 2^15 gives rho about 2^16.
    Real A(32768);
    const auto& z = f.zeros;
    for (int k = 0; k < z.count; ++k) {
        Real dist, axis;
        detail::zero_distance_and_axis(c, h, z.re[k], z.im[k], dist, axis);
        const Real ak = axis * (Real(1) - Real(8) * eps) - z.radius[k] / h;
        if (!(ak < A)) {
            if (!(ak == ak)) return e;  // NaN: no disk known
            continue;
        }
        A = ak;
    }
    if (!(A > Real(1))) return e;
    e.q = A - Real(1);
    const Real sizes = f.norms[0] + abs(c) * (f.norms[1] + abs(c) * f.norms[2]);
    e.M = detail::speed_sup_bound<Real, Dim>(f.d1, f.d2, f.d3, c, h * A) * (Real(1) + Real(8) * eps) + Real(4) * eps * sizes;
    return e;
}

namespace detail {

// The least index of the ladder whose bound on [x, y] inside the panel meets `allowance`
// (file comment), or -1; `bound` receives it.  With rho = 1 + d, the bound
// k (64 / 15) M rho^2 / ((rho^2 - 1) rho^2n) meets it where
//   k (64 / 15) M rho^2 <= allowance d (d + 2) rho^2n,
// whose ratio grows with rho, so it is decided at a d below the exact one: d = q' + sqrt(q' (q'
// + 2)) with q' = A' - 1 = q (b - a) / (y - x), sums and products of positive numbers, each
// rounding relative, lowered by 8 eps; the left side raised and the right lowered for their own
// rounding (the powers: at most 20 products).  One division and one square root per piece.
constexpr bool every_piece_step_has_its_power() {
    for (std::size_t i = 1; i < gauss_legendre_orders.size(); ++i) {
        const int d = gauss_legendre_orders[i] - gauss_legendre_orders[i - 1];
        if (d != 1 && d != 2 && d != 4 && d != 6) return false;
    }
    return true;
}
static_assert(every_piece_step_has_its_power(), "a step of gauss_legendre_orders that piece_order has no power for");

template <class Real>
int piece_order(const panel_ellipse<Real>& e, const Real& x, const Real& y, const Real& allowance, Real& bound) {
    using std::sqrt;
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real q = e.q * ((e.b - e.a) / (y - x));
    Real d = (q + sqrt(q * (q + Real(2)))) * (Real(1) - Real(8) * eps);
    if (d > Real(65535)) d = Real(65535);
    if (!(d > Real(0))) return -1;
    const Real rho2 = (Real(1) + d) * (Real(1) + d);
    const Real gap = d * (d + Real(2)) * (Real(1) - Real(4) * eps);
    const Real lhs = (y - x) / Real(2) * (Real(64) / Real(15)) * e.M * rho2 * (Real(1) + Real(128) * eps);
    const Real room = allowance * gap * (Real(1) - Real(4) * eps);
    // The ladder's steps of 1, 2, 4 and 6 points multiply rho^2n by rho^2, rho^4, rho^8 or rho^12.
    const Real rho4 = rho2 * rho2, rho8 = rho4 * rho4, step[7] = {Real(0), rho2, rho4, Real(0), rho8, Real(0), rho8 * rho4};
    Real power = rho4;  // rho^2n for n = gauss_legendre_orders[0] = 2
    for (std::size_t i = 0; i < gauss_legendre_orders.size(); ++i) {
        if (i > 0) power = power * step[gauss_legendre_orders[i] - gauss_legendre_orders[i - 1]];
        // The bound's denominator past the range (rho^2 <= 2^32 and n <= 30, so only in float,
        // where a product that overflows is infinite): this order's bound and every higher one's
        // could not be represented, so none is taken.
        if (!(gap * power <= std::numeric_limits<Real>::max())) return -1;
        if (lhs <= room * power) {
            bound = lhs / (gap * power) * (Real(1) + Real(4) * eps);
            const Real tiny = std::numeric_limits<Real>::min();
            if (bound < tiny) bound = tiny;  // an underflow never reports less than the least normal
            return int(i);
        }
    }
    return -1;
}

// The rule `rule` of the ladder on [x, y]: h sum w_k f(x_k) summed in four lanes, not with
// compensation (whose branchy serial loop took most of gauss_legendre_panel_sum's samples in
// `perf annotate` of a query); the
// terms are all >= 0, so the sum errs by at most gamma_(n/4 + 2) < 5 eps of resabs for n <= 30
// (Higham, "Accuracy and Stability of Numerical Algorithms", 2002, section 4.2), which the piece's
// rounding bound adds to speed_rounding_bound's.  Also resabs, as there.
template <class Real, int Dim>
Real piece_sum(const speed_function<Real, Dim>& f, const Real& x, const Real& y, int rule) {
    const auto& r = gauss_legendre_ladder<Real>()[std::size_t(rule)];
    const Real c = (x + y) / Real(2), h = (y - x) / Real(2);
    Real u[gauss_legendre_max_order], v[gauss_legendre_max_order];
    for (int i = 0; i < r.n; ++i) u[i] = c + h * r.x[i];
    f(u, v, r.n);
    Real s0(0), s1(0), s2(0), s3(0);
    int i = 0;
    for (; i + 4 <= r.n; i += 4) s0 += r.w[i] * v[i], s1 += r.w[i + 1] * v[i + 1], s2 += r.w[i + 2] * v[i + 2], s3 += r.w[i + 3] * v[i + 3];
    for (; i < r.n; ++i) s0 += r.w[i] * v[i];
    return ((s0 + s1) + (s2 + s3)) * h;
}

template <class Real, int Dim>
quadrature_result<Real> piece_gauss_legendre(const speed_function<Real, Dim>& f, const panel_ellipse<Real>& e, const Real& x,
                                             const Real& y, const Real& allowance, int depth) {
    quadrature_result<Real> r;
    r.status = quadrature_status::converged;
    if (!(y > x)) return r;
    Real bound(0);
    const bool inside = x >= e.a && y <= e.b;
    // What the truncation may take: the allowance less the rounding bound at its largest, with
    // resabs = h sum w |f| <= (y - x) sup |f| (the whole allowance where that leaves nothing).
    const Real eps = std::numeric_limits<Real>::epsilon();
    // (the estimate's rounding bound too: speed_rounding_bound's part that does not grow with
    // resabs, plus 6 eps of resabs from it and 5 eps from piece_sum's plain lanes)
    const Real fixed = f.rounding_bound(x, y, Real(0));
    Real rounding(0);
    const auto room = [&](const Real& sup) {
        rounding = fixed + Real(11) * eps * ((y - x) * sup);
        const Real left = allowance - rounding;
        return left > Real(0) ? left : allowance;
    };
    const int rule = inside && e.usable() ? piece_order(e, x, y, room(e.M), bound) : -1;
    auto apply = [&](int chosen, const Real& truncation) {
        r.value = piece_sum(f, x, y, chosen);
        // The rounding bound again with the computed resabs, where that is smaller: the terms are
        // all >= 0, so resabs is within 5 eps of the four-lane sum r.value (8 eps covers it).
        const Real computed = fixed + Real(11) * eps * (r.value * (Real(1) + Real(8) * eps));
        r.error_estimate = truncation + (computed < rounding ? computed : rounding);
        r.evaluations = std::size_t(gauss_legendre_orders[std::size_t(chosen)]);
        if (!(r.error_estimate <= allowance)) r.status = quadrature_status::roundoff_limited;
        return r;
    };
    if (rule >= 0) return apply(rule, bound);
    if (inside && !e.usable()) {
        const Real flat = e.flat_rate * (y - x) * (Real(1) + Real(4) * eps);
        if (flat <= room(e.M)) return apply(0, flat);
    }
    if (depth == 0) {
        // Every candidate of the bound on the piece itself (speed_error_bound.hpp), at the least
        // order that meets the allowance: what a plan computes for one panel.
        static const Real cap = rho_cap<Real>(2 * gauss_legendre_max_order - 1);
        const auto terms = planned_terms_of(f, x, y, cap);
        const int least = order_for(terms, room(terms.t.sup_bound / (y - x)));
        if (least >= 0) return apply(least, terms.t.bound(2 * gauss_legendre_orders[std::size_t(least)] - 1));
    }
    const Real mid = x + (y - x) / Real(2);
    if (!inside || !e.usable() || depth >= piece_max_depth || !(mid > x && mid < y)) return bounded_gauss_legendre(f, x, y, {Real(0), allowance});
    const auto lo = piece_gauss_legendre(f, e, x, mid, allowance / Real(2), depth + 1);
    const auto hi = piece_gauss_legendre(f, e, mid, y, allowance / Real(2), depth + 1);
    r.value = lo.value + hi.value;
    r.error_estimate = lo.error_estimate + hi.error_estimate + eps * r.value;
    r.evaluations = lo.evaluations + hi.evaluations;
    r.subdivisions = lo.subdivisions + hi.subdivisions + 1;
    r.status = r.error_estimate <= allowance ? quadrature_status::converged : quadrature_status::roundoff_limited;
    return r;
}

}  // namespace detail

// The length of the speed f over [x, y], a piece of the panel whose ellipse is e, to the absolute
// `allowance` (file comment); converged when the estimate is within it.
template <class Real, int Dim>
quadrature_result<Real> piece_gauss_legendre(const speed_function<Real, Dim>& f, const panel_ellipse<Real>& e, const Real& x,
                                             const Real& y, const Real& allowance) {
    return detail::piece_gauss_legendre(f, e, x, y, allowance, 0);
}

// A panel's partial lengths and speeds at a + (b - a) j / panel_partial_steps, j = 0 .. steps,
// from the speed at its nodes (file comment): partial[0] = 0 and partial[steps] is the panel's
// computed length, so the guesses stay inside the panel's certified ends.
inline constexpr int panel_partial_steps = 8;

// With, per step j, what guess_in_panel needs: 1 / (partial[j + 1] - partial[j]) (0 where that is
// not positive) and Hermite's end slopes m = (ds / dx) / speed in units of the step, or 1 and 1
// (linear) where a speed is not positive or a slope is above 3 (the cubic may not be monotone:
// Fritsch and Carlson, SIAM J. Numer. Anal. 17(2), 1980).
template <class Real>
struct panel_partials {
    std::array<Real, panel_partial_steps + 1> partial{}, speed{};
    std::array<Real, panel_partial_steps> inverse_step{}, m0{}, m1{};
};

// sigma in [0, 1] mapped by the cubic Hermite interpolant with end values 0, 1 and end slopes m0,
// m1 (m0 = m1 = 1: the identity).
template <class Real>
Real hermite_step(const Real& sigma, const Real& m0, const Real& m1) {
    const Real s2 = sigma * sigma, s3 = s2 * sigma;
    return (s3 - Real(2) * s2 + sigma) * m0 + (Real(3) * s2 - Real(2) * s3) + (s3 - s2) * m1;
}

namespace detail {

// Per ladder order and node: the node value's weights in the partial integrals (in units of the
// half-width) at the inner steps j = 1 .. steps - 1 (those at the ends are 0 and the panel's
// computed length), then in the values at j = 0 .. steps: 2 steps numbers per node, so that one
// node's terms are two full AVX-512 vectors of doubles (by step, each sum was a serial chain of n
// products; by node with the ends' integrals too, 18 numbers, GCC left the loop scalar).
inline constexpr std::size_t panel_partial_terms = 2 * panel_partial_steps;

// A node's terms as `count` vectors of GCC's vector extension, 64 bytes each (one AVX-512
// register: a wider vector was kept in memory, each sum waiting on the store of the last).
template <class Real>
struct partial_terms;
template <>
struct partial_terms<double> {
    typedef double type __attribute__((vector_size(64)));
    static constexpr std::size_t count = panel_partial_terms * sizeof(double) / 64;
};
template <>
struct partial_terms<float> {
    typedef float type __attribute__((vector_size(64)));
    static constexpr std::size_t count = panel_partial_terms * sizeof(float) / 64;
};

template <class Real>
struct partial_weights {
    std::array<std::array<std::array<Real, panel_partial_terms>, gauss_legendre_max_order>, gauss_legendre_orders.size()> w{};
};

template <class Real>
const partial_weights<Real>& panel_partial_weights() {
    static const auto table = [] {
        partial_weights<Real> t;
        const auto& ladder = gauss_legendre_ladder<long double>();
        for (std::size_t o = 0; o < ladder.size(); ++o) {
            const auto& rule = ladder[o];
            const int n = rule.n;
            for (int j = 0; j <= panel_partial_steps; ++j) {
                const long double s = -1.0L + 2.0L * j / panel_partial_steps;
                // P_0 .. P_n at s.
                std::array<long double, gauss_legendre_max_order + 2> Ps{};
                Ps[0] = 1, Ps[1] = s;
                for (int k = 1; k <= n; ++k) Ps[std::size_t(k + 1)] = ((2 * k + 1) * s * Ps[std::size_t(k)] - k * Ps[std::size_t(k - 1)]) / (k + 1);
                for (int i = 0; i < n; ++i) {
                    const long double x = rule.x[i];
                    long double pkm1 = 1, pk = x;  // P_(k-1)(x), P_k(x)
                    long double integral = (s + 1) / 2, value = 0.5L;
                    for (int k = 1; k < n; ++k) {
                        integral += pk * (Ps[std::size_t(k + 1)] - Ps[std::size_t(k - 1)]) / 2;
                        value += (k + 0.5L) * pk * Ps[std::size_t(k)];
                        const long double next = ((2 * k + 1) * x * pk - k * pkm1) / (k + 1);
                        pkm1 = pk, pk = next;
                    }
                    auto& w = t.w[o][std::size_t(i)];
                    if (j > 0 && j < panel_partial_steps) w[std::size_t(j - 1)] = Real(rule.w[i] * integral);
                    w[std::size_t(panel_partial_steps - 1 + j)] = Real(rule.w[i] * value);
                }
            }
        }
        return t;
    }();
    return table;
}

}  // namespace detail

// The partials of the panel p whose node speeds are `values` and whose computed length is
// `length`, times 2^scale.
template <class Real>
panel_partials<Real> panel_partials_of(const gauss_legendre_panel<Real>& p, const Real* values, const Real& length, int scale = 0) {
    const auto& t = detail::panel_partial_weights<Real>();
    const std::size_t o = std::size_t(p.rule);
    const int n = gauss_legendre_orders[o];
    const Real h = (p.b - p.a) / Real(2);
    std::array<Real, detail::panel_partial_terms> sum{};  // the inner integrals, then the values
    if constexpr (std::is_same_v<Real, double> || std::is_same_v<Real, float>) {
        // The node's terms in vectors (GCC's vector extension: element by element the scalar
        // loop's products and sums; left to itself, GCC vectorized over the nodes instead, with
        // a transposition that cost more than the sums).
        using terms = detail::partial_terms<Real>;
        constexpr std::size_t lanes = 64 / sizeof(Real);
        typename terms::type acc[terms::count]{};
        for (int i = 0; i < n; ++i)
            for (std::size_t c = 0; c < terms::count; ++c) {
                typename terms::type w;
                std::memcpy(&w, t.w[o][std::size_t(i)].data() + c * lanes, sizeof w);
                acc[c] += w * values[i];
            }
        std::memcpy(sum.data(), acc, sizeof acc);
    } else {
        for (int i = 0; i < n; ++i)
            for (std::size_t k = 0; k < detail::panel_partial_terms; ++k) sum[k] += t.w[o][std::size_t(i)][k] * values[i];
    }
    panel_partials<Real> out;
    out.partial[0] = Real(0);
    for (std::size_t j = 1; j < std::size_t(panel_partial_steps); ++j) out.partial[j] = std::clamp(h * sum[j - 1], Real(0), length);
    out.partial[panel_partial_steps] = length;
    for (std::size_t j = 0; j <= std::size_t(panel_partial_steps); ++j) {
        const Real v = sum[std::size_t(panel_partial_steps) - 1 + j];
        out.speed[j] = v > Real(0) ? v : Real(0);
    }
    for (int j = 1; j <= panel_partial_steps; ++j)  // nondecreasing, as the length is
        out.partial[std::size_t(j)] = std::max(out.partial[std::size_t(j)], out.partial[std::size_t(j - 1)]);
    for (int j = 0; j <= panel_partial_steps; ++j)
        out.partial[std::size_t(j)] = times_two_to(out.partial[std::size_t(j)], scale), out.speed[std::size_t(j)] = times_two_to(out.speed[std::size_t(j)], scale);
    // (branch-free, every quotient computed, so that the steps are one SIMD loop)
    const Real inverse_width = Real(panel_partial_steps) / (p.b - p.a);
    std::array<Real, panel_partial_steps + 1> slope{};  // 1 / (w speed), 0 where the speed is not positive
    for (std::size_t j = 0; j <= std::size_t(panel_partial_steps); ++j) {
        const Real q = inverse_width / out.speed[j];
        slope[j] = out.speed[j] > Real(0) ? q : Real(0);
    }
    for (std::size_t j = 0; j < std::size_t(panel_partial_steps); ++j) {
        const Real ds = out.partial[j + 1] - out.partial[j], inverse = Real(1) / ds;
        const Real m0 = ds * slope[j], m1 = ds * slope[j + 1];
        const bool cubic = (ds > Real(0)) & (m0 > Real(0)) & (m1 > Real(0)) & (m0 <= Real(3)) & (m1 <= Real(3));
        out.inverse_step[j] = ds > Real(0) ? inverse : Real(0);
        out.m0[j] = cubic ? m0 : Real(1);
        out.m1[j] = cubic ? m1 : Real(1);
    }
    return out;
}

// The guess in the panel [a, b] at distance t from a: the step holding t, its sigma mapped by
// hermite_step (x as a monotone cubic function of s there, with slopes dx/ds = 1 / speed).
template <class Real>
Real guess_in_panel(const panel_partials<Real>& q, const Real& a, const Real& b, const Real& t) {
    std::size_t j = 0;
    while (j + 1 < std::size_t(panel_partial_steps) && q.partial[j + 1] <= t) ++j;
    const Real sigma = std::clamp((t - q.partial[j]) * q.inverse_step[j], Real(0), Real(1));
    const Real X = std::clamp(hermite_step(sigma, q.m0[j], q.m1[j]), Real(0), Real(1));
    const Real w = b - a;
    return std::clamp(a + w * ((Real(j) + X) / Real(panel_partial_steps)), a, b);
}

}  // namespace arcbench
