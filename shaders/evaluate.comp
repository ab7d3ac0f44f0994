// evaluate.comp: batch evaluation of cubic segments, the GPU twin of batch_evaluate (cpu/batch.hpp).
//
// Layout (std430, shared with curve_record / point_record of batch.hpp; bindings of
// batch_contract.h):
//   CURVES   { VEC4 p[4]; }   p[k] = (x, y, z, 0) of the coefficient of u^k
//   INDICES  uint
//   PARAMS   REAL u
//   OUT      VEC4 (x, y, z, 0)
// Variants: REAL/VEC4 are float/vec4 or double/dvec4 (-DARCBENCH_DOUBLE); the derivative order
// is specialization constant ARCBENCH_SPEC_VARIANT; ORDER -1 is the device's streaming-write roofline (gpu_batch::
// stream_write): each item's slot gets (i, i, i, 0), nothing is read or computed.  Every operation is `precise`, so no multiply-add is fused, as on
// the CPU (-ffp-contract=off): results are the same bits.
//
// GLSL function  CPU twin
//   main         batch.hpp batch_evaluate (ORDER -1: none, the benchmarks' roofline)
#version 450
#extension GL_GOOGLE_include_directive : require
#include "cubic.glsl"

layout(local_size_x = ARCBENCH_WORKGROUP_SIZE) in;
layout(constant_id = ARCBENCH_SPEC_VARIANT) const int ORDER = 0;

layout(std430, binding = ARCBENCH_BINDING_CURVES) readonly buffer Curves { curve_record curves[]; };
layout(std430, binding = ARCBENCH_BINDING_INDICES) readonly buffer Indices { uint indices[]; };
layout(std430, binding = ARCBENCH_BINDING_PARAMS) readonly buffer Params { REAL params[]; };
layout(std430, binding = ARCBENCH_BINDING_OUT) writeonly buffer Out { VEC4 results[]; };
layout(push_constant) uniform Push { ARCBENCH_PUSH_CONSTANTS(uint, int, REAL) } pc;

void main() {
    // A grid-stride loop, so that a dispatch may have fewer invocations than items (gpu_batch
    // dispatches one per item; see its workgroups()).
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint i = gl_GlobalInvocationID.x + pc.first; i < pc.first + pc.count; i += stride) {
        if (ORDER < 0) {
            results[i] = VEC4(REAL(i), REAL(i), REAL(i), REAL(0));
            continue;
        }
        // The coefficients one by one (a copy of the whole record into a private array is slow
        // on lavapipe).
        const uint j = indices[i];
        const VEC4 p0 = curves[j].p[0], p1 = curves[j].p[1], p2 = curves[j].p[2], p3 = curves[j].p[3];
        precise REAL x = params[i];
        precise VEC4 v;
        if (ORDER == 0) v = p0 + x * (p1 + x * (p2 + x * p3));
        else if (ORDER == 1) v = p1 + x * (REAL(2) * p2 + x * (REAL(3) * p3));
        else if (ORDER == 2) v = REAL(2) * p2 + x * (REAL(6) * p3);
        else v = REAL(6) * p3;
        // w: the pad lanes (0), like batch_evaluate, which stores all four lanes too.
        results[i] = v;
    }
}
