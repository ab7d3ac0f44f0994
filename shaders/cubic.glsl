// cubic.glsl: the scalar type, the curve record and the cubic's derivatives, shared by the
// compute shaders.  The GLSL twin of cubic.hpp, operation for operation: every value is declared
// `precise`, so nothing is fused or reordered, as on the CPU (-ffp-contract=off).
//
// GLSL function                       CPU twin
//   to_cubic                          batch.hpp curve_record::to_cubic
//   position, velocity, acceleration  cubic.hpp cubic::position, velocity, acceleration
//   third, speed, is_point            cubic.hpp jet::third (Q'''), cubic::speed, is_point
//   dot3, norm3                       vec.hpp dot, norm
//   scale_exponent                    arclength.hpp scale_exponent
//   times_power_of_two                cubic.hpp cubic::times_power_of_two
//   add, value_of (compensated)       quadrature_result.hpp compensated_sum::add, value
#include "batch_contract.h"

#ifdef ARCBENCH_DOUBLE
#extension GL_ARB_gpu_shader_fp64 : require
#define REAL double
#define VEC3 dvec3
#define VEC4 dvec4
#define EPSILON 2.220446049250313080847263336181640625e-16LF  // 2^-52
#define QUIET_NAN packDouble2x32(uvec2(0u, 0x7ff80000u))
#define POSITIVE_INFINITY packDouble2x32(uvec2(0u, 0x7ff00000u))
#define MAX_EXPONENT 1024  // std::numeric_limits<double>::max_exponent
#else
#define REAL float
#define VEC3 vec3
#define VEC4 vec4
#define EPSILON 1.1920928955078125e-7  // 2^-23
#define QUIET_NAN uintBitsToFloat(0x7fc00000u)
#define POSITIVE_INFINITY uintBitsToFloat(0x7f800000u)
#define MAX_EXPONENT 128  // std::numeric_limits<float>::max_exponent
#endif

struct curve_record { ARCBENCH_CURVE_RECORD(VEC4) };  // p[k] = (x, y, z, 0), the coefficient of u^k

struct cubic { VEC3 p0, p1, p2, p3; };

// batch.hpp's scalar_result, from batch_contract.h's field list.
struct scalar_result { ARCBENCH_SCALAR_RESULT(REAL) };

cubic to_cubic(curve_record r) { return cubic(r.p[0].xyz, r.p[1].xyz, r.p[2].xyz, r.p[3].xyz); }

// (a . b) summed from x to z, as vec.hpp's dot (GLSL's dot() has no fixed order).
REAL dot3(VEC3 a, VEC3 b) {
    precise REAL s = a.x * b.x;
    s += a.y * b.y;
    s += a.z * b.z;
    return s;
}

VEC3 position(cubic c, REAL u) { precise VEC3 v = c.p0 + u * (c.p1 + u * (c.p2 + u * c.p3)); return v; }
VEC3 velocity(cubic c, REAL u) { precise VEC3 v = c.p1 + u * (REAL(2) * c.p2 + u * (REAL(3) * c.p3)); return v; }
VEC3 acceleration(cubic c, REAL u) { precise VEC3 v = REAL(2) * c.p2 + u * (REAL(6) * c.p3); return v; }
VEC3 third(cubic c) { precise VEC3 v = REAL(6) * c.p3; return v; }
REAL norm3(VEC3 v) { precise REAL s = sqrt(dot3(v, v)); return s; }
REAL speed(cubic c, REAL u) { return norm3(velocity(c, u)); }

bool is_point(cubic c) { return c.p1 == VEC3(0) && c.p2 == VEC3(0) && c.p3 == VEC3(0); }

// arclength.hpp's scale_exponent: the e with the largest |coefficient| of p1..p3 in
// [2^(e-1), 2^e); 0 for a point.  `finite` is false for a NaN or infinite coefficient.
int scale_exponent(cubic c, out bool finite) {
    REAL m = REAL(0);
    finite = true;
    VEC3 q[3] = VEC3[3](c.p1, c.p2, c.p3);
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) {
            REAL a = abs(q[k][i]);
            finite = finite && !isnan(a) && !isinf(a);
            m = max(m, a);
        }
    if (!finite || m == REAL(0)) return 0;
    int e;
    frexp(m, e);
    return e;
}

cubic times_power_of_two(cubic c, int e) {
    return cubic(ldexp(c.p0, ivec3(e)), ldexp(c.p1, ivec3(e)), ldexp(c.p2, ivec3(e)), ldexp(c.p3, ivec3(e)));
}

// quadrature_result.hpp's compensated_sum (Neumaier).
struct compensated { REAL sum; REAL comp; };
void add(inout compensated s, REAL x) {
    precise REAL t = s.sum + x;
    precise REAL c;
    if (abs(s.sum) >= abs(x)) c = (s.sum - t) + x;
    else c = (x - t) + s.sum;
    precise REAL comp = s.comp + c;
    s.comp = comp;
    s.sum = t;
}
REAL value_of(compensated s) { precise REAL v = s.sum + s.comp; return v; }
