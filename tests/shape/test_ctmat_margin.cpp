// The CTMAT margin: the grown tuples contain every point within the margin of the outline (the
// dilation property), and the bare CTMAT does not, on every shipped shape.
#include "shape/ctmat_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>

#include "matrvo/ctmat_builder.hpp"
#include "matrvo/ctmat_measure.hpp"
#include "matrvo/shape_file.hpp"
#include "matrvo/tuple.hpp"

namespace matrvo {
namespace {

bool covered(const std::vector<Tuple>& tuples, const Vec2& p, double tol) {
    for (const Tuple& t : tuples)
        if (tuple_contains(t, p, tol)) return true;
    return false;
}

TEST(CtmatMargin, GrowsEveryRadiusAndKeepsTuples) {
    Ctmat c;
    c.circles = {{Vec2(0, 0), 1.0}, {Vec2(3, 0), 0.5}};
    c.tuples = {{0, 1}};
    const Ctmat g = inflated(c, 0.25);
    ASSERT_EQ(g.circles.size(), 2u);
    EXPECT_DOUBLE_EQ(g.circles[0].r, 1.25);
    EXPECT_DOUBLE_EQ(g.circles[1].r, 0.75);
    EXPECT_EQ(g.circles[1].c, c.circles[1].c);
    EXPECT_EQ(g.tuples, c.tuples);
    EXPECT_EQ(inflated(c, 0.0).circles[0].r, 1.0);
}

TEST(CtmatMargin, RejectsNegativeAndNan) {
    Ctmat c;
    c.circles = {{Vec2(0, 0), 1.0}};
    c.tuples = {{0, 0}};
    EXPECT_THROW(inflated(c, -0.1), std::invalid_argument);
    EXPECT_THROW(inflated(c, std::nan("")), std::invalid_argument);
}

// Points p + m u (p on the outline's boundary, |u| <= 1 in any direction) lie in the grown
// union; points p + m n (n the edge's outward normal) mostly do not lie in the bare one.
TEST(CtmatMargin, ShippedShapesGrownUnionContainsTheDilatedOutline) {
    const std::filesystem::path dir = std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes";
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double m = 0.1;
    int shapes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        const ShapeDef def = load_shape_file(entry.path());
        const Polygon& poly = def.vertices;
        const Ctmat bare = build_ctmat(poly);
        const std::vector<Tuple> grown = ctmat_tuples(inflated(bare, m));
        const std::vector<Tuple> plain = ctmat_tuples(bare);
        int outside_bare = 0, samples = 0;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
            const Vec2 e = (b - a).normalized();
            const Vec2 n(e.y(), -e.x());  // outward for a counter-clockwise outline
            for (int k = 0; k < 20; ++k) {
                const Vec2 p = a + u01(rng) * (b - a);
                const double ang = 2.0 * std::numbers::pi * u01(rng);
                const Vec2 q = p + m * std::sqrt(u01(rng)) * Vec2(std::cos(ang), std::sin(ang));
                EXPECT_TRUE(covered(grown, q, 1e-9)) << def.name << " edge " << i;
                const Vec2 out = p + m * n;
                EXPECT_TRUE(covered(grown, out, 1e-9)) << def.name << " edge " << i;
                outside_bare += covered(plain, out, 1e-9) ? 0 : 1;
                ++samples;
            }
        }
        // The bare CTMAT is tight: most points a margin outside the outline are outside it.
        EXPECT_GT(outside_bare, samples / 2) << def.name;
        ++shapes;
    }
    EXPECT_GE(shapes, 13);
}

}  // namespace
}  // namespace matrvo
