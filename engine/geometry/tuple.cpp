#include "matrvo/tuple.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace matrvo {
namespace {

// A tuple in its own frame: c1 at the origin, c2 at (d, 0) along u. The outer tangent lines have
// unit normals (s, +-k) in that frame with s = (r1 - r2) / d and k = sqrt(1 - s^2).
struct TupleFrame {
    bool disc = false;  // one disc contains the other: the tuple is `big`
    Circle big;
    Vec2 c1 = Vec2::Zero();
    Vec2 u = Vec2::UnitX();
    double r1 = 0, r2 = 0, d = 0, s = 0, k = 0;
};

TupleFrame frame_of(const Tuple& t) {
    TupleFrame f;
    const Vec2 dc = t.b.c - t.a.c;
    const double d = dc.norm();
    if (d + std::min(t.a.r, t.b.r) <= std::max(t.a.r, t.b.r) || d == 0.0) {
        f.disc = true;
        f.big = t.a.r >= t.b.r ? t.a : t.b;
        return f;
    }
    f.c1 = t.a.c;
    f.u = dc / d;
    f.r1 = t.a.r;
    f.r2 = t.b.r;
    f.d = d;
    f.s = (t.a.r - t.b.r) / d;
    f.k = std::sqrt(std::max(0.0, 1.0 - f.s * f.s));
    return f;
}

// Parameter interval of p + s (q - p), s in [0, 1], inside the disc.
std::optional<Interval> disc_interval(const Circle& c, const Vec2& p, const Vec2& dir) {
    const Vec2 m = p - c.c;
    const double a = dir.squaredNorm();
    const double b = m.dot(dir);
    const double cc = m.squaredNorm() - c.r * c.r;
    const double disc = b * b - a * cc;
    if (disc < 0.0 || a == 0.0) return std::nullopt;
    const double sq = std::sqrt(disc);
    // Numerically stable roots.
    const double qv = -(b + std::copysign(sq, b));
    double s0, s1;
    if (qv == 0.0) {
        s0 = s1 = 0.0;
    } else {
        s0 = qv / a;
        s1 = cc / qv;
    }
    if (s0 > s1) std::swap(s0, s1);
    const double lo = std::max(0.0, s0), hi = std::min(1.0, s1);
    if (lo > hi) return std::nullopt;
    return Interval{lo, hi};
}

// Counter-clockwise tangent quadrilateral of a non-disc tuple.
std::array<Vec2, 4> tangent_quad(const TangentPoints& tp) {
    std::array<Vec2, 4> q = {tp.a1, tp.b1, tp.b2, tp.a2};
    double area2 = 0.0;
    for (int i = 0; i < 4; ++i) area2 += cross(q[i], q[(i + 1) % 4]);
    if (area2 < 0.0) std::swap(q[1], q[3]);
    return q;
}

std::optional<Interval> quad_interval(const std::array<Vec2, 4>& q, const Vec2& p,
                                      const Vec2& dir) {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 4; ++i) {
        const Vec2 e = q[(i + 1) % 4] - q[i];
        // Inside is left of each edge: f(s) = cross(e, p - q_i) + s cross(e, dir) >= 0.
        const double f0 = cross(e, p - q[i]);
        const double fd = cross(e, dir);
        if (fd == 0.0) {
            if (f0 < 0.0) return std::nullopt;
            continue;
        }
        const double sr = -f0 / fd;
        if (fd > 0.0)
            lo = std::max(lo, sr);
        else
            hi = std::min(hi, sr);
        if (lo > hi) return std::nullopt;
    }
    return Interval{lo, hi};
}

Tuple inflated(const Tuple& t, double tol) {
    Tuple o = t;
    o.a.r += tol;
    o.b.r += tol;
    return o;
}

}  // namespace

