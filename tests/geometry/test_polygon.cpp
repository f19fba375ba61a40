// Polygon predicates against exact integer arithmetic and brute force.
#include "matrvo/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace matrvo {
namespace {

__extension__ typedef __int128 i128;

// Exact orientation of integer points (|coordinate| < 2^62 / 3 keeps every product in range).
int orientation_i128(i128 ax, i128 ay, i128 bx, i128 by, i128 cx, i128 cy) {
    const i128 d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

// By hand: (1, 0) turned a quarter turn about the origin lands on (0, 1): it moved by (-1, 1);
// (2, 1) turned half a turn lands on (-2, -1): it moved by (-4, -2). No turn, no move.
TEST(Swing, KnownAnswers) {
    const Vec2 a = swing(Vec2(1, 0), 0.0, 0.5 * std::numbers::pi);
    EXPECT_NEAR(a.x(), -1.0, 1e-15);
    EXPECT_NEAR(a.y(), 1.0, 1e-15);
    const Vec2 b = swing(Vec2(2, 1), 0.3, 0.3 + std::numbers::pi);
    EXPECT_NEAR((b - Vec2(-2 * (2 * std::cos(0.3) - std::sin(0.3)),
                          -2 * (2 * std::sin(0.3) + std::cos(0.3))))
                    .norm(),
                0.0, 1e-14);
    EXPECT_EQ(swing(Vec2(3, -4), 1.2, 1.2), Vec2(0, 0));
}

TEST(Orientation, SimpleCases) {
    EXPECT_EQ(orientation({0, 0}, {1, 0}, {0, 1}), 1);
    EXPECT_EQ(orientation({0, 0}, {1, 0}, {0, -1}), -1);
    EXPECT_EQ(orientation({0, 0}, {1, 1}, {3, 3}), 0);
}

// Points a few ulps from a line (Kettner et al., "Classroom examples of robustness problems"):
// the naive determinant gets many of these signs wrong; scaled to integers they are exact.
TEST(Orientation, NearCollinearMatchesExactIntegerArithmetic) {
    const double ulp = std::ldexp(1.0, -53);  // ulp of numbers in [0.5, 1)
    const double scale = std::ldexp(1.0, 53);
    int wrong_naive = 0;
    for (int i = 0; i < 64; ++i) {
        for (int j = 0; j < 64; ++j) {
            const Vec2 a(0.5 + i * ulp, 0.5 + j * ulp);
            const Vec2 b(12.0, 12.0);
            const Vec2 c(24.0, 24.0);
            const int expect = orientation_i128(
                static_cast<i128>(a.x() * scale), static_cast<i128>(a.y() * scale),
                static_cast<i128>(b.x() * scale), static_cast<i128>(b.y() * scale),
                static_cast<i128>(c.x() * scale), static_cast<i128>(c.y() * scale));
            ASSERT_EQ(orientation(a, b, c), expect) << i << " " << j;
            ASSERT_EQ(orientation(b, c, a), expect) << i << " " << j;
            ASSERT_EQ(orientation(c, b, a), -expect) << i << " " << j;
            const double naive = cross(b - a, c - a);
            if ((naive > 0) - (naive < 0) != expect) ++wrong_naive;
        }
    }
    // The exercise is only meaningful if the naive formula fails somewhere.
    EXPECT_GT(wrong_naive, 0);
}

TEST(Orientation, RandomLargeIntegersMatchExact) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<long long> coord(-(1LL << 40), 1LL << 40);
    std::uniform_int_distribution<long long> small(-3, 3);
    for (int k = 0; k < 20000; ++k) {
        const long long ax = coord(rng), ay = coord(rng);
        const long long dx = coord(rng) / 1024, dy = coord(rng) / 1024;
        const long long t = small(rng) + 5;
        // c close to the line through a and b = a + (dx, dy).
        const long long cx = ax + t * dx + small(rng), cy = ay + t * dy + small(rng);
        const Vec2 a(static_cast<double>(ax), static_cast<double>(ay));
        const Vec2 b(static_cast<double>(ax + dx), static_cast<double>(ay + dy));
        const Vec2 c(static_cast<double>(cx), static_cast<double>(cy));
        ASSERT_EQ(orientation(a, b, c), orientation_i128(ax, ay, ax + dx, ay + dy, cx, cy));
    }
}

TEST(Polygon, SignedAreaAndOrientation) {
    const Polygon sq = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_DOUBLE_EQ(signed_area(sq), 2.0);
    EXPECT_TRUE(is_counter_clockwise(sq));
    const Polygon cw(sq.rbegin(), sq.rend());
    EXPECT_DOUBLE_EQ(signed_area(cw), -2.0);
    EXPECT_FALSE(is_counter_clockwise(cw));
    EXPECT_DOUBLE_EQ(area(cw), 2.0);
    EXPECT_DOUBLE_EQ(perimeter(sq), 6.0);
    // Far from the origin the area keeps its precision.
    Polygon far = sq;
    for (Vec2& v : far) v += Vec2(1e6, -1e6);
    EXPECT_NEAR(signed_area(far), 2.0, 1e-9);
}

TEST(Polygon, SignedAreaMatchesGridCount) {
    // An L: a 3x3 square minus its 2x2 top right corner = 5 unit cells.
    const Polygon l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    EXPECT_DOUBLE_EQ(signed_area(l), 5.0);
}

TEST(Polygon, LocatePointExactOnBoundaryAndVertices) {
    const Polygon l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    for (const Vec2& v : l) EXPECT_EQ(locate_point(l, v), PointLocation::Boundary);
    EXPECT_EQ(locate_point(l, {2, 1}), PointLocation::Boundary);
    EXPECT_EQ(locate_point(l, {0.5, 2}), PointLocation::Inside);
    EXPECT_EQ(locate_point(l, {2, 2}), PointLocation::Outside);
    EXPECT_EQ(locate_point(l, {-1, 1}), PointLocation::Outside);  // ray passes through vertices
    EXPECT_EQ(locate_point(l, {0.5, 1}), PointLocation::Inside);  // ray along an edge
    const Polygon cw(l.rbegin(), l.rend());
    EXPECT_EQ(locate_point(cw, {0.5, 2}), PointLocation::Inside);
}

// Brute force: a point is inside a polygon with integer vertices at half-integer grid centres
// iff a grid rasterisation of the L says so; here we compare with the union of two rectangles.
TEST(Polygon, LocatePointMatchesRectangleUnion) {
    const Polygon l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 4.0);
    for (int k = 0; k < 5000; ++k) {
        const Vec2 p(u(rng), u(rng));
        const bool in_a = p.x() > 0 && p.x() < 3 && p.y() > 0 && p.y() < 1;
        const bool in_b = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 3;
        const bool in_both_edge = p.x() > 0 && p.x() < 1 && p.y() == 1;
        const bool inside = in_a || in_b || in_both_edge;
        const PointLocation loc = locate_point(l, p);
        if (loc == PointLocation::Boundary) continue;  // measure zero for random points
        ASSERT_EQ(loc == PointLocation::Inside, inside) << p.transpose();
    }
}

