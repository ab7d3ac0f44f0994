// arclength_interpolant_test: the integrated Chebyshev interpolant of the speed on each panel,
// against the 50-digit reference: its truncation plus rounding bound holds at every point tried,
// the panels tile [0, 1] and meet their shares, and the parts of the bound are what the file
// comment says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <random>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/arclength_interpolant.hpp"
#include "arcbench/reference.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {
// h S^(x) at u, as a query computes it (inversion.hpp's solve_interpolant).
double interpolant_at(const arclength_interpolant<double>& a, const interpolant_panel<double>& q, double u) {
    const double* B = a.data.data() + q.first + (q.degree + 1);
    const double x = (u - q.c) * q.inv_h;
    double S, p;
    arclength_interpolant<double>::clenshaw_pair(a.data.data() + q.first, B, q.degree, x, S, p);
    return q.h * S;
}
}  // namespace

// On the adversarial curves (hairpins 1e-2 to 1e-8, cusps at non-dyadic parameters, near-cusps,
// random 3D and planar cubics) at absolute allowances 1e-4, 1e-8 and 1e-12 of the form's scale, every
// panel's h S^(x) is within truncation + rounding of the reference s(u) - s(a), at the panel's
// right end and at 4 random points; the truncation bounds meet their shares; the panels tile [0, 1].
TEST(arclength_interpolant_test, bound_holds_against_the_reference) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0, panels = 0, capped = 0;
    std::vector<double> ratios;    // error / bound, where the error is above 1e-30
    std::vector<double> rounding;  // sum of the rounding bounds / length / eps, per interpolant
    const auto curves = test::adversarial_curves(406);
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& nc = curves[i];
        const scaled_segment<double, 3> form(nc.c);
        const speed_function<double, 3> f(form.s);
        for (double allowed : {1e-4, 1e-8, 1e-12}) {
            arclength_interpolant<double> a;
            build_arclength_interpolant<double, 3>(f, allowed, a);
            capped += a.capped;
            double total_rounding = 0, length = 0;
            for (const auto& q : a.panels) total_rounding += q.rounding, length += q.length;
            if (length > 0) rounding.push_back(total_rounding / length / std::numeric_limits<double>::epsilon());
            ASSERT_FALSE(a.panels.empty()) << nc.name;
            EXPECT_EQ(a.panels.front().a, 0.0);
            EXPECT_EQ(a.panels.back().b, 1.0);
            for (std::size_t k = 0; k < a.panels.size(); ++k) {
                const auto& q = a.panels[k];
                if (k > 0) {
                    EXPECT_EQ(q.a, a.panels[k - 1].b) << nc.name;
                }
                if (!a.capped) {
                    EXPECT_LE(q.truncation, allowed * (q.b - q.a)) << nc.name;
                }
                std::vector<double> us = {q.b};
                for (int j = 0; j < 4; ++j) us.push_back(q.a + (q.b - q.a) * unit(rng));
                for (double u : us) {
                    const double err = std::fabs(double(reference_arclength_between(form.s, q.a, reference_real(u)) - reference_real(interpolant_at(a, q, u))));
                    const double bound = q.truncation + q.rounding;
                    EXPECT_LE(err, bound) << nc.name << " allowed " << allowed << " panel [" << q.a << ", " << q.b << "] degree " << q.degree
                                          << " u " << u;
                    if (err > 1e-30) ratios.push_back(err / bound);
                    ++checked;
                }
                // The length is the value at the right end, as a query sees it.
                EXPECT_EQ(q.length, a.data[q.first + std::size_t(q.degree + 1) + std::size_t(q.degree + 2) + std::size_t(q.degree)]);
                ++panels;
            }
        }
    }
    std::sort(ratios.begin(), ratios.end());
    std::sort(rounding.begin(), rounding.end());
    std::printf("rounding bound / length: %.0f to %.0f eps, median %.0f\n", rounding.front(), rounding.back(), rounding[rounding.size() / 2]);
    std::printf("%d points on %d panels (%d interpolants capped); error / bound: median %.3g, max %.3g\n", checked, panels, capped,
                ratios.empty() ? 0.0 : ratios[ratios.size() / 2], ratios.empty() ? 0.0 : ratios.back());
    EXPECT_EQ(capped, 0);
}

