// Tuple geometry against brute force: distances against dense boundary sampling, containment
// against the union-of-interpolated-discs definition, intervals against point sampling, areas
// against exact formulas and grid counting.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "matrvo/tuple.hpp"

namespace matrvo {
namespace {

constexpr double kPi = std::numbers::pi;

double u01(std::mt19937_64& rng) {
    return std::uniform_real_distribution<double>(0, 1)(rng);
}

Tuple random_tuple(std::mt19937_64& rng) {
    Tuple t;
    t.a.c = Vec2(4 * u01(rng) - 2, 4 * u01(rng) - 2);
    t.b.c = Vec2(4 * u01(rng) - 2, 4 * u01(rng) - 2);
    t.a.r = 0.05 + 1.2 * u01(rng);
    t.b.r = 0.05 + 1.2 * u01(rng);
    return t;
}

// Definition: p in hull(D1, D2) iff some interpolated disc contains it (dense t sampling gives
// min over t of |p - c(t)| - r(t), the distance for outside points).
double brute_outside_distance(const Tuple& t, const Vec2& p) {
    double best = INFINITY;
    for (int k = 0; k <= 20000; ++k) {
        const double s = k / 20000.0;
        const Vec2 c = (1 - s) * t.a.c + s * t.b.c;
        best = std::min(best, (p - c).norm() - ((1 - s) * t.a.r + s * t.b.r));
    }
    return best;
}

TEST(Tuple, SignedDistanceOutsideMatchesDefinition) {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 300; ++n) {
        const Tuple t = random_tuple(rng);
        const Vec2 p(8 * u01(rng) - 4, 8 * u01(rng) - 4);
        const double sd = tuple_signed_distance(t, p);
        const double bf = brute_outside_distance(t, p);
        if (bf > 1e-6) {
            EXPECT_NEAR(sd, bf, 1e-6) << n;
        } else {
            EXPECT_LE(sd, 1e-6) << n;
        }
    }
}

TEST(Tuple, SignedDistanceInsideIsDepth) {
    // Inside a capsule the depth is the distance to the nearer long side or end cap.
    const Tuple t{{Vec2(0, 0), 1.0}, {Vec2(4, 0), 1.0}};
    EXPECT_NEAR(tuple_signed_distance(t, Vec2(2, 0)), -1.0, 1e-15);
    EXPECT_NEAR(tuple_signed_distance(t, Vec2(2, 0.5)), -0.5, 1e-15);
    EXPECT_NEAR(tuple_signed_distance(t, Vec2(-0.5, 0)), -0.5, 1e-15);
    EXPECT_NEAR(tuple_signed_distance(t, Vec2(5.5, 0)), 0.5, 1e-15);
    EXPECT_NEAR(tuple_signed_distance(t, Vec2(2, 3)), 2.0, 1e-15);
    // Nested discs: the tuple is the larger disc.
    const Tuple n{{Vec2(0, 0), 2.0}, {Vec2(0.5, 0), 1.0}};
    EXPECT_NEAR(tuple_signed_distance(n, Vec2(3, 0)), 1.0, 1e-15);
    // A repeated circle.
    const Tuple s{{Vec2(1, 1), 0.5}, {Vec2(1, 1), 0.5}};
    EXPECT_NEAR(tuple_signed_distance(s, Vec2(1, 2)), 0.5, 1e-15);
}

TEST(Tuple, SegmentContainmentIsBothEnds) {
    std::mt19937_64 rng(2);
    for (int n = 0; n < 200; ++n) {
        const Tuple t = random_tuple(rng);
        const Vec2 p(6 * u01(rng) - 3, 6 * u01(rng) - 3), q(6 * u01(rng) - 3, 6 * u01(rng) - 3);
        bool all = true;
        for (int k = 0; k <= 200; ++k)
            all = all && tuple_contains(t, p + (k / 200.0) * (q - p), 1e-12);
        EXPECT_EQ(tuple_contains_segment(t, p, q, 1e-12), all) << n;
    }
}

TEST(Tuple, AreaMatchesFormulaAndGrid) {
    const Tuple capsule{{Vec2(0, 0), 1.0}, {Vec2(3, 0), 1.0}};
    EXPECT_NEAR(tuple_area(capsule), kPi + 6.0, 1e-12);
    const Tuple nested{{Vec2(0, 0), 2.0}, {Vec2(0.5, 0), 1.0}};
    EXPECT_NEAR(tuple_area(nested), 4 * kPi, 1e-12);
    std::mt19937_64 rng(3);
    for (int n = 0; n < 10; ++n) {
        const Tuple t = random_tuple(rng);
        // Grid count over the bounding box.
        const double lo_x = std::min(t.a.c.x() - t.a.r, t.b.c.x() - t.b.r);
        const double hi_x = std::max(t.a.c.x() + t.a.r, t.b.c.x() + t.b.r);
        const double lo_y = std::min(t.a.c.y() - t.a.r, t.b.c.y() - t.b.r);
        const double hi_y = std::max(t.a.c.y() + t.a.r, t.b.c.y() + t.b.r);
        const int g = 600;
        int inside = 0;
        for (int i = 0; i < g; ++i)
            for (int j = 0; j < g; ++j)
                inside += tuple_contains(t, Vec2(lo_x + (i + 0.5) * (hi_x - lo_x) / g,
                                                 lo_y + (j + 0.5) * (hi_y - lo_y) / g));
        const double grid_area = inside * (hi_x - lo_x) * (hi_y - lo_y) / (g * g);
        EXPECT_NEAR(tuple_area(t), grid_area, 0.01 * grid_area) << n;
        // The scanline union of one tuple is its exact area.
        const Tuple one[] = {t};
        EXPECT_NEAR(tuples_union_area(one), tuple_area(t), 1e-4 * tuple_area(t)) << n;
    }
}

TEST(Tuple, UnionAreaInclusionExclusion) {
    // Two disjoint tuples: sum. A tuple and a copy: once. Two equal overlapping discs: lens
    // formula.
    const Tuple a{{Vec2(0, 0), 1.0}, {Vec2(3, 0), 0.5}};
    const Tuple b{{Vec2(0, 5), 0.7}, {Vec2(2, 7), 0.2}};
    const Tuple ab[] = {a, b};
    EXPECT_NEAR(tuples_union_area(ab), tuple_area(a) + tuple_area(b),
                1e-4 * (tuple_area(a) + tuple_area(b)));
    const Tuple aa[] = {a, a};
    EXPECT_NEAR(tuples_union_area(aa), tuple_area(a), 1e-4 * tuple_area(a));
    const double r = 1.0, d = 1.0;
    const Tuple d1{{Vec2(0, 0), r}, {Vec2(0, 0), r}}, d2{{Vec2(d, 0), r}, {Vec2(d, 0), r}};
    const Tuple dd[] = {d1, d2};
    const double lens = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
    EXPECT_NEAR(tuples_union_area(dd), 2 * kPi - lens, 1e-4 * (2 * kPi - lens));
}

TEST(Tuple, SegmentIntervalMatchesSampling) {
    std::mt19937_64 rng(4);
    for (int n = 0; n < 300; ++n) {
        const Tuple t = random_tuple(rng);
        const Vec2 p(6 * u01(rng) - 3, 6 * u01(rng) - 3), q(6 * u01(rng) - 3, 6 * u01(rng) - 3);
        const auto iv = tuple_segment_interval(t, p, q);
        for (int k = 0; k <= 400; ++k) {
            const double s = k / 400.0;
            const double sd = tuple_signed_distance(t, p + s * (q - p));
            if (sd < -1e-9) {
                ASSERT_TRUE(iv.has_value()) << n;
                EXPECT_TRUE(s >= iv->lo - 1e-9 && s <= iv->hi + 1e-9) << n << " s=" << s;
            } else if (sd > 1e-9 && iv) {
                EXPECT_FALSE(s > iv->lo + 1e-9 && s < iv->hi - 1e-9) << n << " s=" << s;
            }
        }
    }
}

TEST(Tuple, CoverSegmentSplitsAcrossTuples) {
    // A segment covered only by two tuples together, not by either alone.
    const Tuple a{{Vec2(0, 0), 1.0}, {Vec2(2, 0), 1.0}};
    const Tuple b{{Vec2(3, 0), 1.0}, {Vec2(5, 0), 1.0}};
    const Tuple ab[] = {a, b};
    const Vec2 p(-0.5, 0.5), q(5.5, 0.5);
    EXPECT_FALSE(tuple_contains_segment(a, p, q));
    EXPECT_FALSE(tuple_contains_segment(b, p, q));
    EXPECT_TRUE(tuples_cover_segment(ab, p, q));
    // Raise the segment: the discs' gap near x = 2.5 opens above y = sqrt(0.75).
    EXPECT_FALSE(tuples_cover_segment(ab, Vec2(-0.5, 0.9), Vec2(5.5, 0.9)));
    EXPECT_TRUE(tuples_cover_segment(ab, Vec2(-0.5, 0.8), Vec2(5.5, 0.8)));
    const Polygon square = {{0, -0.5}, {5, -0.5}, {5, 0.5}, {0, 0.5}};
    EXPECT_TRUE(tuples_cover_boundary(ab, square));
    const Polygon taller = {{0, -0.9}, {5, -0.9}, {5, 0.9}, {0, 0.9}};
    EXPECT_FALSE(tuples_cover_boundary(ab, taller));
}

TEST(Tuple, MinRadiusIsSmallestContaining) {
    std::mt19937_64 rng(5);
    for (int n = 0; n < 500; ++n) {
        const Tuple t = random_tuple(rng);
        const Vec2 c = t.a.c;
        const Vec2 p(8 * u01(rng) - 4, 8 * u01(rng) - 4);
        const double r = tuple_min_radius(c, t.b, p);
        // Bisection on the monotone predicate "p in hull(D(c, r), other)".
        double lo = 0.0, hi = (p - c).norm();
        if (tuple_contains(Tuple{{c, 0.0}, t.b}, p)) hi = 0.0;
        for (int k = 0; k < 200 && hi > 0.0; ++k) {
            const double mid = 0.5 * (lo + hi);
            (tuple_contains(Tuple{{c, mid}, t.b}, p) ? hi : lo) = mid;
        }
        EXPECT_NEAR(r, hi, 1e-9) << n;
        EXPECT_TRUE(tuple_contains(Tuple{{c, r}, t.b}, p, 1e-12)) << n;
    }
}

TEST(Tuple, TangentPointsAreOnBothCircles) {
    std::mt19937_64 rng(6);
    for (int n = 0; n < 100; ++n) {
        const Tuple t = random_tuple(rng);
        const auto tp = tuple_tangent_points(t);
        if (!tp) continue;
        EXPECT_NEAR((tp->a1 - t.a.c).norm(), t.a.r, 1e-12);
        EXPECT_NEAR((tp->b1 - t.b.c).norm(), t.b.r, 1e-12);
        EXPECT_NEAR((tp->a2 - t.a.c).norm(), t.a.r, 1e-12);
        EXPECT_NEAR((tp->b2 - t.b.c).norm(), t.b.r, 1e-12);
        // Tangency: the segment is perpendicular to both radii.
        EXPECT_NEAR((tp->b1 - tp->a1).dot(tp->a1 - t.a.c), 0.0, 1e-9);
        EXPECT_NEAR((tp->b2 - tp->a2).dot(tp->b2 - t.b.c), 0.0, 1e-9);
    }
}

}  // namespace
}  // namespace matrvo
