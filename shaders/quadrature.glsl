// quadrature.glsl: the arclength of a cubic segment by every method of arclength.hpp, the GLSL
// twin of simpson.hpp, chord_sum.hpp, speed_minima.hpp, adaptive_gauss_kronrod.hpp and
// segment_arclength, in the same order of operations (so that on a device that rounds like the
// CPU, lavapipe, the results are the same bits; gpu_test checks it).  Needs cubic.glsl, and the
// Gauss-Kronrod pair in binding ARCBENCH_BINDING_RULE (gpu_batch.cpp uploads the CPU's tables):
//   rule[0, N)    offsets (centre, then -node[j], then +node[j]), zero-padded to N
//   rule[N, 2N)   Kronrod weights;  rule[2N, 3N) Gauss weights (zero at Kronrod-only nodes)
// with RULE_POINTS Kronrod points and N = RULE_PADDED (a multiple of 4), specialization constants.
// Adaptive Gauss also needs the segment's factored speed (struct speed_zeros below).
//
// GLSL function            CPU twin
//   device_loop_limit      (none: a device's loop limiter; batch_contract.h)
//   quartic, integrand     cubic.hpp cubic::quartic; simpson.hpp's integrand (speed or sqrt(quartic))
//   simpson                simpson.hpp simpson
//   chord_sum              chord_sum.hpp chord_sum
//   quadratic_roots_in     speed_minima.hpp quadratic_roots_in
//   g_of, safeguarded_root speed_minima.hpp detail::speed_minima_where's g, safeguarded_root
//   speed_minima           speed_minima.hpp speed_minima
//   power_of, rho_cap      speed_error_bound.hpp power_of, rho_cap
//   ellipse_bound          speed_error_bound.hpp ellipse_bound
//   near_slope, variation_of_geometry, first_nonzero_chebyshev_error, symmetric_rule_variation_bound
//                          speed_error_bound.hpp, the same names
//   speed_error_bound      speed_error_bound.hpp speed_error_bound
//   speed_rounding_bound   speed_error_bound.hpp speed_rounding_bound
//   two_sum                adaptive_gauss_kronrod.hpp two_sum
//   gauss_kronrod_rule     adaptive_gauss_kronrod.hpp gauss_kronrod_rule
//   adaptive_gauss_kronrod adaptive_gauss_kronrod.hpp adaptive_gauss_kronrod
//   segment_arclength      arclength.hpp segment_arclength
//   batch_status           batch.hpp batch_status_code
layout(constant_id = ARCBENCH_SPEC_RULE_POINTS) const int RULE_POINTS = 61;
layout(constant_id = ARCBENCH_SPEC_RULE_PADDED) const int RULE_PADDED = 64;
layout(std430, binding = ARCBENCH_BINDING_RULE) readonly buffer Rule { REAL rule[]; };

// The codes and limits of batch_contract.h, under the names of this file's CPU twins.
const int METHOD_SIMPSON = ARCBENCH_METHOD_SIMPSON, METHOD_SIMPSON_QUARTIC = ARCBENCH_METHOD_SIMPSON_QUARTIC,
          METHOD_GAUSS = ARCBENCH_METHOD_GAUSS, METHOD_CHORD = ARCBENCH_METHOD_CHORD,
          METHOD_CHORD_RICHARDSON = ARCBENCH_METHOD_CHORD_RICHARDSON;
const int STATUS_CONVERGED = ARCBENCH_QUADRATURE_CONVERGED, STATUS_ROUNDOFF = ARCBENCH_QUADRATURE_ROUNDOFF_LIMITED,
          STATUS_MAX_DEPTH = ARCBENCH_QUADRATURE_MAX_DEPTH, STATUS_NOT_ADAPTIVE = ARCBENCH_QUADRATURE_NOT_ADAPTIVE;
// Not a CPU status: the device stopped the invocation's loops before the work was done (below).
const int STATUS_DEVICE_LOOP_LIMIT = ARCBENCH_QUADRATURE_DEVICE_LOOP_LIMIT;
const int STACK_SIZE = ARCBENCH_GAUSS_KRONROD_STACK_SIZE, MAX_SUBDIVISIONS = ARCBENCH_GAUSS_KRONROD_MAX_SUBDIVISIONS;

struct quadrature_result { REAL value; REAL error; uint evaluations; int status; };

// A result whose loops the device stopped early (see adaptive_gauss_kronrod): no value, flagged.
quadrature_result device_loop_limit(quadrature_result r) {
    r.value = QUIET_NAN;
    r.error = POSITIVE_INFINITY;
    r.status = STATUS_DEVICE_LOOP_LIMIT;
    return r;
}

struct arclength_options { int method; int n; REAL rel; REAL abs_tol; int max_depth; REAL split_ratio; };

