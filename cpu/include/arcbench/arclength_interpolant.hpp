// arclength_interpolant.hpp: the distance along one segment, s(u) - s(a), as a piecewise
// polynomial with a proven error bound, built once so that an inversion needs no quadrature at
// all (inversion.hpp, method chebyshev): arclength_interpolant.
//
// The panels.  [0, 1] is cut into panels [a, b] (centre c, half-width h, u = c + h x); on each,
// the speed f(u) = |Q'(u)| is interpolated at the N + 1 Chebyshev points x_j = cos(j pi / N) by
//   p(x) = sum_k a_k T_k(x),  a_k = (2 / N) sum''_j f_j cos(j k pi / N)  (a_0 and a_N halved)
// (L. N. Trefethen, "Approximation Theory and Approximation Practice", SIAM 2013, ch. 3), and
// integrated exactly, int T_0 = T_1, int T_1 = T_2 / 4, int T_k = T_(k+1) / (2 (k + 1)) -
// T_(k-1) / (2 (k - 1)):
//   S(x) = sum_(m=0)^(N+1) B_m T_m(x),  B_1 = a_0 - a_2 / 2,  B_m = (a_(m-1) - a_(m+1)) / (2 m),
//   B_0 such that S(-1) = 0,
// so that s(c + h x) - s(a) is h S(x) up to the bound below, and the panel's length h S(1) is
// the Clenshaw-Curtis rule of degree N.  A query evaluates S and p by Clenshaw's recurrence.
//
// The truncation bound (uniform in x on the panel).  With f = sum alpha_k T_k, interpolation at
// these points maps T_k (k > N) to T_k' with k' = min(k mod 2N, 2N - k mod 2N) (aliasing, ATAP
// Theorem 4.2), so h int_(-1)^x (f - p) = h sum_(k>N) alpha_k int_(-1)^x (T_k - T_k'), and
// |int_(-1)^x T_m| <= C_m with C_0 = 2, C_1 = 1/2 and C_m = 1 / (m - 1) for m >= 2 (the
// antiderivative T_(m+1) / (2 (m + 1)) - T_(m-1) / (2 (m - 1)) is at most m / (m^2 - 1) in size,
// and its value at -1 is (-1)^m / (m^2 - 1)).
// The coefficients are bounded by the candidates of speed_error_bound.hpp:
//   variation  h |alpha_k| <= lead rho^-k / k (lead = h V / pi, the speed analytic inside the
//              ellipse E_rho through the nearest certified zero and V the integral of |f'| along
//              it): E(N) <= lead (sum_(k=N+1)^(2N-1) rho^-k (C_k + C_(2N-k)) / k + 3 rho^-2N /
//              (2N (1 - 1 / rho))), the tail from C_k + C_k' <= 3 for k >= 2N >= 4 (the finite
//              sum's terms past the fourth taken at their largest weight, a geometric tail);
//   kept       g analytic in E_rho with |g| <= M and ||f - g|| known (the kept factors, the others
//              projected): ||g - I_N g|| <= 4 M rho^-N / (rho - 1) (ATAP Theorem 8.2) and
//              ||I_N (f - g)|| <= Lambda_N ||f - g||, Lambda_N <= 1 + (2 / pi) log(N + 1) the
//              Lebesgue constant of these points (ATAP Theorem 15.2), so
//              E(N) <= (1 + Lambda_N) fixed / 2 + coef rho^-N, with speed_bound_terms' fixed =
//              4 h ||f - g|| and coef = 8 M h / (rho - 1);
//   polynomial g of degree 2 (every factor projected, or the double pair a |u - m|^2), which
//              interpolation reproduces: E(N) <= (1 + Lambda_N) fixed / 2.
// The degree of a panel is the least of interpolant_degrees whose bound meets the panel's share
// of the allowance (its share of the width), found by bisection, with the variation bound alone
// where that meets the share at the largest degree (otherwise every candidate); a panel that
// none meets is split as the bounded
// Gauss-Legendre planner splits (toward the zero nearest to it, gauss_legendre.hpp), so panels
// grade toward cusps and near-cusps.
//
// The rounding bound (uniform in x, what the computed h S^(x) can differ from h S(x) by), with
// u = eps / 2, F the largest sample and F' >= sup f on the panel:
//   samples       each f_j is off by at most d = 1.02 (4 u t + 2 u F + u (|c| + 3 h) (|d2| + 2 r |d3|)),
//                 r = max(|a|, |b|), t = |d1| + r |d2| + r^2 |d3|: the node c + h x_j off by
//                 u (|c| + 3 h) (x_j's own rounding included) times sup |Q''|, Q' by Horner within
//                 gamma_4 t, and |Q'| within 2 u (the squares, their sum, a correctly rounded
//                 square root); the interpolant of those errors is at most Lambda_N d, so h S
//                 moves by at most 2 h Lambda_N d;
//   coefficients  each a_k, the N - 1 interior products with rounded cosines summed in four
//                 partial sums, then the ends and the scale 2 / N: at most ceil((N - 1) / 4) + 7
//                 roundings on a sum of size at most sum'' f_j = N a_0 (f >= 0), so off by
//                 gamma_m 2 a_0 <= (m + 1) eps a_0 (m = floor((N + 2) / 4) + 7), which moves h S
//                 by h (m + 1) eps a_0 sum_k C_k;
//   B_m           a subtraction and a division each: u (|a_(m-1)| + |a_(m+1)|) / m (B_1: u (|a_0| +
//                 |a_2|)), and B_0, summed from the smallest terms, its running bound u sum
//                 |partial sums| (Higham, "Accuracy and Stability of Numerical Algorithms",
//                 2002, sec. 4.2); all grown by 2%;
//   Clenshaw      the rounding of step k of b_k = 2 x b_(k+1) + (B_k - b_(k+2)) (three
//                 operations, 2 x exact) is a perturbation e_k of B_k, which reaches the
//                 sum with |T_k(x)| <= 1: at most gamma_3 (|B_k| + 2 |b_(k+1)| + |b_(k+2)|) each,
//                 with |b_k| <= sum_(m>=k) (m - k + 1) |B_m| (b_k = sum B_m U_(m-k)(x),
//                 |U_j| <= j + 1), grown by 1% for the second-order terms;
//   h S and u     the product by h (u h sum |B_m|), and u = c + h x off by u (|c| + 2 h), which
//                 moves s by F' times that;
// all grown by 1% more.  A segment's rescaling (scaled_segment, a power of two) is exact.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "arcbench/cubic.hpp"
#include "arcbench/speed_error_bound.hpp"

