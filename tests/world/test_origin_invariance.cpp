// Moving an outline in its local frame (vertices + d) and its agents to match (origin and goal
// - R(heading) d, so that every body covers the same ground) changes no outcome. Scene: eight
// 4.5 x 1.8 m rectangles swapping across a 15 m ring, heading policy `fixed` (the heading never
// changes, so the same offset matches the start and the goal; a turning body turns about its
// origin, and moving the origin changes the motion itself).
//
// Tolerance: the steering sees the same relative geometry in exact arithmetic (neighbours are
// found by bounding-disc centres, preferred velocities point from origin to goal, the CTMAT is
// built from the moved vertices), but every double and Box2D's float32 positions round
// differently once the origin is 2.4 m from the body's centre. Outcomes must match (the same
// agents arrive, no exact collision in either run); arrival times within 0.5 s and body centres
// within 0.1 m at every tick, which is a millimetre-level rounding difference amplified at most
// by the few active-set switches of a crowded ring, not a different motion.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario/scenario.hpp"
#include "world/world.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

void write_rect(const fs::path& file, const std::string& name, const Vec2& d) {
    std::ofstream(file) << "{\"name\": \"" << name << "\", \"mass\": 1450, \"vertices\": [["
                        << -2.25 + d.x() << ", " << -0.9 + d.y() << "], [" << 2.25 + d.x() << ", "
                        << -0.9 + d.y() << "], [" << 2.25 + d.x() << ", " << 0.9 + d.y() << "], ["
                        << -2.25 + d.x() << ", " << 0.9 + d.y() << "]]}\n";
}

Scenario ring_of(const std::string& shape, const Vec2& d) {
    Scenario s;
    s.name = "invariance_" + shape;
    s.shapes_dir = "shapes";
    s.duration = 60.0;
    s.agent_defaults.max_speed = 2.0;
    s.agent_defaults.pref_speed = 1.5;
    s.agent_defaults.goal_radius = 0.5;
    constexpr int n = 8;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / n;
        const Vec2 u(std::cos(a), std::sin(a));
        ScenarioAgent ag;
        ag.shape = shape;
        ag.heading = a + M_PI;  // facing the centre
        const Vec2 off = rotate(d, std::cos(ag.heading), std::sin(ag.heading));  // R(heading) d
        ag.position = 15.0 * u - off;
        ag.goal = -15.0 * u - off;
        ag.params = s.agent_defaults;
        s.agents.push_back(ag);
    }
    return s;
}

TEST(OriginInvariance, MovingTheOutlineInItsFrameChangesNoOutcome) {
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "invariance";
    fs::create_directories(dir / "shapes");
    const Vec2 d(2.25, 0.9);  // the rectangle given from its corner
    write_rect(dir / "shapes" / "centred.json", "centred", Vec2::Zero());
    write_rect(dir / "shapes" / "corner.json", "corner", d);
    const LoadedScenario a = prepare_scenario(ring_of("centred", Vec2::Zero()), dir / "a.json");
    const LoadedScenario b = prepare_scenario(ring_of("corner", d), dir / "b.json");
    // The CTMAT of the moved outline is the moved CTMAT.
    const ShapeModel& ma = *a.shapes.at("centred");
    const ShapeModel& mb = *b.shapes.at("corner");
    ASSERT_EQ(ma.ctmat.circles.size(), mb.ctmat.circles.size());
    for (std::size_t k = 0; k < ma.ctmat.circles.size(); ++k) {
        EXPECT_NEAR((ma.ctmat.circles[k].c + d - mb.ctmat.circles[k].c).norm(), 0.0, 1e-9);
        EXPECT_NEAR(ma.ctmat.circles[k].r, mb.ctmat.circles[k].r, 1e-9);
    }
    for (Method m : {Method::matrvo, Method::orca}) {
        SCOPED_TRACE(std::string(method_name(m)));
        World wa(a, WorldOptions{m, 1}), wb(b, WorldOptions{m, 1});
        double worst = 0.0;
        for (int t = 0; t < a.scenario.steps(); ++t) {
            wa.step();
            wb.step();
            for (std::size_t i = 0; i < wa.agent_count(); ++i) {
                const Pose pb = wb.pose(i);
                const Vec2 centre_b =
                    pb.position + rotate(d, std::cos(pb.angle), std::sin(pb.angle));
                worst = std::max(worst, (wa.pose(i).position - centre_b).norm());
            }
        }
        EXPECT_LT(worst, 0.1);
        EXPECT_EQ(wa.stats().exact_collision_ticks, wb.stats().exact_collision_ticks);
        EXPECT_EQ(wb.stats().exact_collision_ticks, 0u);
        for (std::size_t i = 0; i < wa.agent_count(); ++i) {
            const double ta = wa.liveness().agent(i).arrival_time;
            const double tb = wb.liveness().agent(i).arrival_time;
            EXPECT_EQ(ta >= 0.0, tb >= 0.0) << "agent " << i;
            EXPECT_NEAR(ta, tb, 0.5) << "agent " << i;
        }
        EXPECT_EQ(wa.liveness().summary().arrived, wb.liveness().summary().arrived);
        std::cout << method_name(m) << ": largest body-centre difference " << worst
                  << " m, arrived " << wb.liveness().summary().arrived << "/" << wb.agent_count()
                  << "\n";
    }
}

}  // namespace
}  // namespace matrvo
