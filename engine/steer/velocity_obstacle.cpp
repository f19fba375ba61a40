#include "steer/velocity_obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/minkowski.hpp"

namespace matrvo {

namespace {

// Tangent legs of the cone from the origin around M (paper Sec. 4.3). For circle k at distance
// |c| > r, the tangent directions are (L c +- r perp(c)) / |c|^2 with L = sqrt(|c|^2 - r^2).
// When the origin is outside the convex M all directions lie in one open half-plane, so "most
// counter-clockwise" is a total order and the extreme ones are M's legs.
struct Legs {
    Vec2 left_dir, right_dir;    // unit directions
    double left_len, right_len;  // distance from the origin to the tangent points
};

// kSize > 0: the hull has exactly kSize circles (loops unrolled for the small sums of the hot
// path); 0: any size.
template <int kSize>
bool cone_legs(const CircleHullView& m, Legs& legs) {
    const int size = kSize > 0 ? kSize : m.size;
    // Unnormalised tangent directions (length |c|^2) are compared by the sign of their cross
    // product; only the two winners are normalised.
    Vec2 left_raw = Vec2::Zero(), right_raw = Vec2::Zero();
    double left_d2 = 1.0, right_d2 = 1.0;
    double scale = 0.0;  // an upper bound of |c| + r suffices for the verification's tolerance
    for (int k = 0; k < size; ++k) {
        const Vec2& c = m.circle[k].c;
        const double r = m.circle[k].r;
        scale = std::max(scale, std::abs(c.x()) + std::abs(c.y()) + r);
        const double d2 = c.squaredNorm();
        const double l2 = d2 - r * r;
        if (!(l2 > 0.0)) return false;  // the origin is inside circle k
        const double len = std::sqrt(l2);
        const Vec2 left = len * c + r * perp(c);
        const Vec2 right = len * c - r * perp(c);
        if (k == 0 || cross(left_raw, left) > 0.0) {
            left_raw = left;
            left_d2 = d2;
            legs.left_len = len;
        }
        if (k == 0 || cross(right_raw, right) < 0.0) {
            right_raw = right;
            right_d2 = d2;
            legs.right_len = len;
        }
    }
    legs.left_dir = left_raw * (1.0 / left_d2);  // one division per leg, not per component
    legs.right_dir = right_raw * (1.0 / right_d2);
    // Verify: every circle lies right of the left leg and left of the right leg, and the cone is
    // narrower than pi. This fails whenever the origin is inside M (no line through it separates).
    const double tol = 1e-12 * scale;
    const Vec2 nl = perp(legs.left_dir), nr = -perp(legs.right_dir);
    for (int k = 0; k < size; ++k) {
        const Circle& c = m.circle[k];
        if (c.c.dot(nl) + c.r > tol || c.c.dot(nr) + c.r > tol) return false;
    }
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
Best nearest_on_cone(const CircleHullView& m, const Legs& legs, const Vec2& p) {
    const int size = kSize > 0 ? kSize : m.size;
    Best best;
    // Legs: rays from the tangent points outward.
    const double sl = std::max(p.dot(legs.left_dir), legs.left_len);
    take(best, p, sl * legs.left_dir, perp(legs.left_dir));
    const double sr = std::max(p.dot(legs.right_dir), legs.right_len);
    take(best, p, sr * legs.right_dir, -perp(legs.right_dir));
    // p beyond a leg's line (the VO lies on the other side: h(n_leg) <= 0) and past its tangent
    // point: the foot on that leg is the nearest point of the whole convex VO, so no front-face
    // candidate can be closer. Common for neighbours passing beside each other.
    if ((cross(legs.left_dir, p) > 0.0 && p.dot(legs.left_dir) >= legs.left_len) ||
        (cross(p, legs.right_dir) > 0.0 && p.dot(legs.right_dir) >= legs.right_len))
        return best;
    // Front face: the visible boundary of M (outward normal n with h(n) < 0). An arc's visible
    // part ends at a tangent point (a leg's start) or at a segment end, both candidates already.
    for (int k = 0; k < size; ++k) {
        const Circle& c = m.circle[k];
        const Vec2 d = p - c.c;
        // The arc point c + r d / |d| is visible only if c . d < -r |d|, so c . d < 0 first
        // (cheap, and it rejects the back half of M); the ownership test needs only signs, so
        // the square root is taken for candidates only.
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
        if (size == 1) break;
        const Vec2& n = m.normal[k];
        if (c.c.dot(n) + c.r >= 0.0) continue;  // segment not visible from the origin
        const Circle& c2 = m.circle[k + 1 == size ? 0 : k + 1];
        const Vec2 a = c.c + c.r * n;
        const Vec2 ab = c2.c + c2.r * n - a;
        const double l2 = ab.squaredNorm();
        const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        take(best, p, a + t * ab, n);
    }
    return best;
}

}  // namespace

VoNearest vo_nearest(const CircleHullView& m, const Vec2& v, double tau, double dt) {
    VoNearest r;
    Legs legs{};
    if (m.size == 0) return r;
    bool outside = false;
    switch (m.size) {
        case 1:
            outside = cone_legs<1>(m, legs);
            break;
        case 2:
            outside = cone_legs<2>(m, legs);
            break;
        case 3:
            outside = cone_legs<3>(m, legs);
            break;
        case 4:
            outside = cone_legs<4>(m, legs);
            break;
        default:
            outside = cone_legs<0>(m, legs);
            break;
    }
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
    Best b;
    switch (m.size) {
        case 1:
            b = nearest_on_cone<1>(m, legs, p);
            break;
        case 2:
            b = nearest_on_cone<2>(m, legs, p);
            break;
        case 3:
            b = nearest_on_cone<3>(m, legs, p);
            break;
        case 4:
            b = nearest_on_cone<4>(m, legs, p);
            break;
        default:
            b = nearest_on_cone<0>(m, legs, p);
            break;
    }
    r.u = b.q / tau - v;
    r.normal = b.n;
    r.inside = (p - b.q).dot(b.n) <= 0.0;
    return r;
}

VoNearest disc_vo_nearest(const Vec2& c, double r, const Vec2& v, double tau, double dt) {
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

HalfPlane hull_half_plane(const CircleHullView& m, const VoQuery& q) {
    return half_plane_from(q.v_a, vo_nearest(m, q.v_a - q.v_b, q.tau, q.dt), q.share);
}

HalfPlane disc_pair_half_plane(const Circle& a, const Circle& b, const VoQuery& q) {
    return half_plane_from(q.v_a, disc_vo_nearest(b.c - a.c, a.r + b.r, q.v_a - q.v_b, q.tau, q.dt),
                           q.share);
}

HalfPlane tuple_pair_half_plane(const Circle& a0, const Circle& a1, const Circle& b0,
                                const Circle& b1, const VoQuery& q) {
    TupleSum m;
    tuple_minkowski_difference(b0, b1, a0, a1, m);
    return hull_half_plane(m.view(), q);
}

HalfPlane tuple_hull_pair_half_plane(const TupleHull& a, const TupleHull& b, const VoQuery& q) {
    TupleSum m;
    tuple_hull_difference(b, a, m);
    return hull_half_plane(m.view(), q);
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
