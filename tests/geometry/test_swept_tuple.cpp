// The support-envelope tools against brute-force sampling and known answers, and the swept tuple
// (paper Fig. 9) against every rotated copy of the tuple.
#include "geometry/swept_tuple.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace matrvo {
namespace {

Vec2 dir(double a) {
    return Vec2(std::cos(a), std::sin(a));
}

std::vector<Circle> random_circles(std::mt19937& rng, int n, double extent, double rmax) {
    std::uniform_real_distribution<double> u(-extent, extent), ur(0.0, rmax);
    std::vector<Circle> c;
    for (int i = 0; i < n; ++i) c.push_back({Vec2(u(rng), u(rng)), ur(rng)});
    return c;
}

// Minimum of the support over `samples` directions: an upper bound of the true minimum.
double sampled_min_support(const std::vector<Circle>& c, int samples) {
    double m = 1e300;
    for (int i = 0; i < samples; ++i) m = std::min(m, support(c, dir(kTwoPi * i / samples)));
    return m;
}

TEST(SupportEnvelope, MatchesBruteForceSupportEverywhere) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 1 + trial % 12;
        const auto c = random_circles(rng, n, 5.0, trial % 3 == 0 ? 0.0 : 2.0);
        const auto env = support_envelope(c);
        ASSERT_GE(env.size(), 1u);
        ASSERT_LE(env.size(), 2u * c.size());
        for (std::size_t i = 1; i < env.size(); ++i) ASSERT_LT(env[i - 1].begin, env[i].begin);
        for (int s = 0; s < 720; ++s) {
            const double phi = kTwoPi * (s + 0.37) / 720;
            ASSERT_NEAR(envelope_value(env, phi), support(c, dir(phi)), 1e-9)
                << "trial " << trial << " phi " << phi;
        }
    }
}

TEST(SupportEnvelope, DropsContainedCirclesAndDuplicates) {
    const std::vector<Circle> c{{Vec2(0, 0), 2.0}, {Vec2(0.5, 0), 1.0}, {Vec2(0, 0), 2.0}};
    const auto env = support_envelope(c);
    ASSERT_EQ(env.size(), 1u);
    EXPECT_DOUBLE_EQ(env[0].circle.r, 2.0);
}

TEST(SupportEnvelope, TwoEqualCirclesHaveTwoArcsAtTheTangentNormals) {
    const std::vector<Circle> c{{Vec2(-1, 0), 0.5}, {Vec2(1, 0), 0.5}};
    const auto env = support_envelope(c);
    ASSERT_EQ(env.size(), 2u);
    EXPECT_NEAR(env[0].begin, std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(env[1].begin, 3 * std::numbers::pi / 2, 1e-12);
}

TEST(OriginDepth, KnownAnswers) {
    // Disc at distance 5 with radius 2: the origin is 3 away.
    EXPECT_NEAR(origin_depth(std::vector<Circle>{{Vec2(3, 4), 2.0}}), -3.0, 1e-12);
    // Origin inside a disc of radius 2 centred at (1, 0): 1 from the boundary.
    EXPECT_NEAR(origin_depth(std::vector<Circle>{{Vec2(1, 0), 2.0}}), 1.0, 1e-12);
    // Segment from (-1, 2) to (1, 2) (radius 0): 2 away; the same as a capsule of radius 0.5: 1.5.
    EXPECT_NEAR(origin_depth(std::vector<Circle>{{Vec2(-1, 2), 0.0}, {Vec2(1, 2), 0.0}}), -2.0,
                1e-12);
    EXPECT_NEAR(origin_depth(std::vector<Circle>{{Vec2(-1, 2), 0.5}, {Vec2(1, 2), 0.5}}), -1.5,
                1e-12);
    // Square of radius-0 circles with half side 1 around the origin: depth 1.
    EXPECT_NEAR(origin_depth(std::vector<Circle>{
                    {Vec2(1, 1), 0}, {Vec2(-1, 1), 0}, {Vec2(-1, -1), 0}, {Vec2(1, -1), 0}}),
                1.0, 1e-12);
}

TEST(OriginDepth, MatchesDenseSamplingOnRandomHulls) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 200; ++trial) {
        const auto c = random_circles(rng, 1 + trial % 8, 4.0, 1.5);
        const auto env = support_envelope(c);
        double at = 0.0;
        const double exact = min_support_sum(env, {}, &at);
        EXPECT_NEAR(exact, origin_depth(c), 1e-12);
        // The minimum is attained (a real support value), so it is >= the true minimum ...
        EXPECT_NEAR(exact, support(c, dir(at)), 1e-9);
        // ... and no sampled direction goes below it. Sampling overestimates the minimum by at
        // most max|c| * pi / samples (the support is |c|-Lipschitz in the angle).
        const int samples = 20000;
        const double sampled = sampled_min_support(c, samples);
        double lip = 0.0;
        for (const Circle& x : c) lip = std::max(lip, x.c.norm());
        EXPECT_LE(exact, sampled + 1e-12);
        EXPECT_GE(exact, sampled - lip * std::numbers::pi / samples - 1e-12);
    }
}

