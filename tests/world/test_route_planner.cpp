// The visibility-graph route planner against known answers: a clear line goes straight, a
// square in the way is passed at its corner nodes with the exact shortest length, a wall with a
// door routes through the door, and an enclosed goal has no route.
#include "matrvo/route_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace matrvo {
namespace {

Polygon square(double cx, double cy, double h) {
    return {Vec2(cx - h, cy - h), Vec2(cx + h, cy - h), Vec2(cx + h, cy + h), Vec2(cx - h, cy + h)};
}

TEST(RoutePlanner, ClearLineGoesStraight) {
    const RoutePlanner rp({square(0, 5, 1)}, 0.5);
    std::vector<int> s;
    EXPECT_EQ(rp.next(Vec2(-5, 0), Vec2(5, 0), s), Vec2(5, 0));
    EXPECT_DOUBLE_EQ(rp.route_length(Vec2(-5, 0), Vec2(5, 0)), 10.0);
}

TEST(RoutePlanner, CornerNodesSitAtTheClearanceFromBothEdges) {
    const double c = 0.5;
    const RoutePlanner rp({square(0, 0, 1)}, c);
    ASSERT_EQ(rp.nodes().size(), 4u);
    for (const Vec2& n : rp.nodes()) {
        EXPECT_NEAR(std::abs(n.x()), 1.0 + c, 1e-12);
        EXPECT_NEAR(std::abs(n.y()), 1.0 + c, 1e-12);
    }
}

// Around the square [-1, 1]^2 from (-5, 0) to (5, 0): by symmetry the route touches the two
// nodes (+-1.5, 1.5) (or their mirror images) and its length is known in closed form.
TEST(RoutePlanner, SquareInTheWayKnownShortestRoute) {
    const RoutePlanner rp({square(0, 0, 1)}, 0.5);
    std::vector<int> s;
    const Vec2 from(-5, 0), to(5, 0);
    const Vec2 first = rp.next(from, to, s);
    EXPECT_NEAR(first.x(), -1.5, 1e-12);
    EXPECT_NEAR(std::abs(first.y()), 1.5, 1e-12);
    const double expected = 2.0 * std::hypot(3.5, 1.5) + 3.0;
    EXPECT_NEAR(rp.route_length(from, to), expected, 1e-9);
    // Standing on the first node, the route goes on to the next one, not back.
    const Vec2 second = rp.next(first, to, s);
    EXPECT_NEAR(second.x(), 1.5, 1e-12);
    EXPECT_NEAR(second.y(), first.y(), 1e-12);
    // From the second node the goal is in sight.
    EXPECT_EQ(rp.next(second, to, s), to);
}

// Every route the planner returns is made of visible legs, and is never longer than going
// around any obstacle's bounding nodes by brute force would be: checked on random boxes.
TEST(RoutePlanner, RandomRoutesHaveVisibleLegsAndBeatBruteForceDetours) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<Polygon> obs;
        for (int k = 0; k < 4; ++k) obs.push_back(square(u(rng), u(rng), 1.0));
        const RoutePlanner rp(obs, 0.4);
        Vec2 from(-15, u(rng)), to(15, u(rng));
        std::vector<int> s;
        double walked = 0.0;
        Vec2 at = from;
        for (int leg = 0; leg < 40 && at != to; ++leg) {
            const Vec2 nxt = rp.next(at, to, s);
            ASSERT_TRUE(rp.sight_clear(at, nxt)) << "trial " << trial;
            walked += (nxt - at).norm();
            at = nxt;
        }
        ASSERT_EQ(at, to) << "trial " << trial;
        const double len = rp.route_length(from, to);
        EXPECT_NEAR(walked, len, 1e-9) << "trial " << trial;
        EXPECT_GE(len, (to - from).norm() - 1e-9);
        // Brute force over one or two intermediate nodes with clear legs.
        double brute = rp.sight_clear(from, to) ? (to - from).norm() : 1e300;
        for (const Vec2& a : rp.nodes()) {
            if (!rp.sight_clear(from, a)) continue;
            if (rp.sight_clear(a, to)) brute = std::min(brute, (a - from).norm() + (to - a).norm());
            for (const Vec2& b : rp.nodes())
                if (rp.sight_clear(a, b) && rp.sight_clear(b, to))
                    brute = std::min(brute, (a - from).norm() + (b - a).norm() + (to - b).norm());
        }
        EXPECT_LE(len, brute + 1e-9) << "trial " << trial;
    }
}

