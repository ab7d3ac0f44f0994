// inverse.comp: the parameter at many distances, the GPU twin of batch_inverse::invert
// (cpu/batch.hpp, cpu/inversion.hpp).  The per-curve set-up (rescaling, the length, the node
// table, the tolerances) is the CPU's arclength_inverse, uploaded as it is; each query is then
// answered here by the same steps: rescale s, clamp, binary search of the node table, and
// bisection, Newton (bracketed, falling back to bisection) or the table's interpolation, each
// piece integrated by segment_arclength with the (7, 15) pair.  One invocation per query.
// Bindings (batch_contract.h):
//   CURVES   the rescaled segments (curve_record), each curve's consecutive
//   RULE     the (7, 15) pair
//   INFO     per curve: (T, piece tolerance, L, table bound), (scale, first node, M,
//                        max iterations), (out-of-range is an error?, segments n, first
//                        segment, 0), all rescaled
//   NODES    the node tables, back to back: s at u = j / M of each segment,
//                        cumulative over the curve's segments (n M + 1 nodes)
//   INDICES  uint curve index per query;  PARAMS: s per query
//   PIECES   per segment: the rescaled segment of the piece integrals and
//                        (minimum 0, minimum 1, count, e) and its factored speed
//                        (arclength_inverse::piece_setup)
//   OUT      scalar_result (U, residual, evaluations, status)
#version 450
#extension GL_GOOGLE_include_directive : require
#include "cubic.glsl"
#include "quadrature.glsl"

layout(local_size_x = ARCBENCH_WORKGROUP_SIZE) in;
layout(constant_id = ARCBENCH_SPEC_VARIANT) const int INVERSION = ARCBENCH_INVERSION_NEWTON;
const int BISECTION = ARCBENCH_INVERSION_BISECTION, NEWTON = ARCBENCH_INVERSION_NEWTON, TABLE = ARCBENCH_INVERSION_TABLE;

struct inverse_info { VEC4 t; ivec4 i; ivec4 j; };
layout(std430, binding = ARCBENCH_BINDING_CURVES) readonly buffer Curves { curve_record curves[]; };
layout(std430, binding = ARCBENCH_BINDING_INFO) readonly buffer Info { inverse_info infos[]; };
layout(std430, binding = ARCBENCH_BINDING_NODES) readonly buffer Nodes { REAL nodes[]; };
layout(std430, binding = ARCBENCH_BINDING_INDICES) readonly buffer Indices { uint indices[]; };
layout(std430, binding = ARCBENCH_BINDING_PARAMS) readonly buffer Distances { REAL distances[]; };
struct piece_info { curve_record s; VEC4 m; speed_zeros z; };
layout(std430, binding = ARCBENCH_BINDING_PIECES) readonly buffer Pieces { piece_info pieces[]; };
layout(std430, binding = ARCBENCH_BINDING_OUT) writeonly buffer Out { VEC4 results[]; };
layout(push_constant) uniform Push { ARCBENCH_PUSH_CONSTANTS(uint, int, REAL) } pc;

REAL node_u(int j, int M) { return j == M ? REAL(1) : REAL(j) / REAL(M); }

// arclength_inverse::integrate: adaptive Gauss on the segment's precomputed rescaled form,
// split at its precomputed speed minima that lie inside (a, b) and are close enough.
quadrature_result integrate(int segment, REAL a, REAL b, REAL tol) {
    quadrature_result r = quadrature_result(REAL(0), REAL(0), 0u, STATUS_CONVERGED);
    const cubic s = to_cubic(pieces[segment].s);
    const VEC4 m = pieces[segment].m;
    const int count = int(m.z), e = int(m.w);
    if (is_point(s) || !(b > a)) return r;
    REAL breaks[2] = REAL[2](REAL(0), REAL(0));
    int nb = 0;
    for (int i = 0; i < count; ++i) {
        const REAL x = i == 0 ? m.x : m.y;
        precise REAL bound = pc.split_ratio * (b - a) * norm3(acceleration(s, x));
        if (x > a && x < b && speed(s, x) < bound) breaks[nb++] = x;
    }
    r = adaptive_gauss_kronrod(s, pieces[segment].z, a, b, REAL(0), e == 0 ? tol : ldexp(tol, -e), breaks, nb, pc.max_depth);
    if (e != 0) {
        r.value = ldexp(r.value, e);
        r.error = ldexp(r.error, e);
    }
    return r;
}

REAL interpolate(REAL lo, REAL hi, REAL s_lo, REAL s_hi, REAL s) {
    precise REAL ds = s_hi - s_lo;
    if (!(ds > REAL(0))) return lo;
    precise REAL u = lo + (hi - lo) * ((s - s_lo) / ds);
    return clamp(u, lo, hi);
}

