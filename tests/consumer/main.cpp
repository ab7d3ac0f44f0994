// A project outside arcbench that uses the installed package: the length of a straight
// Bezier from (0,0) to (3,4) is 5.
#include <cmath>
#include <cstdio>

// Every installed header, so that the consumer build (-Wall -Wextra -Wpedantic -Werror, with
// and without -march=native; run_consumer.cmake) sees each of them.
#include <arcbench/adaptive_gauss_kronrod.hpp>
#include <arcbench/arclength.hpp>
#include <arcbench/bases.hpp>
#include <arcbench/batch.hpp>
#include <arcbench/chord_sum.hpp>
#include <arcbench/cubic.hpp>
#include <arcbench/curve_file.hpp>
#include <arcbench/curve_sets.hpp>
#include <arcbench/input_error.hpp>
#include <arcbench/inversion.hpp>
#include <arcbench/kinetic.hpp>
#include <arcbench/kinetic_file.hpp>
#include <arcbench/kochanek_bartels.hpp>
#include <arcbench/orientation.hpp>
#include <arcbench/quadrature_result.hpp>
#include <arcbench/reference.hpp>
#include <arcbench/simpson.hpp>
#include <arcbench/speed_error_bound.hpp>
#include <arcbench/speed_minima.hpp>
#include <arcbench/speed_singularities.hpp>
#include <arcbench/spline.hpp>
#include <arcbench/vec.hpp>

int main() {
    arcbench::bezier_form<double, 2> b{{arcbench::vec<double, 2>{0, 0}, {1, 4.0 / 3}, {2, 8.0 / 3}, {3, 4}}};
    const auto r = arcbench::segment_arclength(arcbench::to_power(b), arcbench::arclength_options<double>{});
    std::printf("%.17g\n", r.value);
    return std::fabs(r.value - 5) <= 1e-14 ? 0 : 1;
}
