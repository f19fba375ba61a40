// Two agents of different outlines, built from their vertices, start facing each other on one
// line and swap places: each must steer around the other to reach its goal. Prints both
// positions every simulated second, then one line that says whether both reached their goals
// without their outlines ever overlapping; the exit code is 0 only then.
//
// Only the installed public API is used (include/matrvo), so this builds against an install tree:
//     cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<prefix>
//     cmake --build build-example && build-example/steer_two_shapes
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "matrvo/matrvo.hpp"

namespace {

// A shape from outline vertices (metres, local frame, x forward), checked the way a shape file
// is: make_shape_model expects a simple polygon and builds its CTMAT, disc and ellipse.
std::shared_ptr<const matrvo::ShapeModel> shape_from_vertices(const std::string& name,
                                                              const matrvo::Polygon& vertices) {
    if (!matrvo::is_simple(vertices)) {
        std::fprintf(stderr, "%s: the outline is not a simple polygon\n", name.c_str());
        return nullptr;
    }
    matrvo::ShapeDef def;
    def.name = name;
    def.vertices = vertices;
    return std::make_shared<const matrvo::ShapeModel>(matrvo::make_shape_model(def));
}

// The outline placed at the agent's pose, in the world frame.
matrvo::Polygon world_outline(const matrvo::ShapeModel& shape, const matrvo::Vec2& position,
                              double heading) {
    const double cs = std::cos(heading);
    const double sn = std::sin(heading);
    matrvo::Polygon out;
    out.reserve(shape.outline.size());
    for (const matrvo::Vec2& v : shape.outline) out.push_back(position + matrvo::rotate(v, cs, sn));
    return out;
}

}  // namespace

int main() {
    using matrvo::Vec2;
    // An L-shaped robot (not convex: the CTMAT follows the notch, a disc would not) and a
    // 2 m x 1 m cart, both with their origin at the centre of their bounding box.
    const auto robot =
        shape_from_vertices("l_robot", {Vec2(-0.6, -0.6), Vec2(0.6, -0.6), Vec2(0.6, -0.1),
                                        Vec2(-0.1, -0.1), Vec2(-0.1, 0.6), Vec2(-0.6, 0.6)});
    const auto cart = shape_from_vertices(
        "cart", {Vec2(-1.0, -0.5), Vec2(1.0, -0.5), Vec2(1.0, 0.5), Vec2(-1.0, 0.5)});
    if (!robot || !cart) return 2;

    matrvo::Simulation sim;  // the matrvo method, default horizons
    matrvo::AgentDef a;
    a.shape = robot;
    a.position = Vec2(-6.0, 0.0);
    a.goal = Vec2(6.0, 0.0);
    matrvo::AgentDef b;
    b.shape = cart;
    b.position = Vec2(6.0, 0.0);
    b.heading = std::numbers::pi;  // facing the robot
    b.goal = Vec2(-6.0, 0.0);
    const matrvo::AgentId ida = sim.add_agent(a);
    const matrvo::AgentId idb = sim.add_agent(b);

    const double dt = 0.05;
    const int steps_per_second = 20;
    const double time_limit = 40.0;  // s; 12 m at 1.5 m/s plus the detour takes about 10 s
    bool overlap = false;
    for (int step = 0; step * dt < time_limit; ++step) {
        if (step % steps_per_second == 0) {
            const Vec2 pa = sim.position(ida);
            const Vec2 pb = sim.position(idb);
            std::printf("t = %4.1f s   %s (%6.2f, %5.2f)   %s (%6.2f, %5.2f)\n", sim.time(),
                        robot->name.c_str(), pa.x(), pa.y(), cart->name.c_str(), pb.x(), pb.y());
        }
        if (sim.reached_goal(ida) && sim.reached_goal(idb)) break;
        sim.step(dt);
        // The exact outlines, not the steering proxies, decide whether the agents touched.
        if (matrvo::polygons_intersect(world_outline(*robot, sim.position(ida), sim.heading(ida)),
                                       world_outline(*cart, sim.position(idb), sim.heading(idb)))) {
            if (!overlap) std::printf("t = %4.1f s   the outlines overlap\n", sim.time());
            overlap = true;
        }
    }

    const bool done = sim.reached_goal(ida) && sim.reached_goal(idb);
    if (done && !overlap) {
        std::printf("both agents at their goals after %.2f s, outlines never overlapped\n",
                    sim.time());
        return 0;
    }
    std::printf("FAILED after %.2f s: %s at goal: %s, %s at goal: %s, outlines overlapped: %s\n",
                sim.time(), robot->name.c_str(), sim.reached_goal(ida) ? "yes" : "no",
                cart->name.c_str(), sim.reached_goal(idb) ? "yes" : "no", overlap ? "yes" : "no");
    return 1;
}
