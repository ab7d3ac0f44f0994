// simpson.hpp: composite Simpson's rule (seed, "Numerical integration").
//
//   int_a^b f(u) du ~ h/3 (f_0 + 4 f_1 + 2 f_2 + 4 f_3 + ... + 2 f_{n-2} + 4 f_{n-1} + f_n),
//   u_i = a + i h,  h = (b - a) / n,  n even.
//
// The error is -(b-a) h^4 f''''(xi) / 180 for f in C^4 (Davis and Rabinowitz, "Methods of
// Numerical Integration", 2nd ed., 1984, section 2.2), so Simpson converges at order 4 on smooth
// curves and degrades where the speed is not smooth (at a cusp, |Q'| has a kink: order 2).
//
// Error estimate, at no extra evaluations: when 4 divides n, the rule with n/2 intervals uses
// every other point, and Richardson's argument gives err(S_n) ~ (S_n - S_{n/2}) / 15.  When n is
// only even, the trapezoid rule on the same points is used instead, |S_n - T_n|, which estimates
// the trapezoid's (larger) error and so overestimates Simpson's.  Neither is a bound where the
// integrand is not smooth; arclength_test counts how often they fail to be one.
#pragma once

#include <cmath>
#include <stdexcept>

#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// Simpson's precondition: n even and positive (std::invalid_argument otherwise).
inline void check_simpson_intervals(int n) {
    if (n <= 0 || n % 2 != 0) throw std::invalid_argument("Simpson's rule needs an even, positive number of intervals");
}

template <class Real, class F>
quadrature_result<Real> simpson(F&& f, const Real& a, const Real& b, int n) {
    using std::abs;
    check_simpson_intervals(n);
    const Real h = (b - a) / Real(n);
    const Real ends = f(a) + f(b);
    compensated_sum<Real> odd, even_twice_odd, even_four;  // i odd; i = 2 mod 4; i = 0 mod 4 (interior)
    for (int i = 1; i < n; ++i) {
        const Real fi = f(a + h * Real(i));
        if (i % 2 == 1)
            odd.add(fi);
        else if (i % 4 == 2)
            even_twice_odd.add(fi);
        else
            even_four.add(fi);
    }
    const Real s_odd = odd.value(), s_even = even_twice_odd.value() + even_four.value();
    quadrature_result<Real> r;
    r.value = h / Real(3) * (ends + Real(4) * s_odd + Real(2) * s_even);
    if (n % 4 == 0) {
        const Real half = (Real(2) * h) / Real(3) * (ends + Real(4) * even_twice_odd.value() + Real(2) * even_four.value());
        r.error_estimate = abs(r.value - half) / Real(15);
    } else {
        const Real trapezoid = h * (ends / Real(2) + s_odd + s_even);
        r.error_estimate = abs(r.value - trapezoid);
    }
    r.evaluations = static_cast<std::size_t>(n) + 1;
    r.status = quadrature_status::not_adaptive;
    return r;
}

}  // namespace arcbench
