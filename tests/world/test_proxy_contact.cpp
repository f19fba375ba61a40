// Proxy sweeps against independent references: brute-force direction sampling of the support
// function, the disc closed form, and point sampling of ellipses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "world/proxy_contact.hpp"

namespace matrvo {
namespace {

double brute_min_support(const std::vector<Circle>& cs) {
    double best = 1e300;
    for (int k = 0; k < 200000; ++k) {
        const Vec2 u(std::cos(2 * std::numbers::pi * k / 200000),
                     std::sin(2 * std::numbers::pi * k / 200000));
        double m = -1e300;
        for (const Circle& c : cs) m = std::max(m, c.c.dot(u) + c.r);
        best = std::min(best, m);
    }
    return best;
}

TEST(ProxyContact, CircleHullMinSupportMatchesBruteForce) {
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> pos(-3, 3), rad(0.0, 1.5);
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Circle> cs;
        for (int k = 0; k < 1 + trial % 8; ++k)
            cs.push_back(Circle{Vec2(pos(rng), pos(rng)), rad(rng)});
        const double exact = circle_hull_min_support(cs);
        const double brute = brute_min_support(cs);
        EXPECT_LE(exact, brute + 1e-12);  // the brute force only samples: it is an upper bound
        // The brute force's grid misses kinks by up to slope x half a step (about 1e-4 here); the
        // exact value is itself an evaluation of the support function, so it cannot be too low.
        EXPECT_NEAR(exact, brute, 1e-4);
    }
}

TEST(ProxyContact, SingleCircleTuplesEqualDiscs) {
    std::mt19937_64 rng(22);
    std::uniform_real_distribution<double> pos(-6, 6), vel(-3, 3), rad(0.2, 2.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const Circle a{Vec2(pos(rng), pos(rng)), rad(rng)}, b{Vec2(pos(rng), pos(rng)), rad(rng)};
        const Vec2 va(vel(rng), vel(rng)), vb(vel(rng), vel(rng));
        const std::vector<Circle> ca{a}, cb{b};
        const std::vector<TupleIndex> t{{0, 0}};
        const PlacedCtmat pa{ca, t}, pb{cb, t};
        // Brute force on the disc pair: sampled closest approach.
        double dmin = 1e300;
        for (int s = 0; s <= 2000; ++s) {
            const double tt = 3.0 * s / 2000;
            dmin = std::min(dmin, (b.c + tt * vb - a.c - tt * va).norm());
        }
        const double gap = dmin - a.r - b.r;
        if (std::abs(gap) < 1e-2) continue;
        EXPECT_EQ(discs_collide_within(a, va, b, vb, 3.0), gap < 0);
        EXPECT_EQ(ctmats_collide_within(pa, va, pb, vb, 3.0), gap < 0);
    }
}

// Point inside a placed ellipse?
bool in_ellipse(const Ellipse& e, const Vec2& p) {
    const Vec2 q = rotate(p - e.c, std::cos(e.angle), -std::sin(e.angle));
    return (q.x() / e.a) * (q.x() / e.a) + (q.y() / e.b) * (q.y() / e.b) <= 1.0;
}

bool brute_ellipses_overlap(const Ellipse& a, const Ellipse& b) {
    if (in_ellipse(a, b.c) || in_ellipse(b, a.c)) return true;
    for (int k = 0; k < 400; ++k) {
        const double t = 2 * std::numbers::pi * k / 400;
        for (const auto& [e, f] : {std::pair{a, b}, std::pair{b, a}}) {
            const Vec2 p = e.c + rotate(Vec2(e.a * std::cos(t), e.b * std::sin(t)),
                                        std::cos(e.angle), std::sin(e.angle));
            if (in_ellipse(f, p)) return true;
        }
    }
    return false;
}

Ellipse scaled(Ellipse e, double s) {
    e.a *= s;
    e.b *= s;
    return e;
}
Ellipse moved(Ellipse e, const Vec2& d) {
    e.c += d;
    return e;
}

TEST(ProxyContact, EllipseSweepBracketedByBruteForce) {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> pos(-5, 5), vel(-1, 1), ax(0.3, 2.0),
        ang(-std::numbers::pi, std::numbers::pi);
    int yes = 0, no = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Ellipse a{Vec2(pos(rng), pos(rng)), ax(rng), 0, ang(rng)};
        a.b = a.a * std::uniform_real_distribution<double>(0.2, 1.0)(rng);
        Ellipse b{Vec2(pos(rng), pos(rng)), ax(rng), 0, ang(rng)};
        b.b = b.a * std::uniform_real_distribution<double>(0.2, 1.0)(rng);
        const Vec2 va(vel(rng), vel(rng)), vb(vel(rng), vel(rng));
        const double tau = 2.0;
        // Brute-force sweeps of slightly shrunk and slightly grown ellipses bracket the answer.
        bool shrunk = false, grown = false;
        // Steps of at most 4 mm of relative motion: below the 3 % margin of the smallest axis.
        const int n = 1 + static_cast<int>(std::ceil((va - vb).norm() * tau / 0.004));
        for (int s = 0; s <= n && !shrunk; ++s) {
            const double t = tau * s / n;
            grown = grown || brute_ellipses_overlap(moved(scaled(a, 1.03), t * va),
                                                    moved(scaled(b, 1.03), t * vb));
            if (grown)
                shrunk = brute_ellipses_overlap(moved(scaled(a, 0.97), t * va),
                                                moved(scaled(b, 0.97), t * vb));
        }
        const bool got = ellipses_collide_within(a, va, b, vb, tau);
        if (shrunk) {
            EXPECT_TRUE(got) << trial;
            ++yes;
        }
        if (!grown) {
            EXPECT_FALSE(got) << trial;
            ++no;
        }
        EXPECT_EQ(ellipses_overlap(a, b),
                  ellipses_collide_within(a, Vec2::Zero(), b, Vec2::Zero(), tau));
    }
    EXPECT_GT(yes, 10);
    EXPECT_GT(no, 10);
}