void main() {
    // A grid-stride loop, so that a dispatch may have fewer invocations than items (gpu_batch
    // dispatches one per item; see its workgroups()).
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint q = gl_GlobalInvocationID.x + pc.first; q < pc.first + pc.count; q += stride) {
        const uint ci = indices[q];
        const inverse_info info = infos[ci];
        const int segments = info.j.y, first_segment = info.j.z;
        const REAL T = info.t.x, piece_tol = info.t.y, L = info.t.z, bound = info.t.w;
        const int scale = info.i.x, first_node = info.i.y, M = info.i.z, max_iterations = info.i.w;
        REAL s = ldexp(distances[q], -scale);
        if (isnan(s)) { results[q] = VEC4(QUIET_NAN, REAL(0), REAL(0), REAL(ARCBENCH_RECORD_INVALID_INPUT)); continue; }
        bool clamped = false;
        if (s < REAL(0) || s > L) {
            if (info.j.x != 0) { results[q] = VEC4(QUIET_NAN, REAL(0), REAL(0), REAL(ARCBENCH_RECORD_INVALID_INPUT)); continue; }
            clamped = true;
            s = s < REAL(0) ? REAL(0) : L;
        }
        REAL U = REAL(0), residual = REAL(0);
        uint evaluations = 0u;
        bool met = true, complete = true;  // complete: no piece hit the device's loop limit
        if (s <= REAL(0)) {
            U = REAL(0);
        } else if (s >= L) {
            U = REAL(segments);
        } else {
            // upper_bound on nodes[first_node .. first_node + n M], minus one
            int lo_i = 0, count = segments * M + 1;
            while (count > 0) {
                int step = count / 2;
                if (!(s < nodes[first_node + lo_i + step])) { lo_i += step + 1; count -= step + 1; }
                else count = step;
            }
            const int k = lo_i - 1;
            const int segment = min(k / M, segments - 1);
            const int j = k - segment * M;
            const int g = first_segment + segment;  // the segment's global index
        const cubic c = to_cubic(curves[g]);
            REAL b_lo = node_u(j, M), b_hi = node_u(j + 1, M);
            REAL s_lo = nodes[first_node + k], s_hi = nodes[first_node + k + 1];
            int iterations = 0;
            if (INVERSION == TABLE) {
                U = interpolate(b_lo, b_hi, s_lo, s_hi, s);
                residual = bound;
                met = bound <= T / REAL(2);
            } else if (INVERSION == BISECTION) {
                const REAL target_width = T / REAL(2);
                while (s_hi - s_lo > target_width && iterations < max_iterations) {
                    precise REAL mid = (b_lo + b_hi) / REAL(2);
                    if (!(mid > b_lo && mid < b_hi)) break;
                    ++iterations;
                    quadrature_result piece = integrate(g, b_lo, mid, piece_tol);
                    evaluations += piece.evaluations;
                    complete = complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
                    precise REAL s_mid = s_lo + piece.value;
                    if (s_mid < s) { b_lo = mid; s_lo = s_mid; }
                    else { b_hi = mid; s_hi = s_mid; }
                }
                U = interpolate(b_lo, b_hi, s_lo, s_hi, s);
                quadrature_result piece = integrate(g, b_lo, U, piece_tol);
                evaluations += piece.evaluations;
                complete = complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
                precise REAL res = abs(s_lo + piece.value - s);
                residual = res;
                met = residual <= target_width;
            } else {
                const REAL target = T / REAL(2);
                REAL u = interpolate(b_lo, b_hi, s_lo, s_hi, s);
                quadrature_result first = integrate(g, b_lo, u, piece_tol);
                evaluations += first.evaluations;
                complete = complete && first.status != STATUS_DEVICE_LOOP_LIMIT;
                precise REAL su = s_lo + first.value;
                for (;;) {
                    precise REAL f = su - s;
                    if (abs(f) <= target) break;
                    if (f < REAL(0)) { b_lo = u; s_lo = su; }
                    else { b_hi = u; s_hi = su; }
                    if (iterations >= max_iterations) break;
                    const REAL sp = speed(c, u);
                    ++evaluations;
                    precise REAL next = sp > REAL(0) ? u - f / sp : b_lo;
                    if (!(next > b_lo && next < b_hi)) next = (b_lo + b_hi) / REAL(2);
                    if (!(next > b_lo && next < b_hi)) break;
                    ++iterations;
                    quadrature_result piece = next > u ? integrate(g, u, next, piece_tol) : integrate(g, next, u, piece_tol);
                    evaluations += piece.evaluations;
                    complete = complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
                    precise REAL nsu = next > u ? su + piece.value : su - piece.value;
                    su = nsu;
                    u = next;
                }
                U = u;
                precise REAL res = abs(su - s);
                residual = res;
                met = residual <= target;
            }
            U = REAL(segment) + U;
            if (U > REAL(segments)) U = REAL(segments);
        }
        if (!complete) residual = POSITIVE_INFINITY;
        results[q] = VEC4(U, ldexp(residual, scale), REAL(evaluations), (met && complete && !clamped) ? REAL(ARCBENCH_RECORD_MET) : REAL(ARCBENCH_RECORD_NOT_MET));
    }
}