TEST(HullSeparation, KnownAnswersAndSymmetry) {
    const std::vector<Circle> a{{Vec2(0, 0), 1.0}};
    const std::vector<Circle> b{{Vec2(5, 0), 1.5}};
    EXPECT_NEAR(hull_separation(a, b), 2.5, 1e-12);
    // Two parallel capsules 0.5 apart (surface to surface).
    const std::vector<Circle> p{{Vec2(0, 0), 0.25}, {Vec2(4, 0), 0.25}};
    const std::vector<Circle> q{{Vec2(1, 1), 0.25}, {Vec2(6, 1), 0.25}};
    EXPECT_NEAR(hull_separation(p, q), 0.5, 1e-12);
    EXPECT_NEAR(hull_separation(q, p), 0.5, 1e-12);
    // Overlap by 0.25.
    const std::vector<Circle> o{{Vec2(1, 0.25), 0.5}};
    EXPECT_NEAR(hull_separation(p, o), -0.5, 1e-12);
}

TEST(HullContainsCircle, KnownCases) {
    const std::vector<Circle> capsule{{Vec2(0, 0), 1.0}, {Vec2(4, 0), 1.0}};
    EXPECT_TRUE(hull_contains_circle(capsule, {Vec2(2, 0), 1.0}));
    EXPECT_TRUE(hull_contains_circle(capsule, {Vec2(2, 0.5), 0.5}));
    EXPECT_FALSE(hull_contains_circle(capsule, {Vec2(2, 0.5), 0.5 + 1e-9}));
    EXPECT_FALSE(hull_contains_circle(capsule, {Vec2(-0.5, 0), 0.6}));
}

// Every rotated copy of the tuple (both circles, hence their hull) inside the swept hull, and
// the swept hull not much larger than the union of the copies.
void check_swept(const Circle& a, const Circle& b, double a0, double a1, int segments,
                 std::mt19937& rng) {
    const auto swept = swept_tuple(a, b, a0, a1, segments);
    const Vec2 pivot = a.r >= b.r ? a.c : b.c;
    std::uniform_real_distribution<double> ut(a0, a1);
    for (int s = 0; s < 60; ++s) {
        const double t = s == 0 ? a0 : (s == 1 ? a1 : ut(rng));
        for (const Circle& c : {a, b}) {
            const Circle rc{pivot + rotate(c.c - pivot, std::cos(t), std::sin(t)), c.r};
            ASSERT_TRUE(hull_contains_circle(swept, rc, 1e-12)) << "angle " << t;
        }
    }
    // Tightness: the support of the swept hull exceeds the best rotated copy by at most the
    // sagitta of one piece (checked against 400 copies, which adds their own sampling gap).
    const double rho = std::max((a.c - pivot).norm(), (b.c - pivot).norm());
    const int pieces = swept_circle_count(a0, a1, segments) - 1;
    const double piece = (a1 - a0) / pieces;
    const double sag = rho * (1 - std::cos(piece / 2));
    const double gap = rho * (1 - std::cos((a1 - a0) / 400 / 2));
    for (int k = 0; k < 90; ++k) {
        const Vec2 n = dir(kTwoPi * k / 90);
        double best = -1e300;
        for (int i = 0; i <= 400; ++i) {
            const double t = a0 + (a1 - a0) * i / 400;
            for (const Circle& c : {a, b}) {
                const Vec2 rc = pivot + rotate(c.c - pivot, std::cos(t), std::sin(t));
                best = std::max(best, rc.dot(n) + c.r);
            }
        }
        EXPECT_LE(support(swept, n), best + sag + gap + 1e-9);
    }
}

TEST(SweptTuple, ContainsEveryRotationInTheInterval) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3, 3), ur(0.05, 1.5), ua(-4, 4);
    for (int trial = 0; trial < 200; ++trial) {
        const Circle a{Vec2(u(rng), u(rng)), ur(rng)};
        const Circle b{Vec2(u(rng), u(rng)), ur(rng)};
        const double a0 = ua(rng);
        const double width = trial % 4 == 0 ? 2.5 : std::numbers::pi / 36 * (1 + trial % 3);
        check_swept(a, b, a0, a0 + width, 1 + trial % 3, rng);
    }
}

TEST(SweptTuple, PivotCircleStaysAndSmallCircleGrowsBySagitta) {
    const Circle big{Vec2(1, 0), 1.0}, small{Vec2(4, 0), 0.5};
    const auto s = swept_tuple(big, small, 0.0, std::numbers::pi / 36, 1);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].c, big.c);
    EXPECT_EQ(s[0].r, big.r);
    const double sag = 3.0 * (1 - std::cos(std::numbers::pi / 72));
    EXPECT_NEAR(s[1].r, 0.5 + sag, 1e-11);
    EXPECT_NEAR(s[2].c.y(), 3.0 * std::sin(std::numbers::pi / 36), 1e-12);
}

// The check above can fail: a copy rotated past the interval's end by one more bin sticks out.
TEST(SweptTuple, CopyOutsideTheIntervalIsNotContained) {
    const Circle big{Vec2(0, 0), 0.8}, small{Vec2(3.5, 0), 0.6};
    const double a1 = std::numbers::pi / 36;
    const auto s = swept_tuple(big, small, 0.0, a1, 1);
    const double t = 2 * a1;
    EXPECT_FALSE(hull_contains_circle(s, {rotate(small.c, std::cos(t), std::sin(t)), small.r}));
    EXPECT_FALSE(
        hull_contains_circle(s, {rotate(small.c, std::cos(-0.01), std::sin(-0.01)), small.r}));
}

}  // namespace
}  // namespace matrvo
