// inverse.comp: the parameter at many distances, the GPU twin of batch_inverse::invert
// (cpu/batch.hpp, cpu/inversion.hpp).  The per-curve set-up (rescaling, the length, the node
// table, the tolerances) is the CPU's arclength_inverse, uploaded as it is; each query is then
// answered here by the same steps: rescale s, clamp, binary search of the node table, and
// bisection, Newton (bracketed, falling back to bisection) or the table's interpolation, each
// piece integrated by segment_arclength with the (7, 15) pair.  One invocation per query.
// Bindings (batch_contract.h):
//   CURVES   the rescaled segments (curve_record), each curve's consecutive
//   RULE     the (7, 15) pair
//   INFO     per curve: inverse_info (batch_contract.h's field list), all rescaled
//   NODES    the node tables, back to back: s at u = j / M of each segment,
//                        cumulative over the curve's segments (n M + 1 nodes), then
//                        the bound on the nodes' errors at each segment end (n + 1 more)
//   INDICES  uint curve index per query;  PARAMS: s per query
//   PIECES   per segment: the rescaled segment of the piece integrals and
//                        (minimum 0, minimum 1, count, e) and its factored speed
//                        (arclength_inverse::piece_setup)
//   OUT      scalar_result (U, residual, evaluations, status)
//
// GLSL function      CPU twin (inversion.hpp, arclength_inverse)
//   node_u           node_u
//   integrate        integrate
//   interpolate      interpolate
//   solve_table      solve_table
//   solve_bisection  solve_bisection
//   solve_newton     solve_newton
//   main             batch_inverse::invert and invert_scaled (batch.hpp, inversion.hpp)
#version 450
#extension GL_GOOGLE_include_directive : require
#include "cubic.glsl"
#include "quadrature.glsl"

layout(local_size_x = ARCBENCH_WORKGROUP_SIZE) in;
layout(constant_id = ARCBENCH_SPEC_VARIANT) const int INVERSION = ARCBENCH_INVERSION_NEWTON;
const int BISECTION = ARCBENCH_INVERSION_BISECTION, NEWTON = ARCBENCH_INVERSION_NEWTON, TABLE = ARCBENCH_INVERSION_TABLE;

struct inverse_info { ARCBENCH_INVERSE_INFO(REAL, int) };
layout(std430, binding = ARCBENCH_BINDING_CURVES) readonly buffer Curves { curve_record curves[]; };
layout(std430, binding = ARCBENCH_BINDING_INFO) readonly buffer Info { inverse_info infos[]; };
layout(std430, binding = ARCBENCH_BINDING_NODES) readonly buffer Nodes { REAL nodes[]; };
layout(std430, binding = ARCBENCH_BINDING_INDICES) readonly buffer Indices { uint indices[]; };
layout(std430, binding = ARCBENCH_BINDING_PARAMS) readonly buffer Distances { REAL distances[]; };
struct piece_info { ARCBENCH_PIECE_INFO(curve_record, VEC4, speed_zeros) };
layout(std430, binding = ARCBENCH_BINDING_PIECES) readonly buffer Pieces { piece_info pieces[]; };
layout(std430, binding = ARCBENCH_BINDING_OUT) writeonly buffer Out { scalar_result results[]; };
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

// The node interval holding a distance, its ends in local parameter and global distance
// (arclength_inverse::local_bracket).
struct local_bracket { REAL lo, hi, s_lo, s_hi; };

// What a solver gives back (arclength_inverse's inversion_result, in part): complete is false
// when a piece hit the device's loop limit; piece_error sums the pieces' error estimates.
struct solution { REAL U; REAL residual; uint evaluations; bool met; bool complete; REAL piece_error; };

// arclength_inverse::interpolate: linear interpolation of u between the bracket's ends.
REAL interpolate(local_bracket b, REAL s) {
    precise REAL ds = b.s_hi - b.s_lo;
    if (!(ds > REAL(0))) return b.lo;
    precise REAL u = b.lo + (b.hi - b.lo) * ((s - b.s_lo) / ds);
    return clamp(u, b.lo, b.hi);
}

// arclength_inverse::solve_table
solution solve_table(local_bracket b, REAL s, REAL T, REAL bound) {
    return solution(interpolate(b, s), bound, 0u, bound <= T / REAL(2), true, REAL(0));
}

// arclength_inverse::solve_bisection
solution solve_bisection(int g, local_bracket b, REAL s, REAL T, REAL piece_tol, int max_iterations) {
    solution r = solution(REAL(0), REAL(0), 0u, true, true, REAL(0));
    const REAL target_width = T / REAL(2);
    precise REAL piece_error = REAL(0);
    int iterations = 0;
    while (b.s_hi - b.s_lo > target_width && iterations < max_iterations) {
        precise REAL mid = (b.lo + b.hi) / REAL(2);
        if (!(mid > b.lo && mid < b.hi)) break;  // the bracket is two adjacent values
        ++iterations;
        quadrature_result piece = integrate(g, b.lo, mid, piece_tol);
        r.evaluations += piece.evaluations;
        r.complete = r.complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
        piece_error += piece.error;
        precise REAL s_mid = b.s_lo + piece.value;
        if (s_mid < s) { b.lo = mid; b.s_lo = s_mid; }
        else { b.hi = mid; b.s_hi = s_mid; }
    }
    r.U = interpolate(b, s);
    quadrature_result piece = integrate(g, b.lo, r.U, piece_tol);
    r.evaluations += piece.evaluations;
    r.complete = r.complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
    piece_error += piece.error;
    precise REAL res = abs(b.s_lo + piece.value - s);
    r.residual = res;
    r.met = r.residual <= target_width;
    r.piece_error = piece_error;
    return r;
}

