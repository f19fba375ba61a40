#include "cli/plot_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli/plot_canvas.hpp"
#include "matrvo/method.hpp"

namespace matrvo::cli::plot {

namespace {

constexpr Rgb kStallColour{1.0, 0.85, 0.1};

// The point halfway between the closest pair of vertices of two agents' placed
// outlines: near where they touch, whatever their sizes (the midpoint of two
// origins can be metres off for a bus).
Vec2 contact_point(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
    double best = std::numeric_limits<double>::infinity();
    Vec2 at = Vec2::Zero();
    for (const Polygon& pa : a)
        for (const Vec2& u : pa)
            for (const Polygon& pb : b)
                for (const Vec2& v : pb)
                    if (const double d = (u - v).squaredNorm(); d < best) {
                        best = d;
                        at = 0.5 * (u + v);
                    }
    return at;
}

std::vector<Vec2> placed(const Polygon& outline, const Pose& pose) {
    const double c = std::cos(pose.angle), s = std::sin(pose.angle);
    std::vector<Vec2> out;
    out.reserve(outline.size());
    for (const Vec2& v : outline)
        out.emplace_back(pose.position.x() + c * v.x() - s * v.y(),
                         pose.position.y() + s * v.x() + c * v.y());
    return out;
}

// Bounds of everything drawn: trajectories, goals and obstacles.
std::pair<Vec2, Vec2> bounds(const RunTrace& trace, const World& world) {
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    auto grow = [&](const Vec2& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    for (std::size_t i = 0; i < trace.agents(); ++i) {
        for (const Vec2& p : trace.trajectory(i)) grow(p);
        if (const auto g = world.goal(i)) grow(*g);
    }
    for (const auto& o : world.scenario().obstacles)
        for (const Vec2& v : o.vertices) grow(v);
    if (!(lo.x() <= hi.x())) return {Vec2(-10, -10), Vec2(10, 10)};
    return {lo, hi};
}

double largest_reach(const World& world) {
    double r = 0.0;
    for (std::size_t i = 0; i < world.agent_count(); ++i) r = std::max(r, world.reach(i));
    return r;
}

// One colour per agent: the palette for the first ten, then hues a golden angle
// apart.
Rgb agent_colour(std::size_t i) {
    if (i < 10) return palette(i);
    const double h = std::fmod(static_cast<double>(i) * 0.618033988749895, 1.0) * 6.0;
    const double v = 0.8, s = 0.75, c = v * s;
    const double x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
    const int k = static_cast<int>(h);
    const double r[] = {c, x, 0, 0, x, c}, g[] = {x, c, c, x, 0, 0}, b[] = {0, 0, x, c, c, x};
    return Rgb{r[k] + m, g[k] + m, b[k] + m};
}

std::string subtitle(const World& world) {
    const LivenessSummary live = world.liveness().summary();
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "%zu agents, %.1f s: %zu at goal, %zu exact collision pairs "
                  "(%zu pair-ticks), "
                  "%zu stalled",
                  world.agent_count(), world.time(), world.agents_at_goal(),
                  world.stats().exact_collision_pairs.size(), world.stats().exact_collision_ticks,
                  live.stalled);
    return buf;
}

void draw_run(cairo_t* cr, const RunTrace& trace, const World& world) {
    const Rect frame{70, 60, kRunWidth - 90.0, kRunHeight - 125.0};
    const auto [lo, hi] = bounds(trace, world);
    const auto [xs, ys] = equal_aspect(frame, lo, hi, largest_reach(world) + 1.0);
    Axes ax(cr, frame, xs, ys);
    ax.draw_axes("x (m)", "y (m)");
    ax.clip();
    for (const auto& o : world.scenario().obstacles) ax.polygon(o.vertices, kGrey, 0.6, 1.0);
    const std::size_t n = trace.agents();
    for (std::size_t k = 0; k < trace.snapshots(); ++k)
        for (std::size_t i = 0; i < n; ++i)
            ax.polygon(placed(world.shape(i).outline, trace.snapshot_pose(k, i)), agent_colour(i),
                       0.12, 0.6);
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Vec2> path = trace.trajectory(i);
        ax.polyline(path, agent_colour(i), kTrajectoryWidth);
        if (!path.empty()) ax.marker(path.front(), agent_colour(i), Marker::dot, 5);
        if (const auto g = world.goal(i)) ax.marker(*g, agent_colour(i), Marker::cross, 7);
    }
    for (std::size_t i = 0; i < n; ++i)
        ax.polygon(placed(world.shape(i).outline, world.pose(i)), agent_colour(i), 0.35, 1.0);
    for (const RunTrace::Collision& c : trace.collisions())
        ax.marker(c.at, kRed, Marker::cross, 11);
    for (std::size_t i = 0; i < n; ++i)
        if (world.liveness().agent(i).stalled)
            ax.marker(world.pose(i).position, kStallColour, Marker::diamond, 13);
    ax.unclip();

