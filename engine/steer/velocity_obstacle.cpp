#include "steer/velocity_obstacle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>

#include "geometry/lane_mask.hpp"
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

// The front-face run of a four-circle hull from its visibility mask (bit k: segment k seen from
// the origin): the circle of the left leg (first), the circle of the right leg (after) and the
// number of circles of the front, as cone_legs<4> finds them; circles = 0 where the mask is not
// one run of one to three segments (none or all seen: a search; two runs: the collision case).
struct Run4 {
    unsigned char first, after, circles;
};
constexpr std::array<Run4, 16> run4_table() {
    std::array<Run4, 16> t{};
    for (int mask = 0; mask < 16; ++mask) {
        int first = -1, after = -1, runs = 0, visible = 0;
        bool prev = (mask >> 3) & 1;
        for (int k = 0; k < 4; ++k) {
            const bool vis = (mask >> k) & 1;
            visible += vis;
            if (vis && !prev) first = k, ++runs;
            if (!vis && prev) after = k;
            prev = vis;
        }
        if (runs == 1 && visible < 4)
            t[mask] = {static_cast<unsigned char>(first), static_cast<unsigned char>(after),
                       static_cast<unsigned char>((after - first + 4) % 4 + 1)};
    }
    return t;
}
constexpr std::array<Run4, 16> kRun4 = run4_table();

// The VO of a four-circle sum M outside the collision case: vo_nearest_sized<4> on plain arrays,
// every operation the same as there (the same operands in the same order, so the same bits),
// without the hull's container and the cyclic index arithmetic of the general loops. The legs
// touch circles kl and kr and the front face has `circles` circles from kl on (cone_legs<4>'s
// Front). tl, lens and invs: |c|^2 - r^2, its square root and 1 / |c|^2 of every circle,
// computed beforehand. Returns false (writing nothing) where rounding makes it the collision
// case.
inline bool sum4_vo_outside(int kl, int kr, int circles, const Circle* mc, const Vec2* mn,
                            const double* tl, const double* lens, const double* invs, const Vec2& v,
                            double tau, VoNearest& out) {
    // Legs (cone_legs; disc_legs when kl == kr: the same formulas on one circle).
    if (!(tl[kl] > 0.0) || !(tl[kr] > 0.0)) [[unlikely]]
        return false;
    const Circle& l = mc[kl];
    const Circle& r = mc[kr];
    const double lx = l.c.x(), ly = l.c.y(), rx = r.c.x(), ry = r.c.y();
    const double left_len = lens[kl], right_len = lens[kr];
    const double il = invs[kl], ir = invs[kr];
    const double ldx = (left_len * lx - l.r * ly) * il, ldy = (left_len * ly + l.r * lx) * il;
    const double rdx = (right_len * rx + r.r * ry) * ir, rdy = (right_len * ry - r.r * rx) * ir;
    if (!(rdx * ldy - rdy * ldx > 0.0)) [[unlikely]]
        return false;
    // nearest_on_cone in M's scale: p = v tau.
    const double px = v.x() * tau, py = v.y() * tau;
    double bd2 = std::numeric_limits<double>::infinity(), bqx = 0.0, bqy = 0.0, bnx = 1.0,
           bny = 0.0;
    const auto take = [&](double qx, double qy, double nx, double ny) {
        const double ex = px - qx, ey = py - qy;
        const double d2 = ex * ex + ey * ey;
        if (d2 < bd2) bd2 = d2, bqx = qx, bqy = qy, bnx = nx, bny = ny;
    };
    const double pl = px * ldx + py * ldy, pr = px * rdx + py * rdy;
    const double sl = pl < left_len ? left_len : pl;  // std::max(pl, left_len)
    take(sl * ldx, sl * ldy, -ldy, ldx);
    const double sr = pr < right_len ? right_len : pr;
    take(sr * rdx, sr * rdy, rdy, -rdx);
    const bool beyond = (ldx * py - ldy * px > 0.0 && pl >= left_len) ||
                        (px * rdy - py * rdx > 0.0 && pr >= right_len);
    if (!beyond) {
        // Circle k's arc point, where the direction from its centre to p is one of its normals.
        const auto arc = [&](int k) {
            const Circle& c = mc[k];
            const double cx = c.c.x(), cy = c.c.y();
            const double dx = px - cx, dy = py - cy;
            if (cx * dx + cy * dy < 0.0 &&
                in_normal_interval(Vec2(dx, dy), mn[(k + 3) & 3], mn[k])) {
                const double len = std::sqrt(dx * dx + dy * dy);
                if (len > 0.0) {
                    const double inv = 1.0 / len;
                    const double ux = dx * inv, uy = dy * inv;
                    if (cx * ux + cy * uy + c.r < 0.0) take(cx + c.r * ux, cy + c.r * uy, ux, uy);
                }
            }
        };
        // Tangent segment k, from circle k to the next: the foot of p on it.
        const auto segment = [&](int k) {
            const Circle& c = mc[k];
            const double nx = mn[k].x(), ny = mn[k].y();
            const Circle& c2 = mc[(k + 1) & 3];
            const double ax = c.c.x() + c.r * nx, ay = c.c.y() + c.r * ny;
            const double abx = c2.c.x() + c2.r * nx - ax, aby = c2.c.y() + c2.r * ny - ay;
            const double ab2 = abx * abx + aby * aby;
            double t = 0.0;
            if (ab2 > 0.0) {
                t = ((px - ax) * abx + (py - ay) * aby) / ab2;
                // std::clamp(t, 0.0, 1.0) as two selects (the same value, NaN included), which
                // compile to maxsd and minsd rather than branches on the foot's position.
                const double lo = t < 0.0 ? 0.0 : t;
                t = 1.0 < lo ? 1.0 : lo;
            }
            take(ax + t * abx, ay + t * aby, nx, ny);
        };
        // Arc, segment, arc, ..., arc: the candidates in the order of the general loop, with one
        // loop test per segment instead of a second exit test per circle.
        int k = kl;
        for (int j = 1; j < circles; ++j, k = (k + 1) & 3) {
            arc(k);
            segment(k);
        }
        arc(k);
    }
    out.u = Vec2(bqx / tau - v.x(), bqy / tau - v.y());
    out.normal = Vec2(bnx, bny);
    out.overlapping = false;
    out.inside = (px - bqx) * bnx + (py - bqy) * bny <= 0.0;
    return true;
}

