#include "steer/velocity_obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/minkowski.hpp"

namespace matrvo {

namespace {

// Tangent legs of the cone from the origin around M (paper Sec. 4.3). For circle k at distance
// |c| > r, the tangent directions are (L c +- r perp(c)) / |c|^2 with L = sqrt(|c|^2 - r^2); the
// legs are those of the two circles where they touch M (cone_legs finds them).
struct Legs {
    Vec2 left_dir, right_dir;    // unit directions
    double left_len, right_len;  // distance from the origin to the tangent points
};

// The part of M's boundary seen from the origin (outward normal n with h(n) < 0): circles
// first, first + 1, ..., first + circles - 1 (cyclic), with the tangent segments between
// consecutive ones. The first holds the left leg's tangent point, the last the right leg's.
struct Front {
    int first = 0;
    int circles = 1;
};

// One circle (a disc M): both legs touch it, the whole hull is its only element.
bool disc_legs(const Circle& c, Legs& legs) {
    const double d2 = c.c.squaredNorm();
    const double l2 = d2 - c.r * c.r;
    if (!(l2 > 0.0)) return false;  // the origin is inside the circle
    const double len = std::sqrt(l2);
    legs.left_dir = (len * c.c + c.r * perp(c.c)) * (1.0 / d2);
    legs.right_dir = (len * c.c - c.r * perp(c.c)) * (1.0 / d2);
    legs.left_len = legs.right_len = len;
    return cross(legs.right_dir, legs.left_dir) > 0.0;  // false for a point (r = 0)
}

// Hulls of two or more circles (kSize > 0: exactly kSize, loops unrolled for the small sums of
// the hot path; 0: any size). Tangent segment k is visible when h(normal[k]) < 0. The normals
// with h < 0 form one open arc (empty when the origin is in M), entered counter-clockwise at the
// left leg's normal and left at the right leg's, so the visible segments are one cyclic run
// k1..k2: the left leg touches circle k1 (its own normals go from h >= 0 to h < 0), the right
// leg circle k2 + 1 (run_first and run_after below). No segment visible: the arc lies in one
// circle's normals, the circle whose normal interval holds -c (the direction to the origin); every
// segment visible: in the one circle whose interval exceeds a half-turn. Only the tangent circles
// need a square root.
template <int kSize>
bool cone_legs(const CircleHullView& m, Legs& legs, Front& front) {
    const int size = kSize > 0 ? kSize : m.size;
    int run_first = -1, run_after = -1, visible = 0, runs = 0;
    bool prev = m.circle[size - 1].c.dot(m.normal[size - 1]) + m.circle[size - 1].r < 0.0;
    for (int k = 0; k < size; ++k) {
        const bool vis = m.circle[k].c.dot(m.normal[k]) + m.circle[k].r < 0.0;
        visible += vis;
        if (vis && !prev) run_first = k, ++runs;
        if (!vis && prev) run_after = k;  // segment k - 1 ends the run
        prev = vis;
    }
    int kl = -1, kr = -1;
    if (visible == 0 || visible == size) {
        for (int k = 0; k < size && kl < 0; ++k) {
            const Vec2& n_in = m.normal[k == 0 ? size - 1 : k - 1];
            const Vec2& n_out = m.normal[k];
            if (visible == 0 ? in_normal_interval(-m.circle[k].c, n_in, n_out)
                             : cross(n_in, n_out) < 0.0)
                kl = k;
        }
        if (kl < 0) return false;  // the origin is in M
        kr = kl;
        front = {kl, visible == 0 ? 1 : size + 1};
    } else {
        // Rounding can split the run when the origin nearly touches M: the collision case.
        if (runs != 1) return false;
        kl = run_first;
        kr = run_after;  // the circle after the run's last segment
        front = {run_first, (run_after - run_first + size) % size + 1};
    }
    if (kl == kr) {
        if (!disc_legs(m.circle[kl], legs)) return false;
    } else {
        const Circle& l = m.circle[kl];
        const Circle& r = m.circle[kr];
        const double dl = l.c.squaredNorm(), dr = r.c.squaredNorm();
        const double l2 = dl - l.r * l.r, r2 = dr - r.r * r.r;
        if (!(l2 > 0.0) || !(r2 > 0.0)) return false;  // the origin is on a tangent circle
        legs.left_len = std::sqrt(l2);
        legs.right_len = std::sqrt(r2);
        legs.left_dir = (legs.left_len * l.c + l.r * perp(l.c)) * (1.0 / dl);
        legs.right_dir = (legs.right_len * r.c - r.r * perp(r.c)) * (1.0 / dr);
    }
    // The cone is narrower than a half-turn whenever the origin is outside M; rounding at a
    // touching pair can break that, which is then treated as the collision case.
    return cross(legs.right_dir, legs.left_dir) > 0.0;
}

struct Best {
    double d2 = std::numeric_limits<double>::infinity();
    Vec2 q = Vec2::Zero();
    Vec2 n = Vec2::UnitX();
};

inline void take(Best& b, const Vec2& p, const Vec2& q, const Vec2& n) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < b.d2) b = {d2, q, n};
}

// Nearest point of the boundary of tau VO = union over s >= 1 of s M to p (all in M's scale).
template <int kSize>
Best nearest_on_cone(const CircleHullView& m, const Legs& legs, const Front& front, const Vec2& p) {
    const int size = kSize > 0 ? kSize : m.size;
    Best best;
    // Legs: rays from the tangent points outward.
    const double sl = std::max(p.dot(legs.left_dir), legs.left_len);
    take(best, p, sl * legs.left_dir, perp(legs.left_dir));
    const double sr = std::max(p.dot(legs.right_dir), legs.right_len);
    take(best, p, sr * legs.right_dir, -perp(legs.right_dir));
    // p beyond a leg's line (the VO lies on the other side: h(n_leg) <= 0) and past its tangent
    // point: the foot on that leg is the nearest point of the whole convex VO, so no front-face
    // candidate can be closer.
    if ((cross(legs.left_dir, p) > 0.0 && p.dot(legs.left_dir) >= legs.left_len) ||
        (cross(p, legs.right_dir) > 0.0 && p.dot(legs.right_dir) >= legs.right_len))
        return best;
    // Front face: the visible boundary of M (outward normal n with h(n) < 0), the circles and
    // segments cone_legs found. An arc's visible part ends at a tangent point (a leg's start) or
    // at a segment end, both candidates already.
    int k = front.first;
    for (int j = 0;; ++j) {
        const Circle& c = m.circle[k];
        const Vec2 d = p - c.c;
        // The arc point c + r d / |d| is visible only if c . d < -r |d|, so c . d < 0 first
        // (cheap); the ownership test needs only signs, so the square root is taken for
        // candidates only.
        const bool owned =
            c.c.dot(d) < 0.0 &&
            (size == 1 || in_normal_interval(d, m.normal[k == 0 ? size - 1 : k - 1], m.normal[k]));
        if (owned) {
            const double len = d.norm();
            if (len > 0.0) {
                const Vec2 dir = d * (1.0 / len);
                if (c.c.dot(dir) + c.r < 0.0) take(best, p, c.c + c.r * dir, dir);
            }
        }
        if (j + 1 >= front.circles) break;
        // Tangent segment k, visible: it lies between two circles of the front.
        const Vec2& n = m.normal[k];
        k = k + 1 == size ? 0 : k + 1;
        const Circle& c2 = m.circle[k];
        const Vec2 a = c.c + c.r * n;
        const Vec2 ab = c2.c + c2.r * n - a;
        const double l2 = ab.squaredNorm();
        const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        take(best, p, a + t * ab, n);
    }
    return best;
}

