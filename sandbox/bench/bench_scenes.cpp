#include "bench/bench_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "matrvo/shape_library.hpp"

namespace matrvo {

namespace {
AgentDef base(const ShapePtr& shape) {
    AgentDef d;
    d.shape = shape;
    d.max_speed = 2.0;
    d.pref_speed = 1.5;
    d.goal_radius = 0.5;
    return d;
}
}  // namespace

std::vector<AgentDef> antipodal_ring(std::span<const ShapePtr> shapes, int n, double spacing) {
    std::vector<AgentDef> out;
    if (n <= 0 || shapes.empty()) return out;
    out.reserve(static_cast<std::size_t>(n));
    const double radius = std::max(spacing * n / (2.0 * std::numbers::pi), spacing);
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        AgentDef d = base(shapes[static_cast<std::size_t>(i) % shapes.size()]);
        d.position = Vec2(radius * std::cos(a), radius * std::sin(a));
        d.goal = -d.position;
        d.heading = a + std::numbers::pi;  // facing the centre
        out.push_back(d);
    }
    return out;
}

std::vector<AgentDef> lattice_crossing(std::span<const ShapePtr> shapes, int n, double gap) {
    std::vector<AgentDef> out;
    if (n <= 0 || shapes.empty()) return out;
    out.reserve(static_cast<std::size_t>(n));
    double extent = 0.0;
    for (const ShapePtr& s : shapes) extent = std::max(extent, 2.0 * s->disc.r);
    const double pitch = extent + gap;
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const double span = pitch * side;
    for (int i = 0; i < n; ++i) {
        const int row = i / side, col = i % side;
        AgentDef d = base(shapes[static_cast<std::size_t>(i) % shapes.size()]);
        d.position = Vec2(col * pitch, row * pitch);
        const bool east = (row + col) % 2 == 0;
        d.heading = east ? 0.0 : std::numbers::pi / 2;
        d.goal = d.position + (east ? Vec2(span, 0) : Vec2(0, span));
        out.push_back(d);
    }
    return out;
}

std::vector<ShapePtr> mixed_bench_shapes(const ShapeLibrary& library) {
    CtmatOptions opt;
    opt.max_tuples = 3;
    std::vector<ShapePtr> out;
    for (const char* name :
         {"sedan", "bicycle", "pedestrian", "wheelchair", "l_robot", "motorcycle"})
        out.push_back(library.get(name, opt));
    return out;
}

}  // namespace matrvo
