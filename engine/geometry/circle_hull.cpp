#include "geometry/circle_hull.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace matrvo {

double CircleHullView::support(const Vec2& n) const {
    double h = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < size; ++k) h = std::max(h, circle[k].c.dot(n) + circle[k].r);
    return h;
}

Vec2 outer_tangent_normal(const Circle& a, const Circle& b) {
    const Vec2 d = b.c - a.c;
    const double len = d.norm();
    const Vec2 dir = d / len;
    // n . d = r_a - r_b makes both circles touch the same supporting line; the perpendicular part
    // points to the right of a -> b, which is outward for a counter-clockwise boundary.
    const double s = std::clamp((a.r - b.r) / len, -1.0, 1.0);
    const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
    return s * dir + c * Vec2(dir.y(), -dir.x());
}

namespace {

// Bisector of circle k's normal interval (for a query point at its centre).
Vec2 interval_bisector(const Vec2& a, const Vec2& b) {
    Vec2 m = a + b;
    const double len = m.norm();
    if (len < 1e-12) return perp(a);
    m /= len;
    const double ab = cross(a, b);
    return (ab > 0.0 || (ab == 0.0 && a.dot(b) > 0.0)) ? m : Vec2(-m);
}

struct Candidate {
    double dist = std::numeric_limits<double>::infinity();
    Vec2 point = Vec2::Zero();
    Vec2 normal = Vec2::UnitX();
};

// Keeps the nearest candidate. Ties (the same point reached from two elements, e.g. both sides
// of a zero-width hull) keep the normal that faces p most, which is the right sign outside and
// harmless inside, where every supporting normal faces away from p.
void consider(Candidate& best, const Vec2& p, const Vec2& q, const Vec2& n) {
    const double d = (p - q).squaredNorm();
    const double tie = 1e-24 + 1e-12 * d;
    if (!(best.dist < std::numeric_limits<double>::infinity()) || d < best.dist - tie) {
        best = {d, q, n};
    } else if (d <= best.dist + tie && (p - q).dot(n) > (p - best.point).dot(best.normal)) {
        best = {std::min(d, best.dist), q, n};
    }
}

}  // namespace

BoundaryPoint nearest_boundary_point(const CircleHullView& hull, const Vec2& p) {
    Candidate best;
    if (hull.size == 1) {
        const Circle& c = hull.circle[0];
        const Vec2 d = p - c.c;
        const double len = d.norm();
        const Vec2 dir = len > 0.0 ? Vec2(d / len) : Vec2(Vec2::UnitX());
        return {c.c + c.r * dir, dir, len <= c.r};
    }
    for (int k = 0; k < hull.size; ++k) {
        const Circle& c = hull.circle[k];
        const Vec2& n_in = hull.normal[k == 0 ? hull.size - 1 : k - 1];
        const Vec2& n_out = hull.normal[k];
        // Arc of circle k: the nearest point lies along p - c when that direction is one of the
        // circle's own outward normals; otherwise an arc end, which is also a segment end.
        const Vec2 d = p - c.c;
        const double len = d.norm();
        if (len > 1e-300) {
            const Vec2 dir = d / len;
            if (in_normal_interval(dir, n_in, n_out)) consider(best, p, c.c + c.r * dir, dir);
        } else if (c.r > 0.0) {
            const Vec2 dir = interval_bisector(n_in, n_out);
            consider(best, p, c.c + c.r * dir, dir);
        }
        // Tangent segment from circle k to circle k+1.
        const Circle& c2 = hull.circle[k + 1 == hull.size ? 0 : k + 1];
        const Vec2 a = c.c + c.r * n_out;
        const Vec2 b = c2.c + c2.r * n_out;
        const Vec2 ab = b - a;
        const double l2 = ab.squaredNorm();
        const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        consider(best, p, a + t * ab, n_out);
    }
    return {best.point, best.normal, (p - best.point).dot(best.normal) <= 0.0};
}

double signed_distance(const CircleHullView& hull, const Vec2& p) {
    const BoundaryPoint b = nearest_boundary_point(hull, p);
    const double d = (p - b.point).norm();
    return b.inside ? -d : d;
}

void disc_hull(const Circle& a, TupleHull& out) {
    out.clear();
    out.push(a, Vec2::UnitX());
}

void tuple_hull(const Circle& a, const Circle& b, TupleHull& out) {
    out.clear();
    const double d = (b.c - a.c).norm();
    if (d <= std::abs(a.r - b.r)) {  // one circle contains the other
        out.push(a.r >= b.r ? a : b, Vec2::UnitX());
        return;
    }
    // Both tangents at once (the hot path of tuple-pair sums): n = s dir +- c right(dir) with
    // s = (r_a - r_b) / |d|, as in outer_tangent_normal.
    const Vec2 dir = (b.c - a.c) / d;
    const double sn = std::clamp((a.r - b.r) / d, -1.0, 1.0);
    const double cs = std::sqrt(std::max(0.0, 1.0 - sn * sn));
    const Vec2 right(dir.y(), -dir.x());
    out.push(a, sn * dir + cs * right);
    out.push(b, sn * dir - cs * right);
}

