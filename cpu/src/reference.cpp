// reference.cpp: see reference.hpp.
#include "arcbench/reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <vector>
#include <sstream>
#include <stdexcept>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>

#include "arcbench/speed_minima.hpp"
#include "arcbench/speed_singularities.hpp"

namespace arcbench {
namespace {

using key_type = std::array<double, 14>;

// Both rules are asked for 1e-45 relative: five digits beyond the 40 the tests require, and five
// below the 50 digits of the type, which leaves room for the rounding of the sums.
const reference_real requested_tolerance("1e-45");
// Gauss-Kronrod depth: the interior cusp of the hard set needs intervals of about 1e-17 next to
// its speed minimum, depth 55 (seen in a trace of the driver while developing it); 60 leaves a
// margin, and the roundoff floor of the driver keeps the work bounded at any depth.
constexpr unsigned gauss_kronrod_depth = 60;

struct cache_state {
    std::mutex mutex;
    std::map<key_type, reference_length> entries;
    std::string file;
};

cache_state& cache() {
    static cache_state c;
    return c;
}

key_type make_key(const cubic<double, 3>& c, double a, double b) {
    key_type k{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 3; ++d) k[n++] = c.p[i][d];
    k[12] = a;
    k[13] = b;
    return k;
}

struct pieces {
    std::array<reference_real, 8> knots;
    int count = 0;  // number of pieces; knots[0..count]
};

// Split points: the speed minima (in 50 digits), and the real parts of the speed's complex
// singularities (speed_singularities.hpp, found from the double curve) that lie within a tenth of
// the interval's width of the real axis.  A singularity that close to the inside of a piece
// defeats tanh-sinh, whose nodes cluster at the ends only (seen on a hairpin with legs 1e-8
// apart, whose speed minimum the minima search misses); at an end of a piece it is harmless.
pieces split_at_minima(const cubic<reference_real, 3>& c, const reference_real& a, const reference_real& b) {
    std::array<reference_real, 2> m;
    const int n = speed_minima(c, a, b, m);
    std::vector<reference_real> inside(m.begin(), m.begin() + n);
    double d1[3], d2[3], d3[3];
    for (int d = 0; d < 3; ++d) {
        d1[d] = static_cast<double>(c.p[1][d]);
        d2[d] = 2 * static_cast<double>(c.p[2][d]);
        d3[d] = 3 * static_cast<double>(c.p[3][d]);
    }
    const speed_singularities<double> s = find_speed_singularities<double, 3>(d1, d2, d3);
    const double width = static_cast<double>(b - a);
    for (int k = 0; k < 4; ++k) {
        if (s.radius[k] < 0 || !(std::fabs(s.im[k]) < 0.1 * width) || s.im[k] < 0) continue;
        const reference_real x(s.re[k]);
        // A minimum already next to the singularity (within a few times its distance from the
        // axis, plus the uncertainty of the double zero) is the better split point: a second
        // knot a rounding error away would leave a piece ending near, not at, the singularity,
        // which costs tanh-sinh deep levels (seconds instead of milliseconds on the hard set's
        // collinear backtrack: docs/performance.md).
        const reference_real near_enough(4 * s.im[k] + s.radius[k] + 64 * std::numeric_limits<double>::epsilon());
        bool has_minimum = false;
        for (int i = 0; i < n; ++i) has_minimum = has_minimum || abs(m[i] - x) <= near_enough;
        if (!has_minimum && x > a && x < b) inside.push_back(x);
    }
    std::sort(inside.begin(), inside.end());
    pieces p;
    p.knots[0] = a;
    for (const auto& x : inside)
        if (x > p.knots[p.count] && p.count + 2 < int(p.knots.size())) p.knots[++p.count] = x;
    p.knots[++p.count] = b;
    return p;
}

// One per thread: integrate() extends the rule's abscissa tables lazily, so it is not const.
boost::math::quadrature::tanh_sinh<reference_real>& tanh_sinh_rule() {
    thread_local boost::math::quadrature::tanh_sinh<reference_real> rule(15);
    return rule;
}

// Adaptive bisection driving Boost's non-adaptive 61-point Gauss-Kronrod rule.  Boost's own
// adaptive driver halves its absolute tolerance at every level and so, once the tolerance falls
// below the 50-digit roundoff of a deep interval, splits every interval down to its maximum
// depth (work that grows like 2^depth on the d = 1e-6 Pythagorean-hodograph cubic:
// docs/performance.md).  This driver gives each interval a share of the tolerance in
// proportion to its width, and accepts an interval whose estimate is at its roundoff floor:
// 100 ulps of its L1 norm plus 100 ulps of C (b - a), where C = |p1| + 2|p2| + 3|p3| bounds the
// size of the terms of Q', whose cancellation near a cusp makes the absolute error of the speed
// about eps C rather than eps |Q'|.  The work then stays linear in the depth.
// Note: Boost 1.74's gauss_kronrod reports the error estimate of the rule mapped to [-1, 1],
// not multiplied by the half-width (gauss_kronrod.hpp, recursive_adaptive_integrate), so on an
// interval of width w its estimate is 2/w times too large: a second reason why its adaptive
// driver recurses to the maximum depth at tight tolerances.  The driver here rescales it.
struct gauss_kronrod_61_driver {
    const cubic<reference_real, 3>& c;
    reference_real tolerance_per_width;
    reference_real term_size;  // C above
    std::size_t* evaluations;