// four_square_160: an agent below a block, a few centimetres either side of the line from its
// goal past the block's corner. A point test let the leg that grazes the corner count as clear
// on one side of that line and sent the agent back to the corner node on the other, so the
// target flipped every tick and the agent stayed at the corner. Now the leg must pass the corner
// at half the clearance: the target is the corner node on both sides, and from there the goal.
TEST(RoutePlanner, LegGrazingACornerIsNotClear) {
    const double c = 0.9;
    const RoutePlanner rp({square(0, 0, 1)}, c);
    std::vector<int> s;
    const Vec2 to(1.5, 30.0);
    const Vec2 corner_node(1.0 + c, -1.0 - c);
    for (double x = 0.8; x <= 1.2; x += 0.01) {
        const Vec2 from(x, -1.8);
        const Vec2 first = rp.next(from, to, s);
        EXPECT_NEAR((first - corner_node).norm(), 0.0, 1e-12) << "from x = " << x;
    }
    EXPECT_TRUE(rp.visible(Vec2(1.05, -1.8), to));  // the point test alone calls it clear
    EXPECT_FALSE(rp.sight_clear(Vec2(1.05, -1.8), to));
    EXPECT_EQ(rp.next(corner_node, to, s), to);
    // From the edge of the disc in which the node counts as reached, toward the block.
    EXPECT_EQ(rp.next(corner_node - Vec2(0.5 * c - 1e-6, 0.0), to, s), to);
}

// The pass distance of sight_clear, by hand: the segment y = 1.45 from x = -5 to x = 5 passes the
// square's corners (+-1, 1) at 0.45: clear when corners may be passed at 0.4, not at 0.5 (nor at
// half the clearance, 0.5, the default).
TEST(RoutePlanner, SightClearPassesTheCornersAtTheGivenDistance) {
    const RoutePlanner rp({square(0, 0, 1)}, 1.0);
    const Vec2 p(-5.0, 1.45), q(5.0, 1.45);
    EXPECT_TRUE(rp.sight_clear(p, q, 0.4));
    EXPECT_FALSE(rp.sight_clear(p, q, 0.5));
    EXPECT_FALSE(rp.sight_clear(p, q));
    EXPECT_TRUE(rp.sight_clear(Vec2(-5.0, 1.55), Vec2(5.0, 1.55)));
}

TEST(RoutePlanner, WallWithDoorRoutesThroughTheDoor) {
    // A wall at x in [-0.25, 0.25] with a 2 m door at y in (-1, 1).
    const std::vector<Polygon> wall{
        {Vec2(-0.25, 1), Vec2(0.25, 1), Vec2(0.25, 25), Vec2(-0.25, 25)},
        {Vec2(-0.25, -25), Vec2(0.25, -25), Vec2(0.25, -1), Vec2(-0.25, -1)}};
    const RoutePlanner rp(wall, 0.6);
    std::vector<int> s;
    const Vec2 from(-3, 12), to(3, 12);
    const Vec2 first = rp.next(from, to, s);
    EXPECT_LT(first.x(), -0.25);  // a node in front of the door
    EXPECT_GT(first.y(), 0.0);
    EXPECT_LT(first.y(), 1.0);
    EXPECT_LT(rp.route_length(from, to), 30.0);  // through the door, not round the wall ends
}

TEST(RoutePlanner, EnclosedGoalHasNoRoute) {
    const std::vector<Polygon> ring{{Vec2(-3, -3), Vec2(3, -3), Vec2(3, -2), Vec2(-3, -2)},
                                    {Vec2(2, -2), Vec2(3, -2), Vec2(3, 2), Vec2(2, 2)},
                                    {Vec2(-3, 2), Vec2(3, 2), Vec2(3, 3), Vec2(-3, 3)},
                                    {Vec2(-3, -2), Vec2(-2, -2), Vec2(-2, 2), Vec2(-3, 2)}};
    const RoutePlanner rp(ring, 0.3);
    std::vector<int> s;
    EXPECT_LT(rp.route_length(Vec2(-8, 0), Vec2(0, 0)), 0.0);
    EXPECT_EQ(rp.next(Vec2(-8, 0), Vec2(0, 0), s), Vec2(0, 0));  // no route: head straight
}

TEST(RoutePlanner, RejectsBadClearance) {
    EXPECT_THROW(RoutePlanner({square(0, 0, 1)}, 0.0), std::invalid_argument);
    EXPECT_THROW(RoutePlanner({square(0, 0, 1)}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace matrvo