// vo_nearest for a hull of exactly kSize circles (0: any size, at least two).
template <int kSize>
VoNearest vo_nearest_sized(const CircleHullView& m, const Vec2& v, double tau, double dt) {
    VoNearest r;
    Legs legs{};
    Front front;
    bool outside;
    if constexpr (kSize == 1)
        outside = disc_legs(m.circle[0], legs);
    else
        outside = cone_legs<kSize>(m, legs, front);
    if (!outside) {
        // Already overlapping (0 in M): as ORCA, leave M / dt, i.e. separate within one step.
        r.overlapping = true;
        const BoundaryPoint b = nearest_boundary_point(m, v * dt);
        r.u = b.point / dt - v;
        r.normal = b.normal;
        r.inside = b.inside;
        return r;
    }
    // Work in M's scale: tau VO is the union of s M for s >= 1, and v maps to v tau.
    const Vec2 p = v * tau;
    const Best b = nearest_on_cone<kSize>(m, legs, front, p);
    r.u = b.q / tau - v;
    r.normal = b.n;
    r.inside = (p - b.q).dot(b.n) <= 0.0;
    return r;
}

}  // namespace

VoNearest vo_nearest(const CircleHullView& m, const Vec2& v, double tau, double dt) {
    switch (m.size) {
        case 0:
            return VoNearest{};
        case 1:
            return vo_nearest_sized<1>(m, v, tau, dt);
        case 2:
            return vo_nearest_sized<2>(m, v, tau, dt);
        case 3:
            return vo_nearest_sized<3>(m, v, tau, dt);
        case 4:
            return vo_nearest_sized<4>(m, v, tau, dt);
        default:
            return vo_nearest_sized<0>(m, v, tau, dt);
    }
}

HalfPlane hull_half_plane(const CircleHullView& m, const VoQuery& q) {
    return half_plane_from(q.v_a, vo_nearest(m, q.v_a - q.v_b, q.tau, q.dt), q.share);
}

VoNearest tuple_pair_vo(const Circle& a0, const Circle& a1, const Circle& b0, const Circle& b1,
                        const Vec2& v, double tau, double dt) {
    TupleSum m;
    tuple_minkowski_difference(b0, b1, a0, a1, m);
    return vo_nearest(m.view(), v, tau, dt);
}

VoNearest tuple_hull_pair_vo(const TupleHull& a, const TupleHull& b, const Vec2& v, double tau,
                             double dt) {
    TupleSum m;
    tuple_hull_difference(b, a, m);
    return vo_nearest(m.view(), v, tau, dt);
}

HalfPlane tuple_pair_half_plane(const Circle& a0, const Circle& a1, const Circle& b0,
                                const Circle& b1, const VoQuery& q) {
    return half_plane_from(q.v_a, tuple_pair_vo(a0, a1, b0, b1, q.v_a - q.v_b, q.tau, q.dt),
                           q.share);
}

HalfPlane tuple_hull_pair_half_plane(const TupleHull& a, const TupleHull& b, const VoQuery& q) {
    return half_plane_from(q.v_a, tuple_hull_pair_vo(a, b, q.v_a - q.v_b, q.tau, q.dt), q.share);
}

HalfPlane obstacle_segment_half_plane(const Circle& a0, const Circle& a1, const Vec2& p,
                                      const Vec2& q, const Vec2& v_a, double tau, double dt) {
    TupleSum m;
    tuple_minkowski_difference(Circle{p, 0.0}, Circle{q, 0.0}, a0, a1, m);
    return hull_half_plane(m.view(), VoQuery{v_a, Vec2::Zero(), tau, dt, 1.0});
}

Circle tuple_bounding_disc(const Circle& c0, const Circle& c1) {
    const Vec2 d = c1.c - c0.c;
    const double len = d.norm();
    if (len + c1.r <= c0.r) return c0;
    if (len + c0.r <= c1.r) return c1;
    const double radius = 0.5 * (len + c0.r + c1.r);
    return Circle{c0.c + (radius - c0.r) / len * d, radius};
}

}  // namespace matrvo