TEST(Segments, IntersectionCases) {
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));  // proper crossing
    EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {0, 2}, {0.9, 1.1}));
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));   // T junction
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));   // shared endpoint
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
    EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));  // collinear, apart
    EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));  // parallel
    EXPECT_TRUE(on_segment({0, 0}, {3, 3}, {1, 1}));
    EXPECT_FALSE(on_segment({0, 0}, {3, 3}, {4, 4}));
    // 0.1 and 0.3 are not exactly representable: (0.1, 0.3) is off the line y = 3x by a few
    // ulps, and the exact predicate must see it (the sign is that of 0.3 - 3 * 0.1 in reals
    // over the stored doubles).
    EXPECT_FALSE(on_segment({0.0, 0.0}, {1.0, 3.0}, {0.1, 0.3}));
}

// Brute force for segment intersection on a small integer grid, in exact integer arithmetic:
// non-parallel segments meet iff the parametric solution lies in [0, 1]^2; parallel or
// degenerate ones meet iff an endpoint of one lies on the other.
TEST(Segments, RandomGridMatchesIntegerSolve) {
    using ll = long long;
    auto crs = [](ll ux, ll uy, ll vx, ll vy) { return ux * vy - uy * vx; };
    auto on_seg = [&](ll ax, ll ay, ll bx, ll by, ll px, ll py) {
        return crs(bx - ax, by - ay, px - ax, py - ay) == 0 && std::min(ax, bx) <= px &&
               px <= std::max(ax, bx) && std::min(ay, by) <= py && py <= std::max(ay, by);
    };
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> g(0, 4);
    int hits = 0;
    for (int k = 0; k < 20000; ++k) {
        const ll ax = g(rng), ay = g(rng), bx = g(rng), by = g(rng);
        const ll cx = g(rng), cy = g(rng), dx = g(rng), dy = g(rng);
        const ll den = crs(bx - ax, by - ay, dx - cx, dy - cy);
        bool expect = false;
        if (den != 0) {
            ll sn = crs(cx - ax, cy - ay, dx - cx, dy - cy);
            ll tn = crs(cx - ax, cy - ay, bx - ax, by - ay);
            ll dd = den;
            if (dd < 0) dd = -dd, sn = -sn, tn = -tn;
            expect = sn >= 0 && sn <= dd && tn >= 0 && tn <= dd;
        } else {
            expect = on_seg(ax, ay, bx, by, cx, cy) || on_seg(ax, ay, bx, by, dx, dy) ||
                     on_seg(cx, cy, dx, dy, ax, ay) || on_seg(cx, cy, dx, dy, bx, by);
        }
        const Vec2 a(ax, ay), b(bx, by), c(cx, cy), d(dx, dy);
        ASSERT_EQ(segments_intersect(a, b, c, d), expect)
            << ax << "," << ay << " " << bx << "," << by << " | " << cx << "," << cy << " " << dx
            << "," << dy;
        ASSERT_EQ(segments_intersect(c, d, a, b), expect);
        hits += expect;
    }
    EXPECT_GT(hits, 1000);
    EXPECT_LT(hits, 19000);
}

