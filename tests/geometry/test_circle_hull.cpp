// Circle hulls against brute force: the support function of the hull equals the maximum over the
// input circles, and the exact signed distance equals max_n (p . n - h(n)) over dense directions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/circle_hull.hpp"

namespace matrvo {
namespace {

double brute_support(const std::vector<Circle>& cs, const Vec2& n) {
    double h = -1e300;
    for (const Circle& c : cs) h = std::max(h, c.c.dot(n) + c.r);
    return h;
}

// Signed distance of a convex set from its support function: max over unit n of p.n - h(n).
// Every sample is a lower bound; the best sample is refined by a ternary search next to it.
double brute_signed_distance(const std::vector<Circle>& cs, const Vec2& p, int dirs = 2048) {
    auto g = [&](double a) {
        const Vec2 n(std::cos(a), std::sin(a));
        return p.dot(n) - brute_support(cs, n);
    };
    double best = -1e300, best_a = 0.0;
    const double step = 2.0 * std::numbers::pi / dirs;
    for (int i = 0; i < dirs; ++i) {
        const double v = g(step * i);
        if (v > best) best = v, best_a = step * i;
    }
    double lo = best_a - step, hi = best_a + step;
    for (int it = 0; it < 100; ++it) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (g(m1) < g(m2))
            lo = m1;
        else
            hi = m2;
    }
    return std::max(best, g(0.5 * (lo + hi)));
}

std::vector<Circle> random_circles(std::mt19937& rng, int n, bool zero_radii) {
    std::uniform_real_distribution<double> pos(-3.0, 3.0), rad(0.0, 1.5), coin(0.0, 1.0);
    std::vector<Circle> cs;
    for (int i = 0; i < n; ++i) {
        const double r = zero_radii && coin(rng) < 0.5 ? 0.0 : rad(rng);
        cs.push_back({Vec2(pos(rng), pos(rng)), r});
    }
    return cs;
}

TEST(CircleHull, SupportMatchesBruteForce) {
    std::mt19937 rng(12345);
    for (int trial = 0; trial < 2000; ++trial) {
        const int n = 1 + trial % 12;
        const auto cs = random_circles(rng, n, trial % 3 == 0);
        CircleHull h;
        ASSERT_TRUE(circle_hull(cs, h)) << trial;
        for (int i = 0; i < 256; ++i) {
            const double a = 2.0 * std::numbers::pi * (i + 0.37) / 256;
            const Vec2 dir(std::cos(a), std::sin(a));
            ASSERT_NEAR(h.support(dir), brute_support(cs, dir), 1e-9) << trial;
        }
    }
}

TEST(CircleHull, NormalsAreTangentAndCounterClockwise) {
    std::mt19937 rng(777);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto cs = random_circles(rng, 2 + trial % 10, trial % 2 == 0);
        CircleHull h;
        ASSERT_TRUE(circle_hull(cs, h));
        if (h.size() < 2) continue;
        double turned = 0.0;
        for (int k = 0; k < h.size(); ++k) {
            const Vec2& n = h.normal(k);
            ASSERT_NEAR(n.norm(), 1.0, 1e-12);
            const Circle& a = h.circle(k);
            const Circle& b = h.circle((k + 1) % h.size());
            // Both circles touch the supporting line with normal n, and it supports the hull.
            ASSERT_NEAR(a.c.dot(n) + a.r, brute_support(cs, n), 1e-9) << trial;
            ASSERT_NEAR(b.c.dot(n) + b.r, brute_support(cs, n), 1e-9) << trial;
            const Vec2& prev = h.normal((k + h.size() - 1) % h.size());
            double t = std::atan2(cross(prev, n), prev.dot(n));
            if (t < -1e-9) t += 2.0 * std::numbers::pi;
            turned += t;
        }
        ASSERT_NEAR(turned, 2.0 * std::numbers::pi, 1e-6)
            << trial;  // normals make exactly one turn
    }
}

TEST(CircleHull, SignedDistanceMatchesSupportFunction) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(-6.0, 6.0);
    for (int trial = 0; trial < 400; ++trial) {
        const auto cs = random_circles(rng, 1 + trial % 8, trial % 4 == 0);
        CircleHull h;
        ASSERT_TRUE(circle_hull(cs, h));
        for (int i = 0; i < 10; ++i) {
            const Vec2 p(pos(rng), pos(rng));
            const double exact = signed_distance(h.view(), p);
            // Any direction gives a lower bound; the refined maximum is the exact value.
            const double brute = brute_signed_distance(cs, p);
            ASSERT_LE(brute, exact + 1e-9) << trial;
            ASSERT_NEAR(exact, brute, 1e-7) << trial;
            const BoundaryPoint b = nearest_boundary_point(h.view(), p);
            ASSERT_NEAR((p - b.point).norm(), std::abs(exact), 1e-9);
            ASSERT_NEAR(signed_distance(h.view(), b.point), 0.0, 1e-9);
        }
    }
}