void segment_hull(const Vec2& p, const Vec2& q, double r, TupleHull& out) {
    tuple_hull(Circle{p, r}, Circle{q, r}, out);
}

bool convex_polygon_hull(std::span<const Vec2> v, double r, CircleHull& out) {
    out.clear();
    const int n = static_cast<int>(v.size());
    if (n == 0) return false;
    // Keep strictly convex corners only: a collinear or repeated vertex owns no normal.
    for (int k = 0; k < n; ++k) {
        const Vec2& prev = v[(k + n - 1) % n];
        const Vec2& next = v[(k + 1) % n];
        if (cross(v[k] - prev, next - v[k]) <= 0.0) continue;
        if (out.size() == out.kCapacity) {
            out.clear();
            return false;
        }
        out.push(Circle{v[k], r}, Vec2::Zero());
    }
    if (out.size() < 2) {
        // Degenerate outline (a point or a segment): fall back to the general hull.
        std::vector<Circle> cs;
        for (const Vec2& p : v) cs.push_back({p, r});
        return circle_hull(cs, out);
    }
    for (int k = 0; k < out.size(); ++k) {
        const Vec2 e = (out.circle((k + 1) % out.size()).c - out.circle(k).c).normalized();
        out.set_normal(k, Vec2(e.y(), -e.x()));
    }
    return true;
}

bool circle_hull(std::span<const Circle> in, CircleHull& out) {
    out.clear();
    std::vector<Circle> cs;
    cs.reserve(in.size());
    for (const Circle& c : in) {
        if (!std::isfinite(c.c.x()) || !std::isfinite(c.c.y()) || !std::isfinite(c.r) || c.r < 0.0)
            return false;
    }
    // Drop circles contained in another (identical circles: keep the first).
    for (size_t i = 0; i < in.size(); ++i) {
        bool contained = false;
        for (size_t j = 0; j < in.size() && !contained; ++j) {
            if (i == j) continue;
            const double d = (in[i].c - in[j].c).norm();
            const bool inside = d + in[i].r <= in[j].r;
            const bool same = d == 0.0 && in[i].r == in[j].r;
            contained = same ? j < i : inside;
        }
        if (!contained) cs.push_back(in[i]);
    }
    if (cs.empty()) return false;
    if (cs.size() == 1) {
        out.push(cs[0], Vec2::UnitX());
        return true;
    }
    // Gift wrapping over supporting lines: from the current circle and normal, the next boundary
    // circle is the one whose outer tangent turns the normal least (counter-clockwise).
    const Vec2 n0 = Vec2::UnitX();
    size_t start = 0;
    for (size_t k = 1; k < cs.size(); ++k) {
        const double hk = cs[k].c.x() + cs[k].r, hs = cs[start].c.x() + cs[start].r;
        if (hk > hs || (hk == hs && cs[k].c.y() < cs[start].c.y())) start = k;
    }
    size_t cur = start;
    Vec2 normal = n0;
    double turned = 0.0;  // pseudo-angle turned so far, 4 = full turn
    for (int guard = 0; guard <= 2 * CircleHull::kCapacity; ++guard) {
        size_t best = cur;
        double best_turn = std::numeric_limits<double>::infinity();
        double best_len = -1.0;
        Vec2 best_n = normal;
        for (size_t j = 0; j < cs.size(); ++j) {
            if (j == cur) continue;
            const Vec2 nj = outer_tangent_normal(cs[cur], cs[j]);
            double turn = ccw_pseudo_angle(normal, nj);
            if (turn > 4.0 - 1e-12) turn = 0.0;
            const double len = (cs[j].c - cs[cur].c).squaredNorm();
            if (turn < best_turn - 1e-12 ||
                (std::abs(turn - best_turn) <= 1e-12 && len > best_len)) {
                best = j;
                best_turn = turn;
                best_len = len;
                best_n = nj;
            }
        }
        // Back at the start after a full turn: the hull is closed. The pseudo-angle is not
        // additive, so compare the true accumulated angle.
        const double step = std::atan2(cross(normal, best_n), normal.dot(best_n));
        const double step_pos = step < -1e-12 ? step + 2.0 * kPi : std::max(step, 0.0);
        if (turned + step_pos >= 2.0 * kPi - 1e-9 && cur == start && guard > 0) return true;
        if (out.size() == out.kCapacity) break;
        out.push(cs[cur], best_n);
        turned += step_pos;
        normal = best_n;
        cur = best;
    }
    out.clear();
    return false;
}

}  // namespace matrvo