    char every[64];
    std::snprintf(every, sizeof(every), "outline every %g s", kOutlineEverySeconds);
    const LegendEntry legend[] = {
        {"trajectory (a colour per agent)", palette(0)},
        {every, palette(0), false, false, true, false, Marker::dot, 0.25},
        {"start", kGrey, false, false, false, true, Marker::dot},
        {"goal", kGrey, false, false, false, true, Marker::cross},
        {"exact collision starts", kRed, false, false, false, true, Marker::cross},
        {"stalled at the end", kStallColour, false, false, false, true, Marker::diamond}};
    draw_legend(cr, frame.x + frame.w - 6, frame.y + 6, legend);
    draw_title(cr, kRunWidth,
               world.scenario().name + " - " + std::string(method_name(world.method())),
               subtitle(world));
}

}  // namespace

RunTrace::RunTrace(const World& world, int max_ticks)
    : agents_(world.agent_count()),
      outline_every_(
          std::max(1, static_cast<int>(std::lround(kOutlineEverySeconds / world.time_step())))) {
    const auto ticks = static_cast<std::size_t>(max_ticks) + 1;
    positions_.reserve(ticks * agents_);
    snapshot_ticks_.reserve(ticks / static_cast<std::size_t>(outline_every_) + 1);
    snapshot_poses_.reserve(snapshot_ticks_.capacity() * agents_);
    touching_.reserve(agents_);
}

void RunTrace::observe(const World& world) {
    const int tick = ticks_++;
    for (std::size_t i = 0; i < agents_; ++i) positions_.push_back(world.pose(i).position);
    if (tick % outline_every_ == 0) {
        snapshot_ticks_.push_back(tick);
        for (std::size_t i = 0; i < agents_; ++i) snapshot_poses_.push_back(world.pose(i));
    }
    // A contact lasting many ticks is one mark, at its first tick.
    for (const auto& [a, b] : world.colliding_pairs())
        if (std::find(touching_.begin(), touching_.end(), std::pair(a, b)) == touching_.end())
            collisions_.push_back(
                Collision{contact_point(world.placed_pieces(static_cast<std::size_t>(a)),
                                        world.placed_pieces(static_cast<std::size_t>(b))),
                          tick, a, b});
    touching_.assign(world.colliding_pairs().begin(), world.colliding_pairs().end());
}

std::vector<Vec2> RunTrace::trajectory(std::size_t i) const {
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(ticks_));
    for (std::size_t k = 0; k < static_cast<std::size_t>(ticks_); ++k)
        out.push_back(positions_[k * agents_ + i]);
    return out;
}

void write_run_plot(PlotFile& file, const RunTrace& trace, const World& world) {
    file.write(kRunWidth, kRunHeight, [&](cairo_t* cr) { draw_run(cr, trace, world); });
}

}  // namespace matrvo::cli::plot