// The integrand: |Q'| from the derivative, or the seed's sqrt(quartic) clamped at 0.
struct speed_quartic { REAL A, B, C, D, E; };
speed_quartic quartic(cubic c) {
    precise speed_quartic q;
    q.A = REAL(9) * dot3(c.p3, c.p3);
    q.B = REAL(12) * dot3(c.p3, c.p2);
    q.C = REAL(6) * dot3(c.p3, c.p1) + REAL(4) * dot3(c.p2, c.p2);
    q.D = REAL(4) * dot3(c.p2, c.p1);
    q.E = dot3(c.p1, c.p1);
    return q;
}
REAL integrand(cubic c, speed_quartic q, bool use_quartic, REAL u) {
    if (!use_quartic) return speed(c, u);
    precise REAL v = (((q.A * u + q.B) * u + q.C) * u + q.D) * u + q.E;
    return v > REAL(0) ? sqrt(v) : REAL(0);
}

quadrature_result simpson(cubic c, bool use_quartic, REAL a, REAL b, int n) {
    speed_quartic q = quartic(c);
    precise REAL h = (b - a) / REAL(n);
    precise REAL ends = integrand(c, q, use_quartic, a) + integrand(c, q, use_quartic, b);
    compensated odd = compensated(0, 0), even2 = compensated(0, 0), even4 = compensated(0, 0);
    int done = 0;  // the iterations run: fewer than asked only under a device loop limit
    for (int i = 1; i < n; ++i) {
        ++done;
        precise REAL x = a + h * REAL(i);
        REAL fi = integrand(c, q, use_quartic, x);
        if (i % 2 == 1) add(odd, fi);
        else if (i % 4 == 2) add(even2, fi);
        else add(even4, fi);
    }
    precise REAL s_odd = value_of(odd), s_even = value_of(even2) + value_of(even4);
    quadrature_result r;
    precise REAL v = h / REAL(3) * (ends + REAL(4) * s_odd + REAL(2) * s_even);
    r.value = v;
    if (n % 4 == 0) {
        precise REAL half_rule = (REAL(2) * h) / REAL(3) * (ends + REAL(4) * value_of(even2) + REAL(2) * value_of(even4));
        precise REAL e = abs(v - half_rule) / REAL(15);
        r.error = e;
    } else {
        precise REAL trapezoid = h * (ends / REAL(2) + s_odd + s_even);
        precise REAL e = abs(v - trapezoid);
        r.error = e;
    }
    r.evaluations = uint(n) + 1u;
    r.status = STATUS_NOT_ADAPTIVE;
    if (done != n - 1) r = device_loop_limit(r);
    return r;
}

quadrature_result chord_sum(cubic c, REAL a, REAL b, int n, bool richardson) {
    precise REAL h = (b - a) / REAL(n);
    compensated fine = compensated(0, 0), coarse = compensated(0, 0), quarter = compensated(0, 0);
    VEC3 prev = position(c, a);
    VEC3 prev2 = prev, prev4 = prev;
    int done = 0;  // as in simpson
    for (int j = 1; j <= n; ++j) {
        ++done;
        precise REAL x = a + h * REAL(j);
        VEC3 q = position(c, j == n ? b : x);
        precise VEC3 d = q - prev;
        add(fine, norm3(d));
        prev = q;
        if (j % 2 == 0) {
            precise VEC3 d2 = q - prev2;
            add(coarse, norm3(d2));
            prev2 = q;
        }
        if (j % 4 == 0) {
            precise VEC3 d4 = q - prev4;
            add(quarter, norm3(d4));
            prev4 = q;
        }
    }
    quadrature_result r;
    r.evaluations = uint(n) + 1u;
    r.status = STATUS_NOT_ADAPTIVE;
    if (done != n) return device_loop_limit(r);
    precise REAL cn = value_of(fine);
    if (!richardson) {
        r.value = cn;
        precise REAL e = n % 2 == 0 ? abs(cn - value_of(coarse)) / REAL(3) : REAL(0);
        r.error = e;
        return r;
    }
    precise REAL rn = (REAL(4) * cn - value_of(coarse)) / REAL(3);
    r.value = rn;
    if (n % 4 == 0) {
        precise REAL rhalf = (REAL(4) * value_of(coarse) - value_of(quarter)) / REAL(3);
        precise REAL e = abs(rn - rhalf) / REAL(15);
        r.error = e;
    } else {
        precise REAL e = abs(rn - cn);
        r.error = e;
    }
    return r;
}

// speed_minima.hpp: quadratic_roots_in, safeguarded_root, speed_minima.
int quadratic_roots_in(REAL a, REAL b, REAL c, REAL lo, REAL hi, out REAL r0, out REAL r1) {
    int n = 0;
    r0 = REAL(0);
    r1 = REAL(0);
    REAL found[2] = REAL[2](REAL(0), REAL(0));
    if (a == REAL(0)) {
        if (b != REAL(0)) {
            precise REAL r = -c / b;
            if (r > lo && r < hi) found[n++] = r;
        }
        r0 = found[0];
        return n;
    }
    precise REAL disc = b * b - REAL(4) * a * c;
    if (disc < REAL(0)) return 0;
    precise REAL q = -(b + (b < REAL(0) ? -sqrt(disc) : sqrt(disc))) / REAL(2);
    if (q != REAL(0)) {
        precise REAL x0 = q / a, x1 = c / q;
        if (x0 > lo && x0 < hi) found[n++] = x0;
        if (x1 > lo && x1 < hi) found[n++] = x1;
    } else if (REAL(0) > lo && REAL(0) < hi) {
        found[n++] = REAL(0);
    }
    if (n == 2 && found[1] < found[0]) { REAL t = found[0]; found[0] = found[1]; found[1] = t; }
    if (n == 2 && found[0] == found[1]) n = 1;
    r0 = found[0];
    r1 = found[1];
    return n;
}

