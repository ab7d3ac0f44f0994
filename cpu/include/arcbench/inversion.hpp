// inversion.hpp: the parameter at a given distance along a curve, s -> U with s(U) = s.
//
//   F(u) = s(u) - s,  F'(u) = |Q'(u)| >= 0,
// so F is nondecreasing and has a root in any bracket [lo, hi] with F(lo) <= 0 <= F(hi)
// (seed, "Arclength computation (continued)": s(u) is not invertible in closed form; binary
// search for an interval u, u' with s(u) < s < s(u'), then interpolate between them).
//
// Methods:
//   bisection  the seed's binary search on the exact arclength: the bracket starts as the whole
//              segment and is halved, each half-step integrating only [lo, mid], until
//              s(hi) - s(lo) is within the tolerance; then linear interpolation between lo and hi.
//   newton     u <- u - F(u) / |Q'(u)|, started from the table's interpolated guess, always kept
//              inside a bracket from the table and shrunk at every step; a step that would leave
//              the bracket (or a speed of zero) is replaced by bisection.  Each iteration
//              integrates only the piece between the previous and the new u.
//   itp        the ITP method (Oliveira and Takahashi, "An Enhancement of the Bisection Method
//              Average Performance Preserving Minmax Optimality", ACM TOMS 47(1), 2020), as kurbo's
//              inv_arclen uses it: in the table's bracket, each step interpolates (regula falsi),
//              truncates toward the midpoint by kappa1 w^kappa2 and projects into the minmax
//              interval around it (kappa1 = 0.2 / w0, kappa2 = 2, n0 = 1, the paper's choices),
//              with epsilon = T / (4 sup |Q'|), so a bracket of width 2 epsilon holds |F| <= T/2;
//              each F(x) integrates only the piece from the nearer end of the bracket; stops, like
//              Newton, when |F| <= T/2.  CPU only.
//   table      what most engines do: a table of (u_j, s_j) per segment, binary search on s_j and
//              linear interpolation.  Its residual is bounded by h^2/8 max|s''(u)| with h = 1/M
//              and |s''| = |Q'.Q''| / |Q'| <= |Q''| (linear interpolation error, e.g. Davis,
//              "Interpolation and Approximation", 1963, th. 3.1.1); M is chosen from that bound to
//              meet the tolerance, capped at max_table_size (when capped, met_tolerance says so).
//   wang-table the chord table of Skia's and Rive's contour measures: per segment, Wang's count of
//              chords (chord_sum.hpp) for the flatness f = max(abs, rel * the segment's control
//              polygon length), as chord-wang does, capped at max_table_size; the cumulative chord
//              lengths at u_j = j / n_i (chord_sum's chords), binary search and linear interpolation.  No quadrature
//              at all: the table's length is the polygon's, short of L by the chords' deficit.
//              Its tolerance is that flatness, not a distance: met_tolerance says the flatness was
//              reached (the count was not capped); the residual is an estimate, not a bound: the
//              chord sums' deficit estimates (C_n - C_(n/2)) / 3 summed over the segments up to
//              the answer's.  CPU only.
//   chebyshev  no quadrature at query time: the set-up builds each segment's
//              arclength_interpolant (arclength_interpolant.hpp: panels from the speed's zeros, on
//              each the speed interpolated at Chebyshev points and integrated exactly, with proven
//              truncation and rounding bounds); a query finds its panel by binary search on the
//              panels' cumulative lengths and its node interval in the panel by another, guesses
//              by inverse cubic Hermite interpolation of the node values and slopes, and runs
//              Newton's method on the panel's polynomial, bracketed by the panel (a step that
//              would leave the bracket is replaced by bisection, as in newton).  The set-up's
//              bounds summed over every panel (each panel's truncation within its share of T/4)
//              plus the rounding of the cumulative sums make R; the residual reported is
//              |F| (1 + u) + R, a bound on the true distance error; Newton stops at |F| <= T/2,
//              or lower where R is above T/2 so that the bound meets T (but not below T/4), and
//              met_tolerance says the bound is at most T.  Speed evaluations happen only in
//              the set-up (a query reports 0).  CPU only.
//
// On bounded panels (quadrature gauss-legendre-bounded, for newton, bisection and itp): the node
// table is each segment's bounded Gauss-Legendre plan (gauss_legendre.hpp), its panels' ends the
// nodes, so the set-up integrates each panel once, at its own order; a query's bracket is its
// panel, Newton's guess comes from the panel's partial lengths at its eighths, interpolated from
// the speeds already computed at its nodes (guess_in_panel, gauss_legendre_pieces.hpp), and every
// piece is integrated on the panel's zero-free Bernstein ellipse, which the piece inherits
// (piece_gauss_legendre: the least order whose bound meets the piece's share, with no plan of its
// own; a short piece takes two or three nodes).  Newton's first piece runs from the bracket's
// nearer end (from the end without a zero where the panel has one at an end), and a step whose
// Taylor remainder bound is within T/2 is taken without a piece:
//   |s(u + D) - s| <= |F(u) + f(u) D| + sup |Q''| D^2 / 2,
// f being Lipschitz with constant sup |Q''|, plus the rounding of the computed speed, of F + f D
// and of D; that bound is then the answer's residual.  Where it is not within T/2, the
// second-order step D = D1 - f' D1^2 / (2 f) (D1 = -F / f, f' = Q'.Q'' / f at the same point:
// Halley's correction of Newton's step) is taken without a piece where
//   |s(u + D) - s| <= |F(u) + f(u) D + f'(u) D^2 / 2| + sup |f''| |D|^3 / 6,
//   |f''| = |(|Q''|^2 - f'^2 + Q'.Q''') / f| <= |Q''|^2 / f + |Q'''|,
// with f bounded below on the step by f(u) - sup |Q''| |D| (the step is refused where that is not
// positive), plus the rounding of the speed, of f' and of the model, is within T/2; that bound is
// then the residual.  For 1e-12 of a curve of unit size the first needs the guess within about
// 1e-6 (sup |Q''| D^2 / 2 <= T/2), the second within about 1e-4 (|D|^3 / 6 times |f''| <= T/2);
// the partials' guess is usually within the second, so that most queries end on their first
// step (inversion_test.steps_without_a_piece_bound_their_answers counts them), saving a piece
// and an iteration.
//
// Splines: the segment is found by binary search on the cumulative table at the keys, the
// inversion is local, and the result is the global U = segment + u.
//
// Error budget, for an absolute tolerance T on the distance (T = max(abs, rel * L)):
//   the tables (cumulative lengths at the keys and at the sub-nodes): at most T/8 in all, each
//   of the n M sub-intervals integrated to T / (8 n M);  the pieces that an iteration adds: at
//   most T/8 in all, each integrated to T / (8 max_iterations);  the root: |F(U)| <= T/2 as
//   computed.  So |s_true(U) - s| <= T, which inversion_test checks against the 50-digit inverse.
//   Where an integral misses its share (near a cusp the rounding bound alone can exceed it), the
//   error estimates themselves bound the error: met_tolerance also needs |F| plus the estimates
//   of the node integrals up to the end of the answer's segment plus those of its own pieces to
//   be at most T, a bound on |s_true(U) - s| (the table: its interpolation bound plus the
//   nodes'; at s = L, the nodes' alone).  Within their shares the estimates sum to at most T/8
//   and 65 T/512, so this rejects no answer the budget above admits.
//
// On bounded panels the tables are the panels' lengths, each segment planned to max(abs / 8n, rel
// / 8 of its length), so at most T/8 in all; each piece takes T/16 per panel width (so Newton's
// pieces, which cover their panel about once, about T/16); the root |F| <= T/2 as computed or
// bounded.  met_tolerance checks the sum of the estimates as above.
//
// Termination: at most max_iterations (64 by default: more than the 53 halvings that take any
// bracket in [0, 1] below the spacing of doubles); a bracket that cannot be split any more ends
// the loop too, so a tolerance below what doubles resolve still terminates (met_tolerance false).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "arcbench/arclength.hpp"
#include "arcbench/arclength_interpolant.hpp"
#include "arcbench/gauss_legendre_pieces.hpp"

