// The route follower against answers worked out by hand around the square [-1, 1]^2 with a
// clearance of 1 m: corner nodes at (+-2, +-2), a node counts as reached within 0.5 m, and legs
// count a corner 0.5 m or more from their ends. The agent stands at P = (2.6, 1.6), 0.72 m from
// the node N = (2, 2) beside the corner (1, 1). The leg from P to the far node F = (-2, 2) passes
// that corner at 3.4 / 4.617 = 0.736 m (the cross product of (-4.6, 0.4) and (-1.6, -0.6) over
// the leg's length) and the corner (-1, 1) at 0.91 m.
#include "matrvo/route_follower.hpp"

#include <gtest/gtest.h>

namespace matrvo {
namespace {

const Polygon kSquare{Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)};
const Vec2 kP(2.6, 1.6), kN(2, 2), kF(-2, 2), kGoal(-6, 3);

TEST(RouteFollower, KeepsANearNodeWhileTheOtherLegPassesACornerInsideTheReach) {
    const RoutePlanner rp({kSquare}, 1.0);
    ASSERT_EQ(rp.clearance(), 1.0);
    // The leg P -> F passes (1, 1) at 0.736 m: closer than a 0.8 m reach, farther than 0.7 m.
    EXPECT_TRUE(keep_target(rp, kP, kGoal, kN, kF, 0.8));
    EXPECT_FALSE(keep_target(rp, kP, kGoal, kN, kF, 0.7));
    // The planner itself takes the leg: it passes every corner at half the clearance or more.
    EXPECT_TRUE(rp.sight_clear(kP, kF));
    // Reached (0.28 m from N), or farther than one clearance from it (1.13 m): not kept.
    EXPECT_FALSE(keep_target(rp, Vec2(2.2, 1.8), kGoal, kN, kF, 0.8));
    EXPECT_FALSE(keep_target(rp, Vec2(3.0, 1.2), kGoal, kN, kF, 0.8));
    // The node is the leg's end itself, or the planner's answer: nothing to keep.
    EXPECT_FALSE(keep_target(rp, kP, kN, kN, kF, 0.8));
    EXPECT_FALSE(keep_target(rp, kP, kGoal, kN, kN, 0.8));
}

// The planner's answers F, N, F, F, ...: the return to F is a flip, so the follower keeps N; once
// the agent reaches N it takes F again and stops keeping.
TEST(RouteFollower, AFlipBackToTheEarlierTargetKeepsTheCurrentOne) {
    const RoutePlanner rp({kSquare}, 1.0);
    RouteMemory m;
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kF, 0.8), kF);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kN, 0.8), kN);
    EXPECT_FALSE(m.keeping);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kF, 0.8), kN);
    EXPECT_TRUE(m.keeping);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kF, 0.8), kN);
    EXPECT_EQ(follow_route(rp, m, Vec2(2.2, 1.8), kGoal, kF, 0.8), kF);
    EXPECT_FALSE(m.keeping);
    EXPECT_EQ(*m.target, kF);
    EXPECT_EQ(*m.before, kN);
}

// Answers that move on (F, N, G) are no flip: each is taken as it comes. With a reach the leg to F
// clears (0.7 m), even a flip is not kept.
TEST(RouteFollower, ARouteThatMovesOnIsFollowedAsItComes) {
    const RoutePlanner rp({kSquare}, 1.0);
    RouteMemory m;
    const Vec2 g(2, -2);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kF, 0.8), kF);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, kN, 0.8), kN);
    EXPECT_EQ(follow_route(rp, m, kP, kGoal, g, 0.8), g);
    EXPECT_FALSE(m.keeping);
    RouteMemory thin;
    follow_route(rp, thin, kP, kGoal, kF, 0.7);
    follow_route(rp, thin, kP, kGoal, kN, 0.7);
    EXPECT_EQ(follow_route(rp, thin, kP, kGoal, kF, 0.7), kF);
    EXPECT_FALSE(thin.keeping);
}

}  // namespace
}  // namespace matrvo