// The tables behind the bound: C_m >= max |int_(-1)^x T_m| (sampled finely), and
// Lambda_N >= the Lebesgue function of the N + 1 Chebyshev points at every sample point.
TEST(arclength_interpolant_test, tables_bound_what_they_stand_for) {
    const auto& t = detail::chebyshev_table<double>();
    for (int m = 0; m <= 2 * interpolant_max_degree + 1; ++m) {
        double worst = 0;
        for (int i = 0; i <= 4000; ++i) {
            const double x = -1 + i / 2000.0;
            // int_(-1)^x T_m = int_0^acos(x)... by the antiderivatives of the file comment.
            const double th = std::acos(x);
            double v;
            if (m == 0) v = x + 1;
            else if (m == 1) v = (x * x - 1) / 2;
            else {
                auto F = [&](double theta) { return std::cos((m + 1) * theta) / (2.0 * (m + 1)) - std::cos((m - 1) * theta) / (2.0 * (m - 1)); };
                v = F(th) - F(M_PI);
            }
            worst = std::max(worst, std::fabs(v));
        }
        EXPECT_GE(t.C[std::size_t(m)], worst) << "C_" << m;
        EXPECT_LE(t.C[std::size_t(m)], 1.25 * worst + 1e-3) << "C_" << m << " is not far above what it bounds";
    }
    for (int N : interpolant_degrees) {
        double worst = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double x = -1 + i / 1000.0;
            // The Lebesgue function: sum_j |l_j(x)| by the barycentric weights (-1)^j, halved at the ends.
            double num = 0, den = 0;
            bool at_node = false;
            for (int j = 0; j <= N; ++j) {
                const double xj = std::cos(j * M_PI / N);
                if (x == xj) at_node = true;
                const double w = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == N) ? 0.5 : 1.0);
                num += std::fabs(w / (x - xj)), den += w / (x - xj);
            }
            if (!at_node) worst = std::max(worst, num / std::fabs(den));
        }
        EXPECT_GE(t.lebesgue[std::size_t(N)], worst) << "Lambda_" << N;
    }
}

// Float: the same bound at the allowances 1e-3 and 1e-5 of the form's scale, against the reference.
TEST(arclength_interpolant_test, bound_holds_in_float) {
    int checked = 0;
    const auto curves = test::adversarial_curves(407);
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& nc = curves[i];
        const cubic<float, 3> cf = nc.c.cast<float>();
        const scaled_segment<float, 3> form(cf);
        const speed_function<float, 3> f(form.s);
        const cubic<double, 3> c = form.s.cast<double>();
        for (float allowed : {1e-3f, 1e-5f}) {
            arclength_interpolant<float> a;
            build_arclength_interpolant<float, 3>(f, allowed, a);
            for (const auto& q : a.panels) {
                for (float u : {q.b, q.a + (q.b - q.a) * 0.37f}) {
                    const float* B = a.data.data() + q.first + (q.degree + 1);
                    float S, p;
                    arclength_interpolant<float>::clenshaw_pair(a.data.data() + q.first, B, q.degree, (u - q.c) * q.inv_h, S, p);
                    const double err = std::fabs(double(reference_arclength_between(c, double(q.a), reference_real(double(u))) - reference_real(double(q.h * S))));
                    EXPECT_LE(err, double(q.truncation) + double(q.rounding)) << nc.name << " allowed " << allowed << " degree " << q.degree;
                    ++checked;
                }
            }
        }
    }
    std::printf("%d float points checked\n", checked);
}