REAL g_of(cubic c, REAL u) { return dot3(velocity(c, u), acceleration(c, u)); }

REAL safeguarded_root(cubic c, REAL lo, REAL hi) {
    const REAL eps = EPSILON;
    const REAL small_step = sqrt(eps);
    precise REAL x = (lo + hi) / REAL(2);
    precise REAL step_before = hi - lo, step = step_before;
    bool last = false;
    for (int it = 0; it < ARCBENCH_ROOT_MAX_ITERATIONS; ++it) {
        VEC3 v = velocity(c, x), acc = acceleration(c, x);
        precise REAL fx = dot3(v, acc);
        precise REAL dfx = dot3(acc, acc) + dot3(v, third(c));
        if (fx == REAL(0)) return x;
        if (fx < REAL(0)) lo = x; else hi = x;
        precise REAL width = hi - lo;
        if (width <= REAL(4) * eps * max(abs(lo), abs(hi))) break;
        precise REAL next = dfx > REAL(0) ? x - fx / dfx : lo;
        if (dfx > REAL(0) && next == x) break;
        precise REAL newton_step = abs(next - x);
        bool newton = next > lo && next < hi && newton_step <= step_before / REAL(2);
        if (!newton && last) break;
        if (!newton) next = (lo + hi) / REAL(2);
        step_before = step;
        step = abs(next - x);
        if (next == x) break;
        x = next;
        if (last) break;
        last = newton && step <= small_step * max(abs(x), hi - lo);
    }
    return x;
}

int speed_minima(cubic c, REAL a, REAL b, out REAL m0, out REAL m1) {
    speed_quartic q = quartic(c);
    REAL t0, t1;
    const int nt = quadratic_roots_in(REAL(12) * q.A, REAL(6) * q.B, REAL(2) * q.C, a, b, t0, t1);
    REAL knots[4] = REAL[4](a, t0, t1, b);
    int nk = nt + 2;
    knots[nk - 1] = b;
    REAL out_[2] = REAL[2](REAL(0), REAL(0));
    int n = 0;
    REAL g_lo = g_of(c, knots[0]);
    for (int k = 0; k + 1 < nk; ++k) {
        REAL g_hi = g_of(c, knots[k + 1]);
        if (g_lo < REAL(0) && g_hi > REAL(0) && n < 2) {
            REAL root = safeguarded_root(c, knots[k], knots[k + 1]);
            if (root > a && root < b) out_[n++] = root;
        } else if (g_hi == REAL(0) && k + 2 < nk && g_lo < REAL(0)) {
            if (n < 2) out_[n++] = knots[k + 1];
        }
        g_lo = g_hi;
    }
    m0 = out_[0];
    m1 = out_[1];
    return n;
}

// speed_error_bound.hpp: the factored speed of the rescaled segment, computed on the CPU
// (find_speed_zeros) and uploaded: z = (x0, y0, x1, y1), m = (scale, count, squared, residual 4),
// r = (residual 0..3).
struct speed_zeros { ARCBENCH_SPEED_ZEROS(VEC4) };

REAL power_of(REAL rho, int n) {
    precise REAL result = REAL(1), base = rho;
    for (int e = n; e > 0; e >>= 1) {
        if ((e & 1) != 0) result = result * base;
        base = base * base;
    }
    return result;
}

REAL rho_cap(int n) {
    const int e = (MAX_EXPONENT - 16) / n;
    REAL cap = REAL(1);
    for (int i = 0; i < e; ++i) cap = cap * REAL(2);
    return cap;
}

REAL ellipse_bound(REAL A, REAL M, REAL h, int degree) {
    precise REAL rho = A + sqrt((A - REAL(1)) * (A + REAL(1)));
    precise REAL v = REAL(8) * M * h / (power_of(rho, degree) * (rho - REAL(1)));
    return v;
}

