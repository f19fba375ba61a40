// The velocity LP against exact brute force: the optimum of a convex region closest to a point is
// one of finitely many candidates (the point itself, projections onto lines and the circle,
// vertices), and the least-penetration optimum is one of the vertices of its 3D program.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "steer/lp2d.hpp"

namespace matrvo {
namespace {

double pen(const HalfPlane& l, const Vec2& v) {
    return cross(l.direction, l.point - v);
}

bool feasible(const std::vector<HalfPlane>& ls, double r, const Vec2& v, double tol) {
    if (v.norm() > r + tol) return false;
    for (const auto& l : ls)
        if (pen(l, v) > tol) return false;
    return true;
}

std::vector<Vec2> line_circle(const HalfPlane& l, double r) {
    const double pd = l.point.dot(l.direction);
    const double d = pd * pd + r * r - l.point.squaredNorm();
    if (d < 0) return {};
    const double s = std::sqrt(d);
    return {l.point + (-pd - s) * l.direction, l.point + (-pd + s) * l.direction};
}

std::optional<Vec2> line_line(const HalfPlane& a, const HalfPlane& b) {
    const double den = cross(a.direction, b.direction);
    if (std::abs(den) < 1e-12) return std::nullopt;
    const double t = cross(b.direction, a.point - b.point) / den;
    return a.point + t * a.direction;
}

// Exact optimum of min |v - pref| over disc(r) and the half-planes, or nullopt if empty.
std::optional<Vec2> brute_lp2(const std::vector<HalfPlane>& ls, double r, const Vec2& pref,
                              double tol) {
    std::vector<Vec2> cand{pref, pref.norm() > 0 ? Vec2(pref.normalized() * r) : Vec2(r, 0)};
    for (size_t i = 0; i < ls.size(); ++i) {
        cand.push_back(ls[i].point + ls[i].direction.dot(pref - ls[i].point) * ls[i].direction);
        for (const Vec2& p : line_circle(ls[i], r)) cand.push_back(p);
        for (size_t j = 0; j < i; ++j)
            if (auto p = line_line(ls[i], ls[j])) cand.push_back(*p);
    }
    std::optional<Vec2> best;
    for (const Vec2& c : cand)
        if (feasible(ls, r, c, tol) && (!best || (c - pref).norm() < (*best - pref).norm()))
            best = c;
    return best;
}

double max_pen(const std::vector<HalfPlane>& ls, size_t from, const Vec2& v) {
    double m = -1e300;
    for (size_t i = from; i < ls.size(); ++i) m = std::max(m, pen(ls[i], v));
    return m;
}

// Exact optimum of min over v in disc(r) and obstacle lines [0, no) of the largest penetration
// of the other lines: one of the vertices of the 3D program (equal penetration of three lines,
// of two lines on a boundary curve, best point of one line on the circle, boundary vertices).
double brute_lp3(const std::vector<HalfPlane>& ls, size_t no, double r) {
    std::vector<Vec2> cand;
    std::vector<HalfPlane> bis;  // loci of equal penetration of agent lines i and j
    const size_t n = ls.size();
    for (size_t i = no; i < n; ++i) {
        cand.push_back(r * perp(ls[i].direction));
        for (size_t j = no; j < i; ++j) {
            const double det = cross(ls[i].direction, ls[j].direction);
            HalfPlane b;
            if (std::abs(det) < 1e-12) {
                if (ls[i].direction.dot(ls[j].direction) > 0) continue;
                b.point = 0.5 * (ls[i].point + ls[j].point);
            } else {
                b.point = *line_line(ls[i], ls[j]);
            }
            const Vec2 d = ls[j].direction - ls[i].direction;
            if (d.norm() < 1e-12) continue;
            b.direction = d.normalized();
            bis.push_back(b);
        }
    }
    std::vector<HalfPlane> bound(ls.begin(), ls.begin() + static_cast<long>(no));
    for (const auto& b : bis) {
        for (const Vec2& p : line_circle(b, r)) cand.push_back(p);
        for (const auto& o : bound)
            if (auto p = line_line(b, o)) cand.push_back(*p);
        for (const auto& c : bis)
            if (auto p = line_line(b, c)) cand.push_back(*p);
    }
    for (size_t i = 0; i < bound.size(); ++i) {
        for (const Vec2& p : line_circle(bound[i], r)) cand.push_back(p);
        for (size_t j = 0; j < i; ++j)
            if (auto p = line_line(bound[i], bound[j])) cand.push_back(*p);
    }
    double best = 1e300;
    for (const Vec2& c : cand) {
        if (c.norm() > r + 1e-9) continue;
        bool ok = true;
        for (const auto& o : bound) ok = ok && pen(o, c) <= 1e-9;
        if (ok) best = std::min(best, max_pen(ls, no, c));
    }
    return best;
}

HalfPlane random_line(std::mt19937& rng, double spread) {
    std::uniform_real_distribution<double> u(-spread, spread), a(0, 2 * std::numbers::pi);
    const double t = a(rng);
    return {Vec2(u(rng), u(rng)), Vec2(std::cos(t), std::sin(t))};
}

TEST(Lp2d, MatchesBruteForceOptimum) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-3, 3);
    int feasible_cases = 0, infeasible_cases = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const double r = 2.0;
        std::vector<HalfPlane> ls;
        const int n = 1 + trial % 9;
        // Two thirds of the instances keep a random point q feasible.
        const Vec2 q(0.6 * u(rng), 0.6 * u(rng));
        for (int i = 0; i < n; ++i) {
            HalfPlane l = random_line(rng, 2.0);
            if (trial % 3 != 0 && pen(l, q) > 0) l.direction = -l.direction;
            ls.push_back(l);
        }
        if (trial % 11 == 0 && n >= 2)
            ls[1] = {ls[0].point + 0.3 * ls[0].direction, ls[0].direction};  // coincident
        if (trial % 13 == 0 && n >= 2)
            ls[1] = {ls[0].point - 0.5 * perp(ls[0].direction), -ls[0].direction};  // antiparallel
        if (trial % 17 == 0 && n >= 2)
            ls[1] = {ls[0].point + 0.4 * perp(ls[0].direction), ls[0].direction};  // parallel
        const Vec2 pref(u(rng), u(rng));  // often outside the disc
        Vec2 res;
        const size_t fail = linear_program2(ls, r, pref, false, res);
        // Classify with a margin: the region shrunk by 1e-6 is non-empty / the grown one is empty.
        std::vector<HalfPlane> shrunk = ls, grown = ls;
        for (auto& l : shrunk) l.point += 1e-6 * perp(l.direction);
        for (auto& l : grown) l.point -= 1e-6 * perp(l.direction);
        const auto robust = brute_lp2(shrunk, r - 1e-6, pref, 1e-12);
        const auto loose = brute_lp2(grown, r + 1e-6, pref, 1e-12);
        const auto exact = brute_lp2(ls, r, pref, 1e-9);
        if (robust) {
            ++feasible_cases;
            ASSERT_EQ(fail, ls.size()) << trial;
            ASSERT_TRUE(feasible(ls, r, res, 1e-9)) << trial;
            ASSERT_TRUE(exact.has_value());
            ASSERT_NEAR((res - pref).norm(), (*exact - pref).norm(), 1e-6) << trial;
        } else if (!loose) {
            ++infeasible_cases;
            ASSERT_LT(fail, ls.size()) << trial;
        }
    }
    EXPECT_GT(feasible_cases, 1000);
    EXPECT_GT(infeasible_cases, 300);
}

