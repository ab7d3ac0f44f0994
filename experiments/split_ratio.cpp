// split_ratio.cpp: the study behind arclength_options::split_ratio.  For each ratio, the mean
// number of speed evaluations, the worst relative error against the 50-digit reference and the
// time of adaptive Gauss on the random set (256 Beziers, seed 1) and the hard set, at 1e-12 and
// 1e-14.  Usage: arcbench_split_ratio [reference-cache-file]
#include <chrono>
#include <cstdio>

#include "arcbench/arclength.hpp"
#include "arcbench/curve_sets.hpp"
#include "arcbench/reference.hpp"

using namespace arcbench;

int main(int argc, char** argv) {
    set_reference_cache_file(argc > 1 ? argv[1] : "arcbench-reference-cache.txt");
    std::vector<std::pair<std::string, std::vector<cubic<double, 3>>>> sets;
    sets.push_back({"random", random_beziers(1, 256)});
    std::vector<cubic<double, 3>> hard;
    for (const auto& h : hard_curves()) hard.push_back(h.curve.segments[0]);
    sets.push_back({"hard", hard});
    std::printf("set,rule_points,tolerance,split_ratio,mean_evaluations,max_rel_error,ns_per_curve\n");
    for (const auto& [name, curves] : sets) {
        std::vector<long double> ref;  // not rounded to double: that alone is up to half an ulp
        for (const auto& c : curves) ref.push_back(static_cast<long double>(reference_arclength(c).value));
        for (int points : {15, 31, 61})
        for (double tol : {1e-12, 1e-14})
            for (double ratio : {0.0, 0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 1e300}) {
                arclength_options<double> o;
                o.rule_points = points;
                o.tol = {tol, 0};
                o.split_ratio = ratio;
                double evals = 0;
                long double worst = 0;
                const int reps = 20;
                const auto t0 = std::chrono::steady_clock::now();
                for (int r = 0; r < reps; ++r)
                    for (std::size_t i = 0; i < curves.size(); ++i) {
                        const auto q = segment_arclength(curves[i], o);
                        if (r == 0) {
                            evals += double(q.evaluations);
                            if (ref[i] > 0) worst = std::max(worst, std::fabs(static_cast<long double>(q.value) - ref[i]) / ref[i]);
                        }
                    }
                const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                                  (reps * double(curves.size()));
                std::printf("%s,%d,%g,%g,%.1f,%.2e,%.0f\n", name.c_str(), points, tol, ratio, evals / double(curves.size()), double(worst), ns);
            }
    }
}
