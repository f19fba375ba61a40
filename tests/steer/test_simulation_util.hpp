#pragma once
// Helpers shared by the simulation tests: shipped shapes, world outlines, exact overlap.
#include <memory>
#include <string>

#include "matrvo/polygon.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/simulation.hpp"

namespace matrvo::test {

inline const ShapeLibrary& shapes() {
    static ShapeLibrary lib(std::string(MATRVO_ASSETS_DIR) + "/shapes");
    return lib;
}

inline std::shared_ptr<const ShapeModel> shape(const std::string& name) {
    return shapes().get(name);
}

// A method name usable in a test name ("matrvo-pre" -> "matrvo_pre").
inline std::string test_name(std::string_view name) {
    std::string s(name);
    for (char& c : s)
        if (c == '-') c = '_';
    return s;
}

// The exact outline of an agent at its current pose.
inline Polygon world_outline(const Simulation& sim, AgentId id) {
    const ShapeModel& m = sim.shape(id);
    const double h = sim.heading(id), cs = std::cos(h), sn = std::sin(h);
    const Vec2 p = sim.position(id);
    Polygon out;
    out.reserve(m.outline.size());
    for (const Vec2& v : m.outline) out.push_back(rotate(v, cs, sn) + p);
    return out;
}

// Exact: the closed outlines of a and b share a point.
inline bool outlines_overlap(const Simulation& sim, AgentId a, AgentId b) {
    return polygons_intersect(world_outline(sim, a), world_outline(sim, b));
}

}  // namespace matrvo::test