// arclength_inverse::solve_newton: bracketed Newton, falling back to bisection.
solution solve_newton(int g, cubic c, local_bracket b, REAL s, REAL T, REAL piece_tol, int max_iterations) {
    solution r = solution(REAL(0), REAL(0), 0u, true, true, REAL(0));
    const REAL target = T / REAL(2);
    int iterations = 0;
    REAL u = interpolate(b, s);
    quadrature_result first = integrate(g, b.lo, u, piece_tol);
    r.evaluations += first.evaluations;
    r.complete = r.complete && first.status != STATUS_DEVICE_LOOP_LIMIT;
    precise REAL piece_error = first.error;
    precise REAL su = b.s_lo + first.value;
    for (;;) {
        precise REAL f = su - s;
        if (abs(f) <= target) break;
        if (f < REAL(0)) { b.lo = u; b.s_lo = su; }
        else { b.hi = u; b.s_hi = su; }
        if (iterations >= max_iterations) break;
        const REAL sp = speed(c, u);
        ++r.evaluations;
        precise REAL next = sp > REAL(0) ? u - f / sp : b.lo;  // b.lo forces bisection below
        if (!(next > b.lo && next < b.hi)) next = (b.lo + b.hi) / REAL(2);
        if (!(next > b.lo && next < b.hi)) break;  // two adjacent values: nothing left to refine
        ++iterations;
        quadrature_result piece = next > u ? integrate(g, u, next, piece_tol) : integrate(g, next, u, piece_tol);
        r.evaluations += piece.evaluations;
        r.complete = r.complete && piece.status != STATUS_DEVICE_LOOP_LIMIT;
        piece_error += piece.error;
        precise REAL nsu = next > u ? su + piece.value : su - piece.value;
        su = nsu;
        u = next;
    }
    r.U = u;
    precise REAL res = abs(su - s);
    r.residual = res;
    r.met = r.residual <= target;
    r.piece_error = piece_error;
    return r;
}

// arclength_inverse::invert_scaled, for one query: rescale s, clamp, find the node interval, and
// solve in it by the method of the pipeline.
void main() {
    // A grid-stride loop, so that a dispatch may have fewer invocations than items (gpu_batch
    // dispatches one per item; see its workgroups()).
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint q = gl_GlobalInvocationID.x + pc.first; q < pc.first + pc.count; q += stride) {
        const uint ci = indices[q];
        const inverse_info info = infos[ci];
        const int segments = info.segments, first_segment = info.first_segment;
        const REAL T = info.tolerance, piece_tol = info.piece_tolerance, L = info.total_length, bound = info.interpolation_bound;
        const int scale = info.scale, first_node = info.first_node, M = info.table_size, max_iterations = info.max_iterations;
        REAL s = ldexp(distances[q], -scale);
        if (isnan(s)) { results[q] = scalar_result(QUIET_NAN, REAL(0), REAL(0), REAL(ARCBENCH_RECORD_INVALID_INPUT)); continue; }
        bool clamped = false;
        if (s < REAL(0) || s > L) {
            if (info.out_of_range_is_error != 0) { results[q] = scalar_result(QUIET_NAN, REAL(0), REAL(0), REAL(ARCBENCH_RECORD_INVALID_INPUT)); continue; }
            clamped = true;
            s = s < REAL(0) ? REAL(0) : L;
        }
        solution r = solution(REAL(0), REAL(0), 0u, true, true, REAL(0));
        if (s >= L && s > REAL(0)) {
            r.U = REAL(segments);
            r.met = nodes[first_node + segments * M + 1 + segments] <= T;  // the length's own error bound
        } else if (s > REAL(0)) {
            // arclength_inverse::find_node: upper_bound on nodes[first_node .. first_node + n M],
            // minus one.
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
            local_bracket b = local_bracket(node_u(j, M), node_u(j + 1, M), nodes[first_node + k], nodes[first_node + k + 1]);
            if (INVERSION == TABLE) r = solve_table(b, s, T, bound);
            else if (INVERSION == BISECTION) r = solve_bisection(g, b, s, T, piece_tol, max_iterations);
            else r = solve_newton(g, to_cubic(curves[g]), b, s, T, piece_tol, max_iterations);
            // The claim rests on the estimates too: |F| plus the nodes' bound up to this
            // segment's end plus the pieces'.  (Additions alone, so nothing to contract: not
            // precise, which makes this glslangValidator crash when it reads the solution.)
            const REAL used = r.residual + nodes[first_node + segments * M + 1 + segment + 1] + r.piece_error;
            r.met = r.met && used <= T;
            r.U = REAL(segment) + r.U;
            if (r.U > REAL(segments)) r.U = REAL(segments);
        }
        if (!r.complete) r.residual = POSITIVE_INFINITY;
        results[q] = scalar_result(r.U, ldexp(r.residual, scale), REAL(r.evaluations),
                          (r.met && r.complete && !clamped) ? REAL(ARCBENCH_RECORD_MET) : REAL(ARCBENCH_RECORD_NOT_MET));
    }
}