// speed_error_bound.hpp's variation_of_geometry, for one panel: rho and coef of its variation
// bound, false where no disk separates from the panel.  A radius below 0 is one not known (the
// CPU's infinity).  The same operations as the CPU's, with branches where the CPU selects.
#ifdef ARCBENCH_DOUBLE
#define PI packDouble2x32(uvec2(0x54442d18u, 0x400921fbu))      // double(pi)
#define PERIOD packDouble2x32(uvec2(0xb60924deu, 0x405b8030u))  // double(10.488230217162351^2)
#define ROOT_EIGHT packDouble2x32(uvec2(0x667f3bcdu, 0x4006a09eu))  // double(sqrt(8))
#define ROOT_HALF packDouble2x32(uvec2(0x667f3bcdu, 0x3fe6a09eu))   // double(sqrt(1 / 2))
#define FOUR_THIRDS packDouble2x32(uvec2(0x55555555u, 0x3ff55555u)) // double(4 / 3)
#define FOUR_K packDouble2x32(uvec2(0xaa22168cu, 0x403490fdu))      // 4 (double(pi) + 2)
#define INV_TWO_K packDouble2x32(uvec2(0x5e5f5530u, 0x3fb8e51fu))   // double(1 / (2 (double(pi) + 2)))
#define K_LEN packDouble2x32(uvec2(0xaa22168cu, 0x401490fdu))       // double(pi) + 2
#define INV_G_REACH packDouble2x32(uvec2(0x4590331cu, 0x3fe279a7u)) // double(3^(-1/2))
#else
#define PI uintBitsToFloat(0x40490fdbu)
#define PERIOD uintBitsToFloat(0x42dc0186u)
#define ROOT_EIGHT uintBitsToFloat(0x403504f3u)
#define ROOT_HALF uintBitsToFloat(0x3f3504f3u)
#define FOUR_THIRDS uintBitsToFloat(0x3faaaaabu)
#define FOUR_K uintBitsToFloat(0x41a487eeu)
#define INV_TWO_K uintBitsToFloat(0x3dc728fau)
#define K_LEN uintBitsToFloat(0x40a487eeu)
#define INV_G_REACH uintBitsToFloat(0x3f13cd3au)
#endif
#define EXCESS_REACH REAL(1)

