// The width table (paper Sec. 6) against the brute-force width of the circles' hull, known
// closed forms, and a brute-force search for the smallest fitting rotation.
#include "shape/width_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace matrvo {
namespace {

// Width across travel angle psi from the support function: h(n) + h(-n), n normal to travel.
double brute_width(const std::vector<Circle>& c, double psi) {
    const Vec2 n(-std::sin(psi), std::cos(psi));
    double hp = -1e300, hm = -1e300;
    for (const Circle& x : c) {
        hp = std::max(hp, x.c.dot(n) + x.r);
        hm = std::max(hm, -x.c.dot(n) + x.r);
    }
    return hp + hm;
}

std::vector<Circle> random_circles(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> u(-3, 3), ur(0.0, 1.2);
    std::vector<Circle> c;
    for (int i = 0; i < n; ++i) c.push_back({Vec2(u(rng), 0.4 * u(rng)), ur(rng)});
    return c;
}

TEST(WidthTable, CapsuleClosedForm) {
    // Two circles of radius r at +-d/2 on the x axis: w(psi) = 2r + d |sin psi|.
    const double r = 0.4, d = 3.0;
    const std::vector<Circle> c{{Vec2(-d / 2, 0), r}, {Vec2(d / 2, 0), r}};
    const WidthTable t(c);
    for (int k = 0; k < 1000; ++k) {
        const double psi = -7.0 + 14.0 * k / 1000;
        ASSERT_NEAR(t.width(psi), 2 * r + d * std::abs(std::sin(psi)), 1e-12) << psi;
    }
    EXPECT_NEAR(t.min_width(), 2 * r, 1e-12);
    EXPECT_NEAR(t.max_width(), 2 * r + d, 1e-12);
}

TEST(WidthTable, MatchesBruteForceOnRandomCircleSets) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 300; ++trial) {
        const auto c = random_circles(rng, 1 + trial % 10);
        const WidthTable t(c);
        double bmin = 1e300, bmax = -1e300;
        for (int k = 0; k < 3600; ++k) {
            const double psi = (2 * std::numbers::pi) * (k + 0.5) / 3600;
            const double b = brute_width(c, psi);
            bmin = std::min(bmin, b);
            bmax = std::max(bmax, b);
            ASSERT_NEAR(t.width(psi), b, 1e-9) << "trial " << trial << " psi " << psi;
        }
        // The table's extremes are exact; sampling can only miss by the sampling gap.
        EXPECT_LE(t.min_width(), bmin + 1e-9);
        EXPECT_GE(t.max_width(), bmax - 1e-9);
        EXPECT_GE(t.min_width(), bmin - 0.01);
        EXPECT_LE(t.max_width(), bmax + 0.01);
    }
}

TEST(WidthTable, PiecesFollowThePaperFormula) {
    // Every piece is r_i + r_j + d(c_i, c_j) cos(beta): its amplitude is a centre distance and
    // its base a sum of two radii of the input.
    std::mt19937 rng(2);
    const auto c = random_circles(rng, 6);
    const WidthTable t(c);
    for (const WidthPiece& p : t.pieces()) {
        bool found = false;
        for (const Circle& x : c)
            for (const Circle& y : c)
                if (std::abs(x.r + y.r - p.base) < 1e-12 &&
                    std::abs((x.c - y.c).norm() - std::hypot(p.a, p.b)) < 1e-12)
                    found = true;
        EXPECT_TRUE(found);
    }
}

TEST(WidthTable, FromCtmatUsesTupleCircles) {
    Ctmat m;
    m.circles = {{Vec2(-1, 0), 0.5}, {Vec2(1, 0), 0.5}, {Vec2(0, 9), 3.0}};
    m.tuples = {{0, 1}};  // circle 2 is not part of any tuple
    const WidthTable t(m);
    EXPECT_NEAR(t.width(0.0), 1.0, 1e-12);
    EXPECT_NEAR(t.width(std::numbers::pi / 2), 3.0, 1e-12);
}

// Smallest |delta| with width(psi - delta) <= clearance, by scanning delta on a fine grid.
double brute_fit(const std::vector<Circle>& c, double psi, double clearance, double step) {
    for (double m = 0.0; m <= std::numbers::pi / 2 + step; m += step)
        for (double delta : {m, -m})
            if (brute_width(c, psi - delta) <= clearance) return delta;
    return NAN;
}

TEST(WidthTable, FitRotationIsTheSmallestThatFits) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> ua(0.0, (2 * std::numbers::pi)), uf(0.0, 1.0);
    int rotated = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const auto c = random_circles(rng, 2 + trial % 6);
        const WidthTable t(c);
        const double psi = ua(rng);
        const double clearance = t.min_width() + uf(rng) * (t.max_width() - t.min_width());
        const auto delta = t.fit_rotation(psi, clearance);
        ASSERT_TRUE(delta.has_value());
        EXPECT_LE(brute_width(c, psi - *delta), clearance + 1e-9);
        EXPECT_LE(std::abs(*delta), std::numbers::pi / 2 + 1e-12);
        // No smaller rotation fits: the grid search (which only over-estimates) agrees.
        const double step = 1e-4;
        const double b = brute_fit(c, psi, clearance, step);
        ASSERT_FALSE(std::isnan(b));
        EXPECT_LE(std::abs(*delta), std::abs(b) + 1e-12);
        EXPECT_GE(std::abs(*delta), std::abs(b) - step - 1e-12);
        if (*delta != 0.0) ++rotated;
    }
    EXPECT_GT(rotated, 100);
}

TEST(WidthTable, NoFitBelowMinimumWidthAndNoRotationWhenItFits) {
    const std::vector<Circle> c{{Vec2(-1.5, 0), 0.4}, {Vec2(1.5, 0), 0.4}};
    const WidthTable t(c);
    EXPECT_FALSE(t.fit_rotation(std::numbers::pi / 2, 0.79).has_value());
    EXPECT_EQ(*t.fit_rotation(0.0, 0.8), 0.0);
    // Broadside (width 3.8) in a 1.3 m gap: rotate until 0.8 + 3 |sin| = 1.3.
    const auto d = t.fit_rotation(std::numbers::pi / 2, 1.3);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(std::abs(*d), std::numbers::pi / 2 - std::asin(0.5 / 3.0), 1e-12);
}

}  // namespace
}  // namespace matrvo
