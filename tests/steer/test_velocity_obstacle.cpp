// VO nearest points and half-planes against brute force. Membership in VO^tau is decided
// directly from its definition (exists t in (0, tau] with t v in M; the signed distance of M is
// convex along the segment, so a ternary search finds its minimum) and distances to the VO
// boundary come from its support function (h_M(n) / tau where h_M(n) <= 0), an independent
// route.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "geometry/minkowski.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

template <typename F>
double ternary_min(F f, double lo, double hi, int it = 100) {
    for (int i = 0; i < it; ++i) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (f(m1) < f(m2))
            hi = m2;
        else
            lo = m1;
    }
    return f(0.5 * (lo + hi));
}

// min over t in [0, tau] of sd_M(t v): <= 0 iff v is in the closed VO.
double vo_depth(const CircleHullView& m, const Vec2& v, double tau) {
    return ternary_min([&](double t) { return signed_distance(m, t * v); }, 0.0, tau);
}

// Distance from v (outside) to VO = min over s >= 1/tau of dist(v, s M), convex in s because
// {(s, x) : x in s M} is a convex cone; sd_{sM}(v) = s sd_M(v / s).
double brute_outside_distance(const CircleHullView& m, const Vec2& v, double tau) {
    const double d0 = std::max(1e-9, signed_distance(m, Vec2::Zero()));
    const double s_max = (2.0 * v.norm() + 10.0) / d0 + 1.0 / tau;
    auto f = [&](double s) { return std::max(0.0, s * signed_distance(m, v / s)); };
    return ternary_min(f, 1.0 / tau, s_max, 200);
}

// Support function of VO^tau: sup over s >= 1/tau of s h_M(n), i.e. h_M(n) / tau where
// h_M(n) <= 0 and +infinity elsewhere.
double m_support(const CircleHullView& m, const Vec2& n) {
    double h = -1e300;
    for (int k = 0; k < m.size; ++k) h = std::max(h, m.circle[k].c.dot(n) + m.circle[k].r);
    return h;
}

// Signed distance from v to the closed convex VO: max over unit n of (v . n - h_VO(n)), found by
// dense directions refined with a ternary search (every sample is a lower bound).
double brute_vo_signed_distance(const CircleHullView& m, const Vec2& v, double tau) {
    // Outside the admissible directions (h_M(n) > 0) the support is infinite; an exact penalty
    // keeps the function finite and unimodal there so that the refinement can reach the edge.
    auto g = [&](double a) {
        const Vec2 n(std::cos(a), std::sin(a));
        const double h = m_support(m, n);
        return h <= 0.0 ? v.dot(n) - h / tau : v.dot(n) - 1e4 * h;
    };
    const int dirs = 4096;
    const double step = 2 * std::numbers::pi / dirs;
    double best = -1e300, best_a = 0;
    for (int i = 0; i < dirs; ++i) {
        const double x = g(step * i);
        if (x > best) best = x, best_a = step * i;
    }
    return std::max(best,
                    -ternary_min([&](double a) { return -g(a); }, best_a - step, best_a + step));
}

Circle random_circle(std::mt19937& rng, double spread) {
    std::uniform_real_distribution<double> pos(-spread, spread), rad(0.05, 1.0);
    return {Vec2(pos(rng), pos(rng)), rad(rng)};
}

struct Case {
    TupleSum m;
    Vec2 v;
};

// Random tuple pair B (+) (-A), B placed away from A so that the origin is outside M.
Case random_case(std::mt19937& rng) {
    std::uniform_real_distribution<double> off(-8, 8), vel(-3, 3);
    for (;;) {
        const Circle a0 = random_circle(rng, 1.0), a1 = random_circle(rng, 1.0);
        Circle b0 = random_circle(rng, 1.0), b1 = random_circle(rng, 1.0);
        const Vec2 shift(off(rng), off(rng));
        b0.c += shift;
        b1.c += shift;
        Case c;
        tuple_minkowski_difference(b0, b1, a0, a1, c.m);
        if (signed_distance(c.m.view(), Vec2::Zero()) < 0.05) continue;
        c.v = Vec2(vel(rng), vel(rng));
        return c;
    }
}

// Checks vo_nearest at one query against brute force; returns +1 inside, -1 outside, 0 when the
// query is on the boundary (the sign is a coin toss there). Fatal failures end the test.
int expect_brute_force_answer(const CircleHullView& m, const Vec2& v, double tau, int trial) {
    const VoNearest r = vo_nearest(m, v, tau, 0.1);
    EXPECT_FALSE(r.overlapping) << trial;
    EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12) << trial;
    const double depth = vo_depth(m, v, tau);
    if (std::abs(depth) < 1e-6) return 0;
    EXPECT_EQ(r.inside, depth < 0.0) << trial;
    const double sd = brute_vo_signed_distance(m, v, tau);
    if (std::abs(sd) > 1e-6) {
        EXPECT_EQ(r.inside, sd < 0.0) << trial;
    }
    // Inside: the support-function route; outside: the convex search over the scale.
    const double brute = r.inside ? -sd : brute_outside_distance(m, v, tau);
    EXPECT_NEAR(r.u.norm(), brute, 1e-6 * (1.0 + brute))
        << trial << (r.inside ? " inside" : " outside");
    // The nearest point is on the boundary with the VO on the inner side of the normal.
    const Vec2 q = v + r.u;
    const double eps = 1e-5;
    EXPECT_GT(vo_depth(m, q + eps * r.normal, tau), 0.0) << trial;
    EXPECT_LE(vo_depth(m, q - eps * r.normal, tau), 0.0) << trial;
    return r.inside ? 1 : -1;
}

TEST(VelocityObstacle, NearestPointMatchesBruteForce) {
    std::mt19937 rng(17);
    int inside = 0, outside = 0;
    for (int trial = 0; trial < 1500 && !HasFailure(); ++trial) {
        const Case c = random_case(rng);
        const int side = expect_brute_force_answer(c.m.view(), c.v, trial % 2 ? 2.0 : 5.0, trial);
        inside += side > 0;
        outside += side < 0;
    }
    EXPECT_GT(inside, 50);
    EXPECT_GT(outside, 200);
}

// Hull of n random circles of spread `spread` around a shift in [-shift, shift]^2.
CircleHull random_hull(std::mt19937& rng, int n, double spread, double shift) {
    std::uniform_real_distribution<double> off(-shift, shift);
    std::vector<Circle> cs(static_cast<std::size_t>(n));
    const Vec2 centre(off(rng), off(rng));
    for (Circle& c : cs) c = random_circle(rng, spread), c.c += centre;
    CircleHull m;
    EXPECT_TRUE(circle_hull(cs, m));
    return m;
}

// Hulls of 5-12 circles (the size of ERVO's ellipse sums), whose front faces span several
// circles and segments, with the origin outside.
TEST(VelocityObstacle, LargeHullsMatchBruteForce) {
    std::mt19937 rng(23);
    std::uniform_int_distribution<int> count(5, 12);
    std::uniform_real_distribution<double> vel(-3, 3);
    int inside = 0, outside = 0, sizes_over_four = 0;
    for (int trial = 0; trial < 600 && !HasFailure(); ++trial) {
        const CircleHull m = random_hull(rng, count(rng), 2.0, 9.0);
        if (signed_distance(m.view(), Vec2::Zero()) < 0.05) continue;
        sizes_over_four += m.size() > 4;
        const int side = expect_brute_force_answer(m.view(), Vec2(vel(rng), vel(rng)), 3.0, trial);
        inside += side > 0;
        outside += side < 0;
    }
    EXPECT_GT(sizes_over_four, 100);
    EXPECT_GT(inside, 30);
    EXPECT_GT(outside, 100);
}

// The collision case (origin in M, horizon dt) is chosen exactly when the origin is in M, for
// tuple sums and larger hulls, the origin placed inside, outside and near the boundary.
TEST(VelocityObstacle, CollisionCaseExactlyWhenTheOriginIsInM) {
    std::mt19937 rng(29);
    std::uniform_int_distribution<int> count(1, 9);
    std::uniform_real_distribution<double> vel(-3, 3);
    int in = 0, out = 0, near = 0;
    for (int trial = 0; trial < 4000 && !HasFailure(); ++trial) {
        const CircleHull m = random_hull(rng, count(rng), 1.5, 3.0);
        const double sd = signed_distance(m.view(), Vec2::Zero());
        if (std::abs(sd) < 1e-9) continue;
        near += std::abs(sd) < 0.05;
        const VoNearest r = vo_nearest(m.view(), Vec2(vel(rng), vel(rng)), 3.0, 0.1);
        ASSERT_EQ(r.overlapping, sd < 0.0) << trial << " sd " << sd << " size " << m.size();
        (sd < 0.0 ? in : out) += 1;
    }
    EXPECT_GT(in, 500);
    EXPECT_GT(out, 500);
    EXPECT_GT(near, 50);
}

// The per-step path (tuple hulls built in the shape frame, moved to the world once, sum by the
// two-by-two merge) against the general path (hulls built from the world circles, general merge)
// on random poses, overlapping pairs included.
TEST(VelocityObstacle, WorldTupleHullPathMatchesGeneralPath) {
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), off(-8, 8),
        vel(-3, 3);
    int overlapping = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        Circle la[2] = {random_circle(rng, 1.0), random_circle(rng, 1.0)};
        Circle lb[2] = {random_circle(rng, 1.0), random_circle(rng, 1.0)};
        if (trial % 9 == 0) la[1] = la[0];
        if (trial % 13 == 0) lb[1] = lb[0];
        const double ha = ang(rng), hb = ang(rng);
        const Vec2 pa(off(rng), off(rng)),
            pb = trial % 4 == 0 ? pa + Vec2(off(rng), off(rng)) / 8.0 : Vec2(off(rng), off(rng));
        TupleHull a, b;
        tuple_hull(la[0], la[1], a);
        tuple_hull(lb[0], lb[1], b);
        a.transform(std::cos(ha), std::sin(ha), pa);
        b.transform(std::cos(hb), std::sin(hb), pb);
        Circle wa[2], wb[2];
        for (int k = 0; k < 2; ++k) {
            wa[k] = {rotate(la[k].c, std::cos(ha), std::sin(ha)) + pa, la[k].r};
            wb[k] = {rotate(lb[k].c, std::cos(hb), std::sin(hb)) + pb, lb[k].r};
        }
        const VoQuery q{Vec2(vel(rng), vel(rng)), Vec2(vel(rng), vel(rng)), 3.0, 0.1, 0.5};
        TupleHull ga, gb;
        tuple_hull(wa[0], wa[1], ga);
        tuple_hull(wb[0], wb[1], gb);
        CircleHull m;
        ASSERT_TRUE(minkowski_difference(gb.view(), ga.view(), m));
        const HalfPlane general = hull_half_plane(m.view(), q);
        const HalfPlane fast = tuple_hull_pair_half_plane(a, b, q);
        const HalfPlane recomputed = tuple_pair_half_plane(wa[0], wa[1], wb[0], wb[1], q);
        for (const HalfPlane* h : {&fast, &recomputed}) {
            ASSERT_NEAR((h->point - general.point).norm(), 0.0, 1e-12) << trial;
            ASSERT_NEAR((h->direction - general.direction).norm(), 0.0, 1e-12) << trial;
        }
        overlapping += signed_distance(m.view(), Vec2::Zero()) < 0.0;
    }
    EXPECT_GT(overlapping, 500);
}

TEST(VelocityObstacle, HalfPlanesAreReciprocallySafe) {
    // For any v_A' in A's half-plane and v_B' in B's, v_A' - v_B' is outside the open VO.
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> w(0.1, 3.0), off(-4, 4), coin(0, 1);
    for (int trial = 0; trial < 500; ++trial) {
        const Case c = random_case(rng);
        const double tau = 3.0;
        const Vec2 va = c.v * coin(rng), vb = va - c.v;
        const double wa = w(rng), wb = w(rng);
        VoQuery qa{va, vb, tau, 0.1, responsibility_share(wa, wb)};
        const HalfPlane ha = hull_half_plane(c.m.view(), qa);
        // B's view: M' = A (+) (-B) = -M.
        TupleSum neg;
        for (int k = 0; k < c.m.size(); ++k)
            neg.push(Circle{-c.m.circle(k).c, c.m.circle(k).r}, Vec2(-c.m.normal(k)));
        VoQuery qb{vb, va, tau, 0.1, responsibility_share(wb, wa)};
        const HalfPlane hb = hull_half_plane(neg.view(), qb);
        ASSERT_NEAR(ha.direction.norm(), 1.0, 1e-12);
        for (int s = 0; s < 20; ++s) {
            Vec2 a(off(rng), off(rng)), b(off(rng), off(rng));
            a += ha.point;
            b += hb.point;
            if (cross(ha.direction, a - ha.point) < 0) continue;
            if (cross(hb.direction, b - hb.point) < 0) continue;
            ASSERT_GE(vo_depth(c.m.view(), a - b, tau), -1e-7) << trial;
        }
        // The current velocities themselves are allowed iff they are outside the VO.
        const bool cur_ok = cross(ha.direction, va - ha.point) >= -1e-12;
        const double depth = vo_depth(c.m.view(), c.v, tau);
        if (std::abs(depth) > 1e-6) {
            ASSERT_EQ(cur_ok, depth > 0) << trial;
        }
    }
}

