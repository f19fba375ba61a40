// Outline validation shared by agent shapes and obstacles: each defect named by its vertex, and
// the simple polygons accepted.
#include "geometry/outline_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "matrvo/input_error.hpp"
#include "matrvo/polygon.hpp"

namespace matrvo {
namespace {

// The error check_outline raises for `poly` (fails the test if it accepts it).
InputError outline_error(const Polygon& poly) {
    try {
        check_outline(poly, "o.json", "/obstacles/0/vertices");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted an outline of " << poly.size() << " vertices";
    return InputError("", "", "");
}

void expect_outline_error(const Polygon& poly, const std::string& field,
                          const std::string& reason) {
    const InputError e = outline_error(poly);
    EXPECT_EQ(e.file(), "o.json");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
}

// A 20 x 20 square with a 18 x 18 hole cut by a zero-width slit: the walk returns to the corner
// (-10, -9) it left at vertex 4.
Polygon keyhole() {
    return {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}, {-10, -9},
            {9, -9},    {9, 9},    {-9, 9},  {-9, -9},  {-10, -9}};
}

TEST(OutlineCheck, KeyholeNamesTheRepeatedVertex) {
    expect_outline_error(keyhole(), "/obstacles/0/vertices/9", "vertex 9 repeats vertex 4");
    // The same with vertex 7 typed twice: the consecutive repeat is reported first.
    Polygon twice = keyhole();
    twice.insert(twice.begin() + 7, Vec2(-9, 9));
    expect_outline_error(twice, "/obstacles/0/vertices/8", "vertex 8 repeats vertex 7");
}

TEST(OutlineCheck, RepeatedVertexAnywhereIsFound) {
    // Two triangles touching at one vertex (a figure eight through (2, 0)): vertex 4 repeats 1.
    expect_outline_error({{0, 0}, {2, 0}, {4, 0.5}, {4, -1}, {2, 0}, {0, -1}},
                         "/obstacles/0/vertices/4", "vertex 4 repeats vertex 1");
}

TEST(OutlineCheck, ZeroLengthEdgesAndClosingVertex) {
    expect_outline_error({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, "/obstacles/0/vertices/2",
                         "duplicate consecutive point");
    expect_outline_error({{0, 0}, {1, 0}, {1, 5e-7}, {1, 1}}, "/obstacles/0/vertices/2",
                         "duplicate consecutive point");
    expect_outline_error({{0, 0}, {1, 0}, {1, 1}, {0, 0}}, "/obstacles/0/vertices/3",
                         "repeats the first");
}

TEST(OutlineCheck, SpikesAreRefused) {
    // Exact fold: edges 2 -> 3 -> 4 run along y = 1 and back; reported as touching edges.
    expect_outline_error({{0, 0}, {3, 0}, {3, 1}, {4, 1}, {2, 1}, {0, 1}},
                         "/obstacles/0/vertices/3", "not simple");
    // A spike 4 m long whose sides are 1e-10 m apart at its base: an angle of 2.5e-11 rad,
    // below kMinSpikeAngle, but no two edges meet exactly.
    const Polygon needle = {{0, 0}, {4, 0}, {4, 2}, {8, 2}, {4, 2 + 1e-10}, {4, 4}, {0, 4}};
    ASSERT_TRUE(is_simple(needle));
    expect_outline_error(needle, "/obstacles/0/vertices/3", "spike");
    // The same spike 1e-3 m wide at its base (2.5e-4 rad) is an outline like any other.
    Polygon blunt = needle;
    blunt[4] = Vec2(4, 2 + 1e-3);
    EXPECT_NO_THROW(check_outline(blunt, "o.json", "/v"));
}

TEST(OutlineCheck, CollinearSelfIntersectingAndThin) {
    expect_outline_error({{0, 0}, {1, 1}, {3, 3}, {2, 2}}, "/obstacles/0/vertices", "collinear");
    expect_outline_error({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "/obstacles/0/vertices/2", "not simple");
    expect_outline_error({{0, 0}, {1, 0}, {0.5, 1e-10}}, "/obstacles/0/vertices", "zero area");
    expect_outline_error({{0, 0}, {1, 0}}, "/obstacles/0/vertices", "at least 3");
}

// Random outlines on a coarse grid (repeats, folds, crossings, collinear runs): accepted exactly
// when they are simple polygons (exact predicate) without repeated vertices.
TEST(OutlineCheck, RandomGridOutlinesAcceptedIffSimple) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> g(0, 4), nv(3, 9);
    int accepted = 0, rejected = 0;
    for (int k = 0; k < 4000; ++k) {
        Polygon p;
        for (int i = 0, n = nv(rng); i < n; ++i) p.emplace_back(g(rng), g(rng));
        bool ok = true;
        try {
            check_outline(p, "r.json", "/v");
        } catch (const InputError& e) {
            ok = false;
            EXPECT_EQ(e.file(), "r.json");
        }
        // On integer coordinates a simple polygon has area >= 1/2 and no spike below 1e-9 rad.
        ASSERT_EQ(ok, is_simple(p)) << k;
        (ok ? accepted : rejected)++;
    }
    EXPECT_GT(accepted, 200);
    EXPECT_GT(rejected, 200);
}

}  // namespace
}  // namespace matrvo
