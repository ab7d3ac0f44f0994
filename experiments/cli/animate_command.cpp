// animate_command.cpp: `arcbench animate`, the double interpolant method frame by frame.
//
//   arcbench animate --curves FILE --kinetic FILE (--dt DT | --frames N)
//                    [--inversion newton|bisection] [--tol T] [--acceleration]
// CSV: t,s,U,x,y,z,vx,vy,vz,speed, then ax,ay,az with --acceleration, then with orientation keys
// r00..r22 (the rotation matrix, row by row), qw,qx,qy,qz and a1,a2,a3 (the three angles about
// the file's axes, in degrees: interpolated (euler) or those of the interpolated rotation (slerp)).
#include <iostream>
#include <limits>
#include <memory>

#include "arcbench/input_limits.hpp"
#include "arcbench/kinetic_file.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace arcbench::cli {
namespace {

struct animate_options {
    std::string curves, kinetic, inversion = "newton";
    double dt = 0, tol = 1e-12;
    int frames = 0;
    bool acceleration = false;
};

void run_animate(const animate_options& o, bool by_dt) {
    if (by_dt && !(o.dt > 0 && std::isfinite(o.dt))) throw input_error("option --dt: must be a positive number");
    if (!(o.tol > 0 && std::isfinite(o.tol))) throw input_error("option --tol: must be a positive number");
    inversion_options<double> opt;
    try {
        opt.method = parse_option("--inversion", [&] { return parse_inversion_method(o.inversion); });
    } catch (const std::invalid_argument& e) {
        throw input_error(std::string("option --inversion: ") + e.what());
    }
    opt.tol = {o.tol, 0};
    const auto curves = load_curve_file(o.curves);
    const auto spec = load_kinetic_file(o.kinetic, curves);
    const auto& curve = curves.find(spec.curve);
    const arclength_inverse<double, 3> inv(curve.curve, opt);

    const double t0 = spec.profile.start_time(), t1 = spec.profile.end_time();
    std::vector<double> times;
    if (by_dt) {
        const double steps = std::floor((t1 - t0) / o.dt * (1 + 1e-12));
        check_size("", "option --dt", steps > 9e18 ? std::numeric_limits<long long>::max() : static_cast<long long>(steps) + 1,
                   frames_limit);
        for (double k = 0; k <= steps; ++k) times.push_back(t0 + k * o.dt);
    } else {
        check_size("", "option --frames", o.frames, frames_limit);
        for (int k = 0; k < o.frames; ++k) times.push_back(o.frames == 1 ? t0 : k + 1 == o.frames ? t1 : t0 + (t1 - t0) * k / (o.frames - 1));
    }

    std::cout << "t,s,U,x,y,z,vx,vy,vz,speed";
    if (o.acceleration) std::cout << ",ax,ay,az";
    if (spec.orientation) std::cout << ",r00,r01,r02,r10,r11,r12,r20,r21,r22,qw,qx,qy,qz,a1,a2,a3";
    std::cout << '\n';
    const bool is3d = curve.dimension == 3;
    auto coord = [&](const vec<double, 3>& v, int d) { return d < 2 || is3d ? format_number(v[d]) : std::string(); };
    std::size_t hint = 0;  // the previous frame's place in the inversion table
    for (double t : times) {
        const auto m = sample_motion(inv, spec.profile, t, opt.method, &hint);
        std::cout << format_number(t) << ',' << format_number(m.s) << ',' << format_number(m.U);
        for (int d = 0; d < 3; ++d) std::cout << ',' << coord(m.position, d);
        for (int d = 0; d < 3; ++d) std::cout << ',' << coord(m.velocity, d);
        std::cout << ',' << format_number(m.speed);
        if (o.acceleration)
            for (int d = 0; d < 3; ++d) std::cout << ',' << coord(m.acceleration, d);
        if (spec.orientation) {
            const auto R = spec.orientation->rotation(t);
            for (const auto& row : R)
                for (double x : row) std::cout << ',' << format_number(x);
            for (double x : quaternion_from_matrix(R)) std::cout << ',' << format_number(x);
            for (double a : spec.orientation->angles(t)) std::cout << ',' << format_number(radians_to_degrees(a));
        }
        std::cout << '\n';
    }
}

}  // namespace

void add_animate_command(CLI::App& app) {
    auto o = std::make_shared<animate_options>();
    auto* sub = app.add_subcommand("animate", "Move along a curve under a kinetic spline (double interpolant method)");
    sub->add_option("--curves", o->curves, "Curve file (JSON)")->required();
    sub->add_option("--kinetic", o->kinetic, "Kinetic file (JSON)")->required();
    auto* dt = sub->add_option("--dt", o->dt, "Time step");
    auto* frames = sub->add_option("--frames", o->frames, "Number of frames, evenly spaced over the keys' time span")
                       ->check(CLI::Range(1, 100000000));
    dt->excludes(frames);
    sub->add_option("--inversion", o->inversion, "newton or bisection (or table)")->capture_default_str();
    sub->add_option("--tol", o->tol, "Inversion tolerance, relative to the length")->capture_default_str();
    sub->add_flag("--acceleration", o->acceleration, "Add the acceleration columns ax,ay,az");
    sub->callback([o, dt, frames] {
        if (dt->count() == 0 && frames->count() == 0) throw input_error("animate: give --dt DT or --frames N");
        run_animate(*o, dt->count() > 0);
    });
}

}  // namespace arcbench::cli