// speed_error_bound.hpp's near_slope: k1 of the excess's near bound for one zero.
REAL near_slope(REAL c, REAL inv_h, REAL A, REAL x, REAL radius, REAL e) {
    precise REAL AA = A * A, beta2 = (A - REAL(1)) * (A + REAL(1)) / AA, slack = REAL(4) * EPSILON * AA;
    precise REAL d = x - c;
    precise REAL span = (radius + EXCESS_REACH * e) * (REAL(1) + REAL(8) * EPSILON) + REAL(8) * EPSILON * abs(d);
    precise REAL lo = (d - span) * inv_h, hi = (d + span) * inv_h;
    if (!(lo > -A)) lo = -A;
    if (!(hi < A)) hi = A;
    precise REAL wl = AA - lo * lo + (lo < REAL(0) ? -slack : slack), wh = AA - hi * hi + (hi > REAL(0) ? -slack : slack);
    precise REAL Wl = sqrt(wl > REAL(0) ? wl : REAL(0)), Wh = sqrt(wh > REAL(0) ? wh : REAL(0));
    precise REAL dt = Wl * Wh + beta2 * (lo * hi);
    precise REAL nn = (Wl * Wl + beta2 * (lo * lo)) * (Wh * Wh + beta2 * (hi * hi));
    precise REAL m = sqrt(nn), den = dt + m * (REAL(1) - REAL(8) * EPSILON);
    precise REAL k1 = REAL(2) * sqrt(REAL(2) * m / (den > REAL(0) ? den : m)) * (REAL(1) + REAL(8) * EPSILON);
    return den > REAL(0) && k1 < K_LEN ? k1 : K_LEN;
}
bool variation_of_geometry(REAL c, REAL h, int count, REAL scale, REAL x0, REAL y0, REAL r0, REAL dist0, REAL axis0, REAL x1, REAL y1,
                           REAL r1, REAL dist1, REAL axis1, REAL cap_axis, out REAL rho_out, out REAL coef_out) {
    const bool two = count == 2;
    if (count < 1 || r0 < REAL(0) || (two && r1 < REAL(0))) return false;
    precise REAL inv_h = REAL(1) / h;
    precise REAL a0 = axis0 * (REAL(1) - REAL(8) * EPSILON) - r0 * inv_h, a1 = axis1 * (REAL(1) - REAL(8) * EPSILON) - r1 * inv_h;
    precise REAL A = a0 < cap_axis ? a0 : cap_axis;
    if (two && a1 < A) A = a1;
    if (!(a0 == a0) || (two && !(a1 == a1)) || !(A > REAL(1))) return false;
    precise REAL B = sqrt((A - REAL(1)) * (A + REAL(1)));
    precise REAL rho = A + B;
    precise REAL hA = h * A;
    precise REAL L = PI * h * sqrt(REAL(2) * (A * A + B * B));
    precise REAL Jl = FOUR_K * L, Jp = PERIOD * A * A * h / (REAL(2) * B);
    precise REAL J = Jp < Jl ? Jp : Jl;
    precise REAL D0 = dist0 + r0 + hA, D1 = dist1 + r1 + hA;
    precise REAL gap0 = dist0 - r0 - hA, gap1 = dist1 - r1 - hA;
    precise REAL inv_gap0 = REAL(1) / gap0, inv_gap1 = REAL(1) / gap1;
    precise REAL L2 = L * L;
    precise REAL J0 = J, J1 = J;
    if (gap0 > REAL(0) && L2 < J * gap0) J0 = L2 * inv_gap0;
    if (gap1 > REAL(0) && L2 < J * gap1) J1 = L2 * inv_gap1;
    precise REAL e0 = y0 + r0, e1 = y1 + r1;
    precise REAL q0 = sqrt(J0 * D0), q1 = sqrt(J1 * D1);
    precise REAL R = L * INV_TWO_K, per_eta = FOUR_K / L;
    precise REAL S0 = sqrt(REAL(1) + per_eta * e0), S1 = sqrt(REAL(1) + per_eta * e1);
    precise REAL whole0 = FOUR_K * e0 / (REAL(1) + S0), whole1 = FOUR_K * e1 / (REAL(1) + S1);
    precise REAL k1_0 = near_slope(c, inv_h, A, x0, r0, e0);
    precise REAL k1_1 = two ? near_slope(c, inv_h, A, x1, r1, e1) : K_LEN;
    precise REAL iS0 = REAL(1) / S0, iS1 = REAL(1) / S1;
    precise REAL t0 = EXCESS_REACH * e0, t1 = EXCESS_REACH * e1;
    precise REAL ir0 = t0 >= R ? iS0 : INV_G_REACH, ir1 = t1 >= R ? iS1 : INV_G_REACH;
    precise REAL sub0 = REAL(0), sub1 = REAL(0), far0 = REAL(0), far1 = REAL(0);
    if (gap0 > REAL(0)) {
        precise REAL g0 = sqrt(REAL(1) + REAL(2) * e0 * inv_gap0);
        precise REAL ig0 = REAL(1) / g0;
        if (t0 <= gap0) ir0 = ig0;
        sub0 = REAL(2) * k1_0 * e0 * ig0;
        far0 = L * (g0 - REAL(1)) * (g0 - REAL(1)) * (REAL(0.5) * ig0);
    }
    if (gap1 > REAL(0)) {
        precise REAL g1 = sqrt(REAL(1) + REAL(2) * e1 * inv_gap1);
        precise REAL ig1 = REAL(1) / g1;
        if (t1 <= gap1) ir1 = ig1;
        sub1 = REAL(2) * k1_1 * e1 * ig1;
        far1 = L * (g1 - REAL(1)) * (g1 - REAL(1)) * (REAL(0.5) * ig1);
    }
    precise REAL by_length0 = whole0 - sub0 - REAL(2) * (K_LEN - k1_0) * e0 * ir0;
    precise REAL by_length1 = whole1 - sub1 - REAL(2) * (K_LEN - k1_1) * e1 * ir1;
    if (gap0 > REAL(0) && !(gap0 < R)) by_length0 = far0;
    if (gap1 > REAL(0) && !(gap1 < R)) by_length1 = far1;
    precise REAL reach = ROOT_EIGHT * hA, m0 = q0 - reach, m1 = q1 - reach;
    precise REAL by_q0 = (m0 > REAL(0) ? m0 : REAL(0)) * ROOT_HALF, by_q1 = (m1 > REAL(0) ? m1 : REAL(0)) * ROOT_HALF;
    precise REAL E0 = (by_length0 < by_q0 ? by_length0 : by_q0) + REAL(16) * EPSILON * (whole0 + q0);
    precise REAL E1 = (by_length1 < by_q1 ? by_length1 : by_q1) + REAL(16) * EPSILON * (whole1 + q1);
    precise REAL T0 = q0 < L + E0 ? q0 : L + E0, T1 = q1 < L + E1 ? q1 : L + E1;
    precise REAL I2 = FOUR_THIRDS * h * h * h * (A + B) * (A * A + A * B + B * B);
    precise REAL s0 = sqrt(L * (I2 + dist0 * dist0 * L)) + r0 * L, s1 = sqrt(L * (I2 + dist1 * dist1 * L)) + r1 * L;
    precise REAL B0 = s0 < D0 * L ? s0 : D0 * L, B1 = s1 < D1 * L ? s1 : D1 * L;
    precise REAL dx = x0 - x1, r = r0 + r1;
    precise REAL near = dx * dx + (y0 - y1) * (y0 - y1), far = dx * dx + (y0 + y1) * (y0 + y1);
    const bool meet = two && !(near > r * r && far > r * r);
    if (meet) {
        precise REAL Dm = D0 > D1 ? D0 : D1, Tm = T0 > T1 ? T0 : T1, Em = E0 > E1 ? E0 : E1, Bm = B0 > B1 ? B0 : B1;
        D0 = Dm;
        D1 = Dm;
        T0 = Tm;
        T1 = Tm;
        E0 = Em;
        E1 = Em;
        B0 = Bm;
        B1 = Bm;
    }
    precise REAL V = scale * T0;
    if (two) {
        precise REAL U0 = D1 * T0 < B1 + D1 * E0 ? D1 * T0 : B1 + D1 * E0, U1 = D0 * T1 < B0 + D0 * E1 ? D0 * T1 : B0 + D0 * E1;
        V = scale * (U0 + U1);
    }
    precise REAL lead = h * V / PI * (REAL(1) + REAL(256) * EPSILON);
    precise REAL coef = lead * (rho * rho) / (rho * rho - REAL(1));
    rho_out = rho;
    coef_out = coef;
    return true;
}

// speed_error_bound.hpp's first_nonzero_chebyshev_error and symmetric_rule_variation_bound.
int first_nonzero_chebyshev_error(int degree) { return 2 * (degree / 2 + 1); }

