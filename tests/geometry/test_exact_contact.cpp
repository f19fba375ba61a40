// Exact contact against independent references: Box2D's b2Distance on radius-0 copies, and
// brute-force sampling of the sweep.
#include <box2d/b2_distance.h>
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "matrvo/exact_contact.hpp"

namespace matrvo {
namespace {

Polygon random_convex(std::mt19937_64& rng, const Vec2& centre, double size) {
    std::uniform_real_distribution<double> u(-size, size);
    std::vector<Vec2> pts;
    for (int k = 0; k < 12; ++k) pts.push_back(centre + Vec2(u(rng), u(rng)));
    // Andrew hull, then keep at most 8 vertices (a sub-polygon of a convex polygon is convex).
    std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    std::vector<Vec2> h(2 * pts.size());
    int k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
        h[k++] = pts[i];
    }
    for (int i = static_cast<int>(pts.size()) - 2, lo = k + 1; i >= 0; --i) {
        while (k >= lo && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
        h[k++] = pts[i];
    }
    h.resize(std::min(k - 1, 8));
    return h;
}

// Distance between two convex polygons with Box2D's GJK, without the polygon skin.
double b2_distance(const Polygon& a, const Polygon& b) {
    auto shape = [](const Polygon& p) {
        b2PolygonShape s;
        b2Vec2 v[8];
        for (std::size_t i = 0; i < p.size(); ++i) v[i].Set(float(p[i].x()), float(p[i].y()));
        s.Set(v, static_cast<int>(p.size()));
        s.m_radius = 0.0f;
        return s;
    };
    const b2PolygonShape sa = shape(a), sb = shape(b);
    b2DistanceInput in;
    in.proxyA.Set(&sa, 0);
    in.proxyB.Set(&sb, 0);
    in.transformA.SetIdentity();
    in.transformB.SetIdentity();
    in.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    return out.distance;
}

Polygon shifted(const Polygon& p, const Vec2& d) {
    Polygon q = p;
    for (Vec2& v : q) v += d;
    return q;
}

TEST(ExactContact, OverlapAgreesWithBox2DDistance) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> off(-2.5, 2.5);
    int decided = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const Polygon a = random_convex(rng, Vec2::Zero(), 1.0);
        const Polygon b = random_convex(rng, Vec2(off(rng), off(rng)), 1.0);
        if (a.size() < 3 || b.size() < 3) continue;
        const double d = b2_distance(a, b);
        if (d > 1e-3) {  // Box2D works in float: decide only clear cases
            EXPECT_FALSE(convex_overlap(a, b));
            EXPECT_GT(convex_separation(a, b), 0.0);
            ++decided;
        } else if (d == 0.0 && convex_separation(a, b) < -1e-3) {
            EXPECT_TRUE(convex_overlap(a, b));
            ++decided;
        }
    }
    EXPECT_GT(decided, 2000);
}

TEST(ExactContact, TimeOfImpactMatchesBruteForceSweep) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> off(-4.0, 4.0), vel(-6.0, 6.0);
    int hits = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const Polygon a = random_convex(rng, Vec2::Zero(), 1.0);
        const Polygon b = random_convex(rng, Vec2(off(rng), off(rng)), 1.0);
        if (a.size() < 3 || b.size() < 3) continue;
        const Vec2 d(vel(rng), vel(rng));
        const double toi = convex_time_of_impact(a, b, d);
        // Brute force: first sampled t in [0,1] at which the moved piece overlaps with a clear
        // margin, using Box2D's distance as the independent overlap test.
        double first = kNoImpact;
        for (int s = 0; s <= 400; ++s) {
            const double t = s / 400.0;
            if (b2_distance(shifted(a, t * d), b) == 0.0 &&
                convex_separation(shifted(a, t * d), b) < -1e-3) {
                first = t;
                break;
            }
        }
        if (first < kNoImpact) {
            ++hits;
            EXPECT_LE(toi, first + 1e-9) << trial;
        }
        if (toi < kNoImpact) {
            EXPECT_LT(b2_distance(shifted(a, toi * d), b), 1e-3) << trial;  // touching at toi
            if (toi > 1e-3) {
                EXPECT_GT(b2_distance(shifted(a, (toi - 1e-3) * d), b), 0.0);
            }
        } else {
            EXPECT_GT(b2_distance(shifted(a, d), b), 0.0);  // never met, not even at the end
            EXPECT_EQ(first, kNoImpact);
        }
    }
    EXPECT_GT(hits, 200);
}

TEST(ExactContact, NoSkin) {
    // Two unit squares 1 cm apart: Box2D's default overlap test (2 cm skin) would call them
    // touching; the exact test does not, and they meet after exactly 1 cm of travel.
    const Polygon a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const Polygon b = shifted(a, Vec2(1.01, 0));
    EXPECT_FALSE(convex_overlap(a, b));
    EXPECT_NEAR(convex_time_of_impact(a, b, Vec2(1.0, 0)), 0.01, 1e-12);
    EXPECT_EQ(convex_time_of_impact(a, b, Vec2(0.0099, 0)), kNoImpact);
    EXPECT_EQ(convex_time_of_impact(a, b, Vec2(0, 5)), kNoImpact);
    EXPECT_TRUE(outlines_collide_within(std::vector<Polygon>{a}, Vec2(1, 0),
                                        std::vector<Polygon>{b}, Vec2(-1, 0), 0.006));
    EXPECT_FALSE(outlines_collide_within(std::vector<Polygon>{a}, Vec2(1, 0),
                                         std::vector<Polygon>{b}, Vec2(-1, 0), 0.004));
}

TEST(ExactContact, PlacePiecesRotatesAndTranslates) {
    const std::vector<Polygon> local{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
    std::vector<Polygon> out;
    place_pieces(local, Pose{Vec2(5, 5), std::numbers::pi / 2}, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR((out[0][1] - Vec2(5, 7)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((out[0][2] - Vec2(4, 7)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace matrvo
