// batch_contract.h: the contract between the CPU batch layout (batch.hpp) and the compute
// shaders (shaders/*.comp), in one file that is valid C++ and valid GLSL: both include it, so no
// code, binding, specialization constant, push-constant field or limit is typed twice.  The C++
// enums and constants take their values from here (arclength.hpp, inversion.hpp,
// quadrature_result.hpp, adaptive_gauss_kronrod.hpp); batch.hpp and gpu_batch.cpp check the
// std430 records with static_asserts.  Only preprocessor definitions of integer literals and one
// field-list macro: nothing either language would read differently.
#ifndef ARCBENCH_BATCH_CONTRACT_H
#define ARCBENCH_BATCH_CONTRACT_H

// Arclength methods (arclength_method), the specialization constant ARCBENCH_SPEC_VARIANT of
// arclength.comp.
#define ARCBENCH_METHOD_SIMPSON 0
#define ARCBENCH_METHOD_SIMPSON_QUARTIC 1
#define ARCBENCH_METHOD_GAUSS 2
#define ARCBENCH_METHOD_CHORD 3
#define ARCBENCH_METHOD_CHORD_RICHARDSON 4
#define ARCBENCH_METHOD_GAUSS_LEGENDRE_BOUNDED 5
#define ARCBENCH_METHOD_GAUSS_LEGENDRE 6
// CPU only (no GLSL twin): the strategies of other libraries.
#define ARCBENCH_METHOD_GAUSS_LEGENDRE_ESTIMATED 7
#define ARCBENCH_METHOD_ROMBERG 8
#define ARCBENCH_METHOD_CHORD_WANG 9

// Inversion methods (inversion_method), ARCBENCH_SPEC_VARIANT of inverse.comp.
#define ARCBENCH_INVERSION_BISECTION 0
#define ARCBENCH_INVERSION_NEWTON 1
#define ARCBENCH_INVERSION_TABLE 2
// CPU only (no GLSL twin).
#define ARCBENCH_INVERSION_ITP 3
#define ARCBENCH_INVERSION_WANG_TABLE 4
#define ARCBENCH_INVERSION_CHEBYSHEV 5

// The status of a quadrature (quadrature_status), inside the shaders as on the CPU; one more
// that only a device has: its loop limiter stopped the invocation before the work was done
// (lavapipe; docs/numerics.md), which no CPU result ever carries.
#define ARCBENCH_QUADRATURE_CONVERGED 0
#define ARCBENCH_QUADRATURE_ROUNDOFF_LIMITED 1
#define ARCBENCH_QUADRATURE_MAX_DEPTH 2
#define ARCBENCH_QUADRATURE_NOT_ADAPTIVE 3
#define ARCBENCH_QUADRATURE_INVALID_INPUT 4
#define ARCBENCH_QUADRATURE_DEVICE_LOOP_LIMIT 5

// The status field of a result record (scalar_result::status; batch.hpp's batch_status_code and
// inversion records).  A length: met (converged or a fixed rule), roundoff limited (NOT_MET),
// invalid input, maximum depth.  An inversion: met, not met or clamped (NOT_MET), invalid input.
#define ARCBENCH_RECORD_MET 0
#define ARCBENCH_RECORD_NOT_MET 1
#define ARCBENCH_RECORD_INVALID_INPUT 2
#define ARCBENCH_RECORD_MAX_DEPTH 3

// Storage-buffer bindings, one numbering for every shader (a shader uses some of them).
#define ARCBENCH_BINDING_CURVES 0   // curve_record per curve (segment)
#define ARCBENCH_BINDING_RULE 1     // the Gauss-Kronrod pair (quadrature.glsl)
#define ARCBENCH_BINDING_ZEROS 2    // arclength: speed_zeros per curve
#define ARCBENCH_BINDING_INFO 2     // inversion: inverse_info per curve
#define ARCBENCH_BINDING_NODES 3    // inversion: the node tables
#define ARCBENCH_BINDING_INDICES 4  // curve index per item
#define ARCBENCH_BINDING_PARAMS 5   // u (evaluation) or s (inversion) per item
#define ARCBENCH_BINDING_PIECES 6   // inversion: piece_info per segment
#define ARCBENCH_BINDING_OUT 7      // the results
#define ARCBENCH_BINDING_COUNT 8