namespace arcbench {

enum class inversion_method {
    bisection = ARCBENCH_INVERSION_BISECTION,
    newton = ARCBENCH_INVERSION_NEWTON,
    table = ARCBENCH_INVERSION_TABLE,
    itp = ARCBENCH_INVERSION_ITP,
    wang_table = ARCBENCH_INVERSION_WANG_TABLE,
    chebyshev = ARCBENCH_INVERSION_CHEBYSHEV,
};

inline std::string_view to_string(inversion_method m) {
    switch (m) {
        case inversion_method::bisection: return "bisection";
        case inversion_method::newton: return "newton";
        case inversion_method::itp: return "itp";
        case inversion_method::wang_table: return "wang-table";
        case inversion_method::chebyshev: return "chebyshev";
        default: return "table";
    }
}

inline constexpr std::array<inversion_method, 6> inversion_methods = {inversion_method::bisection, inversion_method::newton,
                                                                     inversion_method::table,     inversion_method::itp,
                                                                     inversion_method::wang_table, inversion_method::chebyshev};

// Whether the Vulkan backend has the method's GLSL twin (shaders/inverse.comp).
inline bool has_gpu_twin(inversion_method m) {
    return m != inversion_method::itp && m != inversion_method::wang_table && m != inversion_method::chebyshev;
}

// Whether the method answers only from a set-up of its own (the others share theirs).
inline bool has_own_setup(inversion_method m) { return m == inversion_method::wang_table || m == inversion_method::chebyshev; }

// Whether inversion_options::quadrature decides how the method integrates (its set-up's lengths
// and its pieces); wang-table and chebyshev integrate nothing by quadrature.
inline bool takes_quadrature(inversion_method m) { return !has_own_setup(m); }

inline inversion_method parse_inversion_method(std::string_view s) {
    for (auto m : inversion_methods)
        if (s == to_string(m)) return m;
    std::string known;
    for (std::size_t i = 0; i < inversion_methods.size(); ++i)
        known += std::string(i == 0 ? "" : i + 1 == inversion_methods.size() ? " or " : ", ") + std::string(to_string(inversion_methods[i]));
    throw std::invalid_argument("unknown inversion method '" + std::string(s) + "' (expected " + known + ")");
}

enum class out_of_range_policy { clamp, error };

// "clamp" or "error"; throws std::invalid_argument for anything else.
inline out_of_range_policy parse_out_of_range(std::string_view s) {
    if (s == "clamp") return out_of_range_policy::clamp;
    if (s == "error") return out_of_range_policy::error;
    throw std::invalid_argument("expected clamp or error, got '" + std::string(s) + "'");
}

// Defaults: 1e-12 relative (the accuracy the benchmarks compare at); Newton's starting table of
// 16 intervals per segment (enough for a guess within the quadratic basin of a smooth cubic,
// where Newton then needs 2 to 4 steps: inversion_test measures the counts).
template <class Real>
struct inversion_options {
    inversion_method method = inversion_method::newton;
    tolerance<Real> tol{Real(1e-12), Real(0)};
    out_of_range_policy out_of_range = out_of_range_policy::clamp;
    int newton_table_size = 16;
    int max_table_size = 1 << 16;
    int max_iterations = 64;
    // How the lengths, the node tables and the pieces are integrated: adaptive Gauss-Kronrod
    // (gauss) or bounded Gauss-Legendre (gauss_legendre_bounded), each to the budgets of the file
    // comment; no other method.
    arclength_method quadrature = arclength_method::gauss;
};

template <class Real>
struct inversion_result {
    Real U{0};               // global parameter
    Real s{0};               // the distance actually inverted (after clamping)
    Real residual{0};        // |s(U) - s| as computed (for table: the a-priori bound)
    int iterations = 0;           // -1: not counted (the Vulkan engine's answers)
    std::size_t evaluations = 0;  // speed evaluations of this query (table: 0, its cost is set-up)
    bool clamped = false;
    bool met_tolerance = true;
    bool invalid_input = false;  // batch results only: a NaN s, or one outside [0, L] under the
                                 // error policy (U is then NaN)
};

// A result's status as the CLI and the Python module report it: ok, clamped or
// tolerance_not_met.
template <class Real>
const char* status_word(const inversion_result<Real>& r) {
    return r.clamped ? "clamped" : r.met_tolerance ? "ok" : "tolerance_not_met";
}

template <class Real, int Dim>
class arclength_inverse {
public:
    arclength_inverse(spline<Real, Dim> curve, const inversion_options<Real>& options)
        : arclength_inverse(std::move(curve), options, unfactored) {
        for (auto& p : pieces_) p.f.zeros = find_speed_zeros<Real, Dim>(p.f.d1, p.f.d2, p.f.d3);
        complete();
    }

    // In two steps, for a batch that factors the speeds of many curves at once
    // (find_speed_zeros_of, the same bits as one at a time): this constructor leaves every
    // segment's speed unfactored (unfactored_speeds), and complete() then makes the set-up.
    struct unfactored_t {};
    static constexpr unfactored_t unfactored{};
    arclength_inverse(spline<Real, Dim> curve, const inversion_options<Real>& options, unfactored_t)
        : original_(std::move(curve)), options_(options) {
        if (original_.size() == 0) throw std::invalid_argument("cannot invert an empty spline");
        // Work on the curve rescaled by 2^-e (exact), e the largest exponent of the segments'
        // derivative coefficients (points aside), so that speeds neither overflow nor underflow
        // for curves near 1e300 or 1e-300, and with p0 dropped (nothing here depends on where
        // the curve lies, and p0 scaled up could overflow); distances are scaled on the way in
        // and out.
        scale_ = std::numeric_limits<int>::min();
        for (const auto& seg : original_.segments)
            if (!seg.is_point()) scale_ = std::max(scale_, scale_exponent(seg));
        if (scale_ == std::numeric_limits<int>::min()) scale_ = 0;
        curve_ = original_;
        for (auto& seg : curve_.segments) {
            seg.p[0] = vec<Real, Dim>{};
            seg = seg.times_power_of_two(-scale_);
        }
        pieces_.reserve(curve_.size());
        on_panels_ = options_.quadrature == arclength_method::gauss_legendre_bounded && !has_own_setup(options_.method) &&
                     options_.method != inversion_method::table;
        // (chebyshev and the bounded panels need no speed minima: their panels come from the
        // speed's zeros)
        const bool minima = options_.method != inversion_method::chebyshev && !on_panels_;
        for (const auto& seg : curve_.segments) pieces_.push_back(piece_setup::of(seg, minima));
        options_.tol.absolute = times_two_to(options_.tol.absolute, -scale_);
        if (options_.max_iterations < 1) throw std::invalid_argument("max_iterations must be positive");
        if (options_.quadrature != arclength_method::gauss && options_.quadrature != arclength_method::gauss_legendre_bounded)
            throw std::invalid_argument("inversion integrates by gauss or gauss-legendre-bounded, not " +
                                        std::string(to_string(options_.quadrature)));
    }