double tuple_signed_distance(const Tuple& t, const Vec2& p) {
    const TupleFrame f = frame_of(t);
    if (f.disc) return (p - f.big.c).norm() - f.big.r;
    const Vec2 rel = p - f.c1;
    const double x = rel.dot(f.u);
    const double y = std::abs(cross(f.u, rel));
    // Position along the tangent segment from the tangent point on disc 1 (lambda = 0) to the
    // one on disc 2 (lambda = d k): decides which boundary piece is nearest.
    const double lambda = x * f.k - y * f.s;
    if (lambda < 0.0) return std::hypot(x, y) - f.r1;
    if (lambda > f.d * f.k) return std::hypot(x - f.d, y) - f.r2;
    return x * f.s + y * f.k - f.r1;
}

double tuple_area(const Tuple& t) {
    const TupleFrame f = frame_of(t);
    if (f.disc) return std::numbers::pi * f.big.r * f.big.r;
    // Two sectors (angles pi + 2 alpha and pi - 2 alpha) plus two right trapezoids between the
    // centres and the tangent points (parallel sides r1, r2, height = tangent length d k).
    const double alpha = std::asin(std::clamp(f.s, -1.0, 1.0));
    const double pi = std::numbers::pi;
    return 0.5 * ((pi + 2 * alpha) * f.r1 * f.r1 + (pi - 2 * alpha) * f.r2 * f.r2) +
           f.d * f.k * (f.r1 + f.r2);
}

std::optional<TangentPoints> tuple_tangent_points(const Tuple& t) {
    const TupleFrame f = frame_of(t);
    if (f.disc) return std::nullopt;
    const Vec2 n1 = f.s * f.u + f.k * perp(f.u);
    const Vec2 n2 = f.s * f.u - f.k * perp(f.u);
    return TangentPoints{t.a.c + f.r1 * n1, t.b.c + f.r2 * n1, t.a.c + f.r1 * n2,
                         t.b.c + f.r2 * n2};
}

std::optional<Interval> tuple_segment_interval(const Tuple& t0, const Vec2& p, const Vec2& q,
                                               double tol) {
    // {x : dist(x, tuple) <= tol} is the tuple of the inflated discs.
    const Tuple t = inflated(t0, tol);
    const Vec2 dir = q - p;
    if (dir.squaredNorm() == 0.0) {
        if (tuple_signed_distance(t, p) <= 0.0) return Interval{0.0, 1.0};
        return std::nullopt;
    }
    std::optional<Interval> out;
    auto merge = [&out](const std::optional<Interval>& iv) {
        if (!iv) return;
        if (!out)
            out = iv;
        else
            out = Interval{std::min(out->lo, iv->lo), std::max(out->hi, iv->hi)};
    };
    merge(disc_interval(t.a, p, dir));
    merge(disc_interval(t.b, p, dir));
    if (const auto tp = tuple_tangent_points(t)) merge(quad_interval(tangent_quad(*tp), p, dir));
    return out;
}

bool tuples_cover_segment(std::span<const Tuple> tuples, const Vec2& p, const Vec2& q, double tol) {
    // Small fixed buffer on the stack for the common case; falls back to a vector.
    std::vector<Interval> ivs;
    ivs.reserve(tuples.size());
    for (const Tuple& t : tuples) {
        if (auto iv = tuple_segment_interval(t, p, q, tol)) {
            if (iv->lo <= 0.0 && iv->hi >= 1.0) return true;
            ivs.push_back(*iv);
        }
    }
    std::sort(ivs.begin(), ivs.end(),
              [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
    double reach = 0.0;
    for (const Interval& iv : ivs) {
        if (iv.lo > reach) return false;
        reach = std::max(reach, iv.hi);
        if (reach >= 1.0) return true;
    }
    return false;
}

bool tuples_cover_boundary(std::span<const Tuple> tuples, const Polygon& poly, double tol) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
        if (!tuples_cover_segment(tuples, poly[i], poly[(i + 1) % poly.size()], tol)) return false;
    }
    return true;
}