namespace arcbench {

// The degrees tried, from the cheapest; a query's Clenshaw recurrences are as long as its
// panel's degree, so the ladder stops at 16 and larger panels are split instead (a ladder to 24
// or 32 cut the panels per random curve from 8.3 to 4.2 and 3.2 but made a query about 1.5 and 1.7 times slower, in
// a timing loop outside the project; not a benchmark of the binary).
inline constexpr std::array<int, 8> interpolant_degrees = {2, 4, 6, 8, 10, 12, 14, 16};
inline constexpr int interpolant_max_degree = 16;
// At most this many panels per segment, and this many nested splits.
inline constexpr int interpolant_max_panels = 256;
inline constexpr int interpolant_max_depth = 64;

// One panel of a segment's interpolant: [a, b] in the segment's parameter, its degree, where its
// numbers start in arclength_interpolant::data, its length h S(1) and its two bounds.
template <class Real>
struct interpolant_panel {
    Real a, b, c, h, inv_h;
    Real length;      // h S^(1), as computed
    Real truncation;  // the truncation bound of the file comment
    Real rounding;    // the rounding bound of the file comment
    int degree;
    std::uint32_t first;  // data[first ...]: a_0..a_N, B_0..B_(N+1), s at the nodes, h f at the nodes
};

namespace detail {

// cos(m pi / N) for 0 <= m < 2N and every degree of the ladder, rounded from long double.
template <class Real>
struct chebyshev_tables {
    std::array<std::array<Real, 2 * interpolant_max_degree>, interpolant_max_degree + 1> cosine{};
    std::array<Real, 2 * interpolant_max_degree + 2> C{};  // C_m of the file comment
    std::array<Real, interpolant_max_degree + 1> lebesgue{};
    std::array<Real, interpolant_max_degree + 1> C_sum{};  // sum_(k=0)^N C_k
    // cos(j k pi / N) at row k (0 <= k <= N + 1), column j (0 <= j <= N), from cosine.
    std::array<std::vector<Real>, interpolant_max_degree + 1> matrix;
    // (C_(N+1+i) + C_(N-1-i)) / (N + 1 + i), 0 <= i <= N - 2: the variation bound's terms.
    std::array<std::vector<Real>, interpolant_max_degree + 1> variation_weights;
    std::array<Real, interpolant_max_degree + 1> variation_tail{};  // max_(i>=4) of those
    chebyshev_tables() {
        const long double pi = 3.141592653589793238462643383279502884L;
        for (int N = 1; N <= interpolant_max_degree; ++N) {
            for (int m = 0; m < 2 * N; ++m) cosine[std::size_t(N)][std::size_t(m)] = Real(std::cos(pi * (long double)m / (long double)N));
            auto& M = matrix[std::size_t(N)];
            M.resize(std::size_t(N + 2) * std::size_t(N + 1));
            for (int k = 0; k <= N + 1; ++k)
                for (int j = 0; j <= N; ++j) M[std::size_t(k * (N + 1) + j)] = cosine[std::size_t(N)][std::size_t((j * k) % (2 * N))];
        }
        C[0] = Real(2), C[1] = Real(0.5);
        for (std::size_t m = 2; m < C.size(); ++m) C[m] = Real(1.0L / (long double)(m - 1)) * Real(1.0001);
        for (int N = 0; N <= interpolant_max_degree; ++N) {
            lebesgue[std::size_t(N)] = Real((1.0L + 2.0L / pi * std::log((long double)N + 1.0L)) * 1.0001L);
            Real sum(0);
            for (int k = 0; k <= N; ++k) sum += C[std::size_t(k)];
            C_sum[std::size_t(N)] = sum * Real(1.0001);
        }
        for (int N = 2; N <= interpolant_max_degree; ++N)
            for (int i = 0; i <= N - 2; ++i)
                variation_weights[std::size_t(N)].push_back(Real((C[std::size_t(N + 1 + i)] + C[std::size_t(N - 1 - i)]) / Real(N + 1 + i)) *
                                                            Real(1.0001));
        for (int N = 6; N <= interpolant_max_degree; ++N)
            for (int i = 4; i <= N - 2; ++i) variation_tail[std::size_t(N)] = std::max(variation_tail[std::size_t(N)], variation_weights[std::size_t(N)][std::size_t(i)]);
    }
};

template <class Real>
const chebyshev_tables<Real>& chebyshev_table() {
    static const chebyshev_tables<Real> t;
    return t;
}

// The candidates of the file comment on one panel.
template <class Real>
struct interpolant_terms {
    bool polynomial;
    Real polynomial_fixed;
    Real fixed[4], coef[4], rho[4];
    int count;
    bool variation;
    Real variation_rho, variation_lead;
    Real axis[2];  // each zero's ellipse, for the split

