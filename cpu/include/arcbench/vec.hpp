// vec.hpp: a fixed-size vector over a scalar type, the smallest piece of geometry arcbench needs.
//
// Contract: vec<Real, Dim> is an aggregate of Dim values of Real (float, double or a Boost
// multiprecision type).  Arithmetic is component-wise and evaluated left to right, so that the
// order of operations, and therefore the rounding, is the same in every caller (the batch engine
// and the shaders rely on that to reproduce the scalar results bit for bit).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace arcbench {

template <class Real, int Dim>
struct vec {
    static_assert(Dim >= 1 && Dim <= 4, "arcbench curves live in 1 to 4 dimensions");
    std::array<Real, Dim> c{};

    static constexpr int dimension = Dim;

    constexpr Real& operator[](std::size_t i) { return c[i]; }
    constexpr const Real& operator[](std::size_t i) const { return c[i]; }

    constexpr vec& operator+=(const vec& o) {
        for (int i = 0; i < Dim; ++i) c[i] += o.c[i];
        return *this;
    }
    constexpr vec& operator-=(const vec& o) {
        for (int i = 0; i < Dim; ++i) c[i] -= o.c[i];
        return *this;
    }
    constexpr vec& operator*=(const Real& s) {
        for (int i = 0; i < Dim; ++i) c[i] *= s;
        return *this;
    }
    friend constexpr vec operator+(vec a, const vec& b) { return a += b; }
    friend constexpr vec operator-(vec a, const vec& b) { return a -= b; }
    friend constexpr vec operator*(vec a, const Real& s) { return a *= s; }
    friend constexpr vec operator*(const Real& s, vec a) { return a *= s; }
    friend constexpr vec operator-(vec a) {
        for (int i = 0; i < Dim; ++i) a.c[i] = -a.c[i];
        return a;
    }
    friend constexpr bool operator==(const vec& a, const vec& b) { return a.c == b.c; }

    // Converts each component to another scalar type (exactly, when widening).
    template <class To>
    constexpr vec<To, Dim> cast() const {
        vec<To, Dim> r;
        for (int i = 0; i < Dim; ++i) r.c[i] = To(c[i]);
        return r;
    }
};

// x * 2^e, the same value as ldexp(x, e) (both are the correctly rounded x * 2^e).  For float
// and double, while 2^e is itself a normal number, it is one multiplication by 2^e built from its
// bits: ldexp is a library call, and those calls took 9% of adaptive Gauss's time (perf record of
// arcbench_benchmarks arclength/method:gauss/tol:1e-12/set:random/threads:1).
template <class Real>
Real times_two_to(const Real& x, int e) {
    using std::ldexp;
    if constexpr (std::is_same_v<Real, double> || std::is_same_v<Real, float>) {
        constexpr int lo = std::numeric_limits<Real>::min_exponent - 1;  // 2^lo: the smallest normal
        constexpr int hi = std::numeric_limits<Real>::max_exponent - 1;
        if (e >= lo && e <= hi) {
            using bits = std::conditional_t<std::is_same_v<Real, double>, std::uint64_t, std::uint32_t>;
            constexpr int mantissa = std::numeric_limits<Real>::digits - 1;
            return x * std::bit_cast<Real>(static_cast<bits>(static_cast<bits>(e - lo + 1) << mantissa));
        }
    }
    return ldexp(x, e);
}

// a . b, summed from the first component to the last.
template <class Real, int Dim>
constexpr Real dot(const vec<Real, Dim>& a, const vec<Real, Dim>& b) {
    Real s = a.c[0] * b.c[0];
    for (int i = 1; i < Dim; ++i) s += a.c[i] * b.c[i];
    return s;
}

// |a| = sqrt(a . a).  Overflow for components beyond sqrt(max) is avoided by the callers, which
// rescale whole curves by a power of two (exact) before measuring them; see spline.hpp.
template <class Real, int Dim>
Real norm(const vec<Real, Dim>& a) {
    using std::sqrt;
    return sqrt(dot(a, a));
}

}  // namespace arcbench
