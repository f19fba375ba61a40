// The fused tuple-pair kernel (tuple_hull_pair_vo for two 2-circle hulls: the sum's merge order
// from signs of cross products, then the VO of four circles on plain arrays) against the path it
// replaced, bit for bit: the merge by pseudo-angles (tuple_hull_difference_by_angles) and the
// VO through the loops for any size (vo_nearest_general), and the unrolled four-circle VO
// (vo_nearest). Random tuple pairs with the cases that take the kernel's other branches: the
// collision case, near-touching pairs, equal circles and zero-length tuples (one-circle hulls),
// zero radii, parallel and nearly parallel edge normals (ties of the merge, and the margin of
// its tie test), nearly nested tuples, a relative velocity of zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "geometry/circle_hull.hpp"
#include "geometry/minkowski.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

bool same_bits(double x, double y) {
    return std::memcmp(&x, &y, sizeof(double)) == 0;
}

bool same_bits(const Vec2& x, const Vec2& y) {
    return same_bits(x.x(), y.x()) && same_bits(x.y(), y.y());
}

::testing::AssertionResult same_answer(const VoNearest& x, const VoNearest& y) {
    if (same_bits(x.u, y.u) && same_bits(x.normal, y.normal) && x.overlapping == y.overlapping &&
        x.inside == y.inside)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "u (" << x.u.x() << ", " << x.u.y() << ") vs (" << y.u.x() << ", " << y.u.y()
           << "), normal (" << x.normal.x() << ", " << x.normal.y() << ") vs (" << y.normal.x()
           << ", " << y.normal.y() << "), overlapping " << x.overlapping << " vs " << y.overlapping
           << ", inside " << x.inside << " vs " << y.inside;
}

struct Counts {
    int overlapping = 0, size4 = 0, smaller = 0, no_segment_seen = 0, front_face = 0;
};

// Visible segments of a sum (cone_legs' test), for the counts only.
int seen_segments(const TupleSum& m) {
    int seen = 0;
    for (int k = 0; k < m.size(); ++k) seen += m.circle(k).c.dot(m.normal(k)) + m.circle(k).r < 0.0;
    return seen;
}

// One pair: the kernel against both references, and the merge against the general merge.
void check_pair(const TupleHull& a, const TupleHull& b, const Vec2& v, double tau, double dt,
                int trial, Counts& counts) {
    TupleSum by_angles;
    tuple_hull_difference_by_angles(b, a, by_angles);
    TupleSum merged;
    tuple_hull_difference(b, a, merged);
    ASSERT_EQ(merged.size(), by_angles.size()) << trial;
    for (int k = 0; k < merged.size(); ++k) {
        ASSERT_TRUE(same_bits(merged.circle(k).c, by_angles.circle(k).c)) << trial << " " << k;
        ASSERT_TRUE(same_bits(merged.circle(k).r, by_angles.circle(k).r)) << trial << " " << k;
        ASSERT_TRUE(same_bits(merged.normal(k), by_angles.normal(k))) << trial << " " << k;
    }
    const VoNearest fused = tuple_hull_pair_vo(a, b, v, tau, dt);
    const VoNearest general = vo_nearest_general(by_angles.view(), v, tau, dt);
    const VoNearest unrolled = vo_nearest(by_angles.view(), v, tau, dt);
    ASSERT_TRUE(same_answer(fused, general)) << "trial " << trial;
    ASSERT_TRUE(same_answer(fused, unrolled)) << "trial " << trial;
    // The half-plane is built from the same answer.
    const VoQuery q{v, Vec2::Zero(), tau, dt, 0.5};
    const HalfPlane h = tuple_hull_pair_half_plane(a, b, q);
    const HalfPlane g = half_plane_from(q.v_a, general, q.share);
    ASSERT_TRUE(same_bits(h.point, g.point) && same_bits(h.direction, g.direction)) << trial;
    counts.overlapping += fused.overlapping;
    counts.size4 += by_angles.size() == 4;
    counts.smaller += by_angles.size() < 4;
    if (!fused.overlapping && by_angles.size() == 4) {
        const int seen = seen_segments(by_angles);
        counts.no_segment_seen += seen == 0;
        counts.front_face += seen > 0;
    }
}

Circle random_circle(std::mt19937& rng, double spread, double max_r) {
    std::uniform_real_distribution<double> pos(-spread, spread), rad(0.0, max_r);
    return {Vec2(pos(rng), pos(rng)), rad(rng)};
}

