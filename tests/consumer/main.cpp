// A project outside arcbench that uses the installed package: the length of a straight
// Bezier from (0,0) to (3,4) is 5.
#include <cmath>
#include <cstdio>

#include <arcbench/arclength.hpp>
#include <arcbench/bases.hpp>

int main() {
    arcbench::bezier_form<double, 2> b{{arcbench::vec<double, 2>{0, 0}, {1, 4.0 / 3}, {2, 8.0 / 3}, {3, 4}}};
    const auto r = arcbench::segment_arclength(arcbench::to_power(b), arcbench::arclength_options<double>{});
    std::printf("%.17g\n", r.value);
    return std::fabs(r.value - 5) <= 1e-14 ? 0 : 1;
}
