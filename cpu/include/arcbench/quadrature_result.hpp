// quadrature_result.hpp: what every arclength method returns, and the tolerance it is given.
//
// Results carry their error and their work (STYLE.md, principle 4): the value, an estimate of
// its absolute error (zero only when the method has none to give and says so), the number of
// integrand evaluations (speed evaluations for the integrals, position evaluations for chord
// sums), the number of subdivisions of the adaptive method, and a status.
#pragma once

#include <cstddef>
#include <string_view>

#include "arcbench/batch_contract.h"

namespace arcbench {

enum class quadrature_status {
    converged = ARCBENCH_QUADRATURE_CONVERGED,                // the error estimate meets the requested tolerance
    roundoff_limited = ARCBENCH_QUADRATURE_ROUNDOFF_LIMITED,  // the tolerance is below what the arithmetic
                                                              // resolves; the estimate says how close
    max_depth = ARCBENCH_QUADRATURE_MAX_DEPTH,                // the maximum subdivision depth was reached
                                                              // before the tolerance was met
    not_adaptive = ARCBENCH_QUADRATURE_NOT_ADAPTIVE,          // a fixed rule (Simpson, chord sum): no tolerance
    invalid_input = ARCBENCH_QUADRATURE_INVALID_INPUT,        // a NaN or infinite coefficient: no length (NaN);
                                                              // batch results only
};

inline std::string_view to_string(quadrature_status s) {
    switch (s) {
        case quadrature_status::converged: return "converged";
        case quadrature_status::roundoff_limited: return "roundoff_limited";
        case quadrature_status::max_depth: return "max_depth";
        case quadrature_status::invalid_input: return "invalid_input";
        default: return "not_adaptive";
    }
}

template <class Real>
struct quadrature_result {
    Real value{0};
    Real error_estimate{0};
    std::size_t evaluations = 0;
    std::size_t subdivisions = 0;
    quadrature_status status = quadrature_status::not_adaptive;
};

// A request: the error may be at most max(absolute, relative * |result|).
template <class Real>
struct tolerance {
    Real relative{0};
    Real absolute{0};
};

// Compensated (Kahan-Babuska-Neumaier) summation: the error of a sum of n terms stays at a few
// ulps of the result instead of growing like n ulps, which matters for the convergence studies of
// the fixed rules at large n.  Requires strict IEEE evaluation (no -ffast-math), which the build
// guarantees.
//   Neumaier, "Rundungsfehleranalyse einiger Verfahren zur Summation endlicher Summen",
//   ZAMM 54 (1974) 39-51.
template <class Real>
struct compensated_sum {
    Real sum{0};
    Real compensation{0};

    void add(const Real& x) {
        using std::abs;
        const Real t = sum + x;
        if (abs(sum) >= abs(x))
            compensation += (sum - t) + x;
        else
            compensation += (x - t) + sum;
        sum = t;
    }
    Real value() const { return sum + compensation; }
};

}  // namespace arcbench