    Real bound(int N) const {
        const auto& t = chebyshev_table<Real>();
        const Real eps = std::numeric_limits<Real>::epsilon();
        const Real lambda = t.lebesgue[std::size_t(N)];
        Real b = std::numeric_limits<Real>::infinity();
        if (polynomial && N >= 2) b = (Real(1) + lambda) * polynomial_fixed / Real(2);
        for (int k = 0; k < count; ++k) {
            const Real candidate = (Real(1) + lambda) * fixed[k] / Real(2) + coef[k] / power_of(rho[k], N);
            b = candidate < b ? candidate : b;
        }
        if (variation) {
            // sum_(i=0)^(N-2) w_i r^i, w_i = (C_(N+1+i) + C_(N-1-i)) / (N + 1 + i): its first
            // four terms, and the rest at most r^4 max_(i>=4) w_i / (1 - r).
            const Real r = Real(1) / variation_rho;
            const Real* w = t.variation_weights[std::size_t(N)].data();
            const Real r2 = r * r;
            Real sum = w[0];
            if (N >= 3) sum += r * w[1];
            if (N >= 4) sum += r2 * w[2];
            if (N >= 5) sum += r2 * r * w[3];
            if (N >= 6) sum += (r2 * r2) * t.variation_tail[std::size_t(N)] / (Real(1) - r);
            const Real rN = power_of(r, N - 1);
            sum += Real(3) * rN / (Real(2 * N) * (Real(1) - r));
            const Real candidate = variation_lead * (rN * (r * r)) * sum * (Real(1) + Real(64 * (N + 4)) * eps);
            b = candidate < b ? candidate : b;
        }
        return b;
    }
};

// The candidates on [a, b]: the variation bound first (it needs only the zeros' geometry, and it
// is the smallest on nearly every panel), and the others only where it does not reach `share` at
// the largest degree (as gauss_legendre_planner does): the degree then found may be above the
// least, its bound holds either way.
template <class Real, int Dim>
interpolant_terms<Real> interpolant_terms_of(const speed_function<Real, Dim>& f, const Real& a, const Real& b, const Real& share) {
    constexpr Real cap = rho_cap<Real>(2 * interpolant_max_degree + 2);
    const auto& z = f.zeros;
    const Real cap_axis = (cap + Real(1) / cap) / Real(2);
    interpolant_terms<Real> t;
    t.count = 0;
    t.polynomial = false;
    t.polynomial_fixed = std::numeric_limits<Real>::infinity();
    // The zeros' axes come from the variation lane, which computes them as geometry_of does.
    const Real c = (a + b) / Real(2), h = (b - a) / Real(2);
    Real coef(0), axis[2];
    t.variation = variation_lane(c, h, z.count, z.scale, z.re[0], z.im[0], z.radius[0], z.re[1], z.im[1], z.radius[1], cap_axis, axis[0],
                                 axis[1], t.variation_rho, coef, t.variation_lead);
    for (int k = 0; k < 2; ++k) t.axis[k] = k < z.count ? axis[k] : std::numeric_limits<Real>::infinity();
    if (t.variation && t.bound(interpolant_max_degree) <= share) return t;
    const panel_geometry<Real> g = geometry_of<Real, Dim>(f.d1, f.d2, f.d3, z, a, b);
    t.count = kept_candidates(g, z, cap_axis, t.fixed, t.coef, t.rho, t.polynomial_fixed);
    t.polynomial = t.polynomial_fixed < std::numeric_limits<Real>::infinity();
    return t;
}

}  // namespace detail

// The interpolants of one segment or more, appended in order: each segment's panels, in
// increasing order, tile [0, 1]; a panel's numbers start at its `first` in data.
template <class Real>
struct arclength_interpolant {
    std::vector<interpolant_panel<Real>> panels;
    std::vector<Real> data;
    std::size_t evaluations = 0;
    bool capped = false;  // some panel could not meet its share (the panel cap or the smallest width)

