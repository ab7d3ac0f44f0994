// gauss_legendre.comp: the panels of bounded Gauss-Legendre plans, one invocation per panel, the
// GPU twin of gauss_legendre.hpp's gauss_legendre_panel_sum.  The CPU plans each curve (the
// panels and their orders come from the proven bound, with no evaluation of the speed) and
// finishes it from the panels' sums in order (finish_gauss_legendre); here every panel is the
// same short loop, so the lanes of a workgroup do not diverge beyond their orders.
// Bindings (batch_contract.h):
//   CURVES  the rescaled curve of each curve (curve_record; p0 is not read)
//   RULE    the ladder of Gauss-Legendre rules: at offset o, n nodes then n weights
//   PIECES  per panel: (a, b, 0, 0), (curve, rule offset o, n, 0)
//   OUT     per panel: (h sum w f, 0, 0, 0) (also the rounding bound's resabs: gauss_legendre_sum)
//
// GLSL function  CPU twin
//   main         gauss_legendre.hpp gauss_legendre_panel_sum (speed_function's speed)
#version 450
#extension GL_GOOGLE_include_directive : require
#include "cubic.glsl"

layout(local_size_x = ARCBENCH_WORKGROUP_SIZE) in;

struct gauss_legendre_panel { ARCBENCH_GAUSS_LEGENDRE_PANEL(VEC4, ivec4) };
layout(std430, binding = ARCBENCH_BINDING_CURVES) readonly buffer Curves { curve_record curves[]; };
layout(std430, binding = ARCBENCH_BINDING_RULE) readonly buffer Rule { REAL rule[]; };
layout(std430, binding = ARCBENCH_BINDING_PIECES) readonly buffer Panels { gauss_legendre_panel panels[]; };
layout(std430, binding = ARCBENCH_BINDING_OUT) writeonly buffer Out { VEC4 results[]; };
layout(push_constant) uniform Push { ARCBENCH_PUSH_CONSTANTS(uint, int, REAL) } pc;

void main() {
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint i = gl_GlobalInvocationID.x + pc.first; i < pc.first + pc.count; i += stride) {
        const gauss_legendre_panel p = panels[i];
        const cubic c = to_cubic(curves[p.index.x]);
        const int o = p.index.y, n = p.index.z;
        precise REAL centre = (p.range.x + p.range.y) / REAL(2), half_width = (p.range.y - p.range.x) / REAL(2);
        compensated s = compensated(REAL(0), REAL(0));
        for (int k = 0; k < n; ++k) {
            precise REAL x = centre + half_width * rule[o + k];
            const REAL f = speed(c, x);
            const REAL w = rule[o + n + k];
            precise REAL wf = w * f;
            add(s, wf);
        }
        precise REAL value = value_of(s) * half_width;
        results[i] = VEC4(value, REAL(0), REAL(0), REAL(0));
    }
}
