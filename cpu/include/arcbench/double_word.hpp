// double_word.hpp: double-word arithmetic (a value as the unevaluated sum hi + lo of two doubles,
// |lo| <= ulp(hi) / 2), for the factorization's residuals (speed_error_bound.hpp), where long
// double would keep each curve on the scalar x87 unit: these operations are plain +, *, fma on
// doubles, so they vectorize across curves.
//
// The algorithms and their error bounds (u = 2^-53, the unit roundoff of double), from M. Joldes,
// J.-M. Muller and V. Popescu, "Tight and rigorous error bounds for basic building blocks of
// double-word arithmetic", ACM Trans. Math. Software 44 (2017), article 15:
//   two_sum, fast_two_sum (|a| >= |b| or a = 0), two_prod (with an FMA): exact, s + e = a op b;
//   add (their Algorithm 6, AccurateDWPlusDW): relative error about 3u^2 (3u^2 + O(u^3));
//   mul (their Algorithm 12, DWTimesDW3): relative error at most 4u^2.
// The callers budget 32 u^2 per operation (below), eight times these, so that the rounding terms
// do not hang on the last digit of either constant.
// Each bound is relative to the exact result of that one operation on its (already rounded)
// operands, barring underflow.  double_word_epsilon = 2^-100 = 64 u^2 plays the part of a machine
// epsilon for the callers' rounding terms: its half is above both bounds, and it is far below long
// double's 2^-63.
#pragma once

#include <cmath>

namespace arcbench {

struct double_word {
    double hi = 0, lo = 0;
};

inline constexpr double double_word_epsilon = 0x1p-100;

namespace detail {

[[gnu::always_inline]] inline double_word two_sum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
[[gnu::always_inline]] inline double_word fast_two_sum(double a, double b) {
    const double s = a + b;
    return {s, b - (s - a)};
}

}  // namespace detail

// a b exactly.
[[gnu::always_inline]] inline double_word two_prod(double a, double b) {
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

[[gnu::always_inline]] inline double_word operator+(double_word x, double_word y) {
    const double_word s = detail::two_sum(x.hi, y.hi), t = detail::two_sum(x.lo, y.lo);
    const double_word v = detail::fast_two_sum(s.hi, s.lo + t.hi);
    return detail::fast_two_sum(v.hi, t.lo + v.lo);
}
[[gnu::always_inline]] inline double_word operator-(double_word x) { return {-x.hi, -x.lo}; }
[[gnu::always_inline]] inline double_word operator-(double_word x, double_word y) { return x + -y; }

[[gnu::always_inline]] inline double_word operator*(double_word x, double_word y) {
    const double_word c = two_prod(x.hi, y.hi);
    const double t = std::fma(x.hi, y.lo, x.lo * y.lo);
    return detail::fast_two_sum(c.hi, c.lo + std::fma(x.lo, y.hi, t));
}

// 2^k x: exact (barring overflow and underflow).
[[gnu::always_inline]] inline double_word times_power_of_two(double_word x, double two_to_k) { return {x.hi * two_to_k, x.lo * two_to_k}; }

// |hi| + |lo| >= |hi + lo|, rounded to nearest (a majorant once rounded up, as round_up does).
[[gnu::always_inline]] inline double magnitude(double_word x) { return std::fabs(x.hi) + std::fabs(x.lo); }

}  // namespace arcbench