Vec2 tuple_outward_normal(const Tuple& t, const Vec2& p) {
    const TupleFrame f = frame_of(t);
    if (f.disc) {
        const Vec2 d = p - f.big.c;
        return d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2::UnitX();
    }
    const Vec2 rel = p - f.c1;
    const double x = rel.dot(f.u);
    const double yr = cross(f.u, rel);
    const double y = std::abs(yr);
    const double lambda = x * f.k - y * f.s;
    Vec2 local;
    if (lambda < 0.0)
        local = Vec2(x, y);
    else if (lambda > f.d * f.k)
        local = Vec2(x - f.d, y);
    else
        local = Vec2(f.s, f.k);
    if (local.norm() == 0.0) local = Vec2(-1.0, 0.0);
    local.normalize();
    if (yr < 0.0) local.y() = -local.y();
    return local.x() * f.u + local.y() * perp(f.u);
}

namespace {

// Boundary pieces as full circles and full tangent lines (point + unit direction).
void boundary_supports(const Tuple& t, std::vector<Circle>& circles,
                       std::vector<std::array<Vec2, 2>>& lines) {
    circles.clear();
    lines.clear();
    const TupleFrame f = frame_of(t);
    if (f.disc) {
        circles.push_back(f.big);
        return;
    }
    circles.push_back(t.a);
    circles.push_back(t.b);
    const auto tp = tuple_tangent_points(t);
    for (const auto& [p, q] : {std::pair{tp->a1, tp->b1}, std::pair{tp->a2, tp->b2}}) {
        if ((q - p).norm() > 0.0) lines.push_back({p, (q - p).normalized()});
    }
}

void circle_circle(const Circle& a, const Circle& b, std::vector<Vec2>& out) {
    const Vec2 d = b.c - a.c;
    const double dist = d.norm();
    if (dist == 0.0 || dist > a.r + b.r || dist < std::abs(a.r - b.r)) return;
    const double x = (dist * dist + a.r * a.r - b.r * b.r) / (2 * dist);
    const double h = std::sqrt(std::max(0.0, a.r * a.r - x * x));
    const Vec2 u = d / dist;
    out.push_back(a.c + x * u + h * perp(u));
    out.push_back(a.c + x * u - h * perp(u));
}

void circle_line(const Circle& c, const std::array<Vec2, 2>& l, std::vector<Vec2>& out) {
    const Vec2 m = l[0] - c.c;
    const double b = m.dot(l[1]);
    const double disc = b * b - (m.squaredNorm() - c.r * c.r);
    if (disc < 0.0) return;
    const double s = std::sqrt(disc);
    out.push_back(l[0] + (-b + s) * l[1]);
    out.push_back(l[0] + (-b - s) * l[1]);
}

void line_line(const std::array<Vec2, 2>& a, const std::array<Vec2, 2>& b, std::vector<Vec2>& out) {
    const double den = cross(a[1], b[1]);
    if (den == 0.0) return;
    out.push_back(a[0] + (cross(b[0] - a[0], b[1]) / den) * a[1]);
}

}  // namespace

std::vector<Vec2> tuple_boundary_crossings(const Tuple& a, const Tuple& b) {
    std::vector<Circle> ca, cb;
    std::vector<std::array<Vec2, 2>> la, lb;
    boundary_supports(a, ca, la);
    boundary_supports(b, cb, lb);
    std::vector<Vec2> cand;
    for (const Circle& x : ca) {
        for (const Circle& y : cb) circle_circle(x, y, cand);
        for (const auto& l : lb) circle_line(x, l, cand);
    }
    for (const auto& l : la) {
        for (const Circle& y : cb) circle_line(y, l, cand);
        for (const auto& m : lb) line_line(l, m, cand);
    }
    double scale = 0.0;
    for (const Circle* c : {&a.a, &a.b, &b.a, &b.b}) scale = std::max(scale, c->c.norm() + c->r);
    const double tol = 1e-9 * std::max(scale, 1e-300);
    std::vector<Vec2> out;
    for (const Vec2& p : cand) {
        if (std::abs(tuple_signed_distance(a, p)) <= tol &&
            std::abs(tuple_signed_distance(b, p)) <= tol)
            out.push_back(p);
    }
    return out;
}

