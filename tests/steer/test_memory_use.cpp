// Simulation::memory_use: the per-kind split of the tables adds up to what the tables hold, the
// per-kind agent counts are the agents added, and the per-agent memory grows with the agents.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

// n agents on a ring, two of every three sedans and one of three buses.
void ring(Simulation& sim, int n) {
    for (int i = 0; i < n; ++i) {
        AgentDef d;
        d.shape = test::shape(i % 3 == 2 ? "bus" : "sedan");
        const double a = 2 * std::numbers::pi * i / n;
        d.position = Vec2(3.0 * n * std::cos(a), 3.0 * n * std::sin(a)) / std::numbers::pi;
        d.goal = -d.position;
        d.heading = a + std::numbers::pi;
        sim.add_agent(d);
    }
}

std::size_t sum_of_kinds(const MemoryUse& u) {
    std::size_t s = 0;
    for (const auto& k : u.kinds) s += k.table_bytes;
    return s;
}

TEST(MemoryUse, KindsCountTheirAgentsAndOrcaHasNoTables) {
    SimParams p;
    p.method = Method::orca;
    Simulation sim(p);
    ring(sim, 30);
    sim.step(0.1);
    const MemoryUse u = sim.memory_use();
    ASSERT_EQ(u.kinds.size(), 2u);
    EXPECT_EQ(u.kinds[0].shape, "sedan");
    EXPECT_EQ(u.kinds[0].agents, 20u);
    EXPECT_EQ(u.kinds[1].shape, "bus");
    EXPECT_EQ(u.kinds[1].agents, 10u);
    EXPECT_EQ(u.table_bytes, 0u);
    EXPECT_EQ(sum_of_kinds(u), 0u);
}

// ERVO holds nothing but its (a, b) tables, so the split by first kind is exact; matrvo-pre's
// split leaves out only its kind and pair indexes (a few hundred bytes here).
TEST(MemoryUse, TheKindsShareOfTheTablesAddsUp) {
    for (Method m : {Method::ervo, Method::matrvo_pre}) {
        SCOPED_TRACE(std::string(method_name(m)));
        SimParams p;
        p.method = m;
        Simulation sim(p);
        ring(sim, 12);
        sim.step(0.1);
        const MemoryUse u = sim.memory_use();
        ASSERT_EQ(u.kinds.size(), 2u);
        EXPECT_EQ(u.table_bytes, sim.table_memory_bytes());
        for (const auto& k : u.kinds) EXPECT_GT(k.table_bytes, 0u) << k.shape;
        if (m == Method::ervo) {
            EXPECT_EQ(sum_of_kinds(u), u.table_bytes);
        } else {
            EXPECT_LE(sum_of_kinds(u), u.table_bytes);
            EXPECT_GT(sum_of_kinds(u), u.table_bytes - 4096);
        }
    }
}

TEST(MemoryUse, AgentMemoryGrowsWithTheAgents) {
    std::size_t bytes[2] = {};
    const int n[2] = {200, 800};
    for (int i = 0; i < 2; ++i) {
        Simulation sim;
        ring(sim, n[i]);
        for (int s = 0; s < 3; ++s) sim.step(0.1);
        bytes[i] = sim.memory_use().agent_bytes;
    }
    // Linear in the agents (the scratch is per thread, not per agent): four times the agents
    // hold between 3 and 5 times the bytes, and an agent holds more than its neighbour list.
    EXPECT_GT(bytes[1], 3 * bytes[0]);
    EXPECT_LT(bytes[1], 5 * bytes[0]);
    EXPECT_GT(bytes[0] / n[0], 10 * sizeof(std::uint32_t));
}

}  // namespace
}  // namespace matrvo
