// The shipped scenarios under matrvo: every agent reaches its goal with zero exact collisions
// (agent-agent and agent-obstacle); under matrvo-pre, zero exact collisions. Each run stops as
// soon as every agent has arrived, capped at the scenario's own duration. The hallway has its
// own tests below.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <ostream>
#include <string>

#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

struct Outcome {
    std::size_t agents = 0, at_goal = 0, collisions = 0, obstacle_collisions = 0;
    int steps = 0;
    double x0 = 0.0, x1 = 0.0;  // final x of the first two agents
};

Outcome run(const std::string& name, Method m, int threads = 2) {
    const LoadedScenario sc = load_scenario(kScenarios / (name + ".json"), kShapes);
    World w(sc, WorldOptions{m, threads});
    const int steps = sc.scenario.steps();
    for (int t = 0; t < steps && w.agents_at_goal() < w.agent_count(); ++t) w.step();
    return Outcome{w.agent_count(),
                   w.agents_at_goal(),
                   w.stats().exact_collision_ticks,
                   w.stats().obstacle_collision_ticks,
                   w.tick(),
                   w.pose(0).position.x(),
                   w.agent_count() > 1 ? w.pose(1).position.x() : 0.0};
}

class ShippedScenario : public ::testing::TestWithParam<const char*> {};

// Known misses of the at-goal check (docs/liveness_layer.md, "The shipped scenes"). A listed
// scene must still be collision-free, and must still miss: the test fails once it passes, so
// that the list stays exact.
const std::map<std::string, std::string> kAtGoalMisses = {
    {"antipodal_bus",
     "48/50 at their goals at the end: every agent arrived by 151.5 s, 2 were pushed off by late "
     "ones and not back by 300 s"},
    {"four_square_160",
     "155/160 at their goals at 150 s: 159 arrived, 4 pushed off; all 160 home by 156.9 s"},
    {"road_crossing",
     "39/40: a bicycle swept from its lane into the crossing street by the pedestrians, held "
     "against the block's wall by the stalled agents' turn"}};

TEST_P(ShippedScenario, MatrvoEveryAgentAtGoalWithoutExactCollision) {
    const Outcome o = run(GetParam(), Method::matrvo);
    if (const auto miss = kAtGoalMisses.find(GetParam()); miss != kAtGoalMisses.end()) {
        std::cout << "[ known miss ] " << GetParam() << ": " << o.at_goal << "/" << o.agents
                  << " at goal (listed: " << miss->second << ")\n";
        EXPECT_LT(o.at_goal, o.agents) << "passes now: remove it from kAtGoalMisses";
    } else {
        EXPECT_EQ(o.at_goal, o.agents) << "after " << o.steps << " steps";
    }
    EXPECT_EQ(o.collisions, 0u);
    EXPECT_EQ(o.obstacle_collisions, 0u);
}

// two_streams_500 is left out for CI time (500 agents; see docs/scenarios.md for its figures).
INSTANTIATE_TEST_SUITE_P(World, ShippedScenario,
                         ::testing::Values("antipodal_sedan", "antipodal_bus", "antipodal_bicycle",
                                           "antipodal_mixed", "four_square_160", "narrow_door_50",
                                           "road_crossing"));

// The same scenes under matrvo-pre (precomputed swept tuple-pair sums, paper Sec. 5): zero exact
// collisions, agent-agent and agent-obstacle. Its own suite so that it fails independently of
// matrvo's and so that a scene can be disabled for this method alone.
class ShippedScenarioPre : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenarioPre, MatrvoPreWithoutExactCollision) {
    const Outcome o = run(GetParam(), Method::matrvo_pre);
    EXPECT_EQ(o.collisions, 0u) << "after " << o.steps << " steps, " << o.at_goal << " of "
                                << o.agents << " at their goals";
    EXPECT_EQ(o.obstacle_collisions, 0u);
}

INSTANTIATE_TEST_SUITE_P(World, ShippedScenarioPre,
                         ::testing::Values("antipodal_sedan", "antipodal_bus", "antipodal_bicycle",
                                           "antipodal_mixed", "four_square_160", "narrow_door_50",
                                           "road_crossing"));

// Zero collisions in a shipped ring must not be luck: the bicycle ring (the densest crowd at its
// centre) with its radius and preferred speed changed slightly. With a fixed 0.1 m margin 7 of
// these 10 copies collided under matrvo; the speed-proportional margin is meant to hold for all.
struct RingVariant {
    double radius, pref_speed;
};

void PrintTo(const RingVariant& v, std::ostream* os) {
    *os << "radius " << v.radius << " m, pref_speed " << v.pref_speed << " m/s";
}

class PerturbedBicycleRing : public ::testing::TestWithParam<RingVariant> {};

TEST_P(PerturbedBicycleRing, MatrvoWithoutExactCollision) {
    LoadedScenario base = load_scenario(kScenarios / "antipodal_bicycle.json", kShapes);
    Scenario s = base.scenario;
    ASSERT_EQ(s.generators.size(), 1u);
    s.generators[0].radius = GetParam().radius;
    s.agent_defaults.pref_speed = GetParam().pref_speed;
    const LoadedScenario sc = prepare_scenario(s, base.file, kShapes);
    World w(sc, WorldOptions{Method::matrvo, 2});
    for (int t = 0; t < s.steps() && w.agents_at_goal() < w.agent_count(); ++t) w.step();
    EXPECT_EQ(w.stats().exact_collision_ticks, 0u);
    EXPECT_EQ(w.agents_at_goal(), w.agent_count());
}

INSTANTIATE_TEST_SUITE_P(World, PerturbedBicycleRing,
                         ::testing::Values(RingVariant{24.6, 2.5}, RingVariant{24.9, 2.5},
                                           RingVariant{25.2, 2.5}, RingVariant{25.4, 2.5},
                                           RingVariant{25.0, 2.3}, RingVariant{25.0, 2.6},
                                           RingVariant{25.0, 2.7}),
                         [](const ::testing::TestParamInfo<RingVariant>& info) {
                             // e.g. radius_24_6_speed_2_5
                             auto tenths = [](double x) {
                                 const int t = static_cast<int>(std::lround(x * 10.0));
                                 return std::to_string(t / 10) + "_" + std::to_string(t % 10);
                             };
                             return "radius_" + tenths(info.param.radius) + "_speed_" +
                                    tenths(info.param.pref_speed);
                         });

TEST(Hallway, DiscsAndEllipsesCannotPass) {
    // The 4.6 m hallway is narrower than two discs (2 x 4.85 m) or two ellipses (2 x 2.55 m):
    // the agents never get past each other (one may reach its goal if it pushes the other
    // back out of the hallway, so "passing" is judged by their order along it).
    for (Method m : {Method::orca, Method::ervo}) {
        const Outcome o = run("hallway", m, 1);
        EXPECT_LT(o.at_goal, 2u) << method_name(m);
        EXPECT_LT(o.x0, o.x1) << method_name(m);
    }
}

// Standing diagonally the sedans are 4.3 m wide: they pass only by turning along the hallway
// (the `fit` heading policy, paper Sec. 6).
TEST(Hallway, CtmatAgentsTurnAndPass) {
    const Outcome o = run("hallway", Method::matrvo, 1);
    EXPECT_EQ(o.at_goal, 2u);
    EXPECT_GT(o.x0, o.x1);
    EXPECT_EQ(o.collisions, 0u);
    EXPECT_EQ(o.obstacle_collisions, 0u);
}

}  // namespace
}  // namespace matrvo
