// arclength.comp: the length of every curve of a batch, the GPU twin of batch_arclength
// (cpu/batch.hpp).  One invocation per curve; the method is specialization constant
// ARCBENCH_SPEC_VARIANT.  Bindings (batch_contract.h):
//   CURVES  curve_record (std430, shared with batch.hpp)
//   RULE    the Gauss-Kronrod pair (quadrature.glsl)
//   ZEROS   per curve, the factored speed of its rescaled form (adaptive Gauss)
//   OUT     scalar_result (value, error estimate, evaluations, status)
//
// GLSL function  CPU twin
//   main         batch.hpp batch_arclength (detail::for_each_length)
#version 450
#extension GL_GOOGLE_include_directive : require
#include "cubic.glsl"
#include "quadrature.glsl"

layout(local_size_x = ARCBENCH_WORKGROUP_SIZE) in;
layout(constant_id = ARCBENCH_SPEC_VARIANT) const int METHOD = METHOD_GAUSS;

layout(std430, binding = ARCBENCH_BINDING_CURVES) readonly buffer Curves { curve_record curves[]; };
layout(std430, binding = ARCBENCH_BINDING_ZEROS) readonly buffer Zeros { speed_zeros zeros[]; };
layout(std430, binding = ARCBENCH_BINDING_OUT) writeonly buffer Out { scalar_result results[]; };
layout(push_constant) uniform Push { ARCBENCH_PUSH_CONSTANTS(uint, int, REAL) } pc;

void main() {
    // A grid-stride loop, so that a dispatch may have fewer invocations than items (gpu_batch
    // dispatches one per item; see its workgroups()).
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint i = gl_GlobalInvocationID.x + pc.first; i < pc.first + pc.count; i += stride) {
        arclength_options o = arclength_options(METHOD, pc.n, pc.rel, pc.abs_tol, pc.max_depth, pc.split_ratio);
        bool finite;
        quadrature_result r = segment_arclength(to_cubic(curves[i]), zeros[i], REAL(0), REAL(1), o, finite);
        if (!finite) {
            // A NaN or infinite coefficient: no length, flagged, never a silent NaN.
            results[i] = scalar_result(QUIET_NAN, REAL(0), REAL(0), REAL(ARCBENCH_RECORD_INVALID_INPUT));
            continue;
        }
        results[i] = scalar_result(r.value, r.error, REAL(r.evaluations), batch_status(r));
    }
}
