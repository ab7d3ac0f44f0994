// reference_test: the 50-digit reference's own guarantees: its two rules agree where a speed
// singularity sits next to the real axis, its cache refuses entries it cannot trust, and the
// speed's singularities it splits at are certified and match a 50-digit solve of the quartic.
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>
#include <fstream>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_complex.hpp>

#include "arcbench/curve_sets.hpp"
#include "arcbench/speed_factorization.hpp"
#include "arcbench/speed_singularities.hpp"
#include "test_support.hpp"

namespace arcbench {
namespace {

// Hairpins: two antiparallel legs `gap` apart; the speed's minimum, about 1.5 gap at the turn,
// sits next to a conjugate pair of zeros of |Q'|^2 at distance about gap / 4 from the axis.
cubic<double, 3> hairpin(double gap) { return bezier({0, 0, 0}, {1, 0, 0}, {1, gap, 0}, {0, gap, 0}); }

// The two rules agree to 40 digits on hairpins down to legs 1e-8 apart (tanh-sinh alone
// disagreed there when the singularity sat inside a piece).
TEST(reference_test, rules_agree_on_hairpins) {
    for (double gap : {1e-2, 1e-4, 1e-6, 1e-8}) {
        const auto r = reference_arclength(hairpin(gap));
        EXPECT_GE(r.agreement_digits, minimum_agreement_digits) << "gap " << gap;
        EXPECT_NO_THROW(checked_reference_arclength(hairpin(gap)));
    }
}

// The two rules agree to 40 digits on cusps and near-cusps in random directions, where the
// speed's minimum (about eps |E| at t0) is far below the terms that cancel in it and a pair of
// zeros of |Q'|^2 sits next to the real axis: Q'(t) = (t - t0)(A t + B) + eps E with A, B, E
// drawn from [-1, 1]^3 (every other curve planar), t0 from (0.05, 0.95) and eps from 0 and
// 1e-12 to 1e-3; and on curves near a line with backtracking, whose control points lie on a
// random line at random places plus noise of 1e-12 to 1e-3.  (With its speed minima located
// wrongly, the reference split these away from the minimum, and its rules disagreed on 9 of
// these 320 curves, to 7 to 25 digits.)
TEST(reference_test, rules_agree_on_random_cusps_and_near_lines) {
    std::mt19937_64 rng(17);
    auto draw = [&](double lo, double hi) { return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53; };
    auto direction = [&](bool planar) { return vec<double, 3>{draw(-1, 1), draw(-1, 1), planar ? 0.0 : draw(-1, 1)}; };
    const double sizes[] = {0, 1e-12, 1e-9, 1e-6, 1e-3};
    int curves = 0;
    for (int i = 0; i < 160; ++i) {
        const bool planar = i % 2 == 1;
        const double t0 = draw(0.05, 0.95), e = sizes[i % 5];
        const auto a = direction(planar), b = direction(planar), n = direction(planar);
        cubic<double, 3> cusp;  // Q' = A t^2 + (B - A t0) t + (e E - B t0)
        for (int d = 0; d < 3; ++d) {
            cusp.p[1][d] = e * n[d] - b[d] * t0;
            cusp.p[2][d] = (b[d] - a[d] * t0) / 2;
            cusp.p[3][d] = a[d] / 3;
        }
        std::array<vec<double, 3>, 4> p;
        for (auto& q : p) {
            const double t = draw(-1, 1);
            for (int d = 0; d < 3; ++d) q[d] = a[d] * t + e * draw(-1, 1) * n[d];
        }
        const auto line = bezier(p[0], p[1], p[2], p[3]);
        for (const auto& c : {cusp, line}) {
            const auto r = reference_arclength(c);
            EXPECT_GE(r.agreement_digits, minimum_agreement_digits) << (&c == &cusp ? "cusp" : "near line") << " " << i;
            ++curves;
        }
    }
    EXPECT_EQ(curves, 320);
}

// Every certified disk of find_speed_singularities contains a zero computed independently in
// closed form (50 digits), for a planar curve and for a twisted one (the quartic path).
TEST(reference_test, speed_singularities_contain_the_zeros) {
    using C = std::complex<long double>;
    struct example {
        double d1[3], d2[3], d3[3];
        std::vector<C> zeros;
    };
    const long double s20 = std::sqrt(20.0L);
    std::vector<C> twisted;  // 9 u^4 + 4 u^2 + 1 = 0: u^2 = (-4 +- i sqrt 20) / 18
    for (int sign : {1, -1}) {
        const C u2 = C(-4.0L, sign * s20) / 18.0L;
        twisted.push_back(std::sqrt(u2));
        twisted.push_back(-std::sqrt(u2));
    }
    const std::vector<example> cases = {
        {{1, 0, 0}, {0, 2, 0}, {0, 0, 0}, {C(0, 0.5L), C(0, -0.5L)}},  // (u, u^2): P = 1 + 4 u^2
        {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, twisted},                    // (u, u^2, u^3)
    };
    for (const auto& ex : cases) {
        const auto s = find_speed_singularities<double, 3>(ex.d1, ex.d2, ex.d3);
        int disks = 0;
        for (int k = 0; k < 4; ++k) {
            if (s.radius[k] < 0) continue;
            ++disks;
            EXPECT_LT(s.radius[k], 1e-12);
            bool holds = false;
            for (const C& z : ex.zeros) holds = holds || std::abs(C(s.re[k], s.im[k]) - z) <= s.radius[k] + 1e-18L;
            EXPECT_TRUE(holds) << "disk " << s.re[k] << " + " << s.im[k] << " i, radius " << s.radius[k];
        }
        EXPECT_EQ(disks, int(ex.zeros.size()));
    }
}

// The zeros of P(u) = |Q'(u)|^2 as find_speed_singularities finds them in double (the closed form
// of the complex quadratic for planar curves, Aberth's iteration on the real quartic for twisted
// ones), against an independent 50-digit solve of the same quartic: its coefficients formed in
// cpp_bin_float_50 (exactly: products of doubles), then the Durand-Kerner iteration from its own
// start, R (0.4 + 0.9 i)^k with R the Cauchy bound, to 1e-40.  On random planar and twisted
// cubics at scales 1e-9, 1 and 1e6: there are four disks, each holds a distinct 50-digit zero
// (what the bounded Gauss-Legendre method's ellipses rely on), and they are tight: radius at most
// 1e-12 of max(1, |z|) (the worst here is 3.8e-15).  The same holds for the factored speed's
// zeros and radii (find_speed_zeros, whose variation bound relies on them), whose radii are
// computed in double: at most 1e-10 of max(1, |z|) (the worst here is 7.7e-12).
TEST(reference_test, speed_zeros_match_a_50_digit_solve) {
    using R = reference_real;
    using Z = boost::multiprecision::cpp_complex_50;
    int checked = 0;
    double worst_distance = 0, worst_radius = 0, worst_factored = 0;
    for (int dim : {2, 3})
        for (double scale : {1e-9, 1.0, 1e6})
            for (const auto& c0 : random_beziers(std::uint64_t(31 + dim), 100)) {
                cubic<double, 3> c = c0;
                for (int k = 0; k < 4; ++k)
                    for (int i = 0; i < 3; ++i) c.p[k][i] = i < dim ? c.p[k][i] * scale : 0.0;
                double d1[3], d2[3], d3[3];
                for (int i = 0; i < 3; ++i) d1[i] = c.p[1][i], d2[i] = 2 * c.p[2][i], d3[i] = 3 * c.p[3][i];
                const auto s = find_speed_singularities<double, 3>(d1, d2, d3);
                // P in 50 digits, monic.
                R a[5] = {0, 0, 0, 0, 0};
                for (int i = 0; i < 3; ++i) {
                    const R e1 = d1[i], e2 = d2[i], e3 = d3[i];
                    a[4] += e3 * e3, a[3] += 2 * e3 * e2, a[2] += e2 * e2 + 2 * e3 * e1, a[1] += 2 * e2 * e1, a[0] += e1 * e1;
                }
                ASSERT_GT(a[4], 0);
                R bound = 0;
                for (int k = 0; k < 4; ++k) bound = std::max(bound, R(abs(a[k] / a[4])));
                auto p = [&](const Z& z) { return (((z + Z(a[3] / a[4])) * z + Z(a[2] / a[4])) * z + Z(a[1] / a[4])) * z + Z(a[0] / a[4]); };
                std::array<Z, 4> z;
                const Z w(R("0.4"), R("0.9"));
                z[0] = Z(1 + bound);
                for (int k = 1; k < 4; ++k) z[k] = z[k - 1] * w;
                bool converged = false;
                for (int it = 0; it < 2000 && !converged; ++it) {
                    R change = 0;
                    for (int i = 0; i < 4; ++i) {
                        Z q(1);
                        for (int j = 0; j < 4; ++j)
                            if (j != i) q *= z[i] - z[j];
                        const Z dz = p(z[i]) / q;
                        z[i] -= dz;
                        change = std::max(change, R(abs(dz) / std::max(R(1), R(abs(z[i])))));
                    }
                    converged = change < R("1e-40");
                }
                ASSERT_TRUE(converged) << "Durand-Kerner, dimension " << dim << " scale " << scale;
                std::array<bool, 4> used{};
                int disks = 0;
                for (int k = 0; k < 4; ++k) {
                    if (s.radius[k] < 0) continue;
                    ++disks;
                    const Z centre(R(s.re[k]), R(s.im[k]));
                    int best = -1;
                    R distance = 0;
                    for (int j = 0; j < 4; ++j)
                        if (!used[j] && (best < 0 || abs(z[j] - centre) < distance)) best = j, distance = R(abs(z[j] - centre));
                    used[std::size_t(best)] = true;
                    EXPECT_LE(distance, R(s.radius[k])) << "dimension " << dim << " scale " << scale << " disk " << k;
                    const double size = std::max(1.0, double(abs(centre)));
                    EXPECT_LE(s.radius[k], 1e-12 * size) << "dimension " << dim << " scale " << scale;
                    worst_distance = std::max(worst_distance, double(distance) / size);
                    worst_radius = std::max(worst_radius, s.radius[k] / size);
                }
                EXPECT_EQ(disks, 4);
                // The factored speed's zeros (speed_error_bound.hpp), z_k and conj z_k with their
                // certified radii, hold the four zeros too.
                const auto fz = find_speed_zeros<double, 3>(d1, d2, d3);
                EXPECT_EQ(fz.count, 2);
                std::array<bool, 4> taken{};
                for (int k = 0; k < fz.count; ++k)
                    for (double sign : {1.0, -1.0}) {
                        const Z centre(R(fz.re[std::size_t(k)]), R(sign * fz.im[std::size_t(k)]));
                        int best = -1;
                        R distance = 0;
                        for (int j = 0; j < 4; ++j)
                            if (!taken[std::size_t(j)] && (best < 0 || abs(z[std::size_t(j)] - centre) < distance))
                                best = j, distance = R(abs(z[std::size_t(j)] - centre));
                        taken[std::size_t(best)] = true;
                        const double size = std::max(1.0, double(abs(centre)));
                        EXPECT_LE(distance, R(fz.radius[std::size_t(k)])) << "factored zero " << k << ", dimension " << dim << " scale " << scale;
                        // In double, not long double (speed_error_bound.hpp): Smith's term 64 eps
                        // of the sizes over the zeros' separation.
                        EXPECT_LE(fz.radius[std::size_t(k)], 1e-10 * size) << "dimension " << dim << " scale " << scale;
                        worst_factored = std::max(worst_factored, fz.radius[std::size_t(k)] / size);
                    }
                ++checked;
            }
    std::printf("%d quartics: worst |z - z_50| %.2e and worst radius %.2e, relative to max(1, |z|); factored zeros' worst radius %.2e\n",
                checked, worst_distance, worst_radius, worst_factored);
}

// The cache file: another version's file is set aside; an entry whose text was altered, one
// whose key appears twice with different values, and a torn line are all recomputed, never used.
TEST(reference_test, cache_entries_are_validated_when_loaded) {
    const std::string file = ::testing::TempDir() + "arcbench-reference-cache-test.txt";
    std::remove(file.c_str());
    const cubic<double, 3> c = bezier({0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 1});
    set_reference_cache_file(file);
    const reference_real truth = reference_arclength(c).value;
    std::string header, entry;
    {
        std::ifstream in(file);
        std::getline(in, header);
        std::getline(in, entry);
    }
    ASSERT_EQ(header, std::string("# ") + reference_version);
    ASSERT_FALSE(entry.empty());
    // Alter one digit of the stored value (the first value token is the 15th).
    std::string altered = entry;
    std::size_t pos = 0;
    for (int t = 0; t < 14; ++t) pos = altered.find(' ', pos) + 1;
    altered[pos + 3] = altered[pos + 3] == '1' ? '2' : '1';
    for (const auto& body : {std::string(altered), entry + "\n" + altered, std::string(entry.substr(0, entry.size() / 2))}) {
        std::ofstream(file, std::ios::trunc) << header << '\n' << body << '\n';
        set_reference_cache_file(file);
        // (A value read back from its 50 decimal digits may differ from the computed one in the
        // last bit of the 50-digit type: 1e-45 relative is far below any altered digit.)
        EXPECT_LE(abs(reference_arclength(c).value - truth), reference_real("1e-45") * truth) << body;
    }
    // Another version's cache: set aside, started anew.
    std::ofstream(file, std::ios::trunc) << "# some other reference\n" << altered << '\n';
    set_reference_cache_file(file);
    EXPECT_LE(abs(reference_arclength(c).value - truth), reference_real("1e-45") * truth);
    std::ifstream in(file);
    std::getline(in, header);
    EXPECT_EQ(header, std::string("# ") + reference_version);
    std::remove(file.c_str());
    std::remove((file + ".stale").c_str());
}

// reference_lengths_to reproduces the partial lengths of closed forms to 40 digits, at points in
// any order, repeated, and at both ends: the parabola (u, u^2), s(u) = u sqrt(1 + 4u^2) / 2 +
// asinh(2u) / 4, and the cusp ((u - a)^2, (u - a)^3) at a = 3/8 (inside, where the speed is
// |u - a| sqrt(4 + 9 (u - a)^2)), s(u) = F(a) -+ F(|u - a|) with F(x) = ((4 + 9x^2)^(3/2) - 8) / 27.
// On a random cubic it agrees with reference_arclength_between, piece by piece.
TEST(reference_test, lengths_to_many_points_reproduce_closed_forms) {
    using boost::multiprecision::asinh;
    using boost::multiprecision::sqrt;
    const std::vector<double> u = {0.9, 0.1, 0.375, 0, 1, 0.5, 0.1, 0.374, 0.376, 0.75};
    cubic<double, 3> parabola, cusp;
    parabola.p[1] = {1, 0, 0};
    parabola.p[2] = {0, 1, 0};
    const double a = 0.375;  // exact, and so is every coefficient below
    cusp.p[0] = {a * a, -a * a * a, 0};
    cusp.p[1] = {-2 * a, 3 * a * a, 0};
    cusp.p[2] = {1, -3 * a, 0};
    cusp.p[3] = {0, 1, 0};
    auto F = [](const reference_real& x) { return (pow(4 + 9 * x * x, reference_real(1.5)) - 8) / 27; };
    auto s_parabola = [](const reference_real& x) { return x * sqrt(1 + 4 * x * x) / 2 + asinh(2 * x) / 4; };
    auto s_cusp = [&](const reference_real& x) { return x >= a ? F(reference_real(a)) + F(x - a) : F(reference_real(a)) - F(a - x); };
    const auto p = reference_lengths_to(parabola, u), k = reference_lengths_to(cusp, u);
    ASSERT_EQ(p.size(), u.size());
    ASSERT_EQ(k.size(), u.size());
    const reference_real tol("1e-40");
    for (std::size_t i = 0; i < u.size(); ++i) {
        EXPECT_LE(abs(p[i] - s_parabola(reference_real(u[i]))), tol * s_parabola(1)) << "parabola, u = " << u[i];
        EXPECT_LE(abs(k[i] - s_cusp(reference_real(u[i]))), tol * s_cusp(1)) << "cusp, u = " << u[i];
    }
    const cubic<double, 3> c = bezier({0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 1});
    const auto r = reference_lengths_to(c, u);
    const reference_real L = checked_reference_arclength(c);
    for (std::size_t i = 0; i < u.size(); ++i)
        EXPECT_LE(abs(r[i] - reference_arclength_between(c, 0, reference_real(u[i]))), tol * L) << "u = " << u[i];
    EXPECT_THROW(reference_lengths_to(c, {0.5, 1.5}), std::domain_error);
    EXPECT_THROW(reference_lengths_to(c, {std::nan("")}), std::domain_error);
}

}  // namespace
}  // namespace arcbench
