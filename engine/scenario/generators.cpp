#include "matrvo/generators.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "matrvo/input_error.hpp"
#include "scenario/split_mix.hpp"

namespace matrvo {
namespace {

ScenarioAgent make_agent(const Generator& g, const AgentParams& defaults, int k, const Vec2& p,
                         const Vec2& goal) {
    ScenarioAgent a;
    a.shape = g.shapes[static_cast<std::size_t>(k) % g.shapes.size()];
    a.position = p;
    a.goal = goal;
    a.via = g.via;
    a.heading = heading_toward(p, a.via.empty() ? goal : a.via.front());
    a.params = g.params ? *g.params : defaults;
    return a;
}

double shape_radius(const ShapeSet& shapes, const std::string& name) {
    const ShapeModel& m = *shapes.at(name);
    return m.reach();
}

void ring(const Generator& g, const AgentParams& d, std::vector<ScenarioAgent>& out) {
    for (int k = 0; k < g.count; ++k) {
        const double a = 2.0 * kPi * k / g.count;
        const Vec2 u(std::cos(a), std::sin(a));
        out.push_back(make_agent(g, d, k, g.center + g.radius * u, g.center - g.radius * u));
    }
}

void two_streams(const Generator& g, const AgentParams& d, std::vector<ScenarioAgent>& out) {
    // Each stream is a block of rows x cols; rows across the direction of travel.
    const int per_stream = g.count / 2;
    const int rows = g.rows > 0 ? g.rows : static_cast<int>(std::ceil(std::sqrt(per_stream)));
    const int cols = (per_stream + rows - 1) / rows;
    int k = 0;
    for (int s = 0; s < 2; ++s) {
        const Vec2 dir = s == 0 ? Vec2(1.0, 0.0) : Vec2(0.0, 1.0);
        const Vec2 side = perp(dir);
        const int n = s == 0 ? per_stream : g.count - per_stream;
        for (int i = 0; i < n; ++i) {
            const int row = i % rows, col = i / rows;
            const Vec2 p = g.center - g.offset * dir - col * g.spacing * dir +
                           (row - 0.5 * (rows - 1)) * g.spacing * side;
            // The whole block travels past the crossing: its last column ends `offset` beyond it.
            out.push_back(
                make_agent(g, d, k++, p, p + (2.0 * g.offset + (cols - 1) * g.spacing) * dir));
        }
    }
}

void lattice(const Generator& g, const AgentParams& d, std::vector<ScenarioAgent>& out) {
    int k = 0;
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            const Vec2 p = g.origin + Vec2(c * g.spacing, r * g.spacing);
            out.push_back(make_agent(g, d, k++, p, p + g.goal_offset));
        }
}

// The bounding discs placed so far, hashed on a uniform grid of cells at least as wide as the
// largest clearance test (2 r_max + 0.1), so that a candidate is tested against the discs of the
// 3 x 3 cells around it only: the same answer as testing every disc, in time independent of
// the group's size.
class PlacedDiscs {
  public:
    PlacedDiscs(const Vec2& origin, double cell) : origin_(origin), cell_(cell) {}
    bool clear(const Vec2& p, double r) const {
        const auto [cx, cy] = cell_of(p);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const auto it = cells_.find(key(cx + dx, cy + dy));
                if (it == cells_.end()) continue;
                for (const std::size_t k : it->second)
                    if ((p - discs_[k].first).norm() < r + discs_[k].second + 0.1) return false;
            }
        return true;
    }
    void add(const Vec2& p, double r) {
        const auto [cx, cy] = cell_of(p);
        cells_[key(cx, cy)].push_back(discs_.size());
        discs_.emplace_back(p, r);
    }

  private:
    std::pair<std::int64_t, std::int64_t> cell_of(const Vec2& p) const {
        return {static_cast<std::int64_t>(std::floor((p.x() - origin_.x()) / cell_)),
                static_cast<std::int64_t>(std::floor((p.y() - origin_.y()) / cell_))};
    }
    static std::uint64_t key(std::int64_t x, std::int64_t y) {
        return (static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint64_t>(y & 0xffffffff);
    }
    Vec2 origin_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
    std::vector<std::pair<Vec2, double>> discs_;
};

void box(const Generator& g, const AgentParams& d, const ShapeSet& shapes, std::uint64_t seed,
         const std::string& file, const std::string& where, std::vector<ScenarioAgent>& out) {
    SplitMix64 rng{seed};
    double r_max = 0.0;
    for (const std::string& shape : g.shapes) r_max = std::max(r_max, shape_radius(shapes, shape));
    PlacedDiscs placed(g.min, 2.0 * r_max + 0.1);  // bounding discs of this group
    for (int k = 0; k < g.count; ++k) {
        const std::string& shape = g.shapes[static_cast<std::size_t>(k) % g.shapes.size()];
        const double r = shape_radius(shapes, shape);
        bool ok = false;
        Vec2 p;
        for (int attempt = 0; attempt < 2000 && !ok; ++attempt) {
            p = Vec2(g.min.x() + r + (g.max.x() - g.min.x() - 2 * r) * rng.uniform01(),
                     g.min.y() + r + (g.max.y() - g.min.y() - 2 * r) * rng.uniform01());
            ok = placed.clear(p, r);
        }
        if (!ok || g.max.x() - g.min.x() < 2 * r || g.max.y() - g.min.y() < 2 * r)
            throw InputError(
                file, where,
                "box too small to place " + std::to_string(g.count) + " agents without overlap");
        placed.add(p, r);
        out.push_back(make_agent(g, d, k, p, p + (g.goal_min - g.min)));
    }
}

}  // namespace

double heading_toward(const Vec2& from, const Vec2& to) {
    const Vec2 d = to - from;
    return d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
}

std::vector<ScenarioAgent> expand_generator(const Generator& g, const AgentParams& defaults,
                                            const ShapeSet& shapes, std::uint64_t seed,
                                            const std::string& file, const std::string& where) {
    if (g.shapes.empty()) throw InputError(file, where + "/shapes", "needs at least one shape");
    std::vector<ScenarioAgent> out;
    switch (g.kind) {
        case GeneratorKind::ring:
            ring(g, defaults, out);
            break;
        case GeneratorKind::two_streams:
            two_streams(g, defaults, out);
            break;
        case GeneratorKind::lattice:
            lattice(g, defaults, out);
            break;
        case GeneratorKind::box:
            box(g, defaults, shapes, seed, file, where, out);
            break;
    }
    return out;
}

}  // namespace matrvo
