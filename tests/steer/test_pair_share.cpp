// pair_share (steer/constraints_frame.hpp): an agent takes the responsibility split of a pair only
// when the partner keeps it among its own neighbours; when the partner does not, the partner
// builds no line against it, and the agent takes the whole avoidance. For every method, a's line
// against b is checked against the same line with b keeping a: the same direction, and the
// point moved twice as far from a's velocity (ORCA's line is v_A + share u).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

struct Lines {
    std::vector<HalfPlane> lines;
    std::vector<AgentId> near_b;
    AgentId c;
    Vec2 v_a;
};

// A walks east at 1.2 m/s towards B, 3 m ahead; C stands 0.9 m beyond B. With one neighbour
// each, A keeps B but B keeps C (nearer), so B does not avoid A; with two, B keeps both.
Lines a_lines(Method m, int max_neighbours) {
    SimParams p;
    p.method = m;
    p.max_neighbours = max_neighbours;
    p.liveness.enabled = false;
    Simulation sim(p);
    const auto add = [&](Vec2 pos, Vec2 vel) {
        AgentDef d;
        d.shape = test::shape("pedestrian");
        d.position = pos;
        d.goal = pos;
        d.heading = 0.0;
        d.velocity = vel;
        return sim.add_agent(d);
    };
    const AgentId a = add(Vec2(0, 0), Vec2(1.2, 0));
    const AgentId b = add(Vec2(3, 0), Vec2::Zero());
    Lines out;
    out.c = add(Vec2(3.9, 0.1), Vec2::Zero());
    out.lines = sim.constraints(a, 0.1);
    out.v_a = sim.velocity(a);
    sim.step(0.1);  // the neighbours chosen from the same state
    out.near_b = sim.neighbours(b);
    return out;
}

class PairShare : public ::testing::TestWithParam<Method> {};

TEST_P(PairShare, AgentTakesTheWholeShareWhenThePartnerDoesNotKeepIt) {
    const Lines one = a_lines(GetParam(), 1);
    const Lines two = a_lines(GetParam(), 2);
    // The premise: with one neighbour B keeps C, not A; with two it keeps A too.
    ASSERT_EQ(one.near_b.size(), 1u);
    ASSERT_EQ(one.near_b[0], one.c);
    ASSERT_EQ(two.near_b.size(), 2u);
    ASSERT_FALSE(one.lines.empty());
    ASSERT_FALSE(two.lines.empty());
    // The same state: A's velocity and its first line (against B, its nearest) differ only in the
    // share: 1 against 1/2.
    ASSERT_EQ(one.v_a, two.v_a);
    const HalfPlane& whole = one.lines[0];
    const HalfPlane& half = two.lines[0];
    EXPECT_NEAR(whole.direction.x(), half.direction.x(), 1e-12);
    EXPECT_NEAR(whole.direction.y(), half.direction.y(), 1e-12);
    const Vec2 u_whole = whole.point - one.v_a, u_half = half.point - two.v_a;
    EXPECT_GT(u_half.norm(), 1e-3);  // a line that moves A's velocity at all
    EXPECT_NEAR(u_whole.x(), 2.0 * u_half.x(), 1e-9);
    EXPECT_NEAR(u_whole.y(), 2.0 * u_half.y(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Methods, PairShare, ::testing::ValuesIn(all_methods()),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo
