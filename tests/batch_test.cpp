// batch_test: the batch engine equals the scalar code exactly, whatever the thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "arcbench/batch.hpp"
#include "test_support.hpp"

using namespace arcbench;

namespace {
std::vector<cubic<double, 3>> curve_set(std::size_t n) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> x(-1, 1);
    std::vector<cubic<double, 3>> out;
    for (const auto& h : test::hard_curves()) out.push_back(h.curve.segments[0]);
    cubic<double, 3> point;  // degenerate: a single point
    point.p[0] = {1, 2, 3};
    out.push_back(point);
    while (out.size() < n) {
        cubic<double, 3> c;
        for (auto& p : c.p)
            for (int d = 0; d < 3; ++d) p[d] = x(rng);
        out.push_back(c);
    }
    return out;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
}  // namespace

// Evaluation: every order, exactly the scalar cubic::evaluate, for batch sizes 0, 1 and 1001
// (not a multiple of any vector width), with 1 and 2 threads giving the same bits.
TEST(batch_test, evaluation_equals_scalar_exactly) {
    const auto curves = curve_set(37);
    const auto records = to_records(curves);
    for (std::size_t n : {0u, 1u, 1001u}) {
        std::vector<std::uint32_t> index(n);
        std::vector<double> u(n);
        for (std::size_t i = 0; i < n; ++i) index[i] = std::uint32_t(i % curves.size()), u[i] = double(i) / double(n);
        for (int order = 0; order <= 3; ++order) {
            std::vector<point_record<double>> one(n), two(n);
            batch_evaluate<double>(records, index, u, order, one, 1);
            batch_evaluate<double>(records, index, u, order, two, 2);
            EXPECT_TRUE(bitwise_equal(one, two));
            for (std::size_t i = 0; i < n; ++i) {
                const auto v = curves[index[i]].evaluate(u[i], order).derivative(order);
                EXPECT_EQ(one[i].x, v[0]);
                EXPECT_EQ(one[i].y, v[1]);
                EXPECT_EQ(one[i].z, v[2]);
            }
        }
    }
}

// Arclength: every method, exactly the scalar segment_arclength, degenerate curves included,
// identical with 1 and 2 threads.
TEST(batch_test, arclength_equals_scalar_exactly) {
    const auto curves = curve_set(101);
    const auto records = to_records(curves);
    for (auto m : {arclength_method::simpson, arclength_method::gauss, arclength_method::chord, arclength_method::chord_richardson,
                   arclength_method::gauss_legendre, arclength_method::gauss_legendre_bounded}) {
        arclength_options<double> o;
        o.method = m;
        o.n = 32;
        std::vector<scalar_result<double>> one(curves.size()), two(curves.size());
        batch_arclength<double>(records, o, one, 1);
        batch_arclength<double>(records, o, two, 2);
        EXPECT_TRUE(bitwise_equal(one, two)) << to_string(m);
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const auto r = segment_arclength(curves[i], o);
            EXPECT_EQ(one[i].value, r.value);
            EXPECT_EQ(one[i].error_estimate, r.error_estimate);
            EXPECT_EQ(one[i].evaluations, double(r.evaluations));
        }
    }
    std::vector<scalar_result<double>> none;
    batch_arclength<double>(std::span<const curve_record<double>>{}, arclength_options<double>{}, none, 2);
}

// Inversion: the same as the scalar inverse, identical with 1 and 2 threads, with either
// quadrature (on bounded panels the batch plans the first passes of 16 curves together).
TEST(batch_test, inversion_equals_scalar_exactly) {
    const auto curves = curve_set(64);
    const auto records = to_records(curves);
    for (auto q : {arclength_method::gauss, arclength_method::gauss_legendre_bounded})
    for (auto m : {inversion_method::bisection, inversion_method::newton, inversion_method::table, inversion_method::itp}) {
        inversion_options<double> o;
        o.method = m;
        o.quadrature = q;
        o.tol = {1e-10, 0};
        const batch_inverse<double> one_thread(records, o, 1), two_threads(records, o, 2);
        const std::size_t n = 333;
        std::vector<std::uint32_t> index(n);
        std::vector<double> s(n);
        for (std::size_t i = 0; i < n; ++i) {
            index[i] = std::uint32_t((i * 7) % curves.size());
            s[i] = one_thread.curve(index[i]).length() * double(i % 11) / 10.0;
        }
        std::vector<scalar_result<double>> a(n), b(n);
        one_thread.invert(index, s, a, m);
        two_threads.invert(index, s, b, m);
        EXPECT_TRUE(bitwise_equal(a, b)) << to_string(m);
        std::vector<arclength_inverse<double, 3>> scalar;
        for (const auto& c : curves) scalar.emplace_back(spline<double, 3>{{c}}, o);
        for (std::size_t c = 0; c < curves.size(); ++c) {
            EXPECT_EQ(one_thread.curve(c).length(), scalar[c].length()) << c;
            EXPECT_EQ(one_thread.curve(c).setup_evaluations(), scalar[c].setup_evaluations()) << c;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const auto r = scalar[index[i]](s[i]);
            EXPECT_EQ(a[i].value, r.U) << to_string(m) << " " << to_string(q) << " " << i;
            EXPECT_EQ(a[i].error_estimate, r.residual) << to_string(m) << " " << to_string(q) << " " << i;
        }
    }
}

