// The shipped scenarios under matrvo: every agent reaches its goal with zero exact collisions
// (agent-agent and agent-obstacle). Each run stops as soon as every agent has arrived, capped
// at the scenario's own duration. The hallway has its own tests below.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/scenario.hpp"
#include "world/world.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

struct Outcome {
    std::size_t agents = 0, at_goal = 0, collisions = 0, obstacle_collisions = 0;
    int steps = 0;
};

Outcome run(const std::string& name, Method m, int threads = 2) {
    const LoadedScenario sc = load_scenario(kScenarios / (name + ".json"), kShapes);
    World w(sc, WorldOptions{m, threads});
    const int steps = sc.scenario.steps();
    for (int t = 0; t < steps && w.agents_at_goal() < w.agent_count(); ++t) w.step();
    return Outcome{w.agent_count(), w.agents_at_goal(), w.stats().exact_collision_ticks,
                   w.stats().obstacle_collision_ticks, w.tick()};
}

class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, MatrvoEveryAgentAtGoalWithoutExactCollision) {
    const Outcome o = run(GetParam(), Method::matrvo);
    EXPECT_EQ(o.at_goal, o.agents) << "after " << o.steps << " steps";
    EXPECT_EQ(o.collisions, 0u);
    EXPECT_EQ(o.obstacle_collisions, 0u);
}

// two_streams_500 is left out for CI time (500 agents; see docs/scenarios.md for its figures).
INSTANTIATE_TEST_SUITE_P(World, ShippedScenario,
                         ::testing::Values("antipodal_sedan", "antipodal_bus", "antipodal_bicycle",
                                           "antipodal_mixed", "four_square_160", "narrow_door_50",
                                           "road_crossing"));

TEST(Hallway, DiscsAndEllipsesCannotPass) {
    // The 5 m hallway is narrower than two discs (2 x 4.85 m) or two ellipses (2 x 2.55 m).
    for (Method m : {Method::orca, Method::ervo}) {
        const Outcome o = run("hallway", m, 1);
        EXPECT_EQ(o.at_goal, 0u) << method_name(m);
    }
}

// Expected to fail until the orientation update (issue 5, the `fit` heading policy) lets the
// sedans turn along the hallway: standing across it they are 4.5 m wide and cannot pass.
TEST(Hallway, DISABLED_CtmatAgentsTurnAndPass) {
    const Outcome o = run("hallway", Method::matrvo, 1);
    EXPECT_EQ(o.at_goal, 2u);
    EXPECT_EQ(o.collisions, 0u);
    EXPECT_EQ(o.obstacle_collisions, 0u);
}

}  // namespace
}  // namespace matrvo