TEST(Lp2d, DirectionModeFindsFurthestPoint) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> a(0, 2 * std::numbers::pi);
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<HalfPlane> ls;
        for (int i = 0; i < 1 + trial % 6; ++i) ls.push_back(random_line(rng, 1.5));
        const double t = a(rng);
        const Vec2 dir(std::cos(t), std::sin(t));
        Vec2 res;
        if (linear_program2(ls, 2.0, dir, true, res) < ls.size()) continue;
        ASSERT_TRUE(feasible(ls, 2.0, res, 1e-9));
        // Brute force: the maximum of a linear function is attained at a vertex of the region.
        double best = -1e300;
        std::vector<Vec2> cand{2.0 * dir};
        for (size_t i = 0; i < ls.size(); ++i) {
            for (const Vec2& p : line_circle(ls[i], 2.0)) cand.push_back(p);
            for (size_t j = 0; j < i; ++j)
                if (auto p = line_line(ls[i], ls[j])) cand.push_back(*p);
        }
        for (const Vec2& c : cand)
            if (feasible(ls, 2.0, c, 1e-9)) best = std::max(best, c.dot(dir));
        ASSERT_NEAR(res.dot(dir), best, 1e-6) << trial;
    }
}

TEST(Lp2d, LeastPenetrationMatchesBruteForce) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3, 3);
    int checked = 0;
    LpScratch scratch;
    for (int trial = 0; trial < 3000; ++trial) {
        const double r = 2.0;
        std::vector<HalfPlane> ls;
        // Obstacle lines keep a known point (q) feasible, so the hard part is never empty.
        const size_t no = trial % 3;
        const Vec2 q(0.3 * u(rng), 0.3 * u(rng));
        for (size_t i = 0; i < no; ++i) {
            HalfPlane l = random_line(rng, 1.0);
            if (pen(l, q) > 0) l.direction = -l.direction;
            ls.push_back(l);
        }
        for (int i = 0; i < 3 + trial % 8; ++i) ls.push_back(random_line(rng, 2.5));
        const Vec2 pref(u(rng), u(rng));
        const Vec2 v = solve_velocity(ls, no, r, pref, scratch);
        if (scratch.feasible) continue;
        const double expect = brute_lp3(ls, no, r);
        if (expect <= 1e-7) continue;  // barely infeasible: the 2D answer is as good
        ++checked;
        ASSERT_LE(v.norm(), r + 1e-9) << trial;
        for (size_t i = 0; i < no; ++i) ASSERT_LE(pen(ls[i], v), 1e-7) << trial;
        ASSERT_NEAR(max_pen(ls, no, v), expect, 1e-6) << trial;
    }
    EXPECT_GT(checked, 500);
}

