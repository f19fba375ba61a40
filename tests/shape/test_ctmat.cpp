// CTMAT builder: Theorem 1 (the union of tuples contains the polygon) on hand shapes, on 300
// random simple polygons and on every shipped outline; tightness targets; max_tuples.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

#include "matrvo/ctmat_builder.hpp"
#include "matrvo/ctmat_measure.hpp"
#include "matrvo/polygon.hpp"
#include "matrvo/shape_file.hpp"
#include "shape/proxies.hpp"
#include "test_ctmat_shapes.hpp"

namespace matrvo {
namespace {

using namespace testshapes;
constexpr double kPi = std::numbers::pi;
constexpr double kRelTol = 1e-9;  // containment tolerance relative to the shape's diameter

::testing::AssertionResult builds_and_contains(const Polygon& poly, const CtmatOptions& o = {}) {
    const Ctmat ct = build_ctmat(poly, o);
    if (ct.circles.empty() || ct.tuples.empty())
        return ::testing::AssertionFailure() << "empty CTMAT";
    for (const TupleIndex& t : ct.tuples) {
        if (t.i < 0 || t.j < 0 || t.i >= static_cast<int>(ct.circles.size()) ||
            t.j >= static_cast<int>(ct.circles.size()))
            return ::testing::AssertionFailure() << "tuple index out of range";
    }
    for (const Circle& c : ct.circles)
        if (!std::isfinite(c.r) || c.r < 0 || !c.c.allFinite())
            return ::testing::AssertionFailure() << "bad circle";
    if (!contains_polygon(ct, poly, kRelTol * shape_size(poly)))
        return ::testing::AssertionFailure() << "not contained (" << ct.tuples.size() << " tuples)";
    return ::testing::AssertionSuccess();
}

double ratio(const Ctmat& ct, const Polygon& poly) {
    return ctmat_area(ct) / area(poly);
}

TEST(Ctmat, HandShapesAreContained) {
    for (const auto& [name, poly] : hand_shapes()) EXPECT_TRUE(builds_and_contains(poly)) << name;
}

TEST(Ctmat, HandShapesContainedForSeveralSpacingsAndPhi) {
    for (const auto& [name, poly] : hand_shapes()) {
        for (double frac : {0.05, 0.01}) {
            CtmatOptions o;
            o.sample_spacing = frac * shape_size(poly);
            EXPECT_TRUE(builds_and_contains(poly, o)) << name << " spacing " << frac;
        }
        CtmatOptions o;
        o.phi = 1.5;
        EXPECT_TRUE(builds_and_contains(poly, o)) << name << " phi 1.5";
    }
}

TEST(Ctmat, RandomConvexPolygonsAreContained) {
    std::mt19937_64 rng(11);
    for (int n = 0; n < 100; ++n) {
        const Polygon p = random_convex(rng, 5 + n % 16);
        ASSERT_TRUE(is_simple(p));
        EXPECT_TRUE(builds_and_contains(p)) << "convex #" << n;
    }
}

TEST(Ctmat, RandomStarPolygonsAreContained) {
    std::mt19937_64 rng(12);
    for (int n = 0; n < 100; ++n) {
        const Polygon p = random_star(rng, 6 + n % 15);
        ASSERT_TRUE(is_simple(p));
        EXPECT_TRUE(builds_and_contains(p)) << "star #" << n;
    }
}

TEST(Ctmat, RandomNonConvexPolygonsAreContained) {
    std::mt19937_64 rng(13);
    for (int n = 0; n < 100; ++n) {
        const Polygon p = random_untangled(rng, 6 + n % 9);
        ASSERT_TRUE(is_simple(p)) << n;
        EXPECT_TRUE(builds_and_contains(p)) << "non-convex #" << n;
    }
}

// The checker itself must be able to fail: shrinking a built CTMAT breaks containment.
TEST(Ctmat, ContainmentCheckDetectsShrunkCover) {
    for (const auto& [name, poly] : hand_shapes()) {
        Ctmat ct = build_ctmat(poly);
        for (Circle& c : ct.circles) c.r *= 0.9;
        EXPECT_FALSE(contains_polygon(ct, poly, kRelTol * shape_size(poly))) << name;
    }
}

TEST(Ctmat, ConvexPolygonsAreCoveredTightly) {
    // Rectangles: two medial circles plus corner cones cover them exactly.
    const Polygon r = rectangle(2.0, 1.0);
    const Ctmat ct = build_ctmat(r);
    EXPECT_LT(ratio(ct, r), 1.02);
    const Polygon t = triangle();
    EXPECT_LT(ratio(build_ctmat(t), t), 1.05);
}

TEST(Ctmat, NearCircleCollapsesToOneCircle) {
    Polygon p;
    for (int k = 0; k < 40; ++k)
        p.emplace_back(std::cos(2 * kPi * k / 40), std::sin(2 * kPi * k / 40));
    CtmatOptions o;
    o.sample_spacing = 1.0;  // vertices only: all of them lie on one circle
    const Ctmat ct = build_ctmat(p, o);
    ASSERT_EQ(ct.tuples.size(), 1u);
    EXPECT_EQ(ct.tuples[0].i, ct.tuples[0].j);
    EXPECT_NEAR(ct.circles[ct.tuples[0].i].r, 1.0, 1e-6);
    EXPECT_TRUE(contains_polygon(ct, p, kRelTol * 2));
}

TEST(Ctmat, RedundantTuplesArePruned) {
    // A fine 64-gon: its central circle alone holds it once grown, the ear tuples are dropped.
    Polygon p;
    for (int k = 0; k < 64; ++k)
        p.emplace_back(std::cos(2 * kPi * k / 64), 0.999 * std::sin(2 * kPi * k / 64));
    const Ctmat ct = build_ctmat(p);
    EXPECT_EQ(ct.tuples.size(), 1u);
    EXPECT_LT(ratio(ct, p), 1.01);
    EXPECT_TRUE(contains_polygon(ct, p, kRelTol * 2));
}

TEST(Ctmat, SedanTargetWithTwoTuples) {
    CtmatOptions o;
    o.max_tuples = 2;
    for (const Polygon& p :
         {sedan(), load_shape_file(std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes/sedan.json")
                       .vertices}) {
        const Ctmat ct = build_ctmat(p, o);
        EXPECT_LE(ct.tuples.size(), 2u);
        EXPECT_LE(ratio(ct, p), 1.30);
        EXPECT_TRUE(contains_polygon(ct, p, kRelTol * shape_size(p)));
        const Circle d = min_enclosing_disc(p);
        const Ellipse e = min_enclosing_ellipse(p);
        EXPECT_LT(ratio(ct, p), kPi * e.a * e.b / area(p));
        EXPECT_LT(ratio(ct, p), kPi * d.r * d.r / area(p));
    }
}

TEST(Ctmat, MaxTuplesReducesCountAndKeepsContainment) {
    for (const auto& [name, poly] : hand_shapes()) {
        if (name == "U" || name == "plus") continue;  // the slowest merges; L covers non-convex
        const std::size_t full = build_ctmat(poly).tuples.size();
        for (int cap : {3, 1}) {
            CtmatOptions o;
            o.max_tuples = cap;
            const Ctmat ct = build_ctmat(poly, o);
            EXPECT_LE(ct.tuples.size(), static_cast<std::size_t>(cap)) << name;
            if (full > static_cast<std::size_t>(cap)) {
                EXPECT_LT(ct.tuples.size(), full) << name;
            }
            EXPECT_TRUE(contains_polygon(ct, poly, kRelTol * shape_size(poly)))
                << name << " cap " << cap;
        }
    }
}

TEST(Ctmat, ShippedShapesContainedAndTighterThanProxies) {
    const std::filesystem::path dir = std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        const ShapeDef def = load_shape_file(entry.path());
        const Polygon& p = def.vertices;
        const Ctmat ct = build_ctmat(p);
        EXPECT_TRUE(contains_polygon(ct, p, kRelTol * shape_size(p))) << def.name;
        const double a = area(p);
        const Circle d = min_enclosing_disc(p);
        const Ellipse e = min_enclosing_ellipse(p);
        const double rc = ratio(ct, p), rd = kPi * d.r * d.r / a, re = kPi * e.a * e.b / a;
        EXPECT_LT(rc, re) << def.name;
        EXPECT_LT(rc, rd) << def.name;
        if (rd > 1.6) {  // elongated shapes: far below the disc
            EXPECT_LT(rc, 0.8 * rd) << def.name;
        }
        std::printf("%-16s tuples %2zu  ctmat %.3f  ellipse %.3f  disc %.3f\n", def.name.c_str(),
                    ct.tuples.size(), rc, re, rd);
        ++count;
    }
    EXPECT_GE(count, 10);
}

TEST(Ctmat, Deterministic) {
    const Polygon p = l_shape();
    const Ctmat a = build_ctmat(p), b = build_ctmat(p);
    ASSERT_EQ(a.circles.size(), b.circles.size());
    for (std::size_t i = 0; i < a.circles.size(); ++i) {
        EXPECT_EQ(a.circles[i].c, b.circles[i].c);
        EXPECT_EQ(a.circles[i].r, b.circles[i].r);
    }
    EXPECT_EQ(a.tuples, b.tuples);
}

}  // namespace
}  // namespace matrvo