REAL symmetric_rule_variation_bound(REAL rho, REAL coef, int j) {
    precise REAL power = power_of(rho * (REAL(1) - REAL(4) * EPSILON), j);
    if (!(power < POSITIVE_INFINITY)) return POSITIVE_INFINITY;
    precise REAL factor = (REAL(2) + REAL(2) / (REAL(j) * REAL(j) - REAL(1))) / REAL(j);
    precise REAL v = coef / power * factor * (REAL(1) + REAL(16) * EPSILON);
    return v;
}

// speed_error_bound, for the rescaled segment c.
REAL speed_error_bound(cubic c, speed_zeros z, REAL a, REAL b, int degree, REAL cap, out REAL irreducible) {
    precise REAL cc = (a + b) / REAL(2), h = (b - a) / REAL(2);
    precise REAL cap_axis = (cap + REAL(1) / cap) / REAL(2);
    precise VEC3 d2 = REAL(2) * c.p2, d3 = REAL(3) * c.p3;
    precise VEC3 q1 = c.p1 + cc * (d2 + cc * d3);
    precise VEC3 q2 = d2 + (REAL(2) * cc) * d3;
    precise REAL v0 = dot3(q1, q1), v1 = dot3(q2, q2), v2 = dot3(d3, d3);
    precise REAL bound = REAL(2) * h * (sqrt(v0) + h * (sqrt(v1) + h * sqrt(v2)));
    const int count = int(z.m.y);
    const REAL scale = z.m.x;
    const REAL re[2] = REAL[2](z.z.x, z.z.z), im[2] = REAL[2](z.z.y, z.z.w);
    REAL dist[2] = REAL[2](REAL(0), REAL(0)), sup[2], axis[2] = REAL[2](REAL(0), REAL(0));
    REAL inside[2];
    precise REAL sup_f0 = scale, min_f0 = scale;
    for (int k = 0; k < count; ++k) {
        const REAL x = re[k], y = im[k];
        precise REAL dk = sqrt((cc - x) * (cc - x) + y * y);
        dist[k] = dk;
        precise REAL sk = dk + h;
        sup[k] = sk;
        precise REAL wx = (x - cc) / h, wy = y / h;
        precise REAL ax = (sqrt((wx - REAL(1)) * (wx - REAL(1)) + wy * wy) + sqrt((wx + REAL(1)) * (wx + REAL(1)) + wy * wy)) / REAL(2);
        axis[k] = ax;
        precise REAL ins = x > a && x < b ? (x - a < b - x ? x - a : b - x) : REAL(0);
        inside[k] = ins;
        precise REAL gap = x < a ? a - x : (x > b ? x - b : REAL(0));
        precise REAL low = sqrt(gap * gap + y * y);
        sup_f0 = sup_f0 * sk;
        min_f0 = min_f0 * low;
    }
    precise REAL r = abs(cc) + h;
    precise REAL R = (((z.m.w * r + z.r.w) * r + z.r.z) * r + z.r.y) * r + z.r.x;
    precise REAL residual = R;
    if (z.m.z != REAL(0)) {
        residual = sqrt(R);
        precise REAL q = R / min_f0;
        if (min_f0 > REAL(0) && q < residual) residual = q;
    }
    residual = residual + REAL(2) * EPSILON * sup_f0;
    // The variation bound first; where it applies, no kept factor's sup-norm bound.
    const int first = first_nonzero_chebyshev_error(degree);
    precise REAL variation_cap = rho_cap(first);
    precise REAL rho, coef;
    const bool variation = variation_of_geometry(cc, h, count, scale, re[0], im[0], z.q.x, dist[0], axis[0], re[1], im[1], z.q.y, dist[1],
                                                 axis[1], (variation_cap + REAL(1) / variation_cap) / REAL(2), rho, coef);
    precise REAL by_variation = variation ? symmetric_rule_variation_bound(rho, coef, first) : POSITIVE_INFINITY;
    for (int keep = 0; keep < (1 << count); ++keep) {
        if (keep != 0 && variation) continue;
        precise REAL projection = REAL(0), A = cap_axis;
        for (int k = 0; k < count; ++k) {
            if ((keep & (1 << k)) != 0) {
                A = axis[k] < A ? axis[k] : A;
            } else {
                precise REAL others = scale;
                for (int j = 0; j < count; ++j)
                    if (j != k) others = others * sup[j];
                projection = projection + others * (im[k] + REAL(2) * inside[k]);
            }
        }
        precise REAL analytic = REAL(0);
        if (keep != 0) {
            if (!(A > REAL(1))) continue;
            precise REAL M = scale;
            for (int k = 0; k < count; ++k) {
                precise REAL f = (keep & (1 << k)) != 0 ? dist[k] + h * A : abs(cc - re[k]) + h * A;
                M = M * f;
            }
            analytic = ellipse_bound(A, M, h, degree);
        }
        precise REAL candidate = REAL(4) * h * (residual + projection) + analytic;
        bound = candidate < bound ? candidate : bound;
    }
    if (count == 2) {
        precise REAL dx = (re[0] - re[1]) / REAL(2), dy = (im[0] - im[1]) / REAL(2);
        precise REAL candidate = REAL(4) * h * (residual + scale * (dx * dx + dy * dy));
        bound = candidate < bound ? candidate : bound;
    }
    if (by_variation <= bound) {
        irreducible = REAL(0);
        return by_variation;
    }
    precise REAL floor_part = REAL(4) * h * residual;
    irreducible = floor_part < bound ? floor_part : bound;
    return bound;
}