    reference_real operator()(const reference_real& a, const reference_real& b, unsigned depth) const {
        using gk = boost::math::quadrature::gauss_kronrod<reference_real, 61>;
        static const reference_real floor_ulps = 100 * std::numeric_limits<reference_real>::epsilon();
        reference_real error, l1;
        const reference_real v = gk::integrate([&](const reference_real& u) { return c.speed(u); }, a, b, 0, 0, &error, &l1);
        if (evaluations) *evaluations += 61;
        const reference_real width = b - a;
        error *= width / 2;  // Boost 1.74 returns the estimate of the rule on [-1, 1], unscaled
        if (error <= tolerance_per_width * width || error <= floor_ulps * (l1 + term_size * width) || depth == 0) return v;
        const reference_real mid = (a + b) / 2;
        return (*this)(a, mid, depth - 1) + (*this)(mid, b, depth - 1);
    }
};

reference_real gauss_kronrod_length(const cubic<reference_real, 3>& c, const pieces& p, std::size_t* evaluations = nullptr) {
    using gk = boost::math::quadrature::gauss_kronrod<reference_real, 61>;
    reference_real term_size = 0;
    for (int k = 1; k < 4; ++k)
        for (int d = 0; d < 3; ++d) term_size += k * abs(c.p[k][d]);
    reference_real total = 0;
    for (int i = 0; i < p.count; ++i) {
        const reference_real a = p.knots[i], b = p.knots[i + 1];
        if (!(b > a)) continue;
        reference_real error, l1;
        const reference_real first = gk::integrate([&](const reference_real& u) { return c.speed(u); }, a, b, 0, 0, &error, &l1);
        const gauss_kronrod_61_driver drive{c, requested_tolerance * abs(first) / 10 / (b - a), term_size, evaluations};
        total += drive(a, b, gauss_kronrod_depth);
    }
    return total;
}

reference_real tanh_sinh_length(const cubic<reference_real, 3>& c, const pieces& p, std::size_t* evaluations) {
    reference_real total = 0;
    for (int i = 0; i < p.count; ++i) {
        if (!(p.knots[i + 1] > p.knots[i])) continue;
        reference_real error, l1;
        std::size_t levels = 0;
        total += tanh_sinh_rule().integrate([&](const reference_real& u) { ++*evaluations; return c.speed(u); }, p.knots[i],
                                            p.knots[i + 1], requested_tolerance, &error, &l1, &levels);
    }
    return total;
}

double agreement(const reference_real& gauss_kronrod, const reference_real& tanh_sinh) {
    const reference_real diff = abs(gauss_kronrod - tanh_sinh);
    if (diff == 0 || gauss_kronrod == 0) return 50;
    return std::min(50.0, static_cast<double>(-log10(diff / abs(gauss_kronrod))));
}

std::string hex(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", x);
    return buf;
}

reference_length compute(const cubic<double, 3>& c, double a, double b) {
    reference_length r;
    const auto cr = c.cast<reference_real>();
    if (c.is_point() || !(b > a)) {
        r.agreement_digits = 50;
        return r;
    }
    const auto p = split_at_minima(cr, reference_real(a), reference_real(b));
    r.gauss_kronrod_value = gauss_kronrod_length(cr, p, &r.evaluations);
    r.tanh_sinh_value = tanh_sinh_length(cr, p, &r.evaluations);
    r.value = r.gauss_kronrod_value;
    r.agreement_digits = agreement(r.gauss_kronrod_value, r.tanh_sinh_value);
    return r;
}

// FNV-1a (64 bits) of a line's text: detects a line altered after it was written.
std::uint64_t checksum(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char ch : text) {
        h ^= ch;
        h *= 1099511628211ull;
    }
    return h;
}

std::string entry_text(const key_type& k, const reference_length& r) {
    std::ostringstream out;
    for (double x : k) out << hex(x) << ' ';
    out << to_string(r.value, 50) << ' ' << to_string(r.gauss_kronrod_value, 50) << ' ' << to_string(r.tanh_sinh_value, 50) << ' '
        << r.agreement_digits << ' ' << r.evaluations;
    return out.str();
}

const std::string& cache_header() {
    static const std::string h = std::string("# ") + reference_version;
    return h;
}

std::string describe(const cubic<double, 3>& c, double a, double b) {
    std::ostringstream os;
    os.precision(17);
    os << "the cubic with coefficients";
    for (const auto& p : c.p) os << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    os << " on [" << a << ", " << b << "]";
    return os.str();
}

void append_to_file(const std::string& file, const key_type& k, const reference_length& r) {
    std::ofstream out(file, std::ios::app);
    const std::string text = entry_text(k, r);
    out << text << ' ' << std::hex << checksum(text) << '\n';
}

}  // namespace