TEST(Simplicity, DetectsCrossingsAndNamesEdges) {
    const Polygon square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_TRUE(is_simple(square));
    const Polygon bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    const auto e = find_self_intersection(bowtie);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(*e, (EdgePair{0, 2}));  // edge 0: v0->v1 crosses edge 2: v2->v3
    // A vertex touching a non-adjacent edge.
    const Polygon touch = {{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}};
    ASSERT_TRUE(find_self_intersection(touch).has_value());
    // A spike that folds back on itself.
    const Polygon spike = {{0, 0}, {2, 0}, {2, 1}, {3, 1}, {2, 1}, {0, 1}};
    ASSERT_TRUE(find_self_intersection(spike).has_value());
    // Collinear vertices that continue forward are fine.
    const Polygon straight = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_TRUE(is_simple(straight));
    // Repeated vertex.
    const Polygon rep = {{0, 0}, {1, 0}, {1, 0}, {1, 1}};
    EXPECT_FALSE(is_simple(rep));
}

// Random polygons: compare the sweep against an all-pairs test.
TEST(Simplicity, SweepMatchesAllPairs) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> g(0, 6);
    std::uniform_int_distribution<int> nv(3, 9);
    int simple_count = 0;
    for (int k = 0; k < 5000; ++k) {
        Polygon p(static_cast<std::size_t>(nv(rng)));
        for (Vec2& v : p) v = Vec2(g(rng), g(rng));
        const int n = static_cast<int>(p.size());
        bool bad = false;
        for (int i = 0; i < n && !bad; ++i) {
            for (int j = i + 1; j < n && !bad; ++j) {
                const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
                const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
                if (!adjacent) {
                    bad = segments_intersect(a, b, c, d);
                } else {
                    // Shared vertex s; the edges may only meet there.
                    const Vec2 s = (j == i + 1) ? b : a;
                    const Vec2 u = (j == i + 1) ? a : b;  // other end of edge i
                    const Vec2 w = (j == i + 1) ? d : c;  // other end of edge j
                    bad = u == s || w == s || (on_segment(s, u, w) || on_segment(s, w, u));
                }
            }
        }
        const bool simple = is_simple(p);
        ASSERT_EQ(simple, !bad) << k;
        simple_count += simple;
    }
    EXPECT_GT(simple_count, 100);
}

TEST(Polygon, BoundingBoxAndDiameter) {
    const Polygon l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    const Box2 b = bounding_box(l);
    EXPECT_EQ(b.min, Vec2(0, 0));
    EXPECT_EQ(b.max, Vec2(3, 3));
    EXPECT_DOUBLE_EQ(diameter(l), std::sqrt(18.0));
    EXPECT_DOUBLE_EQ(diameter({{0, 0}, {1, 0}, {2, 0}}), 2.0);
    EXPECT_DOUBLE_EQ(diameter({{1, 1}}), 0.0);
}

TEST(Polygon, DiameterAndHullMatchBruteForce) {
    std::mt19937 rng(9);
    std::normal_distribution<double> n01(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        std::vector<Vec2> pts(3 + k % 40);
        for (Vec2& v : pts) v = Vec2(n01(rng), 0.3 * n01(rng));
        double brute = 0.0;
        for (const Vec2& a : pts)
            for (const Vec2& b : pts) brute = std::max(brute, (a - b).norm());
        ASSERT_DOUBLE_EQ(diameter(pts), brute);
        const auto hull = convex_hull(pts);
        ASSERT_GT(signed_area(hull), 0.0);
        for (const Vec2& v : pts) ASSERT_TRUE(contains_point(hull, v));
        for (std::size_t i = 0; i < hull.size(); ++i)  // strictly convex
            ASSERT_EQ(
                orientation(hull[i], hull[(i + 1) % hull.size()], hull[(i + 2) % hull.size()]), 1);
    }
}

TEST(Polygon, PolygonsIntersect) {
    const Polygon a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    const Polygon inner = {{0.5, 0.5}, {1, 0.5}, {1, 1}};
    const Polygon apart = {{3, 0}, {4, 0}, {4, 1}};
    const Polygon touching = {{2, 0}, {3, 0}, {3, 1}};
    EXPECT_TRUE(polygons_intersect(a, inner));
    EXPECT_TRUE(polygons_intersect(inner, a));
    EXPECT_FALSE(polygons_intersect(a, apart));
    EXPECT_TRUE(polygons_intersect(a, touching));
    // Non-convex: a U around a square that sits in its notch without touching.
    const Polygon u = {{0, 0}, {5, 0}, {5, 5}, {4, 5}, {4, 1}, {1, 1}, {1, 5}, {0, 5}};
    const Polygon in_notch = {{2, 2}, {3, 2}, {3, 3}, {2, 3}};
    EXPECT_FALSE(polygons_intersect(u, in_notch));
}

}  // namespace
}  // namespace matrvo
