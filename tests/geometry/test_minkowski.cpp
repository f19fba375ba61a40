// Minkowski sums B (+) (-A) against brute force: the support function of the sum is
// h_B(n) + h_A(-n), and every difference b - a of points of B and A is contained.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/minkowski.hpp"

namespace matrvo {
namespace {

double brute_support(const std::vector<Circle>& cs, const Vec2& n) {
    double h = -1e300;
    for (const Circle& c : cs) h = std::max(h, c.c.dot(n) + c.r);
    return h;
}

std::vector<Circle> random_circles(std::mt19937& rng, int n, bool zero_radii) {
    std::uniform_real_distribution<double> pos(-3.0, 3.0), rad(0.0, 1.5), coin(0.0, 1.0);
    std::vector<Circle> cs;
    for (int i = 0; i < n; ++i)
        cs.push_back({Vec2(pos(rng), pos(rng)), zero_radii && coin(rng) < 0.5 ? 0.0 : rad(rng)});
    return cs;
}

template <typename Hull>
void expect_valid_sum(const Hull& m, const std::vector<Circle>& b, const std::vector<Circle>& a,
                      int trial) {
    for (int i = 0; i < 360; ++i) {
        const double ang = 2.0 * std::numbers::pi * (i + 0.5) / 360;
        const Vec2 n(std::cos(ang), std::sin(ang));
        ASSERT_NEAR(m.support(n), brute_support(b, n) + brute_support(a, -n), 1e-9) << trial;
    }
    // Structure: every edge normal supports the sum at both circles it joins.
    if (m.size() < 2) return;
    for (int k = 0; k < m.size(); ++k) {
        const Vec2& n = m.normal(k);
        const double h = brute_support(b, n) + brute_support(a, -n);
        ASSERT_NEAR(m.circle(k).c.dot(n) + m.circle(k).r, h, 1e-9) << trial;
        const Circle& c2 = m.circle((k + 1) % m.size());
        ASSERT_NEAR(c2.c.dot(n) + c2.r, h, 1e-9) << trial;
    }
}

TEST(Minkowski, GeneralSumSupportMatchesBruteForce) {
    std::mt19937 rng(2024);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto b = random_circles(rng, 1 + trial % 7, trial % 3 == 0);
        const auto a = random_circles(rng, 1 + (trial / 7) % 6, trial % 5 == 0);
        CircleHull hb, ha, m;
        ASSERT_TRUE(circle_hull(b, hb));
        ASSERT_TRUE(circle_hull(a, ha));
        ASSERT_TRUE(minkowski_difference(hb.view(), ha.view(), m));
        ASSERT_LE(m.size(), hb.size() + ha.size());
        expect_valid_sum(m, b, a, trial);
    }
}

TEST(Minkowski, TupleFastPathMatchesBruteForce) {
    std::mt19937 rng(31337);
    for (int trial = 0; trial < 5000; ++trial) {
        auto b = random_circles(rng, 2, false);
        auto a = random_circles(rng, 2, false);
        if (trial % 10 == 0) b[1] = b[0];  // one-circle tuple
        if (trial % 13 == 0) a[1] = a[0];
        if (trial % 7 == 0) {  // axis-aligned, parallel edges
            b[1].c = b[0].c + Vec2(2, 0);
            b[1].r = b[0].r;
            a[1].c = a[0].c + Vec2(-1, 0);
            a[1].r = a[0].r;
        }
        TupleSum m;
        tuple_minkowski_difference(b[0], b[1], a[0], a[1], m);
        ASSERT_GE(m.size(), 1);
        expect_valid_sum(m, b, a, trial);
    }
}

// The specialised two-by-two merge against the general merge: the same circles and normals in
// the same order, bit for bit, unless two of the four edge normals are within the tie tolerance
// (then only the support function must agree, as the zero-length edges may fall differently).
TEST(Minkowski, TupleHullDifferenceMatchesGeneralMerge) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi);
    int exact = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        auto b = random_circles(rng, 2, trial % 4 == 0);
        auto a = random_circles(rng, 2, trial % 6 == 0);
        if (trial % 17 == 0) b[1] = b[0];
        if (trial % 19 == 0) a[1] = a[0];
        if (trial % 5 == 0) {  // A a rotated / reflected copy of B: parallel edges
            const double t = trial % 10 == 0 ? std::numbers::pi : ang(rng);
            const Vec2 o(ang(rng), ang(rng));
            for (int k = 0; k < 2; ++k)
                a[k] = {rotate(b[k].c, std::cos(t), std::sin(t)) + o, b[k].r};
        }
        if (trial % 11 == 0)
            a[1].r = a[0].r + (a[1].c - a[0].c).norm() * (1 - 1e-13);  // nearly nested
        TupleHull hb, ha;
        tuple_hull(b[0], b[1], hb);
        tuple_hull(a[0], a[1], ha);
        TupleSum fast;
        CircleHull general;
        tuple_hull_difference(hb, ha, fast);
        ASSERT_TRUE(minkowski_difference(hb.view(), ha.view(), general));
        bool near_tie = false;
        std::vector<Vec2> ns;
        for (int k = 0; k < hb.size(); ++k) ns.push_back(hb.normal(k));
        for (int k = 0; k < ha.size(); ++k) ns.push_back(-ha.normal(k));
        for (size_t i = 0; i < ns.size(); ++i)
            for (size_t j = i + 1; j < ns.size(); ++j)
                near_tie = near_tie || (ns[i] - ns[j]).norm() < 1e-9;
        if (hb.size() == 1 || ha.size() == 1) near_tie = false;  // no merge at all
        if (!near_tie) {
            ASSERT_EQ(fast.size(), general.size()) << trial;
            for (int k = 0; k < fast.size(); ++k) {
                ASSERT_EQ(fast.circle(k).c, general.circle(k).c) << trial;
                ASSERT_EQ(fast.circle(k).r, general.circle(k).r) << trial;
                ASSERT_EQ(fast.normal(k), general.normal(k)) << trial;
            }
            ++exact;
        }
        expect_valid_sum(fast, b, a, trial);
    }
    EXPECT_GT(exact, 15000);
}

