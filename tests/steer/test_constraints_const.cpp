// Simulation::constraints() writes nothing shared: asking for one agent's lines leaves every other
// agent's neighbours and preferred velocity of the last step as they were, and two threads asking
// at once, each with its own time step, get the lines a serial call gives. The scene has reused
// slots (dense indices differ from slots) and agents close to their goals, whose preferred
// velocities depend on the time step: a call that filled the shared per-step arrays would leave
// other values behind, or hand one thread the other's.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

constexpr double kStep = 0.1;

// Ten agents in two facing rows 3 m apart, heading for each other's places, plus two agents a few
// centimetres from their goals (their braking speed is limited by the step) and a wall segment.
// Two early agents are removed and re-added, so that slots are reused out of insertion order.
std::vector<AgentId> fill(Simulation& sim) {
    const char* names[] = {"sedan", "pedestrian", "bicycle", "l_robot", "wheelchair"};
    sim.add_obstacle({Vec2(-6, 3), Vec2(6, 3), Vec2(6, 3.4), Vec2(-6, 3.4)});
    std::vector<AgentId> ids;
    for (int i = 0; i < 10; ++i) {
        AgentDef d;
        d.shape = test::shape(names[i % 5]);
        const double side = i < 5 ? -1.0 : 1.0;
        d.position = Vec2(-4.0 + 2.0 * (i % 5), 1.5 * side);
        d.goal = Vec2(d.position.x() + 0.3, -d.position.y());
        d.heading = side < 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2;
        d.heading_policy = i % 2 ? HeadingPolicy::velocity : HeadingPolicy::fixed;
        ids.push_back(sim.add_agent(d));
    }
    for (int i = 0; i < 2; ++i) {
        AgentDef d;
        d.shape = test::shape("pedestrian");
        d.position = Vec2(-7.0 + 14.0 * i, 0.0);
        d.goal = d.position + Vec2(0.04, 0.0);
        ids.push_back(sim.add_agent(d));
    }
    for (int i : {1, 6}) {
        AgentDef d = sim.def(ids[i]);
        d.position = sim.position(ids[i]);
        sim.remove_agent(ids[i]);
        ids[i] = sim.add_agent(d);
    }
    return ids;
}

bool same_lines(const std::vector<HalfPlane>& a, const std::vector<HalfPlane>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].point != b[k].point || a[k].direction != b[k].direction) return false;
    return true;
}

class ConstraintsConst : public ::testing::TestWithParam<Method> {
  protected:
    Simulation sim{params()};
    std::vector<AgentId> ids = fill(sim);

    SimParams params() const {
        SimParams p;
        p.method = GetParam();
        p.threads = 2;
        return p;
    }
    void SetUp() override {
        for (int s = 0; s < 8; ++s) sim.step(kStep);
        sim.compute_velocities(kStep);
    }
};

TEST_P(ConstraintsConst, OneCallLeavesTheOtherAgentsNeighbours) {
    std::vector<std::vector<AgentId>> before;
    std::vector<Vec2> pref;
    std::size_t with_neighbours = 0;
    for (const AgentId id : ids) {
        before.push_back(sim.neighbours(id));
        pref.push_back(sim.preferred_velocity(id));
        with_neighbours += before.back().empty() ? 0 : 1;
    }
    ASSERT_GE(with_neighbours, 10u);  // the rows see each other: there is something to lose
    for (std::size_t asked = 0; asked < ids.size(); ++asked) {
        SCOPED_TRACE("asked for agent " + std::to_string(asked));
        const auto lines = sim.constraints(ids[asked], 0.37);
        EXPECT_FALSE(lines.empty());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            EXPECT_EQ(sim.neighbours(ids[i]), before[i]) << "agent " << i;
            EXPECT_EQ(sim.preferred_velocity(ids[i]), pref[i]) << "agent " << i;
        }
    }
}

TEST_P(ConstraintsConst, TwoThreadsGetTheSerialLines) {
    // Each thread has its own time step, so a shared per-step state would differ between them.
    const double dts[2] = {kStep, 0.37};
    std::vector<std::vector<HalfPlane>> serial[2];
    for (int t = 0; t < 2; ++t)
        for (const AgentId id : ids) serial[t].push_back(sim.constraints(id, dts[t]));
    std::size_t differ = 0;  // the two steps do ask different questions
    for (std::size_t i = 0; i < ids.size(); ++i)
        differ += same_lines(serial[0][i], serial[1][i]) ? 0 : 1;
    ASSERT_GT(differ, 0u);

    std::vector<std::vector<AgentId>> before;
    for (const AgentId id : ids) before.push_back(sim.neighbours(id));

    // Meanwhile this thread keeps reading the last step's neighbours (at least once, however
    // fast the others are): a call that refilled the shared per-step arrays would show here
    // even when the two threads' lines happened to come out right.
    constexpr int kRounds = 20;
    std::vector<std::vector<HalfPlane>> got[2];
    int mismatches[2] = {0, 0};
    std::atomic<int> running{2};
    int changed_neighbours = 0;
    {
        const Simulation& shared = sim;
        std::thread threads[2];
        for (int t = 0; t < 2; ++t)
            threads[t] = std::thread([&, t] {
                got[t].resize(ids.size());
                for (int r = 0; r < kRounds; ++r)
                    for (std::size_t i = 0; i < ids.size(); ++i) {
                        got[t][i] = shared.constraints(ids[i], dts[t]);
                        mismatches[t] += same_lines(got[t][i], serial[t][i]) ? 0 : 1;
                    }
                --running;
            });
        do
            for (std::size_t i = 0; i < ids.size(); ++i)
                changed_neighbours += shared.neighbours(ids[i]) == before[i] ? 0 : 1;
        while (running > 0);
        for (std::thread& th : threads) th.join();
    }
    EXPECT_EQ(changed_neighbours, 0);
    for (int t = 0; t < 2; ++t) {
        EXPECT_EQ(mismatches[t], 0) << "thread " << t;
        for (std::size_t i = 0; i < ids.size(); ++i)
            EXPECT_TRUE(same_lines(got[t][i], serial[t][i])) << "thread " << t << " agent " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ConstraintsConst, ::testing::ValuesIn(all_methods()),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo
