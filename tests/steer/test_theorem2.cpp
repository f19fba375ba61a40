// Paper Theorem 2 as a property: when the LP finds a feasible velocity for both agents (one
// half-plane per tuple pair), sweeping the exact tuples over [0, tau] at those velocities finds
// no overlap. A tuple is the union over s in [0, 1] of the disc interpolating its two circles,
// so the gap between two moving tuples, min over (s, s', t) of |D(s, s') + t w| - r(s) - r'(s'),
// is a convex function minimised exactly: t in closed form, (s, s') by nested ternary search.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "steer/lp2d.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

struct Tuple {
    Circle c0, c1;
};

template <typename F>
double ternary_min(F f, int it = 36) {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < it; ++i) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (f(m1) < f(m2))
            hi = m2;
        else
            lo = m1;
    }
    return std::min({f(0.5 * (lo + hi)), f(0.0), f(1.0)});
}

// Smallest gap between tuple a moving at va and tuple b moving at vb over t in [0, tau].
double min_gap(const Tuple& a, const Vec2& va, const Tuple& b, const Vec2& vb, double tau) {
    const Vec2 w = vb - va;
    const double w2 = w.squaredNorm();
    auto gap = [&](double s, double s2) {
        const Vec2 ca = a.c0.c + s * (a.c1.c - a.c0.c);
        const Vec2 cb = b.c0.c + s2 * (b.c1.c - b.c0.c);
        const double r = a.c0.r + s * (a.c1.r - a.c0.r) + b.c0.r + s2 * (b.c1.r - b.c0.r);
        const Vec2 d = cb - ca;
        const double t = w2 > 0 ? std::clamp(-d.dot(w) / w2, 0.0, tau) : 0.0;
        return (d + t * w).norm() - r;
    };
    return ternary_min(
        [&](double s) { return ternary_min([&](double s2) { return gap(s, s2); }); });
}

// An agent: a chain of 2-4 circles along x (local frame), 1-3 tuples, placed at a pose.
std::vector<Tuple> random_agent(std::mt19937& rng, const Vec2& pos, double heading) {
    std::uniform_real_distribution<double> rad(0.15, 0.9), gap(0.2, 1.5), jit(-0.3, 0.3);
    const int circles = 2 + static_cast<int>(rng() % 3);
    std::vector<Circle> cs;
    double x = 0.0;
    for (int i = 0; i < circles; ++i) {
        cs.push_back({Vec2(x, jit(rng)), rad(rng)});
        x += gap(rng);
    }
    const double cs_ = std::cos(heading), sn = std::sin(heading);
    for (Circle& c : cs) c.c = pos + rotate(c.c - Vec2(0.5 * x, 0), cs_, sn);
    std::vector<Tuple> t;
    for (int i = 0; i + 1 < circles; ++i) t.push_back({cs[i], cs[i + 1]});
    if (rng() % 4 == 0) t.resize(1), t[0].c1 = t[0].c0;  // sometimes a single disc
    return t;
}

Vec2 random_velocity(std::mt19937& rng, double max_speed) {
    std::uniform_real_distribution<double> a(0, 2 * std::numbers::pi), s(0, 1);
    const double t = a(rng);
    return max_speed * std::sqrt(s(rng)) * Vec2(std::cos(t), std::sin(t));
}

