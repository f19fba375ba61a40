#pragma once
// Velocity obstacles of circle hulls and the ORCA-style half-planes built from them (paper
// Sec. 4.2-4.3). M = B (+) (-A) in relative coordinates (B's position relative to A).
// VO^tau = {v | exists t in (0, tau] : t v in M} = union over s >= 1/tau of s M: for convex M not
// containing the origin it is convex, bounded by two legs (tangent rays from the origin) and the
// front face (the part of the boundary of M / tau visible from the origin).
#include <cmath>

#include "geometry/circle_hull.hpp"
#include "matrvo/half_plane.hpp"

namespace matrvo {

// Nearest point of the boundary of the VO (or, when overlapping, of M / dt) to the relative
// velocity v = v_A - v_B.
struct VoNearest {
    Vec2 u = Vec2::Zero();        // nearest - v
    Vec2 normal = Vec2::UnitX();  // outward normal of the VO boundary at the nearest point
    bool overlapping = false;     // 0 in M: the collision case, horizon dt (as in ORCA)
    bool inside = false;          // v in VO (a collision within the horizon if nothing changes)
};

// tau > 0 is the horizon, dt > 0 the time step used when the shapes already overlap.
VoNearest vo_nearest(const CircleHullView& m, const Vec2& v, double tau, double dt);
// The same through the loops for any hull size (no instance unrolled for a small size): the same
// answers; the reference of the tests of the specialised kernels.
VoNearest vo_nearest_general(const CircleHullView& m, const Vec2& v, double tau, double dt);

// The same for one disc M = disc(c, r) in closed form (the ORCA case): the cone's two legs and
// its arc are told apart by the angle of v tau - c, so there is no candidate search. It answers
// what vo_nearest answers for a one-circle hull (tests/steer/test_disc_vo.cpp compares them) in
// fewer operations: one square root outside the arc, two on it. An overlapping pair goes to
// vo_nearest. Inline (below): it runs once per ORCA pair, and as a call across files it cost
// about as much as its own arithmetic.
inline VoNearest disc_vo_nearest(const Vec2& c, double r, const Vec2& v, double tau, double dt);

// Half-plane for A: through v_A + share * u, permitted side {v : (v - point) . normal >= 0}.
inline HalfPlane half_plane_from(const Vec2& v_a, const VoNearest& r, double share) {
    return HalfPlane{v_a + share * r.u, Vec2(r.normal.y(), -r.normal.x())};
}

// Responsibility split of ORCA generalised to weights: A takes w_a / (w_a + w_b) of the change.
inline double responsibility_share(double w_a, double w_b) {
    const double s = w_a + w_b;
    return s > 0.0 ? w_a / s : 0.5;
}

struct VoQuery {
    Vec2 v_a = Vec2::Zero();
    Vec2 v_b = Vec2::Zero();
    double tau = 5.0;    // horizon (s)
    double dt = 0.1;     // time step (s), horizon of the collision case
    double share = 0.5;  // responsibility of A (1 for static obstacles)
};

// The nearest points of the tuple-pair VOs below, before the responsibility split (relative
// velocity v = v_A - v_B). Swapping A and B negates u and normal bit for bit (every operation on
// the way is odd in the inputs), which lets a pair be computed once for both agents
// (pair_vos.hpp).
VoNearest tuple_pair_vo(const Circle& a0, const Circle& a1, const Circle& b0, const Circle& b1,
                        const Vec2& v, double tau, double dt);
// For two 2-circle hulls a fused kernel: the four circles of the sum straight into the VO of four
// circles (tuple_hull_difference_apart, then the cone of a four-circle sum on plain arrays),
// the same bits as tuple_hull_difference followed by vo_nearest, which it falls back to near a
// tie of the sum's normals and in the collision case (tests/steer/test_tuple_pair_kernel.cpp).
VoNearest tuple_hull_pair_vo(const TupleHull& a, const TupleHull& b, const Vec2& v, double tau,
                             double dt);

// Disc agents (ORCA). Inline (below), with disc_vo_nearest.
inline HalfPlane disc_pair_half_plane(const Circle& a, const Circle& b, const VoQuery& q);
// Tuple agents (MATRVO): A = hull(a0, a1), B = hull(b0, b1) in world coordinates; a one-circle
// tuple passes the same circle twice.
HalfPlane tuple_pair_half_plane(const Circle& a0, const Circle& a1, const Circle& b0,
                                const Circle& b1, const VoQuery& q);
// The same from tuple hulls already in the world frame (tuple_hull, then moved once per agent per
// step): the per-pair work is the sum and the VO only.
HalfPlane tuple_hull_pair_half_plane(const TupleHull& a, const TupleHull& b, const VoQuery& q);
// Any M = B (+) (-A) already built (ERVO tables, larger hulls).
HalfPlane hull_half_plane(const CircleHullView& m, const VoQuery& q);
// A static obstacle edge p-q against tuple A: full responsibility, obstacle at rest; tau is the
// obstacle horizon.
HalfPlane obstacle_segment_half_plane(const Circle& a0, const Circle& a1, const Vec2& p,
                                      const Vec2& q, const Vec2& v_a, double tau, double dt);

// Disc containing the tuple hull(c0, c1).
Circle tuple_bounding_disc(const Circle& c0, const Circle& c1);
// Conservative skip test: two shapes inside discs a and b whose relative speed never exceeds
// max_relative_speed cannot touch within tau when the discs' gap exceeds max_relative_speed * tau.
// Returns false only in that provable case. Inline: it runs once per neighbour pair and edge.
inline bool can_meet(const Circle& bound_a, const Circle& bound_b, double max_relative_speed,
                     double tau) {
    // gap = |d| - r_a - r_b > s tau  <=>  |d|^2 > (r_a + r_b + s tau)^2 (both sides >= 0): no
    // square root on this per-pair test.
    const double reach = bound_a.r + bound_b.r + max_relative_speed * tau;
    return !((bound_b.c - bound_a.c).squaredNorm() > reach * reach);
}

inline VoNearest disc_vo_nearest(const Vec2& c, double r, const Vec2& v, double tau, double dt) {
    const double d2 = c.squaredNorm();
    const double l2 = d2 - r * r;
    if (!(l2 > 0.0)) {
        // The origin is in M: the collision case of vo_nearest.
        const Circle m{c, r};
        const Vec2 n = Vec2::UnitX();
        return vo_nearest(CircleHullView{&m, &n, 1}, v, tau, dt);
    }
    VoNearest out;
    // In M's scale (as vo_nearest): tau VO is the union of s M for s >= 1, v maps to p = v tau.
    const Vec2 p = v * tau;
    const Vec2 w = p - c;
    const double wc = w.dot(c);
    const double w2 = w.squaredNorm();
    // w points into the wedge from c towards the origin bounded by the two tangent radii
    // (-w . c > r |w|): the nearest boundary point is on the arc, c + r w / |w|.
    if (wc < 0.0 && wc * wc > r * r * w2) {
        const double wl = std::sqrt(w2);
        const Vec2 n = w * (1.0 / wl);
        out.u = (r - wl) / tau * n;  // (c + r n - p) / tau
        out.normal = n;
        out.inside = wl <= r;
        return out;
    }
    // Otherwise on the leg on p's side of the line through the origin and c: p's foot on it lies
    // past the tangent point, so the ray and its line agree. Ties (p on that line) go left, as
    // the candidate order of vo_nearest does.
    const double len = std::sqrt(l2);
    const bool left = cross(c, p) >= 0.0;
    const Vec2 side = left ? Vec2(r * perp(c)) : Vec2(-r * perp(c));
    const Vec2 dir = (len * c + side) * (1.0 / d2);
    const Vec2 n = left ? perp(dir) : Vec2(-perp(dir));
    out.u = (p.dot(dir) / tau) * dir - v;
    out.normal = n;
    out.inside = p.dot(n) <= 0.0;
    return out;
}

inline HalfPlane disc_pair_half_plane(const Circle& a, const Circle& b, const VoQuery& q) {
    return half_plane_from(q.v_a, disc_vo_nearest(b.c - a.c, a.r + b.r, q.v_a - q.v_b, q.tau, q.dt),
                           q.share);
}

}  // namespace matrvo