    // The segments' speeds, to be factored before complete().
    std::size_t segment_count() const { return pieces_.size(); }
    speed_function<Real, Dim>& unfactored_speed(std::size_t i) { return pieces_[i].f; }

    // On bounded panels, once segment i's speed is factored: the request for its first plan
    // (what build_panels would plan), so that a batch plans many segments together; false where
    // the set-up plans nothing for it.
    bool first_plan_request(std::size_t i, gauss_legendre_plan_request<Real, Dim>& q) const {
        const piece_setup& p = pieces_[i];
        if (!on_panels_ || p.point) return false;
        const tolerance<Real> t = p.form.scaled(panel_tolerance());
        q = {&p.f, Real(0), Real(1), gauss_legendre_allowance(p.f, Real(0), Real(1), t)};
        return true;
    }

    // The set-up, once every segment's speed is factored; on bounded panels, first_plans[i]
    // (where given) is segment i's first plan, made for first_plan_request(i).
    void complete(std::span<const gauss_legendre_first_pass<Real>> first_plans = {}) {
        const std::size_t n = curve_.size();
        if (options_.method == inversion_method::wang_table) {
            build_wang_table();
            return;
        }
        if (options_.method == inversion_method::chebyshev) {
            build_interpolants();
            return;
        }
        if (on_panels_) {
            build_panels(first_plans);
            return;
        }
        // First pass: the lengths, to turn a relative tolerance into T.
        arclength_options<Real> first;
        first.method = options_.quadrature;
        first.tol = {options_.tol.relative / Real(16), options_.tol.absolute / Real(16 * n)};
        if (first.tol.relative == Real(0) && first.tol.absolute == Real(0)) first.tol.relative = std::numeric_limits<Real>::epsilon();
        Real total(0);
        for (const auto& seg : curve_.segments) {
            const auto r = segment_arclength(seg, first);
            total += r.value;
            setup_evaluations_ += r.evaluations;
        }
        tolerance_ = std::max(options_.tol.absolute, options_.tol.relative * total);

        table_size_ = options_.newton_table_size;
        if (options_.method == inversion_method::table) {
            Real worst(0);  // max over segments of max |Q''| = max(|2 p2|, |2 p2 + 6 p3|)
            for (const auto& seg : curve_.segments)
                worst = std::max({worst, norm(seg.acceleration(Real(0))), norm(seg.acceleration(Real(1)))});
            using std::ceil;
            using std::sqrt;
            const Real budget = tolerance_ / Real(2);  // the other half goes to the table's integration
            const Real m = budget > Real(0) ? ceil(sqrt(worst / (Real(8) * budget))) : Real(options_.max_table_size);
            table_size_ = static_cast<int>(std::clamp(m, Real(1), Real(options_.max_table_size)));
            interpolation_bound_ = worst / (Real(8) * Real(table_size_) * Real(table_size_));
        } else if (options_.method == inversion_method::bisection) {
            table_size_ = 1;
        }
        table_size_ = std::max(table_size_, 1);

        // The node tables: s at u_j = j / M of every segment, cumulative over the spline.
        const std::size_t M = static_cast<std::size_t>(table_size_);
        node_tol_ = tolerance<Real>{Real(0), tolerance_ / Real(8 * n * M)};
        piece_tol_ = tolerance<Real>{Real(0), tolerance_ / Real(8 * options_.max_iterations)};
        nodes_.resize(n * M + 1);
        nodes_[0] = Real(0);
        compensated_sum<Real> running;
        segment_error_.assign(n + 1, Real(0));
        Real node_error(0);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < M; ++j) {
                const auto r = integrate(i, node_u(j), node_u(j + 1), node_tol_);
                node_error += r.error_estimate;
                running.add(r.value);
                setup_evaluations_ += r.evaluations;
                nodes_[i * M + j + 1] = running.value();
            }
            segment_error_[i + 1] = node_error;
        }
        segment_first_.resize(n + 1);
        for (std::size_t i = 0; i <= n; ++i) segment_first_[i] = i * M;
        length_ = nodes_.back();
    }

    Real length() const { return unscale(length_); }
    Real absolute_tolerance() const { return unscale(tolerance_); }
    std::size_t setup_evaluations() const { return setup_evaluations_; }
    // Intervals per segment of the node table (wang-table: the chords of all segments;
    // chebyshev and the bounded panels: the panels of all segments).
    int table_size() const { return table_size_; }
    const spline<Real, Dim>& curve() const { return original_; }
    const inversion_options<Real>& options() const { return options_; }

    // Per segment, what every piece integral needs, computed once: the segment rescaled by 2^-e
    // to its largest coefficient in [1/2, 1) with p0 dropped (as segment_arclength does), its
    // speed in vector form, and its interior speed minima on (0, 1).
    struct piece_setup {
        scaled_segment<Real, Dim> form;
        speed_function<Real, Dim> f;
        bool point;
        std::array<Real, 2> minima;
        int count;
        // (f unfactored: its zeros are set by the constructors)
        static piece_setup of(const cubic<Real, Dim>& c, bool minima = true) {
            const scaled_segment<Real, Dim> form(c);
            std::array<Real, 2> m{};
            const int count = minima ? speed_minima(form.s, Real(0), Real(1), m) : 0;
            return {form, speed_function<Real, Dim>(form.s, speed_function<Real, Dim>::unfactored), c.is_point(), m, count};
        }
    };

    // The set-up in its rescaled form, everything a per-query solver needs: what the GPU twin of
    // invert (shaders/inverse.comp) uploads, so that both answer from the same tables.
    struct scaled_state {
        const spline<Real, Dim>& curve;  // rescaled by 2^-scale
        int scale;
        Real tolerance, piece_tolerance, length, interpolation_bound;
        const std::vector<Real>& nodes;  // s at u = j / table_size, per segment, cumulative
        int table_size, max_iterations;
        bool out_of_range_is_error;
        const std::vector<piece_setup>& pieces;
        const std::vector<Real>& segment_errors;  // per segment end, a bound on the nodes' errors (segment_error_)
    };
    scaled_state scaled() const {
        return {curve_, scale_, tolerance_, piece_tol_.absolute, length_, interpolation_bound_, nodes_, table_size_,
                options_.max_iterations, options_.out_of_range == out_of_range_policy::error, pieces_, segment_error_};
    }

    // Cumulative length at key i (0 <= i <= n).
    Real cumulative(std::size_t key) const { return unscale(nodes_[segment_first_[key]]); }

    // U with s(U) = s, by the configured method.  Throws std::domain_error for s outside [0, L]
    // under out_of_range_policy::error, and for a NaN s always.
    inversion_result<Real> operator()(Real s) const { return invert(s, options_.method); }

    // With a hint: the node interval of the previous query (animation steps move forward a
    // little each frame), checked first and then its successor, before the binary search; the
    // hint is updated.  The result is the same as without the hint.
    // The chord table (wang-table) and the interpolants (chebyshev) answer only from their own
    // set-ups, and the other methods only from theirs (std::invalid_argument).
    // The table answers only from its own set-up too (its size is chosen for its interpolation
    // bound).
    inversion_result<Real> invert(Real s, inversion_method method, std::size_t* hint = nullptr) const {
        if ((has_own_setup(method) || has_own_setup(options_.method)) && method != options_.method)
            throw std::invalid_argument("the wang-table and chebyshev inversions need a set-up of their own (" +
                                        std::string(to_string(method)) + " asked of a " +
                                        std::string(to_string(options_.method)) + " set-up)");
        if (method == inversion_method::table && options_.method != inversion_method::table)
            throw std::invalid_argument("the table inversion needs a set-up of its own (asked of a " + std::string(to_string(options_.method)) +
                                        " set-up)");
        auto r = invert_scaled(times_two_to(s, -scale_), method, hint);
        r.s = unscale(r.s);
        r.residual = unscale(r.residual);
        return r;
    }

