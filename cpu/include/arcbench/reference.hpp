// reference.hpp: 50-digit reference arclengths and inverses, the yardstick for every accuracy
// claim arcbench makes.
//
// Method: the double-precision curve is converted exactly to cpp_bin_float_50 (50 decimal
// digits; Boost.Multiprecision), [a, b] is split at the minima of |Q'|^2 (speed_minima.hpp, in
// 50 digits) and at the real parts of the speed's singularities near the real axis
// (speed_singularities.hpp), and each piece is integrated twice, by two independent rules from Boost.Math:
// adaptive Gauss-Kronrod with 61 points and tanh-sinh (Takahasi and Mori, "Double exponential
// formulas for numerical integration", Publ. RIMS 9 (1974) 721-741), both asked for 1e-45.  The
// result records how many digits the two agree to; reference_test requires at least 40 on every
// curve it uses, and closed forms (a line, the parabola y = x^2, the cusp (t^2, t^3)) to 40 digits.
//
// Results are cached per (coefficients, a, b), in memory and, when a cache file is set, on disk
// (one line per result, coefficients as hexadecimal floats), so no run computes the same
// reference twice.  The file starts with reference_version; a file of another version is set
// aside and started anew.  Each line carries both rules' values, their agreement and a checksum
// of the line, and is re-validated when loaded: a line that fails to parse, whose checksum or
// recomputed agreement does not match, whose agreement is below minimum_agreement_digits, or
// whose key appears again with other values, is dropped and recomputed when next needed.
// The functions are thread-safe.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "arcbench/cubic.hpp"
#include "arcbench/spline.hpp"

namespace arcbench {

using reference_real = boost::multiprecision::cpp_bin_float_50;

// The reference algorithm and its settings; results of another version are never reused.
inline constexpr const char* reference_version =
    "arcbench-reference 3: cpp_bin_float_50; split at the speed minima and near-real singularities; adaptive gauss_kronrod<61> "
    "(own driver, depth 60) and tanh_sinh, both to 1e-45; agreement >= 40 digits";

// The two rules must agree to this many digits for a reference to score anything.
inline constexpr double minimum_agreement_digits = 40;

// A reference whose two rules disagree: nothing is scored against it.
struct reference_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct reference_length {
    reference_real value;
    reference_real gauss_kronrod_value;
    reference_real tanh_sinh_value;
    double agreement_digits = 0;  // -log10 |GK - TS| / |value|, capped at 50
    std::size_t evaluations = 0;  // speed evaluations of both rules together
};

// Length of c between a and b, 0 <= a <= b <= 1, both given in double.  Cached.
reference_length reference_arclength(const cubic<double, 3>& c, double a = 0, double b = 1);

// The value of reference_arclength(c, a, b), after checking that its two rules agree to
// minimum_agreement_digits; throws reference_error (naming the curve and the agreement) if not.
reference_real checked_reference_arclength(const cubic<double, 3>& c, double a = 0, double b = 1);

// Length between parameters given in 50 digits, by the Gauss-Kronrod rule alone (not cached;
// the inverse's Newton iteration calls it).
reference_real reference_arclength_between(const cubic<double, 3>& c, const reference_real& a, const reference_real& b);

// s(0, u_i) for every u_i in [0, 1] (any order, repeats allowed), in one pass: [0, 1] is cut at
// the split points of the whole curve and at every distinct u_i, and each piece is integrated by
// the Gauss-Kronrod rule (not cached) with the whole length's tolerance shared in proportion to
// width.  The whole length is the checked reference.  The true distance error of many inversion
// answers U_i for distances s_i on one curve is |reference_lengths_to(c, U)_i - s_i|.
std::vector<reference_real> reference_lengths_to(const cubic<double, 3>& c, const std::vector<double>& u);

// Total length of a spline, the sum of its cached, checked segment references.
reference_real reference_spline_length(const spline<double, 3>& s);

// s(U1) - s(U0) between global parameters 0 <= U0, U1 <= n given in 50 digits (negative when
// U1 < U0): the partial segments by reference_arclength_between, whole ones from the cache.  The
// true distance error of an inversion answer U for the distance s_j is
// |reference_spline_length_between(s, U_ref, U)| with U_ref = reference_spline_inverse(s, s_j).
// Whole segments are checked; the partial pieces use the Gauss-Kronrod rule alone.
reference_real reference_spline_length_between(const spline<double, 3>& s, const reference_real& U0, const reference_real& U1);

// The parameter u in [0, 1] of segment c with s(0, u) = target, 0 <= target <= L, to about 45
// digits (Boost.Math's bracketed Newton-Raphson on the reference arclength).
reference_real reference_inverse(const cubic<double, 3>& c, const reference_real& target);

// Global U of a spline with s(0, U) = target (binary search on the reference cumulative table,
// then reference_inverse on the segment).
reference_real reference_spline_inverse(const spline<double, 3>& s, const reference_real& target);

// Enables the on-disk cache: forgets what is in memory, loads the valid entries of `path` if it
// exists (see the file comment) and appends new results to it.
void set_reference_cache_file(const std::string& path);

// Formats a reference value with `digits` significant digits.
std::string to_string(const reference_real& x, int digits = 40);

}  // namespace arcbench