TEST(VelocityObstacle, OverlapUsesTimeStep) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> vel(-3, 3);
    int overlapping = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Circle a0 = random_circle(rng, 1.0), a1 = random_circle(rng, 1.0);
        const Circle b0 = random_circle(rng, 1.0), b1 = random_circle(rng, 1.0);
        TupleSum m;
        tuple_minkowski_difference(b0, b1, a0, a1, m);
        if (signed_distance(m.view(), Vec2::Zero()) > -1e-6) continue;
        const Vec2 v(vel(rng), vel(rng));
        const double dt = 0.25;
        const VoNearest r = vo_nearest(m.view(), v, 5.0, dt);
        ASSERT_TRUE(r.overlapping);
        ++overlapping;
        // Nearest point of the boundary of M / dt: |u| = |sd_M(v dt)| / dt.
        const double sd = signed_distance(m.view(), v * dt);
        ASSERT_NEAR(r.u.norm(), std::abs(sd) / dt, 1e-9);
        ASSERT_EQ(r.inside, sd <= 0.0);
        ASSERT_NEAR(signed_distance(m.view(), (v + r.u) * dt), 0.0, 1e-9);
    }
    EXPECT_GT(overlapping, 300);
}

TEST(VelocityObstacle, KnownDiscAndObstacleAnswers) {
    // Head-on discs: M/tau is the disc (2, 0) r 0.4 and v = (2, 0) is its centre: |u| = 0.4.
    const VoQuery q{Vec2(1, 0), Vec2(-1, 0), 5.0, 0.1, 0.5};
    const VoNearest r = vo_nearest(
        CircleHullView{std::array<Circle, 1>{Circle{Vec2(10, 0), 2.0}}.data(), nullptr, 1},
        Vec2(2, 0), 5.0, 0.1);
    EXPECT_TRUE(r.inside);
    EXPECT_NEAR(r.u.norm(), 0.4, 1e-12);
    const HalfPlane h = disc_pair_half_plane({Vec2(0, 0), 1.0}, {Vec2(10, 0), 1.0}, q);
    EXPECT_LT(cross(h.direction, q.v_a - h.point), 0.0);  // the current velocity is forbidden
    // A unit disc moving at 2 m/s toward a wall at x = 3 (horizon 2 s): permitted v.x <= 1.
    const HalfPlane w = obstacle_segment_half_plane(
        {Vec2(0, 0), 1.0}, {Vec2(0, 0), 1.0}, Vec2(3, -50), Vec2(3, 50), Vec2(2, 0), 2.0, 0.1);
    EXPECT_NEAR(w.point.x(), 1.0, 1e-9);
    EXPECT_GE(cross(w.direction, Vec2(0.99, 0.5) - w.point), 0.0);
    EXPECT_LT(cross(w.direction, Vec2(1.01, 0.5) - w.point), 0.0);
}

// ORCA's closed form for two discs (van den Berg et al. 2011, Sec. 5.2), written from the paper:
// project w = v - p / tau onto the cut-off circle when it lies in the front sector, otherwise onto
// the nearer leg; when overlapping, onto the circle of time step dt.
HalfPlane orca_closed_form(const Circle& a, const Circle& b, const Vec2& va, const Vec2& vb,
                           double tau, double dt) {
    const Vec2 p = b.c - a.c, v = va - vb;
    const double R = a.r + b.r, d2 = p.squaredNorm();
    Vec2 dir, u;
    if (d2 > R * R) {
        const Vec2 w = v - p / tau;
        const double w2 = w.squaredNorm(), dot = w.dot(p);
        if (dot < 0 && dot * dot > R * R * w2) {
            const Vec2 uw = w / std::sqrt(w2);
            dir = Vec2(uw.y(), -uw.x());
            u = (R / tau - std::sqrt(w2)) * uw;
        } else {
            const double leg = std::sqrt(d2 - R * R);
            if (cross(p, w) > 0)
                dir = Vec2(p.x() * leg - p.y() * R, p.x() * R + p.y() * leg) / d2;
            else
                dir = -Vec2(p.x() * leg + p.y() * R, -p.x() * R + p.y() * leg) / d2;
            u = v.dot(dir) * dir - v;
        }
    } else {
        const Vec2 w = v - p / dt;
        const Vec2 uw = w / w.norm();
        dir = Vec2(uw.y(), -uw.x());
        u = (R / dt - w.norm()) * uw;
    }
    return {va + 0.5 * u, dir};
}

