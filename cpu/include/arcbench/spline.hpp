// spline.hpp: a chain of cubic segments under one global parameter.
//
// Global parametrization (seed, "Global parametrization"): a spline of n segments is traversed by
// one parameter U in [0, n]; segment i covers [i, i+1] with local parameter u = U - i.  U = n is
// the end of the last segment (i = n-1, u = 1), not the start of a segment n that does not exist.
//
// The mapping is exact in floating point: i = floor(U) is exact, and U - i is exact because
// i <= U < i+1 with i >= U/2 for U >= 1 (Sterbenz's lemma), and trivially for U < 1.
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "arcbench/cubic.hpp"

namespace arcbench {

template <class Real>
struct segment_parameter {
    std::size_t segment;
    Real u;
};

// (segment, local u) of a global U in [0, n].  Precondition: n >= 1 and 0 <= U <= n.
template <class Real>
segment_parameter<Real> locate(const Real& U, std::size_t n) {
    using std::floor;
    if (!(U >= Real(0) && U <= Real(n)))
        throw std::domain_error("global parameter outside [0, number of segments]");
    Real i = floor(U);
    if (i >= Real(n)) i = Real(n - 1);  // U = n is the end of the last segment
    return {static_cast<std::size_t>(i), U - i};
}

template <class Real, int Dim>
struct spline {
    using real_type = Real;
    static constexpr int dimension = Dim;

    std::vector<cubic<Real, Dim>> segments;

    std::size_t size() const { return segments.size(); }

    jet<Real, Dim> evaluate(const Real& U, int order = 3) const {
        auto at = locate(U, segments.size());
        return segments[at.segment].evaluate(at.u, order);
    }

    template <class To>
    spline<To, Dim> cast() const {
        spline<To, Dim> r;
        r.segments.reserve(segments.size());
        for (const auto& s : segments) r.segments.push_back(s.template cast<To>());
        return r;
    }
};

}  // namespace arcbench