TEST(Lp2d, SolveVelocityKeepsPreferredWhenFree) {
    LpScratch scratch;
    const std::vector<HalfPlane> ls{{Vec2(0, -5), Vec2(1, 0)}};
    const Vec2 v = solve_velocity(ls, 0, 2.0, Vec2(1, 1), scratch);
    EXPECT_TRUE(scratch.feasible);
    EXPECT_EQ(v, Vec2(1, 1));
    const Vec2 w = solve_velocity(ls, 0, 2.0, Vec2(10, 0), scratch);  // clipped to the speed disc
    EXPECT_NEAR(w.x(), 2.0, 1e-12);
    EXPECT_NEAR(w.y(), 0.0, 1e-12);
}

TEST(Lp2d, NoAllocationWithReservedScratch) {
    std::mt19937 rng(4);
    LpScratch scratch;
    scratch.reserve(64);
    const auto* before = scratch.projected.data();
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<HalfPlane> ls;
        for (int i = 0; i < 40; ++i) ls.push_back(random_line(rng, 2.0));
        solve_velocity(ls, 0, 1.0, Vec2(1, 0), scratch);
    }
    EXPECT_EQ(scratch.projected.data(), before);
    EXPECT_EQ(scratch.projected.capacity(), 64u);
}

}  // namespace
}  // namespace matrvo
