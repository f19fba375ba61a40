#include <gtest/gtest.h>

#include <random>

#include "geometry/circumcircle.hpp"

namespace matrvo {
namespace {

double u(std::mt19937_64& rng) {
    return std::uniform_real_distribution<double>(-3, 3)(rng);
}

TEST(Circumcircle, PassesThroughTheThreeVertices) {
    std::mt19937_64 rng(7);
    for (int n = 0; n < 500; ++n) {
        const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng));
        const auto cc = circumcircle(a, b, c);
        if (!cc) continue;
        for (const Vec2* p : {&a, &b, &c})
            EXPECT_NEAR((*p - cc->c).norm(), cc->r, 1e-9 * cc->r) << n;
    }
}

TEST(Circumcircle, KnownAnswers) {
    const auto rt = circumcircle(Vec2(0, 0), Vec2(2, 0), Vec2(0, 2));  // right angle: hypotenuse
    ASSERT_TRUE(rt);
    EXPECT_NEAR(rt->c.x(), 1.0, 1e-15);
    EXPECT_NEAR(rt->c.y(), 1.0, 1e-15);
    EXPECT_NEAR(rt->r, std::sqrt(2.0), 1e-15);
    // Far from the origin the relative formulation keeps the digits.
    const Vec2 off(1e6, -1e6);
    const auto far = circumcircle(off + Vec2(0, 0), off + Vec2(2, 0), off + Vec2(0, 2));
    ASSERT_TRUE(far);
    EXPECT_NEAR(far->r, std::sqrt(2.0), 1e-9);
    EXPECT_FALSE(circumcircle(Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)));
    EXPECT_FALSE(circumcircle(Vec2(0, 0), Vec2(0, 0), Vec2(1, 0)));
}

// Brute force smallest enclosing disc of three points: the best of the three diametral discs
// that hold the third point, else the circumcircle.
double brute_min_disc(const Vec2& a, const Vec2& b, const Vec2& c) {
    const Vec2* p[3] = {&a, &b, &c};
    double best = INFINITY;
    for (int i = 0; i < 3; ++i) {
        const Vec2& x = *p[i];
        const Vec2& y = *p[(i + 1) % 3];
        const Vec2& z = *p[(i + 2) % 3];
        const Vec2 m = 0.5 * (x + y);
        const double r = 0.5 * (x - y).norm();
        if ((z - m).norm() <= r * (1 + 1e-12)) best = std::min(best, r);
    }
    if (best == INFINITY) best = circumcircle(a, b, c)->r;
    return best;
}

TEST(Circumcircle, EnclosingDiscIsSmallestAndContains) {
    std::mt19937_64 rng(8);
    for (int n = 0; n < 500; ++n) {
        const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng));
        if (!circumcircle(a, b, c)) continue;
        const Circle d = triangle_enclosing_disc(a, b, c);
        for (const Vec2* p : {&a, &b, &c}) EXPECT_LE((*p - d.c).norm(), d.r) << n;
        EXPECT_NEAR(d.r, brute_min_disc(a, b, c), 1e-9 * d.r) << n;
    }
}

}  // namespace
}  // namespace matrvo