std::string to_string(const reference_real& x, int digits) {
    std::ostringstream os;
    os.precision(digits);
    os << x;
    return os.str();
}

void set_reference_cache_file(const std::string& path) {
    auto& c = cache();
    std::lock_guard lock(c.mutex);
    c.file = path;
    c.entries.clear();
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line) || line != cache_header()) {
        // Absent, empty, or of another reference version: set an old file aside, start anew.
        in.close();
        std::error_code ec;
        if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0)
            std::filesystem::rename(path, path + ".stale", ec);
        std::ofstream(path, std::ios::trunc) << cache_header() << '\n';
        return;
    }
    std::map<key_type, std::string> seen;  // the text of each key's valid entry
    std::set<key_type> conflicting;
    while (std::getline(in, line)) {
        std::istringstream is(line);
        key_type k{};
        std::string tok;
        bool ok = true;
        for (auto& x : k) {
            char* end_ = nullptr;
            if (!(is >> tok)) { ok = false; break; }
            x = std::strtod(tok.c_str(), &end_);
            ok = ok && end_ == tok.c_str() + tok.size() && std::isfinite(x);
        }
        std::string v, g, t, sum;
        double digits = 0;
        std::size_t evaluations = 0;
        if (!ok || !(is >> v >> g >> t >> digits >> evaluations >> sum)) continue;  // torn or corrupt
        reference_length r;
        try {
            r.value = reference_real(v);
            r.gauss_kronrod_value = reference_real(g);
            r.tanh_sinh_value = reference_real(t);
        } catch (const std::exception&) {
            continue;
        }
        r.agreement_digits = digits;
        r.evaluations = evaluations;
        const std::string text = entry_text(k, r);
        std::ostringstream expected;
        expected << std::hex << checksum(text);
        const bool valid = sum == expected.str() && text == line.substr(0, text.size()) && r.value == r.gauss_kronrod_value &&
                           boost::multiprecision::isfinite(r.value) && r.value >= 0 &&
                           std::fabs(agreement(r.gauss_kronrod_value, r.tanh_sinh_value) - digits) < 1e-3 &&
                           digits >= minimum_agreement_digits;
        if (!valid) continue;
        auto [it, fresh] = seen.emplace(k, text);
        if (!fresh && it->second != text) conflicting.insert(k);
        if (fresh) c.entries.emplace(k, r);
    }
    for (const auto& k : conflicting) c.entries.erase(k);
}

reference_length reference_arclength(const cubic<double, 3>& c, double a, double b) {
    if (!(a >= 0 && a <= b && b <= 1)) throw std::domain_error("reference arclength needs 0 <= a <= b <= 1");
    const key_type k = make_key(c, a, b);
    auto& state = cache();
    {
        std::lock_guard lock(state.mutex);
        auto it = state.entries.find(k);
        if (it != state.entries.end()) return it->second;
    }
    reference_length r = compute(c, a, b);
    std::lock_guard lock(state.mutex);
    if (state.entries.emplace(k, r).second && !state.file.empty()) append_to_file(state.file, k, r);
    return r;
}

reference_real checked_reference_arclength(const cubic<double, 3>& c, double a, double b) {
    const reference_length r = reference_arclength(c, a, b);
    if (!(r.agreement_digits >= minimum_agreement_digits))
        throw reference_error("the 50-digit reference of " + describe(c, a, b) + " is not trustworthy: its two rules agree to " +
                              std::to_string(r.agreement_digits) + " digits, fewer than " +
                              std::to_string(int(minimum_agreement_digits)));
    return r.value;
}