// Bad queries and bad curves never leave an OpenMP region as an exception (which would end the
// program): a NaN s, or one outside [0, length] under the error policy, is status 2 with a NaN U,
// on 1 and 2 threads, and a NaN curve makes the constructor throw, naming the curve.
TEST(batch_test, inversion_flags_bad_queries_and_names_bad_curves) {
    auto records = to_records(curve_set(8));
    inversion_options<double> o;
    o.out_of_range = out_of_range_policy::error;
    for (int threads : {1, 2}) {
        const batch_inverse<double> inv(records, o, threads);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::vector<std::uint32_t> index = {0, 1, 2, 3, 4, 5};
        const std::vector<double> s = {nan, -1.0, inv.curve(2).length() * 2, 0.0, inv.curve(4).length() / 2, nan};
        std::vector<scalar_result<double>> out(s.size());
        inv.invert(index, s, out, inversion_method::newton);
        for (std::size_t i : {0u, 1u, 2u, 5u}) {
            EXPECT_TRUE(std::isnan(out[i].value)) << i;
            EXPECT_EQ(out[i].status, 2.0) << i;
        }
        for (std::size_t i : {3u, 4u}) {
            EXPECT_TRUE(std::isfinite(out[i].value)) << i;
            EXPECT_EQ(out[i].status, 0.0) << i;
        }
    }
    records[5].p[2][1] = std::numeric_limits<double>::quiet_NaN();
    try {
        const batch_inverse<double> inv(records, o, 2);
        ADD_FAILURE() << "a NaN curve was accepted";
    } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("curve 5"), std::string::npos) << e.what();
    }
}

// Options no curve can be measured with are rejected before the parallel loop (an exception
// inside it would end the program), with the method's own message.
TEST(batch_test, bad_arclength_options_throw_before_the_loop) {
    const auto records = to_records(curve_set(8));
    std::vector<scalar_result<double>> out(records.size());
    arclength_options<double> o;
    auto rejects = [&](arclength_method m, int n, int points) {
        o.method = m, o.n = n, o.rule_points = points;
        EXPECT_THROW(batch_arclength<double>(records, o, out, 2), std::invalid_argument) << to_string(m) << " " << n;
    };
    rejects(arclength_method::simpson, 7, 61);
    rejects(arclength_method::simpson_quartic, 0, 61);
    rejects(arclength_method::chord, -2, 61);
    rejects(arclength_method::chord_richardson, 9, 61);
    rejects(arclength_method::gauss, 64, 17);
}

// Cumulative tables: the same bits as the scalar cumulative_lengths with 1 and 2 threads, for
// every method; nondecreasing; the last entry within the tolerance of the segment's length; a
// NaN curve a row of NaN with status 2; wrong sizes rejected before any work.
TEST(batch_test, cumulative_tables_equal_scalar_exactly) {
    auto curves = curve_set(37);
    auto records = to_records(curves);
    records[11].p[3][0] = std::numeric_limits<double>::quiet_NaN();
    const int steps = 9;
    const std::size_t row = steps + 1;
    for (auto m : {arclength_method::simpson, arclength_method::simpson_quartic, arclength_method::gauss,
                   arclength_method::chord, arclength_method::chord_richardson}) {
        arclength_options<double> o;
        o.method = m;
        o.n = 8;
        std::vector<double> one(records.size() * row), two(records.size() * row), scalar(row);
        std::vector<scalar_result<double>> t1(records.size()), t2(records.size());
        batch_cumulative_lengths<double>(records, steps, o, one, t1, 1);
        batch_cumulative_lengths<double>(records, steps, o, two, t2, 2);
        EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0) << to_string(m);
        EXPECT_TRUE(bitwise_equal(t1, t2)) << to_string(m);
        for (std::size_t i = 0; i < records.size(); ++i) {
            if (i == 11) {
                EXPECT_EQ(t1[i].status, 2.0);
                for (std::size_t j = 0; j < row; ++j) EXPECT_TRUE(std::isnan(one[i * row + j]));
                continue;
            }
            const auto r = cumulative_lengths(curves[i], o, std::span<double>(scalar));
            EXPECT_EQ(std::memcmp(scalar.data(), one.data() + i * row, row * sizeof(double)), 0) << to_string(m) << " " << i;
            EXPECT_EQ(t1[i].value, r.value);
            EXPECT_EQ(one[i * row], 0.0);
            for (std::size_t j = 0; j + 1 < row; ++j) EXPECT_LE(one[i * row + j], one[i * row + j + 1]);
            if (m == arclength_method::gauss) {
                const double whole = segment_arclength(curves[i], o).value;
                EXPECT_NEAR(one[i * row + steps], whole, 4e-12 * whole) << i;
            }
        }
    }
    std::vector<double> small(5);
    std::vector<scalar_result<double>> totals(records.size());
    EXPECT_THROW(batch_cumulative_lengths<double>(records, steps, {}, small, totals, 2), std::invalid_argument);
    EXPECT_THROW(batch_cumulative_lengths<double>(records, 0, {}, small, totals, 2), std::invalid_argument);
}

// The shared layout: one curve record is the std430 block `dvec4 p[4]`.
TEST(batch_test, records_have_the_std430_layout) {
    const auto c = test::smooth_curve();
    const auto r = curve_record<double>::from(c);
    const double* lanes = &r.p[0][0];
    for (int k = 0; k < 4; ++k) {
        for (int d = 0; d < 3; ++d) EXPECT_EQ(lanes[4 * k + d], c.p[k][d]);
        EXPECT_EQ(lanes[4 * k + 3], 0.0);
    }
    EXPECT_EQ(r.to_cubic(), c);
}