// speed_rounding_bound; n = (|d1|, |d2|, |d3|).
REAL speed_rounding_bound(VEC3 n, REAL a, REAL b, REAL resabs) {
    precise REAL r = abs(a) > abs(b) ? abs(a) : abs(b);
    precise REAL cc = abs((a + b) / REAL(2)), h = (b - a) / REAL(2);
    precise REAL m1 = (a >= REAL(0) || b <= REAL(0)) ? (abs(a) + abs(b)) / REAL(2) : r;
    precise REAL m2 = (a * a + a * b + b * b) / REAL(3);
    precise REAL k = cc + REAL(3) * h;
    precise REAL terms = n.x + m1 * n.y + m2 * n.z;
    precise REAL shift = k * n.y + m1 * (n.y + REAL(2) * k * n.z) + REAL(2) * m2 * n.z;
    precise REAL v = EPSILON * (REAL(6) * resabs + (b - a) * (REAL(3) * terms + shift / REAL(2)));
    return v;
}

// adaptive_gauss_kronrod.hpp: one rule application, and the adaptive driver.  (The driver has
// no `precise`: it has no product feeding a sum, so nothing to contract, and glslang's precise
// propagation does not finish on it.)
struct interval { REAL a, b, value, error, floor_, truncation; int depth; };

void two_sum(inout REAL s, inout REAL e, REAL b) {
    precise REAL a = s;
    precise REAL t = a + b;
    precise REAL bp = t - a;
    precise REAL ne = e + ((a - (t - bp)) + (b - bp));
    s = t;
    e = ne;
}

// The error is the a-priori bound plus the rounding bound, as on the CPU for speed_function.
interval gauss_kronrod_rule(cubic c, speed_zeros z, VEC3 norms, REAL cap, REAL a, REAL b) {
    const int N = RULE_PADDED;
    precise REAL centre = (a + b) / REAL(2), half_width = (b - a) / REAL(2);
    REAL fv[RULE_PADDED];
    for (int i = 0; i < N; ++i) {
        precise REAL x = centre + half_width * rule[i];
        fv[i] = i < RULE_POINTS ? speed(c, x) : REAL(0);
    }
    precise VEC4 ks = VEC4(0), kc = VEC4(0), ra = VEC4(0);
    for (int i = 0; i < N; i += 4) {
        VEC4 f = VEC4(fv[i], fv[i + 1], fv[i + 2], fv[i + 3]);
        VEC4 wk = VEC4(rule[N + i], rule[N + i + 1], rule[N + i + 2], rule[N + i + 3]);
        precise VEC4 t = wk * f;
        precise VEC4 s = ks + t;
        precise VEC4 bp = s - ks;
        kc = kc + ((ks - (s - bp)) + (t - bp));
        ks = s;
        ra = ra + wk * abs(f);
    }
    precise REAL ksum = ks[0], kcomp = kc[0], resabs = ra[0];
    for (int l = 1; l < 4; ++l) {
        kcomp = kcomp + kc[l];
        two_sum(ksum, kcomp, ks[l]);
        resabs = resabs + ra[l];
    }
    precise REAL kronrod = ksum + kcomp;
    precise REAL width = abs(half_width);
    interval r;
    r.depth = 0;
    r.a = a;
    r.b = b;
    precise REAL value = kronrod * half_width;
    r.value = value;
    resabs = resabs * width;
    const int degree = 3 * ((RULE_POINTS - 1) / 2) + 1;
    REAL irreducible;
    precise REAL tr = speed_error_bound(c, z, a, b, degree, cap, irreducible);
    precise REAL rounding = speed_rounding_bound(norms, a, b, resabs);
    precise REAL fl = rounding + irreducible;
    r.truncation = tr;
    r.floor_ = fl;
    precise REAL e = tr + rounding;
    r.error = e;
    return r;
}