// vo_nearest for a four-circle sum outside the collision case (false: the collision case, or
// where rounding makes it one; the caller then runs vo_nearest, which finds the same).
bool tuple_sum_vo_outside(const Circle* mc, const Vec2* mn, const Vec2& v, double tau,
                          VoNearest& out) {
    // The legs' square roots and reciprocals for every circle, two circles per vector operation
    // (IEEE square roots and quotients: the same bits as one at a time), started before the
    // visibility says which two circles the legs touch, so that their latency overlaps it.
    const Eigen::Array2d x01(mc[0].c.x(), mc[1].c.x()), y01(mc[0].c.y(), mc[1].c.y()),
        r01(mc[0].r, mc[1].r), x23(mc[2].c.x(), mc[3].c.x()), y23(mc[2].c.y(), mc[3].c.y()),
        r23(mc[2].r, mc[3].r);
    const Eigen::Array2d d01 = x01 * x01 + y01 * y01, d23 = x23 * x23 + y23 * y23;
    const Eigen::Array2d t01 = d01 - r01 * r01, t23 = d23 - r23 * r23;
    const Eigen::Array2d len01 = t01.sqrt(), len23 = t23.sqrt();  // NaN where t <= 0: unused
    const Eigen::Array2d inv01 = d01.inverse(), inv23 = d23.inverse();
    const double tl[4] = {t01(0), t01(1), t23(0), t23(1)};
    const double lens[4] = {len01(0), len01(1), len23(0), len23(1)};
    const double invs[4] = {inv01(0), inv01(1), inv23(0), inv23(1)};
    // Segment k is seen from the origin when h(normal[k]) < 0 (cone_legs).
    const Eigen::Array2d h01 = x01 * Eigen::Array2d(mn[0].x(), mn[1].x()) +
                               y01 * Eigen::Array2d(mn[0].y(), mn[1].y()) + r01,
                         h23 = x23 * Eigen::Array2d(mn[2].x(), mn[3].x()) +
                               y23 * Eigen::Array2d(mn[2].y(), mn[3].y()) + r23;
    const unsigned mask = lanes_negative(h01) | lanes_negative(h23) << 2;
    // One run of seen segments (cone_legs<4>: the left leg touches its first circle, the right
    // leg the one after its last segment; the front face has the run's circles).
    int kl = kRun4[mask].first, kr = kRun4[mask].after, circles = kRun4[mask].circles;
    if (circles == 0) [[unlikely]] {
        if (mask != 0 && mask != 15) return false;  // two runs: the collision case
        // No segment seen: the front is the one arc whose normal interval holds the direction
        // to the origin; every segment seen: the circle whose interval exceeds a half-turn, all
        // the way round (cone_legs' search).
        kl = -1;
        for (int k = 0; k < 4 && kl < 0; ++k) {
            const Vec2& n_in = mn[(k + 3) & 3];
            const Vec2& n_out = mn[k];
            if (mask == 0 ? in_normal_interval(-mc[k].c, n_in, n_out) : cross(n_in, n_out) < 0.0)
                kl = k;
        }
        if (kl < 0) return false;  // the origin is in M
        kr = kl;
        circles = mask == 0 ? 1 : 5;
    }
    return sum4_vo_outside(kl, kr, circles, mc, mn, tl, lens, invs, v, tau, out);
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

VoNearest vo_nearest_general(const CircleHullView& m, const Vec2& v, double tau, double dt) {
    if (m.size < 2) return vo_nearest(m, v, tau, dt);  // no loop for zero or one circle
    return vo_nearest_sized<0>(m, v, tau, dt);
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
    // The fused kernel (the header): it answers what the path below answers, bit for bit.
    if (a.size() == 2 && b.size() == 2) {
        // Every circle is written by the merge before it is read: raw storage rather than four
        // circles zeroed by their default initialisers, stores the merge would overwrite (C++20
        // creates the Circle objects, an implicit-lifetime type, in the byte array).
        alignas(Circle) std::byte storage[sizeof(Circle) * 4];
        Circle* const mc = std::launder(reinterpret_cast<Circle*>(storage));
        Vec2 mn[4];
        if (tuple_hull_difference_apart(b, a, mc, mn)) {
            VoNearest r;
            if (tuple_sum_vo_outside(mc, mn, v, tau, r)) return r;
            return vo_nearest(CircleHullView{mc, mn, 4}, v, tau, dt);
        }
    }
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
