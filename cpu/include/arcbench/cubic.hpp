// cubic.hpp: one cubic segment in the power basis, and what can be measured on it pointwise.
//
//   Q(u) = p0 + p1 u + p2 u^2 + p3 u^3,   0 <= u <= 1                       (seed, "Cubic bases")
//   Q'(u) = p1 + 2 p2 u + 3 p3 u^2,  Q''(u) = 2 p2 + 6 p3 u,  Q'''(u) = 6 p3
//
// The speed is |Q'(u)|, and its square is the quartic of the seed, "Integration of arclength":
// writing the seed's x(u) = a u^3 + b u^2 + c u + d per coordinate (so a = p3, b = p2, c = p1),
//
//   |Q'(u)|^2 = A u^4 + B u^3 + C u^2 + D u + E,
//   A = 9 a.a,  B = 12 a.b,  C = 6 a.c + 4 b.b,  D = 4 b.c,  E = c.c.
//
// Floating-point contraction policy (all of arcbench): the library is compiled with
// -ffp-contract=off, so a*b+c is two roundings everywhere, on every compiler and in the shaders
// (which mark their arithmetic `precise`).  That makes the CPU scalar code, the CPU batch engine
// and the GPU produce the same bits on the same inputs; fused multiply-adds would be slightly
// more accurate but would make those comparisons depend on the compiler's whims.
#pragma once

#include "arcbench/speed_factorization.hpp"

#include <array>
#include <cmath>

#include "arcbench/vec.hpp"

namespace arcbench {

// Position and derivatives at one parameter value; unused orders are left zero.
template <class Real, int Dim>
struct jet {
    vec<Real, Dim> position;
    vec<Real, Dim> first;   // Q'(u)
    vec<Real, Dim> second;  // Q''(u)
    vec<Real, Dim> third;   // Q'''(u)

    const vec<Real, Dim>& derivative(int order) const {
        switch (order) {
            case 0: return position;
            case 1: return first;
            case 2: return second;
            default: return third;
        }
    }
};

// Coefficients of |Q'(u)|^2 = A u^4 + B u^3 + C u^2 + D u + E.
template <class Real>
struct speed_quartic {
    Real A{}, B{}, C{}, D{}, E{};

    // Horner's rule.  The expanded form cancels near a zero of the speed (its value is a
    // difference of terms of size |Q'|^2 at nearby u); arclength_test measures the loss.
    Real operator()(const Real& u) const { return (((A * u + B) * u + C) * u + D) * u + E; }
    // d/du (|Q'|^2) = 4A u^3 + 3B u^2 + 2C u + D.
    Real derivative(const Real& u) const { return ((Real(4) * A * u + Real(3) * B) * u + Real(2) * C) * u + D; }
};

template <class Real, int Dim>
struct cubic {
    using real_type = Real;
    using point = vec<Real, Dim>;
    static constexpr int dimension = Dim;

    // Power-basis coefficients: p[k] multiplies u^k.
    std::array<point, 4> p{};

    // Q and its derivatives up to `order` (0..3) at u, all by Horner's rule.
    jet<Real, Dim> evaluate(const Real& u, int order = 3) const {
        jet<Real, Dim> j;
        j.position = p[0] + u * (p[1] + u * (p[2] + u * p[3]));
        if (order >= 1) j.first = p[1] + u * (Real(2) * p[2] + u * (Real(3) * p[3]));
        if (order >= 2) j.second = Real(2) * p[2] + u * (Real(6) * p[3]);
        if (order >= 3) j.third = Real(6) * p[3];
        return j;
    }

    point position(const Real& u) const { return p[0] + u * (p[1] + u * (p[2] + u * p[3])); }
    point velocity(const Real& u) const { return p[1] + u * (Real(2) * p[2] + u * (Real(3) * p[3])); }
    point acceleration(const Real& u) const { return Real(2) * p[2] + u * (Real(6) * p[3]); }

    // |Q'(u)|, computed from the derivative (no cancellation at zero speed).
    Real speed(const Real& u) const { return norm(velocity(u)); }

    // The seed's quartic, A..E as above.
    speed_quartic<Real> quartic() const {
        const point& a = p[3];
        const point& b = p[2];
        const point& c = p[1];
        speed_quartic<Real> q;
        q.A = Real(9) * dot(a, a);
        q.B = Real(12) * dot(a, b);
        q.C = Real(6) * dot(a, c) + Real(4) * dot(b, b);
        q.D = Real(4) * dot(b, c);
        q.E = dot(c, c);
        return q;
    }