// The merge order read from signs of cross products against the merge by pseudo-angles it
// replaced: the same circles and normals, bit for bit, ties and near-ties included (those fall
// back to the pseudo-angles: A a rotated copy of B by a half-turn plus 0 or 1e-13 .. 1e-5 rad,
// which makes the two tuples' normals parallel or nearly so, and nearly nested tuples).
TEST(Minkowski, TupleHullDifferenceEqualsTheMergeByAnglesBitForBit) {
    std::mt19937 rng(8080);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), frac(0.0, 1.0);
    int sums_of_four = 0, smaller = 0;
    for (int trial = 0; trial < 100000; ++trial) {
        auto b = random_circles(rng, 2, trial % 4 == 0);
        auto a = random_circles(rng, 2, trial % 6 == 0);
        if (trial % 17 == 0) b[1] = b[0];
        if (trial % 3 == 1) {
            const double t = trial % 9 == 1 ? std::numbers::pi
                             : trial % 9 == 4
                                 ? ang(rng)
                                 : std::numbers::pi + (frac(rng) < 0.5 ? -1 : 1) *
                                                          std::pow(10.0, -5.0 - 8.0 * frac(rng));
            const Vec2 o(ang(rng), ang(rng));
            for (int k = 0; k < 2; ++k)
                a[k] = {rotate(b[k].c, std::cos(t), std::sin(t)) + o, b[k].r};
        }
        if (trial % 11 == 0)
            a[1].r =
                a[0].r + (a[1].c - a[0].c).norm() * (1 - std::pow(10.0, -3.0 - 10.0 * frac(rng)));
        TupleHull hb, ha;
        tuple_hull(b[0], b[1], hb);
        tuple_hull(a[0], a[1], ha);
        const double h = ang(rng);
        hb.transform(std::cos(h), std::sin(h), Vec2(1, 2));
        ha.transform(std::cos(h), std::sin(h), Vec2(1, 2));
        TupleSum fast, by_angles;
        tuple_hull_difference(hb, ha, fast);
        tuple_hull_difference_by_angles(hb, ha, by_angles);
        ASSERT_EQ(fast.size(), by_angles.size()) << trial;
        for (int k = 0; k < fast.size(); ++k) {
            // Bit for bit: operator== on doubles, and no NaN here.
            ASSERT_EQ(fast.circle(k).c, by_angles.circle(k).c) << trial;
            ASSERT_EQ(fast.circle(k).r, by_angles.circle(k).r) << trial;
            ASSERT_EQ(fast.normal(k), by_angles.normal(k)) << trial;
        }
        sums_of_four += fast.size() == 4;
        smaller += hb.size() == 2 && ha.size() == 2 && fast.size() < 4;
    }
    EXPECT_GT(sums_of_four, 70000);
    EXPECT_GT(smaller, 3000);  // ties merged into one edge: the fallback was taken
}

TEST(Minkowski, ContainsPointDifferences) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto hull_point = [&](const std::vector<Circle>& cs) {
        const Circle& c1 = cs[rng() % cs.size()];
        const Circle& c2 = cs[rng() % cs.size()];
        auto disc = [&](const Circle& c) {
            const double a = 2 * std::numbers::pi * u(rng), r = c.r * std::sqrt(u(rng));
            return Vec2(c.c + r * Vec2(std::cos(a), std::sin(a)));
        };
        const double w = u(rng);
        return Vec2(w * disc(c1) + (1 - w) * disc(c2));
    };
    for (int trial = 0; trial < 1000; ++trial) {
        const auto b = random_circles(rng, 2, trial % 2 == 0);
        const auto a = random_circles(rng, 2, trial % 3 == 0);
        TupleSum m;
        tuple_minkowski_difference(b[0], b[1], a[0], a[1], m);
        for (int s = 0; s < 20; ++s) {
            const Vec2 p = hull_point(b) - hull_point(a);
            ASSERT_LE(signed_distance(m.view(), p), 1e-9) << trial;
        }
    }
}

TEST(Minkowski, KnownSquareSum) {
    // Unit square (+) -(unit square) is the square [-1, 1]^2.
    const std::vector<Vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    CircleHull a, m;
    ASSERT_TRUE(convex_polygon_hull(sq, 0.0, a));
    ASSERT_TRUE(minkowski_difference(a.view(), a.view(), m));
    EXPECT_EQ(m.size(), 4);
    EXPECT_NEAR(signed_distance(m.view(), Vec2(0, 0)), -1.0, 1e-12);
    EXPECT_NEAR(signed_distance(m.view(), Vec2(2, 0)), 1.0, 1e-12);
    EXPECT_NEAR(signed_distance(m.view(), Vec2(2, 2)), std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace matrvo