double tuple_min_radius(const Vec2& c, const Circle& other, const Vec2& p) {
    const Vec2 q = p - other.c;
    const double dist = q.norm();
    if (dist <= other.r) return 0.0;
    // Already inside the cone from the bare centre: the constraint r >= 0 is the active one.
    if (tuple_signed_distance(Tuple{Circle{c, 0.0}, other}, p) <= 0.0) return 0.0;
    double best = (p - c).norm();
    // The two tangent lines from p to `other`: outward normals n with n . q = other.r.
    const Vec2 qh = q / dist;
    const double cs = other.r / dist;
    const double sn = std::sqrt(std::max(0.0, 1.0 - cs * cs));
    for (int side = -1; side <= 1; side += 2) {
        const Vec2 n = cs * qh + side * sn * perp(qh);
        const double h = n.dot(p - c);  // distance of c from the line, on the tuple's side
        if (h < 0.0 || h >= best) continue;
        const Vec2 tn = other.c + other.r * n;  // tangent point on `other`
        const Vec2 tc = c + h * n;              // tangent point on the new disc
        // p must lie between the two tangent points on the line.
        if ((p - tn).dot(p - tc) <= 0.0) best = h;
    }
    return best;
}

double tuples_union_area(std::span<const Tuple> tuples, int rows) {
    if (tuples.empty() || rows <= 0) return 0.0;
    double ylo = INFINITY, yhi = -INFINITY;
    for (const Tuple& t : tuples) {
        for (const Circle* c : {&t.a, &t.b}) {
            ylo = std::min(ylo, c->c.y() - c->r);
            yhi = std::max(yhi, c->c.y() + c->r);
        }
    }
    struct Prepared {
        TupleFrame f;
        Tuple t;
        std::array<Vec2, 4> quad;
    };
    std::vector<Prepared> prep;
    prep.reserve(tuples.size());
    for (const Tuple& t : tuples) {
        Prepared p{frame_of(t), t, {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()}};
        if (const auto tp = tuple_tangent_points(t)) p.quad = tangent_quad(*tp);
        prep.push_back(p);
    }
    std::vector<Interval> ivs;
    ivs.reserve(tuples.size());
    const double h = (yhi - ylo) / rows;
    double total = 0.0;
    for (int row = 0; row < rows; ++row) {
        const double y = ylo + (row + 0.5) * h;
        ivs.clear();
        for (const Prepared& p : prep) {
            double lo = INFINITY, hi = -INFINITY;
            auto disc = [&](const Circle& c) {
                const double dy = y - c.c.y();
                const double w2 = c.r * c.r - dy * dy;
                if (w2 < 0.0) return;
                const double w = std::sqrt(w2);
                lo = std::min(lo, c.c.x() - w);
                hi = std::max(hi, c.c.x() + w);
            };
            if (p.f.disc) {
                disc(p.f.big);
            } else {
                disc(p.t.a);
                disc(p.t.b);
                for (int i = 0; i < 4; ++i) {
                    const Vec2& e0 = p.quad[i];
                    const Vec2& e1 = p.quad[(i + 1) % 4];
                    if ((e0.y() - y) * (e1.y() - y) > 0.0 || e0.y() == e1.y()) continue;
                    const double x = e0.x() + (y - e0.y()) / (e1.y() - e0.y()) * (e1.x() - e0.x());
                    lo = std::min(lo, x);
                    hi = std::max(hi, x);
                }
            }
            if (lo <= hi) ivs.push_back({lo, hi});
        }
        std::sort(ivs.begin(), ivs.end(),
                  [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
        double run_lo = 0.0, run_hi = -INFINITY, len = 0.0;
        for (const Interval& iv : ivs) {
            if (iv.lo > run_hi) {
                if (run_hi > run_lo) len += run_hi - run_lo;
                run_lo = iv.lo;
                run_hi = iv.hi;
            } else {
                run_hi = std::max(run_hi, iv.hi);
            }
        }
        if (run_hi > run_lo) len += run_hi - run_lo;
        total += len * h;
    }
    return total;
}

}  // namespace matrvo