TEST(ProxyContact, CircularEllipseEqualsDisc) {
    const Ellipse a{Vec2(0, 0), 1.0, 1.0, 0.3}, b{Vec2(5, 0.5), 1.0, 1.0, -1.0};
    const Circle ca{a.c, 1.0}, cb{b.c, 1.0};
    for (double vx = 0.0; vx < 2.0; vx += 0.05) {
        const Vec2 va(vx, 0);
        EXPECT_EQ(ellipses_collide_within(a, va, b, Vec2::Zero(), 3.0),
                  discs_collide_within(ca, va, cb, Vec2::Zero(), 3.0))
            << vx;
    }
}

TEST(ProxyContact, TuplePairKnownAnswer) {
    // Two capsules 4 m long, radius 0.25, side by side with centre lines 1.0 m apart (0.5 m gap),
    // moving parallel in opposite directions: they never meet.
    const std::vector<Circle> a{{Vec2(-2, 0), 0.25}, {Vec2(2, 0), 0.25}};
    const std::vector<Circle> b{{Vec2(-2, 1), 0.25}, {Vec2(2, 1), 0.25}};
    const std::vector<TupleIndex> t{{0, 1}};
    const PlacedCtmat pa{a, t}, pb{b, t};
    EXPECT_FALSE(ctmats_overlap(pa, pb));
    EXPECT_FALSE(ctmats_collide_within(pa, Vec2(1, 0), pb, Vec2(-1, 0), 5.0));
    // Drifting toward each other at 0.1 m/s each: the 0.5 m gap closes after 2.5 s, while the
    // capsules (4.5 m long) still overlap lengthwise (2.5 m of relative travel).
    EXPECT_TRUE(ctmats_collide_within(pa, Vec2(0.5, 0.1), pb, Vec2(-0.5, -0.1), 2.6));
    EXPECT_FALSE(ctmats_collide_within(pa, Vec2(0.5, 0.1), pb, Vec2(-0.5, -0.1), 2.4));
}

}  // namespace
}  // namespace matrvo
