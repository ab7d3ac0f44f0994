// segment_sum.hpp: the result of a whole from the results of its parts: a spline's length from
// its segments', a cumulative table's total from its steps', a partial length from its pieces'.
// Every spline-level operation of every engine adds its parts here, so that no two places can
// disagree on how:
//   value, error estimate  compensated sums, in the order the parts are added (so a spline's
//                          length is the same bits whichever engine measured its segments)
//   evaluations, subdivisions  added
//   status                 the worst part's, in the order of severity()
#pragma once

#include <cstddef>

#include "arcbench/quadrature_result.hpp"

namespace arcbench {

// How bad a status is: a whole is as bad as its worst part.
inline int severity(quadrature_status s) {
    switch (s) {
        case quadrature_status::converged:
        case quadrature_status::not_adaptive: return 0;
        case quadrature_status::roundoff_limited: return 1;
        case quadrature_status::max_depth: return 2;
        default: return 3;  // invalid_input
    }
}

template <class Real>
class segment_sum {
public:
    // adaptive: the status of a whole with no failing part is converged, else not_adaptive.
    explicit segment_sum(bool adaptive)
        : status_(adaptive ? quadrature_status::converged : quadrature_status::not_adaptive) {}

    void add(const quadrature_result<Real>& part) {
        value_.add(part.value);
        error_.add(part.error_estimate);
        evaluations_ += part.evaluations;
        subdivisions_ += part.subdivisions;
        add_status(part.status);
    }
    // An error estimate alone (a whole segment taken from a table, whose length is already in
    // the value).
    void add_error(const Real& e) { error_.add(e); }
    void add_value(const Real& v) { value_.add(v); }
    void add_status(quadrature_status s) {
        if (severity(s) > severity(status_)) status_ = s;
    }

    // The sum so far (a cumulative table's entry).
    Real value() const { return value_.value(); }

    quadrature_result<Real> result() const {
        quadrature_result<Real> r;
        r.value = value_.value();
        r.error_estimate = error_.value();
        r.evaluations = evaluations_;
        r.subdivisions = subdivisions_;
        r.status = status_;
        return r;
    }

private:
    compensated_sum<Real> value_, error_;
    std::size_t evaluations_ = 0, subdivisions_ = 0;
    quadrature_status status_;
};

}  // namespace arcbench
