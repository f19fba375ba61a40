#include "cli/plot_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

#include "cli/plot_canvas.hpp"

namespace matrvo::cli::plot {

namespace {

using SeriesKey = std::tuple<std::string, std::string, int>;  // scene, method, threads

// A logarithmic scale when the values span a factor of ten, else a linear one
// from zero.
Scale axis_for(double lo, double hi) {
    // A little room beyond the extreme points, so that no marker sits on the frame.
    if (lo > 0 && hi >= 10 * lo) return log_scale(lo / 1.3, hi * 1.3);
    return zero_based_scale(0.0, hi);
}

template <class T>
std::size_t index_of(std::vector<T>& seen, const T& v) {
    const auto it = std::find(seen.begin(), seen.end(), v);
    if (it != seen.end()) return static_cast<std::size_t>(it - seen.begin());
    seen.push_back(v);
    return seen.size() - 1;
}

constexpr Marker kThreadMarkers[] = {Marker::dot, Marker::square, Marker::triangle,
                                     Marker::diamond};

void draw_bench(cairo_t* cr, const std::vector<BenchPoint>& points, int steps) {
    const Rect frame{90, 60, kBenchWidth - 110.0, kBenchHeight - 130.0};
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = 0;
    double y_lo = x_lo, y_hi = 0;
    std::map<SeriesKey, std::vector<Vec2>> series;
    std::vector<std::string> methods, scenes;
    std::vector<int> threads;
    for (const BenchPoint& p : points) {
        x_lo = std::min(x_lo, double(p.agents));
        x_hi = std::max(x_hi, double(p.agents));
        y_lo = std::min(y_lo, p.ms_per_step);
        y_hi = std::max(y_hi, p.ms_per_step);
        series[{p.scene, p.method, p.threads}].emplace_back(p.agents, p.ms_per_step);
        index_of(methods, p.method);
        index_of(scenes, p.scene);
        index_of(threads, p.threads);
    }
    Scale xs = axis_for(x_lo, x_hi), ys = axis_for(y_lo, y_hi);
    if (!xs.log && x_lo == x_hi) xs = Scale{0, 2 * x_hi, false};  // one size: centred
    Axes ax(cr, frame, xs, ys);
    ax.draw_axes(xs.log ? "agents (log)" : "agents", ys.log ? "ms per step (log)" : "ms per step");
    ax.clip();
    std::vector<LegendEntry> legend;
    for (auto& [key, pts] : series) {
        const auto& [scene, method, thr] = key;
        std::sort(pts.begin(), pts.end(),
                  [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
        const Rgb c = palette(index_of(methods, method));
        const bool dashed = index_of(scenes, scene) % 2 == 1;
        const Marker m = kThreadMarkers[index_of(threads, thr) % std::size(kThreadMarkers)];
        ax.polyline(pts, c, 2.0, dashed);
        for (const Vec2& p : pts) ax.marker(p, c, m, 8);
        legend.push_back({method + ", " + scene + ", " + std::to_string(thr) + " thr", c, true,
                          dashed, false, true, m});
    }
    ax.unclip();
    draw_legend(cr, frame.x + 6, frame.y + 6, legend, 0.0);
    char sub[128];
    std::snprintf(sub, sizeof(sub), "mean wall time of one steering step over %d steps", steps);
    draw_title(cr, kBenchWidth, "Steering speed per method", sub);
}

}  // namespace

void write_bench_plot(PlotFile& file, const std::vector<BenchPoint>& points, int steps) {
    file.write(kBenchWidth, kBenchHeight, [&](cairo_t* cr) { draw_bench(cr, points, steps); });
}

}  // namespace matrvo::cli::plot