    // True when the curve is a single point (length exactly zero).
    bool is_point() const { return p[1] == point{} && p[2] == point{} && p[3] == point{}; }

    template <class To>
    cubic<To, Dim> cast() const {
        cubic<To, Dim> r;
        for (int k = 0; k < 4; ++k) r.p[k] = p[k].template cast<To>();
        return r;
    }

    // The same curve with every coefficient multiplied by s (exact when s is a power of two).
    cubic scaled(const Real& s) const {
        cubic r = *this;
        for (auto& q : r.p) q *= s;
        return r;
    }

    // The same curve times 2^e, coefficient by coefficient (exact while nothing over- or
    // underflows; unlike scaled(2^e), valid when 2^e itself is not a double, e.g. e = 1060).
    cubic times_power_of_two(int e) const {
        cubic r = *this;
        for (auto& q : r.p)
            for (int i = 0; i < Dim; ++i) q[i] = times_two_to(q[i], e);
        return r;
    }

    friend bool operator==(const cubic& a, const cubic& b) { return a.p == b.p; }
};

// The speed |Q'(u)| in a form for many parameters at once: the derivative's coefficients
// p1, 2 p2 and 3 p3, coordinate by coordinate, so that evaluating a rule's nodes is one loop over
// plain arrays, which the compiler vectorizes (square roots included, under -fno-math-errno).
// Every value is the same bits as cubic::speed(u): the same operations in the same order.
template <class Real, int Dim>
struct speed_function {
    Real d1[Dim], d2[Dim], d3[Dim];
    // The zeros of |Q'|^2, for the a-priori error bound (speed_error_bound.hpp).
    speed_zeros<Real> zeros;
    // |d1|, |d2|, |d3| (Euclidean), for the rounding bound.
    Real norms[3];

    explicit speed_function(const cubic<Real, Dim>& c) : speed_function(c, unfactored) {
        zeros = find_speed_zeros<Real, Dim>(d1, d2, d3);
    }

    // Without its zeros, which find_speed_zeros_of then finds for many curves at once (the
    // batches), the same bits as the constructor above.
    struct unfactored_t {};
    static constexpr unfactored_t unfactored{};
    speed_function(const cubic<Real, Dim>& c, unfactored_t) {
        using std::sqrt;
        for (int i = 0; i < Dim; ++i) d1[i] = c.p[1][i], d2[i] = Real(2) * c.p[2][i], d3[i] = Real(3) * c.p[3][i];
        Real n1(0), n2(0), n3(0);
        for (int i = 0; i < Dim; ++i) n1 += d1[i] * d1[i], n2 += d2[i] * d2[i], n3 += d3[i] * d3[i];
        norms[0] = sqrt(n1), norms[1] = sqrt(n2), norms[2] = sqrt(n3);
    }

    // A proven bound on the error of a positive-weight rule exact to degree Degree on [a, b],
    // and its part that halving cannot reduce (speed_error_bound.hpp).
    template <int Degree>
    Real truncation_bound(const Real& a, const Real& b, Real& irreducible) const {
        static constexpr Real cap = rho_cap<Real>(Degree);
        return speed_error_bound<Real, Dim>(d1, d2, d3, zeros, a, b, Degree, cap, irreducible);
    }

    // A bound on the rounding error of the computed rule on [a, b] (speed_error_bound.hpp).
    Real rounding_bound(const Real& a, const Real& b, const Real& resabs) const {
        return speed_rounding_bound<Real>(norms, a, b, resabs);
    }

    Real operator()(const Real& u) const {
        using std::sqrt;
        Real v = d1[0] + u * (d2[0] + u * d3[0]);
        Real s = v * v;
        for (int i = 1; i < Dim; ++i) {
            v = d1[i] + u * (d2[i] + u * d3[i]);
            s += v * v;
        }
        return sqrt(s);
    }

    // out[k] = speed at u[k], k < n.
    void operator()(const Real* u, Real* out, int n) const {
        for (int k = 0; k < n; ++k) out[k] = (*this)(u[k]);
    }
};

}  // namespace arcbench