TEST(CircleHull, ContainsConvexCombinationsOfInputDiscs) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial) {
        const auto cs = random_circles(rng, 1 + trial % 9, trial % 2 == 1);
        CircleHull h;
        ASSERT_TRUE(circle_hull(cs, h));
        for (int s = 0; s < 20; ++s) {
            // A point of a disc, or a convex combination of points of two discs.
            auto disc_point = [&](const Circle& c) {
                const double a = 2.0 * std::numbers::pi * u(rng), r = c.r * std::sqrt(u(rng));
                return Vec2(c.c + r * Vec2(std::cos(a), std::sin(a)));
            };
            const Circle& c1 = cs[rng() % cs.size()];
            const Circle& c2 = cs[rng() % cs.size()];
            const double w = u(rng);
            const Vec2 p = w * disc_point(c1) + (1 - w) * disc_point(c2);
            ASSERT_LE(signed_distance(h.view(), p), 1e-9) << trial;
        }
    }
}

TEST(CircleHull, DropsContainedCircles) {
    const std::vector<Circle> cs{{Vec2(0, 0), 2.0}, {Vec2(0.5, 0), 1.0}, {Vec2(0, 0), 2.0}};
    CircleHull h;
    ASSERT_TRUE(circle_hull(cs, h));
    EXPECT_EQ(h.size(), 1);
    TupleHull t;
    tuple_hull(cs[1], cs[0], t);
    ASSERT_EQ(t.size(), 1);
    EXPECT_DOUBLE_EQ(t.circle(0).r, 2.0);
}

TEST(CircleHull, DegenerateConfigurations) {
    // Equal circles in a row (cotangent): the two ends; a grid of points: the four corners;
    // every input circle touching the hull's boundary from inside.
    std::vector<Circle> row;
    for (int i = 0; i < 10; ++i) row.push_back({Vec2(0.5 * i, 1.0), 0.3});
    CircleHull h;
    ASSERT_TRUE(circle_hull(row, h));
    EXPECT_EQ(h.size(), 2);
    std::vector<Circle> grid;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) grid.push_back({Vec2(i, j), 0.0});
    ASSERT_TRUE(circle_hull(grid, h));
    EXPECT_EQ(h.size(), 4);
    for (const Circle& c : grid) EXPECT_LE(signed_distance(h.view(), c.c), 1e-12);
    // A big circle with small ones poking out on opposite sides: the big one appears twice.
    const std::vector<Circle> poke{{Vec2(0, 0), 2.0}, {Vec2(2.2, 0), 0.5}, {Vec2(-2.2, 0), 0.5}};
    ASSERT_TRUE(circle_hull(poke, h));
    EXPECT_EQ(h.size(), 4);
    for (int i = 0; i < 360; ++i) {
        const Vec2 n(std::cos(i * std::numbers::pi / 180), std::sin(i * std::numbers::pi / 180));
        ASSERT_NEAR(h.support(n), brute_support(poke, n), 1e-12);
    }
}

TEST(CircleHull, RejectsBadInput) {
    CircleHull h;
    EXPECT_FALSE(circle_hull(std::vector<Circle>{}, h));
    EXPECT_FALSE(circle_hull(std::vector<Circle>{{Vec2(NAN, 0), 1.0}}, h));
    EXPECT_FALSE(circle_hull(std::vector<Circle>{{Vec2(0, 0), -1.0}}, h));
}

TEST(CircleHull, TupleAndPolygonConstructors) {
    TupleHull t;
    tuple_hull({Vec2(0, 0), 1.0}, {Vec2(3, 0), 0.5}, t);
    ASSERT_EQ(t.size(), 2);
    const std::vector<Circle> cs{{Vec2(0, 0), 1.0}, {Vec2(3, 0), 0.5}};
    for (int i = 0; i < 64; ++i) {
        const Vec2 n(std::cos(i * 0.1), std::sin(i * 0.1));
        EXPECT_NEAR(t.support(n), brute_support(cs, n), 1e-12);
    }
    // A unit square with a collinear extra vertex: 4 corners survive; containment is exact.
    const std::vector<Vec2> sq{{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}};
    CircleHull p;
    ASSERT_TRUE(convex_polygon_hull(sq, 0.0, p));
    EXPECT_EQ(p.size(), 4);
    EXPECT_NEAR(signed_distance(p.view(), Vec2(0.5, 0.5)), -0.5, 1e-12);
    EXPECT_NEAR(signed_distance(p.view(), Vec2(2, 2)), std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(signed_distance(p.view(), Vec2(0.5, -0.25)), 0.25, 1e-12);
    TupleHull s;
    segment_hull(Vec2(0, 0), Vec2(2, 0), 0.0, s);
    EXPECT_NEAR(signed_distance(s.view(), Vec2(1, 1)), 1.0, 1e-12);
    EXPECT_NEAR(signed_distance(s.view(), Vec2(3, 0)), 1.0, 1e-12);
}

}  // namespace
}  // namespace matrvo
