// The closed-form disc VO (the ORCA path) against the general circle-hull VO of one circle, and
// against answers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

VoNearest general(const Vec2& c, double r, const Vec2& v, double tau, double dt) {
    const Circle m{c, r};
    const Vec2 n = Vec2::UnitX();
    return vo_nearest(CircleHullView{&m, &n, 1}, v, tau, dt);
}

// M = disc((2, 0), 1), tau = 1: the arc's nearest point (1, 0) and the left leg at 30 degrees.
TEST(DiscVo, KnownAnswersOnTheArcAndOnALeg) {
    const Vec2 c(2.0, 0.0);
    // p = (0.5, 0): nearest is the arc point (1, 0), outside the VO, normal towards the origin.
    VoNearest a = disc_vo_nearest(c, 1.0, Vec2(0.5, 0.0), 1.0, 0.1);
    EXPECT_NEAR(a.u.x(), 0.5, 1e-15);
    EXPECT_NEAR(a.u.y(), 0.0, 1e-15);
    EXPECT_NEAR(a.normal.x(), -1.0, 1e-15);
    EXPECT_FALSE(a.inside);
    // p = (1.5, 0) is inside M: the same arc point, now from inside.
    a = disc_vo_nearest(c, 1.0, Vec2(1.5, 0.0), 1.0, 0.1);
    EXPECT_NEAR(a.u.x(), -0.5, 1e-15);
    EXPECT_TRUE(a.inside);
    // p = (2, 2): the left leg has direction (sqrt 3 / 2, 1 / 2); the foot is (p . dir) dir with
    // p . dir = sqrt 3 + 1, and the distance p . n = sqrt 3 - 1 with n = (-1/2, sqrt 3 / 2).
    const double s3 = std::sqrt(3.0);
    a = disc_vo_nearest(c, 1.0, Vec2(2.0, 2.0), 1.0, 0.1);
    EXPECT_NEAR(a.u.x(), (s3 + 1) * s3 / 2 - 2, 1e-14);
    EXPECT_NEAR(a.u.y(), (s3 + 1) / 2 - 2, 1e-14);
    EXPECT_NEAR(a.normal.x(), -0.5, 1e-15);
    EXPECT_NEAR(a.normal.y(), s3 / 2, 1e-15);
    EXPECT_NEAR(a.u.norm(), s3 - 1, 1e-14);
    EXPECT_FALSE(a.inside);
    // The mirror image takes the right leg.
    const VoNearest b = disc_vo_nearest(c, 1.0, Vec2(2.0, -2.0), 1.0, 0.1);
    EXPECT_NEAR(b.u.y(), -a.u.y(), 1e-14);
    EXPECT_NEAR(b.normal.y(), -a.normal.y(), 1e-15);
}

TEST(DiscVo, AgreesWithTheGeneralHullVoOnRandomPairs) {
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> pos(-12.0, 12.0), rad(0.1, 4.0), vel(-4.0, 4.0),
        horizon(0.5, 10.0);
    int arcs = 0, legs = 0, overlapping = 0;
    for (int i = 0; i < 200000; ++i) {
        const Vec2 c(pos(rng), pos(rng));
        const double r = rad(rng);
        const Vec2 v(vel(rng), vel(rng));
        const double tau = horizon(rng), dt = 0.1;
        const VoNearest f = disc_vo_nearest(c, r, v, tau, dt);
        const VoNearest g = general(c, r, v, tau, dt);
        const double scale = c.norm() + r + v.norm() * tau;
        ASSERT_EQ(f.overlapping, g.overlapping) << i;
        overlapping += f.overlapping ? 1 : 0;
        // The same nearest point (u), up to rounding.
        ASSERT_NEAR((f.u - g.u).norm(), 0.0, 1e-11 * scale / tau) << i;
        // The same normal, except where p is (nearly) equidistant from both legs.
        const Vec2 p = v * tau;
        const bool tie = std::abs(cross(c.normalized(), p)) < 1e-9 * scale;
        if (!tie) {
            ASSERT_NEAR((f.normal - g.normal).norm(), 0.0, 1e-9) << i;
        }
        // Inside agrees, except on the boundary itself.
        if (f.u.norm() * tau > 1e-9 * scale) {
            ASSERT_EQ(f.inside, g.inside) << i;
        }
        if (!f.overlapping) {
            const bool arc =
                (p - c).dot(c) < 0 && std::abs((p - c).normalized().dot(f.normal) - 1.0) < 1e-12;
            (arc ? arcs : legs) += 1;
        }
    }
    // Every branch was exercised many times.
    EXPECT_GT(arcs, 1000);
    EXPECT_GT(legs, 1000);
    EXPECT_GT(overlapping, 1000);
}

}  // namespace
}  // namespace matrvo