// Specialization constants.
#define ARCBENCH_SPEC_VARIANT 0      // evaluate: derivative order (-1: the streaming write);
                                     // arclength: method; inverse: inversion method
#define ARCBENCH_SPEC_RULE_POINTS 1  // Kronrod points of the pair
#define ARCBENCH_SPEC_RULE_PADDED 2  // its table stride (a multiple of 4)

// Adaptive Gauss-Kronrod's limits (adaptive_gauss_kronrod.hpp).
#define ARCBENCH_GAUSS_KRONROD_STACK_SIZE 64
#define ARCBENCH_GAUSS_KRONROD_MAX_SUBDIVISIONS 1000

// The speed minima's safeguarded Newton iteration (speed_minima.hpp): at most this many steps.
#define ARCBENCH_ROOT_MAX_ITERATIONS 200

// The workgroup size of every shader (one invocation per item).
#define ARCBENCH_WORKGROUP_SIZE 64

// The push constants of every shader, as a field list: GLSL declares
//   layout(push_constant) uniform Push { ARCBENCH_PUSH_CONSTANTS(uint, int, REAL) } pc;
// and gpu_batch.cpp the same fields as a struct.  count and first: the chunk's items; n (fixed
// rules), max_depth, rel, abs_tol and split_ratio: the arclength options.
#define ARCBENCH_PUSH_CONSTANTS(UINT, INT, REAL_T) \
    UINT count;                                    \
    UINT first;                                    \
    INT n;                                         \
    INT max_depth;                                 \
    REAL_T rel;                                    \
    REAL_T abs_tol;                                \
    REAL_T split_ratio;

// The std430 records, as field lists that both languages declare as structs (C++: batch.hpp's
// curve_record and scalar_result, gpu/src/records.hpp's others, each with a static_assert on its
// size, four-lane vectors as batch.hpp's lanes4; GLSL: the structs of the same names).
//   scalar_result: one length or inversion; status is an ARCBENCH_RECORD_* code
#define ARCBENCH_SCALAR_RESULT(REAL_T) \
    REAL_T value;                      \
    REAL_T error_estimate;             \
    REAL_T evaluations;                \
    REAL_T status;
//   curve_record: a cubic's power-basis coefficients, p[k] = (x, y, z, 0) of u^k
#define ARCBENCH_CURVE_RECORD(VEC4_T) VEC4_T p[4];
//   speed_zeros: the factored speed (speed_error_bound.hpp): z = (x0, y0, x1, y1), m = (scale,
//   count, squared, residual 4), r = (residual 0..3), q = (radius 0, radius 1, 0, 0), a radius
//   that is not finite (no disk known) as -1
#define ARCBENCH_SPEED_ZEROS(VEC4_T) \
    VEC4_T z;                        \
    VEC4_T m;                        \
    VEC4_T r;                        \
    VEC4_T q;
//   piece_info: one segment of an inversion batch: its rescaled form s, (minimum 0, minimum 1,
//   count, e), its factored speed
#define ARCBENCH_PIECE_INFO(CURVE_T, VEC4_T, ZEROS_T) \
    CURVE_T s;                                        \
    VEC4_T m;                                         \
    ZEROS_T z;
//   gauss_legendre_panel: (a, b, 0, 0), (curve, rule offset, order, 0)
#define ARCBENCH_GAUSS_LEGENDRE_PANEL(VEC4_T, IVEC4_T) \
    VEC4_T range;                                      \
    IVEC4_T index;
//   inverse_info: one curve of an inversion batch (arclength_inverse::scaled), all rescaled
#define ARCBENCH_INVERSE_INFO(REAL_T, INT_T) \
    REAL_T tolerance;                        \
    REAL_T piece_tolerance;                  \
    REAL_T total_length;                     \
    REAL_T interpolation_bound;              \
    INT_T scale;                             \
    INT_T first_node;                        \
    INT_T table_size;                        \
    INT_T max_iterations;                    \
    INT_T out_of_range_is_error;             \
    INT_T segments;                          \
    INT_T first_segment;                     \
    INT_T unused;

#endif
