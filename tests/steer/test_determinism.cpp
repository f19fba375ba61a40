// Determinism: the same input gives bit-identical positions and velocities after N steps with
// one and two threads, and the same per-agent result whatever the order the agents were added in.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

struct Spec {
    AgentDef def;
};

// A mixed antipodal ring with jitter and an obstacle: agents of several shapes.
std::vector<AgentDef> ring_scene(int n) {
    const char* names[] = {"sedan", "pedestrian", "bicycle", "l_robot", "bus", "wheelchair"};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    const double radius = 5.0 * n / (2 * std::numbers::pi) + 8.0;
    std::vector<AgentDef> out;
    for (int i = 0; i < n; ++i) {
        const double ang = 2 * std::numbers::pi * i / n;
        AgentDef d;
        d.shape = test::shape(names[i % 6]);
        d.position =
            Vec2(radius * std::cos(ang) + jitter(rng), radius * std::sin(ang) + jitter(rng));
        d.goal = -d.position;
        d.heading = ang + std::numbers::pi;
        const HeadingPolicy policies[] = {HeadingPolicy::fixed, HeadingPolicy::velocity,
                                          HeadingPolicy::fit};
        d.heading_policy = policies[i % 3];
        d.responsibility = 0.3 + 0.1 * (i % 5);
        out.push_back(d);
    }
    return out;
}

struct Result {
    std::vector<Vec2> pos, vel;
    std::vector<double> heading;
};

Result run(Method m, int threads, const std::vector<AgentDef>& defs, const std::vector<int>& order,
           int steps) {
    SimParams p;
    p.method = m;
    p.threads = threads;
    Simulation sim(p);
    sim.add_obstacle({Vec2(-2, -2), Vec2(2, -2), Vec2(2, 2), Vec2(0, 0.5), Vec2(-2, 2)});
    std::vector<AgentId> ids(defs.size());
    for (int i : order)
        ids[static_cast<std::size_t>(i)] = sim.add_agent(defs[static_cast<std::size_t>(i)]);
    for (int s = 0; s < steps; ++s) sim.step(0.1);
    Result r;
    for (const AgentId id : ids) {
        r.pos.push_back(sim.position(id));
        r.vel.push_back(sim.velocity(id));
        r.heading.push_back(sim.heading(id));
    }
    return r;
}

void expect_bit_identical(const Result& a, const Result& b) {
    ASSERT_EQ(a.pos.size(), b.pos.size());
    for (std::size_t i = 0; i < a.pos.size(); ++i) {
        // Exact equality on purpose: determinism means the same bits.
        EXPECT_EQ(a.pos[i].x(), b.pos[i].x()) << "agent " << i;
        EXPECT_EQ(a.pos[i].y(), b.pos[i].y()) << "agent " << i;
        EXPECT_EQ(a.vel[i].x(), b.vel[i].x()) << "agent " << i;
        EXPECT_EQ(a.vel[i].y(), b.vel[i].y()) << "agent " << i;
        EXPECT_EQ(a.heading[i], b.heading[i]) << "agent " << i;
    }
}

class Determinism : public ::testing::TestWithParam<Method> {};

TEST_P(Determinism, OneAndTwoThreadsAndAnyInsertionOrder) {
    const std::vector<AgentDef> defs = ring_scene(150);
    std::vector<int> order(defs.size());
    std::iota(order.begin(), order.end(), 0);
    const Result base = run(GetParam(), 1, defs, order, 120);
    // Something happened: agents moved away from their start.
    double moved = 0;
    for (std::size_t i = 0; i < defs.size(); ++i) moved += (base.pos[i] - defs[i].position).norm();
    EXPECT_GT(moved / static_cast<double>(defs.size()), 3.0);

    expect_bit_identical(base, run(GetParam(), 2, defs, order, 120));
    std::mt19937 rng(5);
    std::shuffle(order.begin(), order.end(), rng);
    expect_bit_identical(base, run(GetParam(), 2, defs, order, 120));
    std::reverse(order.begin(), order.end());
    expect_bit_identical(base, run(GetParam(), 1, defs, order, 120));
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Determinism, ::testing::ValuesIn(all_methods()),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo
