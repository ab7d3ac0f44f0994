// gauss_legendre_rule.hpp: the n-point Gauss-Legendre rule on [-1, 1] (gauss_legendre_rule_of),
// and what its error is on the Chebyshev polynomials beyond its degree
// (gauss_legendre_chebyshev_errors), which the variation bound of speed_error_bound.hpp sums.
//
// The errors E_n(T_j) = I(T_j) - Q_n(T_j) of the exact n-point rule on T_j(x) = cos(j acos x):
// 0 for j <= 2n - 1 (its degree) and for odd j (its nodes and weights are symmetric); for even
// j >= 2n, |I(T_j)| = 2 / (j^2 - 1) and |Q_n(T_j)| <= sum w = 2 bound it by 2 + 2 / (j^2 - 1)
// (the bound used by L. N. Trefethen, "Is Gauss quadrature better than Clenshaw-Curtis?", SIAM
// Review 50 (2008), Theorem 4.5), but between 2n + 4 and 4n - 2 it is much smaller.  Computed
// here for each n (in long double from Boost.Math's nodes, as the rules are): over n = 1 to 64,
// |E_n(T_2n)| is 1.33 to 1.56, |E_n(T_(2n + 2))| 1.58 to 1.76 (n >= 2), and every |E_n(T_j)|
// with 2n + 4 <= j <= 4n - 2 at most 0.129 (gauss_legendre_test prints them, from 50-digit
// nodes); from j = 4n on the general bound is used.  So for
// 0 <= r < 1
//   S_n(r) = sum_(i >= 0) |E_n(T_(2n + 2i))| r^i / (2n + 2i)
//          <= first + second r + (middle r^2 + tail r^n) / (1 - r)
// with first = |E_n(T_2n)| / 2n, second = |E_n(T_(2n + 2))| / (2n + 2) (0 for n = 1, whose
// T_4 is the tail's), middle = max |E_n(T_j)| / (2n + 4) over 2n + 4 <= j <= 4n - 2 (0 for
// n <= 2) and tail = (2 + 2 / (16 n^2 - 1)) / 4n.  Each computed error is raised by 1e-10 before
// it is divided and rounded up to Real: the long double nodes and weights are within a few ulps of
// the exact ones and T_j's slope is at most j^2, so for j <= 254 the computation is off by well
// under 1e-12.
// gauss_legendre_test recomputes every entry from 50-digit nodes.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/special_functions/legendre.hpp>

namespace arcbench {

// The fixed rule (method gauss-legendre, --n) takes any order up to this.
inline constexpr int gauss_legendre_max_fixed_order = 64;

// The n-point rule on [-1, 1]: nodes and weights, computed in long double (Boost.Math's gauss,
// its tables or its Legendre zeros) and rounded once to Real.
template <class Real>
struct gauss_legendre_rule {
    int n = 0;
    Real x[gauss_legendre_max_fixed_order], w[gauss_legendre_max_fixed_order];
};

// The n-point rule for any 1 <= n <= gauss_legendre_max_fixed_order: the zeros of the Legendre
// polynomial P_n and the weights 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz and Stegun 25.4.29), in
// long double by Boost.Math, rounded once; built once per order.  Throws std::invalid_argument
// for other n.
template <class Real>
const gauss_legendre_rule<Real>& gauss_legendre_rule_of(int n) {
    if (n < 1 || n > gauss_legendre_max_fixed_order)
        throw std::invalid_argument("gauss-legendre needs 1 <= n <= " + std::to_string(gauss_legendre_max_fixed_order) + " points, got " +
                                    std::to_string(n));
    static const auto rules = [] {
        std::array<gauss_legendre_rule<Real>, gauss_legendre_max_fixed_order + 1> r{};
        for (int m = 1; m <= gauss_legendre_max_fixed_order; ++m) {
            const std::vector<long double> zeros = boost::math::legendre_p_zeros<long double>(m);  // >= 0, ascending
            auto& rule = r[std::size_t(m)];
            rule.n = m;
            int k = 0;
            auto weight = [m](long double x) {
                const long double d = boost::math::legendre_p_prime(m, x);
                return 2 / ((1 - x * x) * d * d);
            };
            for (int i = int(zeros.size()) - 1; i >= 0; --i)
                if (zeros[std::size_t(i)] != 0) rule.x[k] = Real(-zeros[std::size_t(i)]), rule.w[k] = Real(weight(zeros[std::size_t(i)])), ++k;
            for (long double z : zeros) rule.x[k] = Real(z), rule.w[k] = Real(weight(z)), ++k;
        }
        return r;
    }();
    return rules[std::size_t(n)];
}

// The bound S_n(r) <= first + second r + (middle r^2 + tail r^n) / (1 - r) of the file comment,
// for the n-point rule, each coefficient rounded up.
template <class Real>
struct gauss_legendre_chebyshev_error {
    Real first, second, middle, tail;
};

// The coefficients for n = 1 .. gauss_legendre_max_fixed_order (index n), built once.
template <class Real>
const std::array<gauss_legendre_chebyshev_error<Real>, gauss_legendre_max_fixed_order + 1>& gauss_legendre_chebyshev_errors() {
    static const auto table = [] {
        std::array<gauss_legendre_chebyshev_error<Real>, gauss_legendre_max_fixed_order + 1> t{};
        const auto up = [](long double x) {
            const Real r = Real(x);
            return (long double)r < x ? std::nextafter(r, std::numeric_limits<Real>::infinity()) : r;
        };
        for (int n = 1; n <= gauss_legendre_max_fixed_order; ++n) {
            const auto& rule = gauss_legendre_rule_of<long double>(n);
            // |E_n(T_j)| + 1e-10, even j.
            const auto error = [&](int j) {
                long double q = 0;
                for (int k = 0; k < n; ++k) q += rule.w[k] * std::cos((long double)j * std::acos(rule.x[k]));
                return std::fabs(2.0L / (1.0L - (long double)j * j) - q) + 1e-10L;
            };
            long double middle = 0;
            for (int j = 2 * n + 4; j <= 4 * n - 2; j += 2) middle = std::max(middle, error(j));
            t[std::size_t(n)] = {up(error(2 * n) / (2 * n)), n >= 2 ? up(error(2 * n + 2) / (2 * n + 2)) : Real(0),
                                 up(middle / (2 * n + 4)), up((2.0L + 2.0L / (16.0L * n * n - 1.0L)) / (4 * n))};
        }
        return t;
    }();
    return table;
}

}  // namespace arcbench