TEST(VelocityObstacle, DiscPairsMatchOrcaClosedForm) {
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> pos(-6, 6), rad(0.2, 1.5), vel(-2, 2);
    int same = 0, inside = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Circle a{Vec2(pos(rng), pos(rng)), rad(rng)}, b{Vec2(pos(rng), pos(rng)), rad(rng)};
        const Vec2 va(vel(rng), vel(rng)), vb(vel(rng), vel(rng));
        const double tau = 3.0, dt = 0.1;
        const HalfPlane mine = disc_pair_half_plane(a, b, {va, vb, tau, dt, 0.5});
        const HalfPlane orca = orca_closed_form(a, b, va, vb, tau, dt);
        const Circle mc{b.c - a.c, a.r + b.r};
        const VoNearest r = vo_nearest(CircleHullView{&mc, nullptr, 1}, va - vb, tau, dt);
        if (r.inside && !r.overlapping) {
            // ORCA's point is on the VO boundary but not always the nearest one from inside.
            ++inside;
            ASSERT_LE(2.0 * (mine.point - va).norm(), 2.0 * (orca.point - va).norm() + 1e-9)
                << trial;
            continue;
        }
        ++same;
        ASSERT_NEAR((mine.point - orca.point).norm(), 0.0, 1e-9) << trial;
        ASSERT_NEAR((mine.direction - orca.direction).norm(), 0.0, 1e-9) << trial;
    }
    EXPECT_GT(same, 10000);
    EXPECT_GT(inside, 500);
}

TEST(VelocityObstacle, NearlyTouchingShapesGiveFiniteConstraints) {
    // Gaps from -1e-6 to 1e-6 (dense crowds): finite planes, unit normals, and an approaching
    // relative velocity is never permitted.
    std::mt19937 rng(43);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), g(-1e-6, 1e-6),
        vel(-2, 2);
    for (int trial = 0; trial < 5000; ++trial) {
        const Circle a0 = random_circle(rng, 1.0), a1 = random_circle(rng, 1.0);
        Circle b0 = random_circle(rng, 1.0), b1 = random_circle(rng, 1.0);
        TupleSum m0;
        tuple_minkowski_difference(b0, b1, a0, a1, m0);
        // Translate B so that the support point q of M in direction -dir lands at gap * dir: the
        // origin is then `gap` outside M (inside when negative) along M's outward normal -dir.
        const double t = ang(rng);
        const Vec2 dir(std::cos(t), std::sin(t));
        int k = 0;
        for (int i = 1; i < m0.size(); ++i)
            if (m0.circle(i).c.dot(-dir) + m0.circle(i).r >
                m0.circle(k).c.dot(-dir) + m0.circle(k).r)
                k = i;
        const Vec2 q = m0.circle(k).c - m0.circle(k).r * dir;
        const Vec2 shift = g(rng) * dir - q;
        b0.c += shift;
        b1.c += shift;
        TupleSum m;
        tuple_minkowski_difference(b0, b1, a0, a1, m);
        const Vec2 v(vel(rng), vel(rng));
        const VoNearest r = vo_nearest(m.view(), v, 3.0, 0.1);
        ASSERT_TRUE(std::isfinite(r.u.x()) && std::isfinite(r.u.y())) << trial;
        ASSERT_NEAR(r.normal.norm(), 1.0, 1e-9) << trial;
        const HalfPlane hp = half_plane_from(v, r, 1.0);  // v_A = v, v_B = 0, full share
        // Relative velocity straight into B at 1 m/s is forbidden.
        ASSERT_LT(cross(hp.direction, dir - hp.point), 1e-9) << trial;
    }
}

TEST(VelocityObstacle, BoundingDiscAndSkipTest) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> ang(0, 2 * std::numbers::pi);
    for (int trial = 0; trial < 2000; ++trial) {
        const Circle c0 = random_circle(rng, 2.0), c1 = random_circle(rng, 2.0);
        const Circle d = tuple_bounding_disc(c0, c1);
        for (const Circle& c : {c0, c1}) ASSERT_LE((c.c - d.c).norm() + c.r, d.r + 1e-12);
        // Minimal: the disc touches both far ends when neither circle contains the other.
        const double diam = std::max({2 * c0.r, 2 * c1.r, (c1.c - c0.c).norm() + c0.r + c1.r});
        ASSERT_NEAR(2 * d.r, diam, 1e-12);
    }
    EXPECT_TRUE(can_meet({Vec2(0, 0), 1}, {Vec2(5, 0), 1}, 1.0, 3.0));   // gap 3 = 1 * 3
    EXPECT_FALSE(can_meet({Vec2(0, 0), 1}, {Vec2(5, 0), 1}, 1.0, 2.9));  // gap 3 > 2.9
}

}  // namespace
}  // namespace matrvo