private:
    Real unscale(const Real& x) const {
        return times_two_to(x, scale_);
    }

    // The node interval k with nodes_[k] <= s < nodes_[k+1].
    std::size_t find_node(const Real& s, std::size_t* hint) const {
        if (hint) {
            for (std::size_t k = *hint; k < *hint + 2 && k + 1 < nodes_.size(); ++k)
                if (nodes_[k] <= s && s < nodes_[k + 1]) return *hint = k;
        }
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(nodes_.begin(), nodes_.end(), s) - nodes_.begin()) - 1;
        if (hint) *hint = k;
        return k;
    }

    inversion_result<Real> invert_scaled(Real s, inversion_method method, std::size_t* hint) const {
        inversion_result<Real> r;
        if (!(s == s)) throw std::domain_error("the distance to invert is NaN");
        if (s < Real(0) || s > length_) {
            if (options_.out_of_range == out_of_range_policy::error)
                throw std::domain_error("distance outside [0, length]");
            r.clamped = true;
            s = s < Real(0) ? Real(0) : length_;
        }
        r.s = s;
        const std::size_t n = curve_.size();
        if (s <= Real(0)) return r;  // U = 0 exactly
        if (s >= length_) {
            r.U = Real(n);
            // The interpolants' residual bounds the true distance error, here that of the
            // computed length itself (the others report |s(U) - s| as computed: 0).
            if (options_.method == inversion_method::chebyshev) {
                r.residual = interpolant_bound_;
                r.met_tolerance = r.residual <= tolerance_ && !interpolant_.capped;
            } else if (!has_own_setup(options_.method)) {
                r.met_tolerance = segment_error_.back() <= tolerance_;  // the length's own error bound
            }
            return r;
        }
        // The node interval holding s: nodes_[k] <= s < nodes_[k+1] (skips zero-length pieces).
        const std::size_t k = find_node(s, hint);
        // The segment: by division for the uniform tables; by search in the chord table and the
        // interpolants, whose segments have their own counts.
        const std::size_t segment =
            has_own_setup(options_.method) || on_panels_
                ? std::min(static_cast<std::size_t>(std::upper_bound(segment_first_.begin(), segment_first_.end(), k) - segment_first_.begin()) - 1,
                           n - 1)
                : std::min(k / static_cast<std::size_t>(table_size_), n - 1);
        const std::size_t j = k - segment_first_[segment];
        const std::size_t M = segment_first_[segment + 1] - segment_first_[segment];
        local_bracket b{node_u(j, M), node_u(j + 1, M), nodes_[k], nodes_[k + 1]};
        if (options_.method == inversion_method::wang_table) b.lo = chord_u(j, M), b.hi = chord_u(j + 1, M);
        if (on_panels_) b.lo = panels_[k].ellipse.a, b.hi = panels_[k].ellipse.b;
        // The length of a piece [x, y] of the bracket: in the panel k on its ellipse, or by the
        // quadrature to its share.
        const auto piece = [&](const Real& x, const Real& y) {
            return on_panels_ ? integrate_in_panel(segment, k, x, y) : integrate(segment, x, y, piece_tol_);
        };
        Real piece_error(0);  // the error estimates of the pieces the answer integrated
        switch (method) {
            case inversion_method::table: solve_table(b, s, r); break;
            case inversion_method::wang_table:
                r.U = interpolate(b, s);
                r.residual = chord_deficit_[segment];
                r.met_tolerance = !wang_capped_;
                break;
            case inversion_method::bisection: solve_bisection(b, s, piece, piece_error, r); break;
            case inversion_method::itp: solve_itp(segment, b, s, piece, piece_error, r); break;
            case inversion_method::chebyshev: solve_interpolant(k, s, r); break;
            default: solve_newton(segment, k, b, s, piece, piece_error, r); break;
        }
        // The claim rests on the estimates too (file comment, error budget): |F| (the table: its
        // interpolation bound) plus the nodes' bound up to this segment's end plus the pieces'.
        if (!has_own_setup(options_.method) && !(r.residual + segment_error_[segment + 1] + piece_error <= tolerance_))
            r.met_tolerance = false;
        r.U = Real(segment) + r.U;
        if (r.U > Real(n)) r.U = Real(n);
        return r;
    }

    struct local_bracket {
        Real lo, hi;      // local parameters
        Real s_lo, s_hi;  // global distances at lo and hi
    };

    // u_j = j / M of a segment's table of M intervals.
    static Real node_u(std::size_t j, std::size_t M) { return j == M ? Real(1) : Real(j) / Real(M); }
    Real node_u(std::size_t j) const { return node_u(j, static_cast<std::size_t>(table_size_)); }
    // The wang-table's chord ends, where sum_chords evaluates them: u_j = j (1 / M).
    static Real chord_u(std::size_t j, std::size_t M) { return j == M ? Real(1) : Real(1) / Real(M) * Real(j); }

    // The wang-table set-up (file comment): per segment Wang's count for its flatness, capped at
    // max_table_size, the chords of sum_chords (chord_sum.hpp) and their cumulative lengths; the
    // deficit estimate of every segment, summed.
    void build_wang_table() {
        const auto& t = options_.tol;
        if (!(t.relative > Real(0) || t.absolute > Real(0)))
            throw std::invalid_argument("wang-table needs a positive flatness tolerance");
        const std::size_t n = curve_.size();
        segment_first_.assign(n + 1, 0);
        chord_deficit_.assign(n, Real(0));
        nodes_.assign(1, Real(0));
        compensated_sum<Real> running;
        Real deficit(0), flattest(0);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& seg = curve_.segments[i];
            const Real relative = t.relative * control_polygon_length(bezier_piece(seg, Real(0), Real(1)));
            const Real flat = std::max(t.absolute, relative);
            flattest = std::max(flattest, flat);
            int m = 1;
            if (flat > Real(0)) {
                const Real count = wang_chord_count(seg, Real(0), Real(1), flat);
                m = wang_chords_used(count);
                if (!(count <= Real(options_.max_table_size))) {
                    wang_capped_ = true;
                    m = std::max(1, options_.max_table_size);
                }
            }
            const auto sums = sum_chords(seg, Real(0), Real(1), m, [&](int, const Real& chord) {
                running.add(chord);
                nodes_.push_back(running.value());
            });
            using std::abs;
            if (m % 2 == 0) deficit += abs(sums.fine - sums.coarse) / Real(3);  // chord_sum's estimate
            chord_deficit_[i] = deficit;
            setup_evaluations_ += std::size_t(m) + 1;
            segment_first_[i + 1] = nodes_.size() - 1;
        }
        table_size_ = static_cast<int>(std::min<std::size_t>(nodes_.size() - 1, std::size_t(std::numeric_limits<int>::max())));
        tolerance_ = flattest;
        length_ = nodes_.back();
    }

    // The chebyshev set-up (file comment): every segment's interpolant, planned for T0 = max(abs,
    // rel L0) with L0 the sum of the chords (at most the length, so T0 <= T), and planned again
    // for T = max(abs, rel L) when the plan for T0 missed T0's quarter and T is larger (a chord
    // of zero: a closed segment), at most twice.
    void build_interpolants() {
        const auto& t = options_.tol;
        const std::size_t n = curve_.size();
        Real chords(0);
        for (const auto& seg : curve_.segments) chords += norm(seg.position(Real(1)) - seg.position(Real(0)));
        Real T = std::max(t.absolute, t.relative * chords);
        for (int pass = 0;; ++pass) {
            // Every segment's panels append to one interpolant, each segment's part scaled back
            // by its form's power of two (exact) once built.
            interpolant_ = {};
            interpolant_.panels.reserve(8 * n);  // (about 9 panels per random segment)
            interpolant_.data.reserve(8 * n * std::size_t(4 * interpolant_max_degree + 5));
            segment_first_.assign(n + 1, 0);
            nodes_.reserve(interpolant_.panels.capacity() + 1);
            nodes_.assign(1, Real(0));
            compensated_sum<Real> running;
            Real truncation(0), rounding(0);
            for (std::size_t i = 0; i < n; ++i) {
                const piece_setup& p = pieces_[i];
                segment_first_[i] = interpolant_.panels.size();
                if (p.point) continue;
                const std::size_t first_panel = interpolant_.panels.size(), first_value = interpolant_.data.size();
                const Real allowed = times_two_to(T / Real(4 * n), -p.form.e);
                build_arclength_interpolant<Real, Dim>(p.f, allowed > Real(0) ? allowed : std::numeric_limits<Real>::min(), interpolant_);
                for (std::size_t j = first_value; j < interpolant_.data.size(); ++j) interpolant_.data[j] = times_two_to(interpolant_.data[j], p.form.e);
                for (std::size_t j = first_panel; j < interpolant_.panels.size(); ++j) {
                    auto& q = interpolant_.panels[j];
                    q.length = times_two_to(q.length, p.form.e);
                    q.truncation = times_two_to(q.truncation, p.form.e);
                    q.rounding = times_two_to(q.rounding, p.form.e);
                    truncation += q.truncation, rounding += q.rounding;
                    running.add(q.length);
                    nodes_.push_back(running.value());
                }
            }
            segment_first_[n] = interpolant_.panels.size();
            setup_evaluations_ += interpolant_.evaluations;
            length_ = nodes_.back();
            const Real eps = std::numeric_limits<Real>::epsilon();
            const Real allowed_T = std::max(t.absolute, t.relative * length_);
            // 4 eps L covers the rounding of the cumulative sums (compensated), of t = s - s_k and
            // of the residual h S - t.
            interpolant_bound_ = (truncation + rounding + Real(4) * eps * length_) * (Real(1) + Real(4) * eps);
            tolerance_ = allowed_T;
            if (truncation <= allowed_T / Real(4) || pass == 2 || !(allowed_T > T)) break;
            T = allowed_T;
        }
        table_size_ = static_cast<int>(std::min<std::size_t>(interpolant_.panels.size(), std::size_t(std::numeric_limits<int>::max())));
    }

    // x in [x0, x1] at distance t, with s(x0) = s0, s(x1) = s1 and ds/dx = slope0, slope1 there:
    // x as a cubic Hermite function of s (slopes dx/ds = 1 / slope), or linear where a slope is
    // not positive or the cubic may not be monotone (derivatives above 3: Fritsch and Carlson,
    // SIAM J. Numer. Anal. 17(2), 1980).
    static Real monotone_hermite_inverse(const Real& t, const Real& s0, const Real& s1, const Real& x0, const Real& x1, const Real& slope0,
                                         const Real& slope1) {
        const Real ds = s1 - s0, w = x1 - x0;
        const Real sigma = ds > Real(0) ? std::clamp((t - s0) / ds, Real(0), Real(1)) : Real(0);
        Real X = sigma;
        if (slope0 > Real(0) && slope1 > Real(0)) {
            const Real m0 = ds / (w * slope0), m1 = ds / (w * slope1);
            if (m0 <= Real(3) && m1 <= Real(3)) X = hermite_step(sigma, m0, m1);
        }
        return x0 + w * std::clamp(X, Real(0), Real(1));
    }

    // The tolerance of every segment's length on bounded panels: max(abs / 8n, rel / 8 of its
    // length).
    tolerance<Real> panel_tolerance() const {
        tolerance<Real> t{options_.tol.relative / Real(8), options_.tol.absolute / Real(8 * curve_.size())};
        if (t.relative == Real(0) && t.absolute == Real(0)) t.relative = std::numeric_limits<Real>::epsilon();
        return t;
    }

    // The bounded panels' set-up (file comment): every segment's length by bounded
    // Gauss-Legendre to panel_tolerance(), its panels the node table, and per panel its ellipse
    // (gauss_legendre_pieces.hpp) and the partial lengths for a guess.
    void build_panels(std::span<const gauss_legendre_first_pass<Real>> first) {
        const std::size_t n = curve_.size();
        const tolerance<Real> t = panel_tolerance();
        thread_local std::vector<gauss_legendre_panel<Real>> plan;
        thread_local std::vector<gauss_legendre_sum<Real>> sums;
        thread_local std::vector<Real> values;
        segment_first_.assign(n + 1, 0);
        segment_error_.assign(n + 1, Real(0));
        nodes_.assign(1, Real(0));
        panels_.clear();
        compensated_sum<Real> running;
        Real error(0);
        for (std::size_t i = 0; i < n; ++i) {
            const piece_setup& p = pieces_[i];
            segment_first_[i] = panels_.size();
            if (!p.point) {
                const auto r = bounded_gauss_legendre(p.f, Real(0), Real(1), p.form.scaled(t), plan, sums, &values,
                                                      i < first.size() ? &first[i] : nullptr);
                setup_evaluations_ += r.evaluations;
                error += times_two_to(r.error_estimate, p.form.e);
                const Real* v = values.data();
                for (std::size_t j = 0; j < plan.size(); ++j) {
                    // A panel of fewer than 8 points guesses from the 8-point rule's nodes: a
                    // polynomial speed's panel takes 2 points, too few to interpolate its partials.
                    constexpr int guess_rule = 6;
                    static_assert(gauss_legendre_orders[guess_rule] == 8);
                    const gauss_legendre_panel<Real> finer{plan[j].a, plan[j].b, guess_rule, Real(0)};
                    Real speeds[8];
                    if (plan[j].rule < guess_rule) {
                        gauss_legendre_panel_sum(p.f, finer, static_cast<const gauss_legendre_rule<Real>*>(nullptr), speeds);
                        setup_evaluations_ += 8;
                    }
                    const auto partials = plan[j].rule < guess_rule ? panel_partials_of(finer, speeds, sums[j].value, p.form.e)
                                                                    : panel_partials_of(plan[j], v, sums[j].value, p.form.e);
                    v += gauss_legendre_orders[std::size_t(plan[j].rule)];
                    running.add(times_two_to(sums[j].value, p.form.e));
                    nodes_.push_back(running.value());
                    const auto e = panel_ellipse_of(p.f, plan[j].a, plan[j].b, true);
                    int zero_end = 0;
                    if (!e.usable()) {
                        const Real mid = plan[j].a + (plan[j].b - plan[j].a) / Real(2);
                        zero_end = (panel_ellipse_of(p.f, plan[j].a, mid).usable() ? 0 : 1) | (panel_ellipse_of(p.f, mid, plan[j].b).usable() ? 0 : 2);
                    }
                    panels_.push_back({e, partials, zero_end, Real(0)});
                }
            }
            segment_error_[i + 1] = error;
        }
        segment_first_[n] = panels_.size();
        length_ = nodes_.back();
        tolerance_ = std::max(options_.tol.absolute, options_.tol.relative * length_);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = segment_first_[i]; k < segment_first_[i + 1]; ++k) {
                auto& P = panels_[k];
                P.allowance_rate = times_two_to(tolerance_ / Real(16), -pieces_[i].form.e) / (P.ellipse.b - P.ellipse.a);
            }
        table_size_ = static_cast<int>(std::min<std::size_t>(panels_.size(), std::size_t(std::numeric_limits<int>::max())));
    }

    // The guess in panel k at distance s (guess_in_panel, gauss_legendre_pieces.hpp).
    Real panel_guess(std::size_t k, const Real& s) const {
        const auto& P = panels_[k];
        return guess_in_panel(P.partials, P.ellipse.a, P.ellipse.b, s - nodes_[k]);
    }

    // The length of [x, y] inside panel k of segment `segment`, on the panel's ellipse (or, where
    // the panel has none, a zero at its end, on the piece's own), to the share T / 16 of the
    // panel's length per width (so the pieces of a query that cover the panel about once take
    // T / 16).
    quadrature_result<Real> integrate_in_panel(std::size_t segment, std::size_t k, const Real& x, const Real& y) const {
        const piece_setup& p = pieces_[segment];
        const auto& panel = panels_[k].ellipse;
        quadrature_result<Real> r;
        r.status = quadrature_status::converged;
        if (p.point || !(y > x)) return r;
        const Real allowance = panels_[k].allowance_rate * (y - x);  // in the segment form's scale
        if (panel.usable()) return p.form.unscaled(piece_gauss_legendre(p.f, panel, x, y, allowance));
        auto e = panel;
        if (!(panel.flat_rate * (y - x) <= allowance)) e = panel_ellipse_of(p.f, x, y);
        return p.form.unscaled(piece_gauss_legendre(p.f, e, x, y, allowance));
    }

    // Newton on a panel's polynomial (file comment, chebyshev); k is the panel.
    void solve_interpolant(std::size_t k, const Real& s, inversion_result<Real>& r) const {
        using std::abs;
        const auto& q = interpolant_.panels[k];
        const int N = q.degree;
        const Real* a = interpolant_.data.data() + q.first;
        const Real* B = a + (N + 1);
        const Real* nodes = B + (N + 2);
        const Real* slopes = nodes + (N + 1);
        const auto& cosine = detail::chebyshev_table<Real>().cosine[std::size_t(N)];
        const auto node_x = [&](int i) { return i == 0 ? Real(-1) : i == N ? Real(1) : cosine[std::size_t(N - i)]; };
        const Real t = s - nodes_[k];
        // The node interval holding t, by bisection (the node values need not be monotone where
        // the interpolant dips below zero beside a zero of the speed: any interval gives a guess).
        const Real* base = nodes;
        for (int len = N + 1; len > 1;) {
            const int half = len / 2;
            base = base[half] <= t ? base + half : base;
            len -= half;
        }
        const int i = std::min(int(base - nodes), N - 1);
        const Real node_lo = node_x(i), node_hi = node_x(i + 1);
        // The guess: x as a cubic Hermite function of s between the two nodes (slopes dx/ds =
        // 1 / (h f)), or linear where a slope is not positive or the cubic may not be monotone
        // (derivatives above 3: Fritsch and Carlson, SIAM J. Numer. Anal. 17(2), 1980).
        Real x = monotone_hermite_inverse(t, nodes[i], nodes[i + 1], node_lo, node_hi, slopes[i], slopes[i + 1]);
        // Newton's bracket is the whole panel, where h S runs from 0 to the panel's length.
        Real lo(-1), hi(1);
        // Stop at |F| <= T/2 as the other methods do, or lower where R is above T/2, so that the
        // bound |F| (1 + u) + R meets T (but not below T/4: R above 3T/4 cannot be met).
        const Real u = std::numeric_limits<Real>::epsilon() / Real(2);
        const Real target = std::max(std::min(tolerance_ / Real(2), (tolerance_ - interpolant_bound_) / (Real(1) + Real(2) * u)), tolerance_ / Real(4));
        Real residual(0);
        for (;;) {
            Real S, p;
            arclength_interpolant<Real>::clenshaw_pair(a, B, N, x, S, p);
            residual = q.h * S - t;
            if (abs(residual) <= target) break;
            if (residual < Real(0)) lo = x;
            else hi = x;
            if (r.iterations >= options_.max_iterations) break;
            const Real slope = q.h * p;
            Real next = slope > Real(0) ? x - residual / slope : lo;  // lo forces bisection below
            if (!(next > lo && next < hi)) next = (lo + hi) / Real(2);
            if (!(next > lo && next < hi)) break;  // two adjacent doubles
            ++r.iterations;
            x = next;
        }
        r.U = std::clamp(q.c + q.h * x, q.a, q.b);
        r.residual = abs(residual) * (Real(1) + u) + interpolant_bound_;
        r.met_tolerance = r.residual <= tolerance_ && !interpolant_.capped;
    }

    // The length of segment `segment` between a and b, with its rescaling, its factored speed and
    // its speed minima computed once per segment (piece_setup) instead of at every piece:
    //   gauss                   segment_arclength's adaptive Gauss with the (7, 15) pair; (7, 15)
    //                           because the pieces are short: the (15, 31) pair doubles Newton's
    //                           evaluations per query (arcbench_benchmarks,
    //                           invert/method:newton/tol:1e-12/set:random/threads:1;
    //                           docs/performance.md);
    //   gauss_legendre_bounded  bounded_gauss_legendre planned on the piece itself (the table's
    //                           node integrals: newton, bisection and itp take the bounded
    //                           panels instead, integrate_in_panel).
    quadrature_result<Real> integrate(std::size_t segment, const Real& a, const Real& b, const tolerance<Real>& t) const {
        const piece_setup& p = pieces_[segment];
        quadrature_result<Real> r;
        r.status = quadrature_status::converged;
        if (p.point || !(b > a)) return r;
        const tolerance<Real> tt = p.form.scaled(t);
        if (options_.quadrature == arclength_method::gauss_legendre_bounded) return p.form.unscaled(bounded_gauss_legendre(p.f, a, b, tt));
        std::array<Real, 2> breaks{};
        int nb = 0;
        for (int i = 0; i < p.count; ++i) {
            const Real m = p.minima[i];
            if (m > a && m < b && p.form.s.speed(m) < split_ratio() * (b - a) * norm(p.form.s.acceleration(m))) breaks[nb++] = m;
        }
        return p.form.unscaled(adaptive_gauss_kronrod<15>(p.f, a, b, tt, breaks.data(), nb, default_max_depth));
    }
    static Real split_ratio() { return arclength_options<Real>{}.split_ratio; }

    // Linear interpolation of u between the bracket's ends at distance s.
    static Real interpolate(const local_bracket& b, const Real& s) {
        const Real ds = b.s_hi - b.s_lo;
        if (!(ds > Real(0))) return b.lo;
        const Real u = b.lo + (b.hi - b.lo) * ((s - b.s_lo) / ds);
        return std::clamp(u, b.lo, b.hi);
    }

    void solve_table(const local_bracket& b, const Real& s, inversion_result<Real>& r) const {
        r.U = interpolate(b, s);
        r.residual = interpolation_bound_;
        r.met_tolerance = interpolation_bound_ <= tolerance_ / Real(2);
    }

    // piece_error: the pieces' error estimates, summed (invert_scaled checks the claim with them).
    template <class Piece>
    void solve_bisection(local_bracket b, const Real& s, const Piece& piece_of, Real& piece_error, inversion_result<Real>& r) const {
        const Real target_width = tolerance_ / Real(2);
        while (b.s_hi - b.s_lo > target_width && r.iterations < options_.max_iterations) {
            const Real mid = (b.lo + b.hi) / Real(2);
            if (!(mid > b.lo && mid < b.hi)) break;  // the bracket is two adjacent doubles
            ++r.iterations;
            const auto piece = piece_of(b.lo, mid);
            r.evaluations += piece.evaluations;
            piece_error += piece.error_estimate;
            const Real s_mid = b.s_lo + piece.value;
            if (s_mid < s) {
                b.lo = mid;
                b.s_lo = s_mid;
            } else {
                b.hi = mid;
                b.s_hi = s_mid;
            }
        }
        r.U = interpolate(b, s);
        const auto piece = piece_of(b.lo, r.U);
        r.evaluations += piece.evaluations;
        piece_error += piece.error_estimate;
        using std::abs;
        r.residual = abs(b.s_lo + piece.value - s);
        r.met_tolerance = r.residual <= target_width;
    }

    // piece_error: the pieces' error estimates, summed (invert_scaled checks the claim with them).
    template <class Piece>
    void solve_itp(std::size_t c, local_bracket b, const Real& s, const Piece& piece_of, Real& piece_error, inversion_result<Real>& r) const {
        using std::abs;
        using std::ceil;
        using std::log2;
        const Real target = tolerance_ / Real(2);
        const auto& f = pieces_[c].f;
        // sup |Q'| on [0, 1] of the rescaled segment, back in this curve's scale.
        const Real sup_speed = times_two_to(f.norms[0] + f.norms[1] + f.norms[2], pieces_[c].form.e);
        const Real eps = sup_speed > Real(0) ? target / (Real(2) * sup_speed) : Real(1);
        Real fa = b.s_lo - s, fb = b.s_hi - s;
        const Real w0 = b.hi - b.lo, kappa1 = Real(0.2) / w0;
        const int n_half = w0 > Real(2) * eps ? int(ceil(log2(w0 / (Real(2) * eps)))) : 0;
        const int n_max = n_half + 1;
        Real u = b.lo, fu = fa;
        bool done = abs(fa) <= target;
        for (int j = 0; !done && b.hi - b.lo > Real(2) * eps && r.iterations < options_.max_iterations; ++j) {
            const Real w = b.hi - b.lo, mid = (b.lo + b.hi) / Real(2);
            const Real radius = eps * std::ldexp(Real(1), n_max - j) - w / Real(2);
            const Real delta = kappa1 * w * w;
            const Real xf = fb != fa ? (b.hi * fa - b.lo * fb) / (fa - fb) : mid;
            const Real sigma = mid >= xf ? Real(1) : Real(-1);
            const Real xt = delta <= abs(mid - xf) ? xf + sigma * delta : mid;
            Real x = abs(xt - mid) <= radius ? xt : mid - sigma * radius;
            if (!(x > b.lo && x < b.hi)) x = mid;
            if (!(x > b.lo && x < b.hi)) break;  // two adjacent doubles
            ++r.iterations;
            // F(x) from the nearer end of the bracket: only that piece is integrated.
            const bool from_lo = x - b.lo <= b.hi - x;
            const auto piece = from_lo ? piece_of(b.lo, x) : piece_of(x, b.hi);
            r.evaluations += piece.evaluations;
            piece_error += piece.error_estimate;
            const Real sx = from_lo ? b.s_lo + piece.value : b.s_hi - piece.value;
            u = x, fu = sx - s;
            if (abs(fu) <= target) done = true;
            else if (fu < Real(0)) b.lo = x, b.s_lo = sx, fa = fu;
            else b.hi = x, b.s_hi = sx, fb = fu;
        }
        if (!done) {
            // The bracket is below 2 epsilon (or the iterations ran out): its interpolated point.
            u = interpolate(b, s);
            const auto piece = piece_of(b.lo, u);
            r.evaluations += piece.evaluations;
            piece_error += piece.error_estimate;
            fu = b.s_lo + piece.value - s;
        }
        r.U = u;
        r.residual = abs(fu);
        r.met_tolerance = r.residual <= target;
    }

    // piece_error: the pieces' error estimates, summed (invert_scaled checks the claim with them).
    // On the bounded panels (k the panel) the guess is panel_guess's and the first piece runs from
    // the bracket's nearer end.
    template <class Piece>
    void solve_newton(std::size_t c, std::size_t k, local_bracket b, const Real& s, const Piece& piece_of, Real& piece_error,
                      inversion_result<Real>& r) const {
        using std::abs;
        const Real target = tolerance_ / Real(2);
        Real u = on_panels_ ? panel_guess(k, s) : interpolate(b, s);
        // (from the end without a zero, where the panel has one at an end: a piece from it has no
        // ellipse of its own)
        const int zero_end = on_panels_ ? panels_[k].zero_end : 0;
        const bool from_hi = on_panels_ && (zero_end == 1 || (zero_end != 2 && b.hi - u < u - b.lo));
        const auto first = from_hi ? piece_of(u, b.hi) : piece_of(b.lo, u);
        r.evaluations += first.evaluations;
        piece_error += first.error_estimate;
        Real su = from_hi ? b.s_hi - first.value : b.s_lo + first.value;
        Real stepped = -1;  // on the bounded panels: the bound on |F| after a step taken without a piece
        // On the bounded panels: |p1|, 2 |p2|, 3 |p3|, the sizes of the terms of Q' (the form's
        // norms times 2^e), for the steps' remainder bounds.
        Real z[3] = {};
        if (on_panels_) {
            const auto& p = pieces_[c];
            for (int i = 0; i < 3; ++i) z[i] = times_two_to(p.f.norms[i], p.form.e);
        }
        for (;;) {
            const Real f = su - s;
            if (abs(f) <= target) break;
            if (f < Real(0)) {
                b.lo = u;
                b.s_lo = su;
            } else {
                b.hi = u;
                b.s_hi = su;
            }
            if (r.iterations >= options_.max_iterations) break;
            // (cubic::speed's operations: the velocity is kept for the second-order step)
            const auto velocity = curve_.segments[c].velocity(u);
            const Real speed = norm(velocity);
            ++r.evaluations;
            Real next = speed > Real(0) ? u - f / speed : b.lo;  // b.lo forces bisection below
            if (!(next > b.lo && next < b.hi)) next = (b.lo + b.hi) / Real(2);
            if (!(next > b.lo && next < b.hi)) break;  // two adjacent doubles: nothing left to refine
            ++r.iterations;
            if (on_panels_ && speed > Real(0)) {
                // The step's remainder instead of a piece: with D = next - u, s(next) - s = F(u) +
                // f(u) D + R, |R| <= sup |Q''| D^2 / 2 (f is Lipschitz with constant sup |Q''|,
                // |Q''| <= 2 |p2| + 6 |p3| |t|), plus the computed speed's error (4 eps of the
                // sizes of the terms of Q', 2 eps of the speed) times |D|, and the rounding of F,
                // of F + speed D and of D itself.
                const Real eps = std::numeric_limits<Real>::epsilon();
                const Real D = next - u, t = std::max(abs(u), abs(next));
                const Real speed_error = computed_speed_error(z, t, speed);
                const Real linear = abs(f + speed * D) + Real(2) * eps * (abs(f) + speed * abs(D) + abs(s)) + (speed_error + eps * speed) * abs(D);
                const Real bound = (linear + acceleration_bound(z, t) * D * D / Real(2)) * (Real(1) + Real(8) * eps);
                if (bound <= target) {
                    u = next;
                    stepped = bound;
                    break;
                }
                // Else the second-order step (file comment), where its remainder bound meets T/2.
                Real bound2;
                const Real next2 = second_order_step(c, u, velocity, f, speed, s, b, z, bound2);
                if (bound2 <= target) {
                    u = next2;
                    stepped = bound2;
                    break;
                }
            }
            const auto piece = next > u ? piece_of(u, next) : piece_of(next, u);
            r.evaluations += piece.evaluations;
            piece_error += piece.error_estimate;
            su = next > u ? su + piece.value : su - piece.value;
            u = next;
        }
        r.U = u;
        r.residual = stepped >= Real(0) ? stepped : abs(su - s);
        r.met_tolerance = r.residual <= target;
    }

    // With z = |d1|, |d2|, |d3| (Q' = d1 + d2 t + d3 t^2) in the curve's scale and |u| <= t: the
    // sizes of Q''s terms (>= |Q'|), the bound on the computed speed's error (4 eps of those sizes,
    // 2 eps of the speed), and |d2| + 2 t |d3| >= |Q''| and the sizes of its terms.
    static Real velocity_sizes(const Real (&z)[3], const Real& t) { return z[0] + t * (z[1] + t * z[2]); }
    static Real computed_speed_error(const Real (&z)[3], const Real& t, const Real& speed) {
        const Real eps = std::numeric_limits<Real>::epsilon();
        return Real(4) * eps * velocity_sizes(z, t) + Real(2) * eps * speed;
    }
    static Real acceleration_bound(const Real (&z)[3], const Real& t) { return z[1] + Real(2) * t * z[2]; }

    // The second-order step from u (file comment): with F = s(u) - s as computed, the computed
    // velocity Q'(u) and speed, and f' = Q'.Q'' / f, the step D = D1 - f' D1^2 / (2 f) from
    // Newton's D1 = -F / f, and the bound on |s(u + D) - s| it returns in `bound` (infinite where it
    // does not apply: the step leaves the bracket, or the speed may vanish on it).  z as for
    // computed_speed_error.
    Real second_order_step(std::size_t c, const Real& u, const vec<Real, Dim>& velocity, const Real& F, const Real& speed, const Real& s,
                           const local_bracket& b, const Real (&z)[3], Real& bound) const {
        using std::abs;
        const Real eps = std::numeric_limits<Real>::epsilon();
        bound = std::numeric_limits<Real>::infinity();
        const Real g = dot(velocity, curve_.segments[c].acceleration(u)) / speed;
        const Real D1 = -F / speed;
        const Real next = u + (D1 - g * D1 * D1 / (Real(2) * speed));
        if (!(next > b.lo && next < b.hi)) return next;
        const Real D = next - u, aD = abs(D), t = std::max(abs(u), abs(next));
        const Real sizes = velocity_sizes(z, t), A = acceleration_bound(z, t);
        const Real speed_error = computed_speed_error(z, t, speed);
        // The speed stays above `low` on the step (Lipschitz with constant sup |Q''| <= A); the
        // difference may cancel, so its rounding is taken off in absolute terms.
        const Real low = speed - speed_error - A * aD * (Real(1) + eps) - Real(4) * eps * (speed + speed_error + A * aD);
        if (!(low > Real(0))) return next;
        // |f' - g|: the velocity and the acceleration off by 4 eps of their terms' sizes, the dot
        // product by 4 eps of the sizes' product, the speed by speed_error, the division by eps.
        const Real ev = Real(4) * eps * sizes, ea = Real(4) * eps * A;
        const Real g_error = (ev * A + (speed + Real(2) * ev) * ea + Real(4) * eps * (speed + ev) * A * (Real(1) + Real(4) * eps) + A * speed_error) / speed +
                             eps * abs(g);
        // The quadratic model at the computed step, its rounding (and that of F and of D), the
        // errors of the speed and of g, and the remainder: |f''| <= |Q''|^2 / f + |Q'''| with
        // |Q'''| = 2 |d3|, times |D|^3 / 6.
        const Real model = abs(F + speed * D + g * D * D / Real(2));
        const Real rounding = Real(4) * eps * (abs(F) + speed * aD + abs(g) * D * D + abs(s)) + (speed_error + eps * speed) * aD + (g_error / Real(2) + eps * abs(g)) * D * D;
        const Real remainder = (A * A / low + Real(2) * z[2]) * aD * aD * aD / Real(6);
        bound = (model + rounding + remainder) * (Real(1) + Real(8) * eps);
        return next;
    }

    spline<Real, Dim> original_, curve_;  // as given, and rescaled by 2^-scale_
    int scale_ = 0;
    inversion_options<Real> options_;
    std::vector<Real> nodes_;
    std::vector<std::size_t> segment_first_;  // index in nodes_ of each segment's first node, and the end
    std::vector<Real> chord_deficit_;         // wang-table: the deficit estimates summed up to each segment
    bool wang_capped_ = false;
    Real length_{0};
    Real tolerance_{0};
    Real interpolation_bound_{0};
    tolerance<Real> node_tol_{}, piece_tol_{};
    int table_size_ = 1;
    std::size_t setup_evaluations_ = 0;
    // Per segment end, the node integrals' error estimates summed from the start: a bound on how
    // far any node up to there may be from the true cumulative length (file comment, error
    // budget).  Per segment rather than per node, so that the GPU twin uploads n + 1 numbers,
    // not the table's n M + 1 again.
    std::vector<Real> segment_error_;
    std::vector<piece_setup> pieces_;
    // The bounded panels (on_panels_: newton, bisection and itp with gauss-legendre-bounded
    // quadrature): per node interval, its panel's ellipse and partials.
    struct bounded_panel {
        panel_ellipse<Real> ellipse;
        panel_partials<Real> partials;
        int zero_end;  // where the panel has no ellipse: 1, 2 or 3 when its left, right or both halves have none
        Real allowance_rate;  // T / 16 per unit width, in the segment form's scale
    };
    bool on_panels_ = false;
    std::vector<bounded_panel> panels_;
    // chebyshev: every segment's panels in order (segment_first_ says where each segment's
    // start), and R of the file comment.
    arclength_interpolant<Real> interpolant_;
    Real interpolant_bound_{0};
};

}  // namespace arcbench