TEST(Theorem2, FeasibleVelocitiesNeverCollideWithinHorizon) {
    std::mt19937 rng(2018);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), dist(2.0, 9.0),
        w(0.2, 2.0);
    const double tau = 4.0, dt = 0.1, max_speed = 2.0;
    LpScratch scratch;
    int feasible = 0, checked_pairs = 0, unconstrained_collisions = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const double bearing = ang(rng);
        const auto a = random_agent(rng, Vec2::Zero(), ang(rng));
        const auto b =
            random_agent(rng, dist(rng) * Vec2(std::cos(bearing), std::sin(bearing)), ang(rng));
        bool apart = true;
        for (const auto& ta : a)
            for (const auto& tb : b)
                apart = apart && min_gap(ta, Vec2::Zero(), tb, Vec2::Zero(), 0.0) > 0.02;
        if (!apart) continue;
        // Preferred velocities aimed roughly at each other make collisions likely.
        const Vec2 pa =
            max_speed * (b[0].c0.c - a[0].c0.c).normalized() + random_velocity(rng, 0.8);
        const Vec2 pb =
            max_speed * (a[0].c0.c - b[0].c0.c).normalized() + random_velocity(rng, 0.8);
        const Vec2 va = random_velocity(rng, max_speed), vb = random_velocity(rng, max_speed);
        const double wa = w(rng), wb = w(rng);
        std::vector<HalfPlane> la, lb;
        for (const auto& ta : a)
            for (const auto& tb : b) {
                la.push_back(tuple_pair_half_plane(
                    ta.c0, ta.c1, tb.c0, tb.c1, {va, vb, tau, dt, responsibility_share(wa, wb)}));
                lb.push_back(tuple_pair_half_plane(
                    tb.c0, tb.c1, ta.c0, ta.c1, {vb, va, tau, dt, responsibility_share(wb, wa)}));
            }
        const Vec2 na = solve_velocity(la, 0, max_speed, pa, scratch);
        const bool fa = scratch.feasible;
        const Vec2 nb = solve_velocity(lb, 0, max_speed, pb, scratch);
        const bool fb = scratch.feasible;
        bool collides_unconstrained = false;
        for (const auto& ta : a)
            for (const auto& tb : b)
                collides_unconstrained =
                    collides_unconstrained || min_gap(ta, pa, tb, pb, tau) < 0.0;
        unconstrained_collisions += collides_unconstrained;
        if (!fa || !fb) continue;
        ++feasible;
        for (const auto& ta : a)
            for (const auto& tb : b) {
                ++checked_pairs;
                ASSERT_GE(min_gap(ta, na, tb, nb, tau), -1e-6) << trial;
            }
    }
    EXPECT_GT(feasible, 600);
    EXPECT_GT(checked_pairs, 2000);
    EXPECT_GT(unconstrained_collisions, 300);  // the sweep does find collisions when they exist
}

TEST(Theorem2, ObstacleSegmentsAreNeverCrossedWhenFeasible) {
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), u(-6, 6),
        len(0.5, 5.0);
    const double tau_obst = 2.0, dt = 0.1, max_speed = 2.0;
    LpScratch scratch;
    int feasible = 0, unconstrained_hits = 0;
    for (int trial = 0; trial < 700; ++trial) {
        const auto a = random_agent(rng, Vec2::Zero(), ang(rng));
        std::vector<Tuple> segs;
        for (int k = 0; k < 3; ++k) {
            const Vec2 p(u(rng), u(rng));
            const double t = ang(rng);
            segs.push_back({{p, 0.0}, {p + len(rng) * Vec2(std::cos(t), std::sin(t)), 0.0}});
        }
        bool apart = true;
        for (const auto& ta : a)
            for (const auto& s : segs)
                apart = apart && min_gap(ta, Vec2::Zero(), s, Vec2::Zero(), 0.0) > 0.02;
        if (!apart) continue;
        const Vec2 va = random_velocity(rng, max_speed),
                   pref = random_velocity(rng, max_speed * 1.2);
        std::vector<HalfPlane> lines;
        for (const auto& ta : a)
            for (const auto& s : segs)
                lines.push_back(
                    obstacle_segment_half_plane(ta.c0, ta.c1, s.c0.c, s.c1.c, va, tau_obst, dt));
        const Vec2 v = solve_velocity(lines, lines.size(), max_speed, pref, scratch);
        bool hit = false;
        for (const auto& ta : a)
            for (const auto& s : segs)
                hit = hit || min_gap(ta, pref, s, Vec2::Zero(), tau_obst) < 0.0;
        unconstrained_hits += hit;
        if (!scratch.feasible) continue;
        ++feasible;
        for (const auto& ta : a)
            for (const auto& s : segs)
                ASSERT_GE(min_gap(ta, v, s, Vec2::Zero(), tau_obst), -1e-6) << trial;
    }
    EXPECT_GT(feasible, 200);
    EXPECT_GT(unconstrained_hits, 50);
}

}  // namespace
}  // namespace matrvo
