// Every outline that validation accepts (geometry/outline_check.hpp) goes through the convex
// decomposition for Box2D: CGAL's optimal partition is handed only simple polygons. Random
// outlines on a small integer grid (concave notches, collinear runs, repeated corners, spikes)
// and the same outlines scaled to far-away, non-integer coordinates: whatever is accepted
// decomposes into convex pieces whose areas sum to the outline's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/convex_decomposition.hpp"
#include "geometry/outline_check.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/polygon.hpp"

namespace matrvo {
namespace {

bool accepted(const Polygon& p) {
    try {
        check_outline(p, "r.json", "/v");
        return true;
    } catch (const InputError&) {
        return false;
    }
}

void expect_decomposes(const Polygon& p) {
    const std::vector<Polygon> pieces = convex_decomposition(p);
    ASSERT_FALSE(pieces.empty());
    double sum = 0.0;
    for (const Polygon& piece : pieces) {
        ASSERT_TRUE(is_convex_piece(piece));
        ASSERT_LE(piece.size(), static_cast<std::size_t>(kMaxPieceVertices));
        sum += area(piece);  // relative to its first vertex: exact enough far from the origin
    }
    EXPECT_NEAR(sum, area(p), 1e-9 * area(p));
}

TEST(OutlineDecomposes, EveryAcceptedGridOutlineDecomposes) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> g(0, 6), nv(4, 12);
    int tried = 0;
    for (int k = 0; k < 20000 && tried < 400; ++k) {
        Polygon p;
        for (int i = 0, n = nv(rng); i < n; ++i) p.emplace_back(g(rng), g(rng));
        if (!accepted(p)) continue;
        ++tried;
        SCOPED_TRACE(k);
        expect_decomposes(p);
        // The same outline far from the origin at a non-integer scale (rounded coordinates).
        Polygon far;
        for (const Vec2& v : p) far.emplace_back(9.0e4 + 0.37 * v.x(), -4.1e4 + 0.37 * v.y());
        if (accepted(far)) expect_decomposes(far);
    }
    EXPECT_GE(tried, 400);  // enough non-convex accepted outlines to mean something
}

}  // namespace
}  // namespace matrvo