    // S and p at x together: two independent recurrences, interleaved.  Each step is written
    // 2 x b_(k+1) + (B_k - b_(k+2)), so that the subtraction is off the chain of dependent
    // operations (a multiplication and an addition per step, not three operations).
    static void clenshaw_pair(const Real* speed, const Real* integral, int N, const Real& x, Real& S, Real& p) {
        const Real x2 = x + x;
        Real s1 = integral[N + 1], s2(0), q1(0), q2(0);
        for (int k = N; k >= 1; --k) {
            const Real s = x2 * s1 + (integral[k] - s2);
            const Real q = x2 * q1 + (speed[k] - q2);
            s2 = s1, s1 = s, q2 = q1, q1 = q;
        }
        S = integral[0] + x * s1 - s2;
        p = speed[0] + x * q1 - q2;
    }
};

// Builds the interpolant of the speed f on [0, 1] for the absolute allowance `allowed` (the
// truncation bounds sum to at most that, each panel's share its width), appending its panels,
// numbers and evaluations to `out` (capped: also when an earlier segment's was).
template <class Real, int Dim>
void build_arclength_interpolant(const speed_function<Real, Dim>& f, const Real& allowed, arclength_interpolant<Real>& out) {
    using std::abs;
    using std::sqrt;
    const auto& tables = detail::chebyshev_table<Real>();
    const Real eps = std::numeric_limits<Real>::epsilon(), u = eps / Real(2);
    struct pending {
        Real a, b;
        int depth;
    };
    std::array<pending, interpolant_max_depth + 2> stack;
    int top = 0, count = 1;
    stack[top++] = {Real(0), Real(1), 0};
    const Real min_width = Real(64) * eps;
    std::array<Real, interpolant_max_degree + 1> samples;
    while (top > 0) {
        const pending p = stack[--top];
        const Real share = allowed * (p.b - p.a);
        const auto terms = detail::interpolant_terms_of<Real, Dim>(f, p.a, p.b, share);
        // The least degree of the ladder that meets the share, by bisection: the bound falls with
        // the degree (all but the Lebesgue constant's slow growth in the fixed parts, so the
        // degree found may be above the least; its bound is checked either way).
        int N = -1;
        Real found_bound(0);
        constexpr int last = int(interpolant_degrees.size()) - 1;
        const Real best = terms.bound(interpolant_max_degree);
        if (best <= share) {
            int lo = 0, hi = last;
            Real hi_bound = best;
            while (lo < hi) {
                const int mid = (lo + hi) / 2;
                const Real b = terms.bound(interpolant_degrees[std::size_t(mid)]);
                if (b <= share) hi = mid, hi_bound = b;
                else lo = mid + 1;
            }
            N = interpolant_degrees[std::size_t(hi)], found_bound = hi_bound;
        }
        if (N < 0) {
            if (count + 1 <= interpolant_max_panels && p.depth < interpolant_max_depth && p.b - p.a > min_width) {
                // Split toward the zero with the smallest ellipse (gauss_legendre_planner::decide).
                const Real c = (p.a + p.b) / Real(2), margin = (p.b - p.a) / Real(5);
                Real nearest = std::numeric_limits<Real>::infinity(), split = c;
                for (int k = 0; k < f.zeros.count; ++k) {
                    if (!(terms.axis[k] < nearest)) continue;
                    nearest = terms.axis[k];
                    const Real x = f.zeros.re[k];
                    if (x > p.a + margin && x < p.b - margin) split = x;
                    else split = x <= c ? p.a + margin : p.b - margin;
                }
                if (!(split > p.a && split < p.b)) split = c;
                ++count;
                stack[top++] = {split, p.b, p.depth + 1};  // the left half first: panels in order
                stack[top++] = {p.a, split, p.depth + 1};
                continue;
            }
            out.capped = true;
            N = interpolant_max_degree, found_bound = best;
        }
        interpolant_panel<Real> q;
        q.a = p.a, q.b = p.b, q.c = (p.a + p.b) / Real(2), q.h = (p.b - p.a) / Real(2), q.inv_h = Real(1) / q.h;
        q.degree = N;
        q.first = std::uint32_t(out.data.size());
        q.truncation = found_bound;
        const auto& cosine = tables.cosine[std::size_t(N)];
        // (The samples first, a loop the compiler vectorizes, square roots included; then their
        // largest, whose comparisons would keep the samples' loop scalar.)
        for (int j = 0; j <= N; ++j) samples[std::size_t(j)] = f(q.c + q.h * cosine[std::size_t(j)]);
        Real F(0);
        for (int j = 0; j <= N; ++j) F = samples[std::size_t(j)] > F ? samples[std::size_t(j)] : F;
        out.evaluations += std::size_t(N) + 1;
        out.data.resize(out.data.size() + std::size_t(4 * N + 5));
        Real* a = out.data.data() + q.first;
        Real* B = a + (N + 1);
        Real* nodes = B + (N + 2);
        Real* slopes = nodes + (N + 1);
        const Real scale = Real(2) / Real(N);
        const Real* matrix = tables.matrix[std::size_t(N)].data();  // cos(j k pi / N), row j (symmetric)
        {
            // Four partial sums over j (the coefficients' rounding bound of the file comment),
            // each a vector over k.
            std::array<std::array<Real, interpolant_max_degree + 1>, 4> part{};
            for (int j = 1; j < N; ++j) {
                const Real fj = samples[std::size_t(j)];
                const Real* row = matrix + std::size_t(j) * std::size_t(N + 1);
                Real* acc = part[std::size_t(j % 4)].data();
                for (int k = 0; k <= N; ++k) acc[k] += fj * row[k];
            }
            const Real even = (samples[0] + samples[std::size_t(N)]) / Real(2), odd = (samples[0] - samples[std::size_t(N)]) / Real(2);
            for (int k = 0; k <= N; ++k) {
                const Real ends = k % 2 == 0 ? even : odd;
                const std::size_t i = std::size_t(k);
                a[k] = (ends + ((part[0][i] + part[1][i]) + (part[2][i] + part[3][i]))) * ((k == 0 || k == N) ? scale / Real(2) : scale);
            }
        }
        Real sum_a(0);
        for (int k = 0; k <= N; ++k) sum_a += abs(a[k]);
        const auto coefficient = [&](int k) { return k <= N ? a[k] : Real(0); };
        B[1] = a[0] - coefficient(2) / Real(2);
        for (int m = 2; m <= N + 1; ++m) B[m] = (coefficient(m - 1) - coefficient(m + 1)) / Real(2 * m);
        // B_0 summed from the smallest terms, with its running error bound u sum |partial sums|
        // (N. J. Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., 2002, sec. 4.2).
        Real b0(0), partials(0), sum_B(0), sum_b(0);
        for (int m = N + 1; m >= 1; --m) {
            b0 += (m % 2 == 0 ? -B[m] : B[m]);
            partials += abs(b0);
        }
        B[0] = b0;
        // B_1..B_(N+1): a subtraction and a division each (B_1: a halving and a subtraction).
        Real B_error = partials + abs(a[0]) + abs(coefficient(2));
        for (int m = 2; m <= N + 1; ++m) B_error += (abs(coefficient(m - 1)) + abs(coefficient(m + 1))) / Real(m);
        for (int m = 0; m <= N + 1; ++m) sum_B += abs(B[m]);
        // sum_k |b_k| <= sum_m |B_m| (m + 1) (m + 2) / 2 (the file comment).
        for (int m = 0; m <= N + 1; ++m) sum_b += abs(B[m]) * Real((m + 1) * (m + 2) / 2);
        // The nodes in increasing x: x = -cos(i pi / N) is the sample N - i, and S there is
        // sum_m B_m cos(m (N - i) pi / N) = sum_m (-1)^m B_m cos(m i pi / N) (only a query's guess
        // uses them).
        for (int i = 0; i <= N; ++i) slopes[i] = q.h * samples[std::size_t(N - i)];
        {
            std::array<Real, interpolant_max_degree + 1> sums;  // (a local array: no aliasing with B)
            for (int i = 0; i <= N; ++i) sums[std::size_t(i)] = B[0];
            for (int m = 1; m <= N + 1; ++m) {
                const Real* row = matrix + std::size_t(m) * std::size_t(N + 1);
                const Real Bm = m % 2 == 0 ? B[m] : -B[m];
                for (int i = 0; i <= N; ++i) sums[std::size_t(i)] += Bm * row[i];
            }
            for (int i = 0; i <= N; ++i) nodes[i] = q.h * sums[std::size_t(i)];
        }
        nodes[0] = Real(0);
        q.length = nodes[N];
        // The rounding bound of the file comment.
        const Real sup_f = detail::speed_sup_bound<Real, Dim>(f.d1, f.d2, f.d3, q.c, q.h);
        const Real lambda = tables.lebesgue[std::size_t(N)];
        Real d;  // a sample's rounding bound (file comment)
        {
            const Real r = abs(p.a) > abs(p.b) ? abs(p.a) : abs(p.b);
            const Real sizes = f.norms[0] + r * (f.norms[1] + r * f.norms[2]), curvature = f.norms[1] + Real(2) * r * f.norms[2];
            d = Real(1.02) * (Real(4) * u * sizes + Real(2) * u * F + u * (abs(q.c) + Real(3) * q.h) * curvature);
        }
        const Real gamma3 = Real(3) * u / (Real(1) - Real(3) * u);
        const Real per_x = Real(2) * lambda * d + Real((N + 2) / 4 + 8) * eps * abs(a[0]) * tables.C_sum[std::size_t(N)] +
                           Real(1.02) * u * B_error + Real(1.01) * gamma3 * (sum_B + Real(3) * sum_b) + u * sum_B;
        q.rounding = Real(1.01) * (q.h * per_x + sup_f * u * (abs(q.c) + Real(2) * q.h));
        out.panels.push_back(q);
    }
}

}  // namespace arcbench
