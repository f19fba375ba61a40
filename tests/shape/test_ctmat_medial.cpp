// Triangulation, T/S/J classification, medial graph and the Gamma filter rules (paper Eq. 1).
#include <gtest/gtest.h>

#include "matrvo/polygon.hpp"
#include "shape/ctmat_medial.hpp"
#include "shape/ctmat_triangulation.hpp"
#include "test_ctmat_shapes.hpp"

namespace matrvo {
namespace {

std::vector<Vec2> sampled(const Polygon& poly, double spacing) {
    std::vector<Vec2> ring;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
        for (int j = 0; j < k; ++j) ring.push_back(a + (static_cast<double>(j) / k) * (b - a));
    }
    return ring;
}

TEST(CtmatTriangulation, InsideTrianglesTilePolygon) {
    for (const auto& [name, poly] : testshapes::hand_shapes()) {
        const std::vector<Vec2> ring = sampled(poly, 0.1);
        const CdtMesh mesh = triangulate_polygon(ring);
        ASSERT_EQ(mesh.points.size(), ring.size()) << name;    // no Steiner points needed
        EXPECT_EQ(mesh.tris.size(), ring.size() - 2) << name;  // triangulation of an n-gon
        double sum = 0.0;
        int boundary_edges = 0;
        for (std::size_t t = 0; t < mesh.tris.size(); ++t) {
            const auto& tr = mesh.tris[t];
            const Polygon tri = {mesh.points[tr[0]], mesh.points[tr[1]], mesh.points[tr[2]]};
            EXPECT_GT(signed_area(tri), 0.0) << name;
            sum += signed_area(tri);
            EXPECT_TRUE(contains_point(poly, (tri[0] + tri[1] + tri[2]) / 3.0)) << name;
            for (int k = 0; k < 3; ++k) {
                const int n = mesh.nbr[t][k];
                if (n < 0) {
                    ++boundary_edges;
                } else {
                    EXPECT_NE(
                        std::find(mesh.nbr[n].begin(), mesh.nbr[n].end(), static_cast<int>(t)),
                        mesh.nbr[n].end());
                }
            }
        }
        EXPECT_NEAR(sum, area(poly), 1e-9 * area(poly)) << name;
        EXPECT_EQ(boundary_edges, static_cast<int>(ring.size())) << name;
    }
}

TEST(CtmatMedial, ClassificationAndGraphOfRectangle) {
    // Unsampled rectangle: two ears, both T, adjacent.
    const CdtMesh bare = triangulate_polygon(testshapes::rectangle(2, 1));
    ASSERT_EQ(bare.tris.size(), 2u);
    EXPECT_EQ(classify_triangle(bare, 0), TriangleKind::T);
    EXPECT_EQ(classify_triangle(bare, 1), TriangleKind::T);
    // Sampled: four corner ears (T) and two junctions (J), connected as a tree.
    const CdtMesh mesh = triangulate_polygon(sampled(testshapes::rectangle(2, 1), 0.05));
    const MedialGraph g = medial_graph(mesh);
    int t = 0, j = 0, edges = 0;
    for (std::size_t i = 0; i < g.circles.size(); ++i) {
        (g.kinds[i] == TriangleKind::T ? t : j) += 1;
        edges += static_cast<int>(g.adj[i].size());
        EXPECT_EQ(g.adj[i].size(), g.kinds[i] == TriangleKind::T ? 1u : 3u);
    }
    EXPECT_EQ(t, 4);
    EXPECT_EQ(j, 2);
    EXPECT_EQ(edges / 2, static_cast<int>(g.circles.size()) - 1);
    // The junction circles are the rectangle's inscribed end circles (centres on the axis).
    for (std::size_t i = 0; i < g.circles.size(); ++i) {
        if (g.kinds[i] != TriangleKind::J) continue;
        EXPECT_NEAR(g.circles[i].r, 0.5, 0.01);
        EXPECT_NEAR(std::abs(g.circles[i].c.x()), 0.5, 0.02);
        EXPECT_NEAR(g.circles[i].c.y(), 0.0, 0.01);
    }
}

TEST(CtmatMedial, GammaRatioKnownValues) {
    const Circle big{Vec2(0, 0), 2.0}, small{Vec2(1, 0), 1.0};
    EXPECT_DOUBLE_EQ(gamma_ratio(big, small), 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(gamma_ratio(small, big), 2.0 / 3.0);  // larger circle first either way
    const Circle away{Vec2(2.5, 0), 1.0};
    EXPECT_GT(gamma_ratio(big, away), 1.0);  // centre outside the larger circle
}

MedialGraph chain(const std::vector<Circle>& c, const std::vector<TriangleKind>& k) {
    MedialGraph g;
    g.circles = c;
    g.kinds = k;
    g.adj.assign(c.size(), {});
    g.alive.assign(c.size(), true);
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        g.adj[i].push_back(static_cast<int>(i + 1));
        g.adj[i + 1].push_back(static_cast<int>(i));
    }
    return g;
}

TEST(CtmatMedial, GammaFilterDropsTCircleWhenKindsDiffer) {
    // The T circle is the larger one, but the rule drops T whatever the sizes.
    MedialGraph g =
        chain({{Vec2(0, 0), 1.0}, {Vec2(0.5, 0), 2.0}}, {TriangleKind::J, TriangleKind::T});
    gamma_filter(g, 1.0);
    EXPECT_TRUE(g.alive[0]);
    EXPECT_FALSE(g.alive[1]);
}

TEST(CtmatMedial, GammaFilterDropsSmallerOfSameKindAndPassesNeighbours) {
    // 0 -- 1 -- 2: circles 0 and 1 overlap deeply (J, J): 1 is smaller and goes; 2 (far away)
    // becomes a neighbour of 0.
    MedialGraph g = chain({{Vec2(0, 0), 1.0}, {Vec2(0.3, 0), 0.8}, {Vec2(5, 0), 0.5}},
                          {TriangleKind::J, TriangleKind::J, TriangleKind::T});
    gamma_filter(g, 1.0);
    EXPECT_TRUE(g.alive[0]);
    EXPECT_FALSE(g.alive[1]);
    EXPECT_TRUE(g.alive[2]);
    EXPECT_EQ(g.adj[0], std::vector<int>{2});
    EXPECT_EQ(g.adj[2], std::vector<int>{0});
    std::vector<Circle> circles;
    std::vector<std::array<int, 2>> edges;
    graph_to_ctmat(g, circles, edges);
    ASSERT_EQ(circles.size(), 2u);
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_EQ(edges[0], (std::array<int, 2>{0, 1}));
}

TEST(CtmatMedial, GammaFilterKeepsPairsAtOrAbovePhi) {
    MedialGraph g =
        chain({{Vec2(0, 0), 1.0}, {Vec2(3, 0), 1.0}}, {TriangleKind::T, TriangleKind::T});
    gamma_filter(g, 1.0);  // Gamma = 4 / 2
    EXPECT_TRUE(g.alive[0] && g.alive[1]);
    gamma_filter(g, 2.5);  // a larger phi merges them
    EXPECT_EQ(std::count(g.alive.begin(), g.alive.end(), true), 1);
    std::vector<Circle> circles;
    std::vector<std::array<int, 2>> edges;
    graph_to_ctmat(g, circles, edges);
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_EQ(edges[0][0], edges[0][1]);  // lone circle: tuple [i, i]
}

}  // namespace
}  // namespace matrvo