reference_real reference_arclength_between(const cubic<double, 3>& c, const reference_real& a, const reference_real& b) {
    if (c.is_point() || !(b > a)) return 0;
    const auto cr = c.cast<reference_real>();
    return gauss_kronrod_length(cr, split_at_minima(cr, a, b));
}

std::vector<reference_real> reference_lengths_to(const cubic<double, 3>& c, const std::vector<double>& u) {
    for (double x : u)
        if (!(x >= 0 && x <= 1)) throw std::domain_error("reference_lengths_to needs every u in [0, 1]");
    std::vector<reference_real> out(u.size());
    if (c.is_point() || u.empty()) return out;
    const reference_real length = checked_reference_arclength(c);
    const auto cr = c.cast<reference_real>();
    // The knots: the whole curve's split points, then every distinct u, in order.
    const pieces p = split_at_minima(cr, reference_real(0), reference_real(1));
    std::vector<reference_real> knots(p.knots.begin(), p.knots.begin() + p.count + 1);
    for (double x : u) knots.emplace_back(x);
    std::sort(knots.begin(), knots.end());
    knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    reference_real term_size = 0;
    for (int k = 1; k < 4; ++k)
        for (int d = 0; d < 3; ++d) term_size += k * abs(c.p[k][d]);
    // The whole length's tolerance shared in proportion to width, as gauss_kronrod_length does.
    const gauss_kronrod_61_driver drive{cr, requested_tolerance * length / 10, term_size, nullptr};
    std::vector<reference_real> at(knots.size());
    for (std::size_t i = 1; i < knots.size(); ++i) at[i] = at[i - 1] + drive(knots[i - 1], knots[i], gauss_kronrod_depth);
    for (std::size_t i = 0; i < u.size(); ++i)
        out[i] = at[std::size_t(std::lower_bound(knots.begin(), knots.end(), reference_real(u[i])) - knots.begin())];
    return out;
}

reference_real reference_spline_length(const spline<double, 3>& s) {
    reference_real total = 0;
    for (const auto& seg : s.segments) total += checked_reference_arclength(seg);
    return total;
}

reference_real reference_spline_length_between(const spline<double, 3>& s, const reference_real& U0, const reference_real& U1) {
    if (U1 < U0) return -reference_spline_length_between(s, U1, U0);
    const std::size_t n = s.size();
    if (n == 0) return 0;
    // Segment i covers [i, i + 1]; U = n belongs to the last one.
    auto segment_of = [&](const reference_real& U) {
        const reference_real f = floor(U);
        std::size_t i = f <= 0 ? 0 : static_cast<std::size_t>(f);
        return std::min(i, n - 1);
    };
    const std::size_t i0 = segment_of(U0), i1 = segment_of(U1);
    const reference_real u0 = U0 - reference_real(i0), u1 = U1 - reference_real(i1);
    // The partial pieces by the Gauss-Kronrod rule alone: tanh-sinh on every short piece as well
    // kept tests/experiments/inversion.toml running for over 5 minutes instead of 13 s; whole
    // segments are checked.
    if (i0 == i1) return reference_arclength_between(s.segments[i0], u0, u1);
    reference_real total = reference_arclength_between(s.segments[i0], u0, 1);
    for (std::size_t i = i0 + 1; i < i1; ++i) total += checked_reference_arclength(s.segments[i]);
    return total + reference_arclength_between(s.segments[i1], 0, u1);
}

reference_real reference_inverse(const cubic<double, 3>& c, const reference_real& target) {
    const reference_real length = reference_arclength(c).value;
    if (target <= 0 || length == 0) return 0;
    if (target >= length) return 1;
    const auto cr = c.cast<reference_real>();
    // Incremental: each evaluation integrates from the last point it was asked about.
    reference_real last_u = 0, last_s = 0;
    auto f = [&](const reference_real& u) {
        const reference_real s = last_s + (u >= last_u ? reference_arclength_between(c, last_u, u)
                                                       : -reference_arclength_between(c, u, last_u));
        last_u = u;
        last_s = s;
        return std::make_pair(reference_real(s - target), reference_real(cr.speed(u)));
    };
    std::uintmax_t iterations = 200;
    const reference_real guess = target / length;
    // 150 bits, about 45 digits.
    return boost::math::tools::newton_raphson_iterate(f, guess, reference_real(0), reference_real(1), 150, iterations);
}

reference_real reference_spline_inverse(const spline<double, 3>& s, const reference_real& target) {
    reference_real before = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const reference_real len = reference_arclength(s.segments[i]).value;
        if (target <= before + len || i + 1 == s.size())
            return reference_real(i) + reference_inverse(s.segments[i], target - before);
        before += len;
    }
    return 0;
}

}  // namespace arcbench
