#pragma once
// `sandbox bench --plot FILE.svg|png`: milliseconds per steering step against
// the number of agents, one line per method (colour), scene (solid ring, dashed
// lattice) and thread count (marker). Both axes are logarithmic when their
// values span a factor of ten or more.
#include <string>
#include <vector>

namespace matrvo::cli::plot {

class PlotFile;

inline constexpr int kBenchWidth = 900;
inline constexpr int kBenchHeight = 600;

struct BenchPoint {
    std::string scene;
    std::string method;
    int agents = 0;
    int threads = 1;
    double ms_per_step = 0.0;
};

void write_bench_plot(PlotFile& file, const std::vector<BenchPoint>& points, int steps);

}  // namespace matrvo::cli::plot