quadrature_result adaptive_gauss_kronrod(cubic c, speed_zeros z, REAL a, REAL b, REAL rel, REAL abs_tol, REAL breaks[2], int count,
                                         int max_depth) {
    quadrature_result result = quadrature_result(REAL(0), REAL(0), 0u, STATUS_CONVERGED);
    if (!(b > a)) return result;
    max_depth = clamp(max_depth, 0, STACK_SIZE - 8);
    // speed_function's norms: |d1|, |d2|, |d3|.
    precise VEC3 d2 = REAL(2) * c.p2, d3 = REAL(3) * c.p3;
    precise VEC3 norms = VEC3(sqrt(dot3(c.p1, c.p1)), sqrt(dot3(d2, d2)), sqrt(dot3(d3, d3)));
    const REAL cap = rho_cap(3 * ((RULE_POINTS - 1) / 2) + 1);
    interval stack_[STACK_SIZE];
    int top = 0;
    REAL first_estimate = REAL(0);
    for (int k = count; k >= 0; --k) {
        REAL lo = k == 0 ? a : breaks[k - 1];
        REAL hi = k == count ? b : breaks[k];
        if (!(hi > lo)) continue;
        stack_[top] = gauss_kronrod_rule(c, z, norms, cap, lo, hi);
        first_estimate = first_estimate + stack_[top].value;
        ++top;
        result.evaluations += uint(RULE_POINTS);
    }
    REAL total_tol = max(abs_tol, rel * abs(first_estimate));
    REAL budget = total_tol;
    REAL unvisited = b - a;
    compensated sum = compensated(0, 0), error = compensated(0, 0);
    bool hit_floor = false, hit_depth = false;
    int subdivisions = 0;
    while (top > 0) {
        interval iv = stack_[--top];
        REAL width = iv.b - iv.a;
        REAL allowance = unvisited > REAL(0) ? budget * (width / unvisited) : budget;
        REAL mid = (iv.a + iv.b) / REAL(2);
        bool at_floor = iv.truncation <= iv.floor_;
        bool too_deep = iv.depth >= max_depth || subdivisions >= MAX_SUBDIVISIONS || !(mid > iv.a && mid < iv.b);
        if (iv.error <= allowance || at_floor || too_deep) {
            if (iv.error > allowance) {
                if (at_floor) hit_floor = true; else hit_depth = true;
            }
            add(sum, iv.value);
            add(error, iv.error);
            REAL left_over = budget - iv.error;
            budget = max(REAL(0), left_over);
            unvisited = unvisited - width;
            continue;
        }
        interval left = gauss_kronrod_rule(c, z, norms, cap, iv.a, mid);
        interval right = gauss_kronrod_rule(c, z, norms, cap, mid, iv.b);
        left.depth = iv.depth + 1;
        right.depth = iv.depth + 1;
        stack_[top++] = right;
        stack_[top++] = left;
        result.evaluations += uint(2 * RULE_POINTS);
        ++subdivisions;
    }
    result.value = value_of(sum);
    result.error = value_of(error);
    if (result.error > total_tol)
        result.status = hit_depth ? STATUS_MAX_DEPTH : (hit_floor ? STATUS_ROUNDOFF : STATUS_CONVERGED);
    if (top > 0) {
        // The loop ended with intervals left: only a device that stops loops can do that.  Mesa's
        // llvmpipe (lavapipe) ends every loop of an invocation once all its loops together have
        // run 65535 iterations (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS), so a segment that needs
        // more than a few hundred subdivisions would come back as a partial sum.  It comes back
        // flagged instead (status 3, no value, an infinite error estimate).
        result = device_loop_limit(result);
    }
    return result;
}

// arclength.hpp's segment_arclength: rescale by 2^-e, drop p0, measure, scale back.  `finite`
// is false for a NaN or infinite coefficient (the CPU throws; the batch reports status 2).
quadrature_result segment_arclength(cubic c, speed_zeros z, REAL a, REAL b, arclength_options o, out bool finite) {
    quadrature_result r = quadrature_result(REAL(0), REAL(0), 0u, o.method == METHOD_GAUSS ? STATUS_CONVERGED : STATUS_NOT_ADAPTIVE);
    const int e = scale_exponent(c, finite);
    if (!finite || is_point(c) || !(b > a)) return r;
    cubic s = times_power_of_two(c, -e);
    s.p0 = VEC3(0);
    if (o.method == METHOD_SIMPSON || o.method == METHOD_SIMPSON_QUARTIC) {
        r = simpson(s, o.method == METHOD_SIMPSON_QUARTIC, a, b, o.n);
    } else if (o.method == METHOD_GAUSS) {
        REAL m[2], breaks[2] = REAL[2](REAL(0), REAL(0));
        const int nm = speed_minima(s, a, b, m[0], m[1]);
        int nb = 0;
        for (int i = 0; i < nm; ++i) {
            precise REAL bound = o.split_ratio * (b - a) * norm3(acceleration(s, m[i]));
            if (speed(s, m[i]) < bound) breaks[nb++] = m[i];
        }
        r = adaptive_gauss_kronrod(s, z, a, b, o.rel, ldexp(o.abs_tol, -e), breaks, nb, o.max_depth);
    } else {
        r = chord_sum(s, a, b, o.n, o.method == METHOD_CHORD_RICHARDSON);
    }
    r.value = ldexp(r.value, e);
    r.error = ldexp(r.error, e);
    return r;
}

// batch.hpp's batch_status_code: met (converged or not adaptive), roundoff limited (not met),
// maximum depth (which the device's loop limit is reported as, with an infinite error estimate).
REAL batch_status(quadrature_result r) {
    if (r.status == STATUS_CONVERGED || r.status == STATUS_NOT_ADAPTIVE) return REAL(ARCBENCH_RECORD_MET);
    return r.status == STATUS_ROUNDOFF ? REAL(ARCBENCH_RECORD_NOT_MET) : REAL(ARCBENCH_RECORD_MAX_DEPTH);
}
