// Convex decomposition: pieces are convex, CCW, at most 8 vertices, their areas sum to the
// outline's and their union is the outline (checked by point sampling against an independent
// point-in-polygon test).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/convex_decomposition.hpp"

namespace matrvo {
namespace {

bool inside_polygon(const Polygon& poly, const Vec2& p) {  // even-odd ray cast
    bool in = false;
    for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

double dist_to_boundary(const Polygon& poly, const Vec2& p) {
    double d = 1e300;
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % n];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        d = std::min(d, (p - a - t * (b - a)).norm());
    }
    return d;
}

void check_decomposition(const Polygon& outline, std::mt19937_64& rng) {
    const auto pieces = convex_decomposition(outline);
    ASSERT_FALSE(pieces.empty());
    double sum = 0.0;
    for (const Polygon& p : pieces) {
        EXPECT_LE(p.size(), 8u);
        EXPECT_GE(p.size(), 3u);
        EXPECT_TRUE(is_convex_piece(p, 1e-9));
        sum += piece_signed_area(p);
    }
    const double area = std::abs(piece_signed_area(outline));
    EXPECT_NEAR(sum, area, 1e-9 * area);
    // Union = outline: a point clearly inside the outline lies in exactly one piece (interiors
    // are disjoint), a point clearly outside lies in none.
    Vec2 lo = outline[0], hi = outline[0];
    for (const Vec2& v : outline) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
    const double margin = 1e-7 * (hi - lo).norm();
    for (int k = 0; k < 2000; ++k) {
        const Vec2 p(ux(rng), uy(rng));
        bool near_edge = dist_to_boundary(outline, p) < margin;
        int count = 0;
        for (const Polygon& piece : pieces) {
            if (dist_to_boundary(piece, p) < margin) near_edge = true;
            count += inside_polygon(piece, p) ? 1 : 0;
        }
        if (near_edge) continue;
        EXPECT_EQ(count, inside_polygon(outline, p) ? 1 : 0) << "at " << p.transpose();
    }
}

TEST(ConvexDecomposition, LShapeBothOrientations) {
    std::mt19937_64 rng(1);
    Polygon l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
    check_decomposition(l, rng);
    std::reverse(l.begin(), l.end());  // clockwise input is accepted
    check_decomposition(l, rng);
    EXPECT_GE(convex_decomposition(l).size(), 2u);
}

TEST(ConvexDecomposition, LargeConvexIsSplitIntoEightVertexPieces) {
    std::mt19937_64 rng(2);
    Polygon circle;
    for (int k = 0; k < 40; ++k)
        circle.emplace_back(std::cos(k * 0.05 * std::numbers::pi),
                            std::sin(k * 0.05 * std::numbers::pi));
    check_decomposition(circle, rng);
    EXPECT_EQ(split_convex(circle, 8).size(), 7u);  // fan: 1 + 6 per piece after the first
}

TEST(ConvexDecomposition, CollinearVerticesAreDropped) {
    const Polygon square{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 2}, {0, 2}};
    const auto pieces = convex_decomposition(square);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].size(), 4u);
}

TEST(ConvexDecomposition, RandomStarShapedPolygons) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> r(0.3, 1.0);
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 5 + trial % 30;
        Polygon p;
        for (int k = 0; k < n; ++k) {
            const double a = 2.0 * std::numbers::pi * k / n, rad = r(rng);
            p.emplace_back(rad * std::cos(a), rad * std::sin(a));
        }
        SCOPED_TRACE(trial);
        check_decomposition(p, rng);
    }
}

TEST(ConvexDecomposition, RejectsDegenerateInput) {
    EXPECT_THROW(convex_decomposition(Polygon{{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace matrvo