// 120 000 random pairs, a tenth each of eleven kinds of degenerate or borderline input beside
// the plain ones.
TEST(TuplePairKernel, FusedKernelEqualsTheUnfusedPathBitForBit) {
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<double> unit(-1.0, 1.0),
        ang(-std::numbers::pi, std::numbers::pi), frac(0.0, 1.0);
    Counts counts;
    constexpr int kTrials = 120000;
    for (int trial = 0; trial < kTrials; ++trial) {
        Circle a0 = random_circle(rng, 1.5, 1.0), a1 = random_circle(rng, 1.5, 1.0);
        Circle b0 = random_circle(rng, 1.5, 1.0), b1 = random_circle(rng, 1.5, 1.0);
        const Vec2 offset = 6.0 * Vec2(unit(rng), unit(rng));
        b0.c += offset;
        b1.c += offset;
        Vec2 v = 2.0 * Vec2(unit(rng), unit(rng));
        const double tau = trial % 3 == 0 ? 1.5 : 3.0;
        switch (trial % 12) {
            case 1:  // equal circles: a one-circle hull
                a1 = a0;
                break;
            case 2:  // zero-length tuple with two radii (nested): one circle
                b1.c = b0.c;
                break;
            case 3:  // bare segments and points
                a0.r = a1.r = 0.0;
                if (trial % 24 == 3) b0.r = 0.0;
                break;
            case 4: {  // A a rotated (often by a half-turn) copy of B: parallel normals
                const double t = trial % 48 < 24 ? std::numbers::pi : ang(rng);
                const Vec2 o = 5.0 * Vec2(unit(rng), unit(rng));
                a0 = {rotate(b0.c - offset, std::cos(t), std::sin(t)) + o, b0.r};
                a1 = {rotate(b1.c - offset, std::cos(t), std::sin(t)) + o, b1.r};
                break;
            }
            case 5: {  // A's edge normals within 1e-12 .. 1e-6 rad of a parallel copy of B's
                const double t = std::numbers::pi + std::pow(10.0, -6.0 - 6.0 * frac(rng)) *
                                                        (unit(rng) < 0.0 ? -1.0 : 1.0);
                const Vec2 o = 5.0 * Vec2(unit(rng), unit(rng));
                a0 = {rotate(b0.c - offset, std::cos(t), std::sin(t)) + o, b0.r};
                a1 = {rotate(b1.c - offset, std::cos(t), std::sin(t)) + o, b1.r};
                break;
            }
            case 6:  // nearly nested: the two normals of a tuple nearly equal
                a1.r =
                    a0.r + (a1.c - a0.c).norm() * (1.0 - std::pow(10.0, -3.0 - 10.0 * frac(rng)));
                break;
            case 7:  // overlapping: B moved onto A
                b0.c -= offset;
                b1.c -= offset;
                break;
            case 8:
            case 9: {  // near-touching: B moved along the offset until the gap is about 0
                TupleHull ha, hb;
                tuple_hull(a0, a1, ha);
                tuple_hull(b0, b1, hb);
                CircleHull m;
                ASSERT_TRUE(minkowski_difference(hb.view(), ha.view(), m));
                const double gap = signed_distance(m.view(), Vec2::Zero());
                const Vec2 dir = offset.normalized();
                const double target =
                    (trial % 24 < 12 ? 1.0 : -1.0) * std::pow(10.0, -12.0 * frac(rng));
                // sd of M along -dir changes at rate <= 1; one Newton-like step lands near target.
                b0.c -= (gap - target) * dir;
                b1.c -= (gap - target) * dir;
                break;
            }
            case 10:  // no relative motion, or a velocity along the centre line
                v = trial % 24 == 10 ? Vec2::Zero() : Vec2(-0.3 * offset);
                break;
            case 11:  // identical tuples (A = B shifted): every normal parallel to one of the other
                a0 = {b0.c - offset * 0.5, b0.r};
                a1 = {b1.c - offset * 0.5, b1.r};
                break;
            default:
                break;
        }
        TupleHull a, b;
        tuple_hull(a0, a1, a);
        tuple_hull(b0, b1, b);
        // Rotate both into a random frame, as the simulation moves them each step.
        const double h = ang(rng);
        const Vec2 t = 10.0 * Vec2(unit(rng), unit(rng));
        a.transform(std::cos(h), std::sin(h), t);
        b.transform(std::cos(h), std::sin(h), t);
        check_pair(a, b, v, tau, 0.1, trial, counts);
        check_pair(b, a, -v, tau, 0.1, trial, counts);  // the pair seen from B
        if (HasFatalFailure()) return;
    }
    // Every branch of the kernel was taken, many times.
    EXPECT_GT(counts.overlapping, 20000);
    EXPECT_GT(counts.size4, 150000);
    EXPECT_GT(counts.smaller, 10000);
    EXPECT_GT(counts.no_segment_seen, 2000);
    EXPECT_GT(counts.front_face, 50000);
}

}  // namespace
}  // namespace matrvo
