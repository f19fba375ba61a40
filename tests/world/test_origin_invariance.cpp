// Moving an outline in its local frame (vertices + d) and its agents to match (origin and goal
// - R(heading) d, so that every body covers the same ground) changes no outcome. Scene: eight
// 4.5 x 1.8 m rectangles swapping across a 15 m ring, heading policy `fixed` (the heading never
// changes, so the same offset matches the start and the goal; a turning body turns about its
// origin, and moving the origin changes the motion itself).
//
// What must hold (the outcome): the same agents arrive and no exact collision, for every method.
// Beyond that, the motion itself agrees to rounding for as long as rounding stays small: the
// steering sees the same relative geometry in exact arithmetic (neighbours by bounding-disc
// centres, preferred velocities from origin to goal, the CTMAT built from the moved vertices);
// only the rounding of doubles and of Box2D's float32 positions (an ulp is 2e-6 m at 20 m)
// differs once the origin is 2.4 m from the centre. ORCA keeps that to a few ulps for the whole
// run. MATRVO does for the first seconds, then amplifies it: the same scene with one agent moved
// by 10 um (no origin change at all) ends 12 m apart after 20 s (the eight rectangles settle
// who passes first by a hair), so for MATRVO the motion is compared over the approach only and
// the outcome over the whole run (docs/liveness.md, "Sensitivity").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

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
    // The steering geometry is under test, without the liveness layer: its stall test is a
    // threshold, and a difference of one ulp can flip a decision and with it the run.
    s.params.liveness.enabled = false;
    constexpr int n = 8;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        const Vec2 u(std::cos(a), std::sin(a));
        ScenarioAgent ag;
        ag.shape = shape;
        ag.heading = a + std::numbers::pi;  // facing the centre
        const Vec2 off = rotate(d, std::cos(ag.heading), std::sin(ag.heading));  // R(heading) d
        ag.position = 15.0 * u - off;
        ag.goal = -15.0 * u - off;
        ag.params = s.agent_defaults;
        s.agents.push_back(ag);
    }
    return s;
}

struct Runs {
    LoadedScenario a, b;
    Vec2 d;
};

Runs runs() {
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "invariance";
    fs::create_directories(dir / "shapes");
    const Vec2 d(2.25, 0.9);  // the rectangle given from its corner
    write_rect(dir / "shapes" / "centred.json", "centred", Vec2::Zero());
    write_rect(dir / "shapes" / "corner.json", "corner", d);
    return Runs{prepare_scenario(ring_of("centred", Vec2::Zero()), dir / "a.json"),
                prepare_scenario(ring_of("corner", d), dir / "b.json"), d};
}

// Runs both scenes with `m`; checks the outcome; returns the largest body-centre difference.
double compare(const Runs& r, Method m, bool exact_motion, int ticks = -1) {
    World wa(r.a, WorldOptions{m, 1}), wb(r.b, WorldOptions{m, 1});
    double worst = 0.0;
    const int steps = ticks > 0 ? ticks : r.a.scenario.steps();
    for (int t = 0; t < steps; ++t) {
        wa.step();
        wb.step();
        for (std::size_t i = 0; i < wa.agent_count(); ++i) {
            const Pose pb = wb.pose(i);
            const Vec2 centre_b = pb.position + rotate(r.d, std::cos(pb.angle), std::sin(pb.angle));
            worst = std::max(worst, (wa.pose(i).position - centre_b).norm());
        }
    }
    EXPECT_EQ(wa.stats().exact_collision_ticks, 0u);
    EXPECT_EQ(wb.stats().exact_collision_ticks, 0u);
    if (ticks > 0) {
        EXPECT_LT(worst, 1e-3);
        return worst;
    }
    for (std::size_t i = 0; i < wa.agent_count(); ++i) {
        const double ta = wa.liveness().agent(i).arrival_time;
        const double tb = wb.liveness().agent(i).arrival_time;
        EXPECT_EQ(ta >= 0.0, tb >= 0.0) << "agent " << i;
        if (exact_motion) {
            EXPECT_NEAR(ta, tb, 1e-9) << "agent " << i;
        }
    }
    if (exact_motion) {
        EXPECT_LT(worst, 1e-3);
    }
    return worst;
}

TEST(OriginInvariance, MovingTheOutlineInItsFrameChangesNoOutcome) {
    const Runs r = runs();
    // The CTMAT of the moved outline is the moved CTMAT.
    const ShapeModel& ma = *r.a.shapes.at("centred");
    const ShapeModel& mb = *r.b.shapes.at("corner");
    ASSERT_EQ(ma.ctmat.circles.size(), mb.ctmat.circles.size());
    for (std::size_t k = 0; k < ma.ctmat.circles.size(); ++k) {
        EXPECT_NEAR((ma.ctmat.circles[k].c + r.d - mb.ctmat.circles[k].c).norm(), 0.0, 1e-9);
        EXPECT_NEAR(ma.ctmat.circles[k].r, mb.ctmat.circles[k].r, 1e-9);
    }
    for (Method m : {Method::matrvo, Method::orca}) {
        SCOPED_TRACE(std::string(method_name(m)));
        compare(r, m, m == Method::orca);
    }
}

// 6 s: the constraints between neighbours are active by then (measured: the difference is 1e-6 m
// at 4 s and 1.3e-4 m at 6 s as the amplification starts, 0.02 m at 8 s, 1 m at 15 s).
TEST(OriginInvariance, MatrvoMotionAgreesToRoundingOnTheApproach) {
    const Runs r = runs();
    EXPECT_LT(compare(r, Method::matrvo, true, 60), 1e-3);
}

}  // namespace
}  // namespace matrvo
