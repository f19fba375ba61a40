// ERVO tables are conservative: for random poses, the looked-up sum contains the exact Minkowski
// sum of the two ellipses (support-function inequality, exact for convex sets), and it is tight.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "steer/ervo_table.hpp"

namespace matrvo {
namespace {

double ellipse_support(const Ellipse& e, const Vec2& n) {
    const Vec2 u(std::cos(e.angle), std::sin(e.angle));
    return e.c.dot(n) + std::hypot(e.a * n.dot(u), e.b * n.dot(perp(u)));
}

Ellipse to_world(const Ellipse& local, const Vec2& pos, double heading) {
    return {pos + rotate(local.c, std::cos(heading), std::sin(heading)), local.a, local.b,
            local.angle + heading};
}

TEST(ErvoTable, EntriesContainExactSumForEveryAngleInTheirBin) {
    std::mt19937 rng(36);
    std::uniform_real_distribution<double> ax(0.2, 3.0), frac(0.1, 1.0), off(-1, 1), ang(-7, 7),
        pos(-10, 10);
    for (int pair = 0; pair < 40; ++pair) {
        Ellipse ea{Vec2(off(rng), off(rng)), ax(rng), 0, ang(rng)},
            eb{Vec2(off(rng), off(rng)), ax(rng), 0, ang(rng)};
        ea.b = ea.a * frac(rng);
        eb.b = eb.a * frac(rng);
        const ErvoTable table(ea, eb);
        ASSERT_EQ(table.bins(), 72);
        CircleHull m;
        for (int s = 0; s < 100; ++s) {
            const Vec2 pa(pos(rng), pos(rng)), pb(pos(rng), pos(rng));
            const double ha = ang(rng), hb = ang(rng);
            table.lookup(pa, ha, pb, hb, m);
            const Ellipse wa = to_world(ea, pa, ha), wb = to_world(eb, pb, hb);
            double worst_excess = 0.0;
            for (int i = 0; i < 720; ++i) {
                const Vec2 n(std::cos(i * std::numbers::pi / 360),
                             std::sin(i * std::numbers::pi / 360));
                // M = B (+) (-A) of the world ellipses: h(n) = h_B(n) + h_A(-n).
                const double exact = ellipse_support(wb, n) + ellipse_support(wa, -n);
                ASSERT_GE(m.support(n), exact - 1e-9) << pair << " " << s;
                worst_excess = std::max(worst_excess, m.support(n) - exact);
            }
            // Polygon excess (1 / cos(pi / 16) - 1 < 2 % of each major axis), the inflation
            // rho_B 2 sin(bin / 4) < 4.5 % of a_B, and up to as much again from the angle's own
            // distance to the bin centre.
            ASSERT_LE(worst_excess, 0.03 * ea.a + 0.12 * eb.a + 1e-9);
        }
    }
}

TEST(ErvoTable, BinsTileTheTurn) {
    const ErvoTable t(Ellipse{Vec2::Zero(), 2, 1, 0}, Ellipse{Vec2::Zero(), 1, 0.5, 0});
    EXPECT_EQ(t.bin_of(0.0), 0);
    EXPECT_EQ(t.bin_of(2 * std::numbers::pi - 1e-9), t.bins() - 1);
    EXPECT_EQ(t.bin_of(-1e-9), t.bins() - 1);
    EXPECT_EQ(t.bin_of(4 * std::numbers::pi + 0.5 * t.bin_width()), 0);
    EXPECT_GT(t.memory_bytes(), 0u);
}

}  // namespace
}  // namespace matrvo
