// Circumscribed polygons contain their ellipse and every edge touches it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/ellipse_polygon.hpp"

namespace matrvo {
namespace {

double ellipse_support(const Ellipse& e, const Vec2& n) {
    const Vec2 u(std::cos(e.angle), std::sin(e.angle));
    return e.c.dot(n) + std::hypot(e.a * n.dot(u), e.b * n.dot(perp(u)));
}

TEST(EllipsePolygon, ContainsEllipseAndEdgesAreTangent) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> pos(-5, 5), ax(0.05, 3.0), ang(-4, 4);
    for (int trial = 0; trial < 2000; ++trial) {
        Ellipse e{Vec2(pos(rng), pos(rng)), ax(rng), 0.0, ang(rng)};
        e.b = e.a * std::uniform_real_distribution<double>(0.05, 1.0)(rng);
        const int k = 3 + trial % 30;
        const Polygon p = circumscribed_polygon(e, k);
        ASSERT_EQ(static_cast<int>(p.size()), k);
        for (int i = 0; i < k; ++i) {
            const Vec2& a = p[i];
            const Vec2& b = p[(i + 1) % k];
            ASSERT_GT(cross(b - a, p[(i + 2) % k] - b), 0.0);  // strictly convex, CCW
            const Vec2 n = Vec2((b - a).y(), -(b - a).x()).normalized();
            // Edge line n . x = n . a supports the ellipse exactly: tangent and containing.
            ASSERT_NEAR(n.dot(a), ellipse_support(e, n), 1e-9 * (1 + e.a + e.c.norm()));
        }
        EXPECT_LE(circumscribed_polygon_radius(e, k), e.a / std::cos(std::numbers::pi / k) + 1e-12);
        for (int s = 0; s < 50; ++s) {  // boundary points of the ellipse are inside the polygon
            const double t = 2 * std::numbers::pi * s / 50;
            const Vec2 q = e.c + rotate(Vec2(e.a * std::cos(t), e.b * std::sin(t)),
                                        std::cos(e.angle), std::sin(e.angle));
            ASSERT_TRUE(ellipse_contains(e, q, 1e-9));
            for (int i = 0; i < k; ++i) ASSERT_GE(cross(p[(i + 1) % k] - p[i], q - p[i]), -1e-9);
        }
    }
}

TEST(EllipsePolygon, ContainsTest) {
    const Ellipse e{Vec2(1, 1), 2.0, 1.0, std::numbers::pi / 2};
    EXPECT_TRUE(ellipse_contains(e, Vec2(1, 2.9)));
    EXPECT_FALSE(ellipse_contains(e, Vec2(2.9, 1)));
    EXPECT_TRUE(ellipse_contains(e, Vec2(1.9, 1)));
}

}  // namespace
}  // namespace matrvo
