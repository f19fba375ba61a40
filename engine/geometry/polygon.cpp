#include "matrvo/polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace matrvo {
namespace {

// Error-free transformations (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates", 1997): a + b = s + e and a * b = p + e exactly, barring
// overflow/underflow (shape coordinates are validated to a few kilometres, far from both).
inline void two_sum(double a, double b, double& s, double& e) {
    s = a + b;
    const double bv = s - a;
    const double av = s - bv;
    e = (a - av) + (b - bv);
}
inline void two_product(double a, double b, double& p, double& e) {
    p = a * b;
    e = std::fma(a, b, -p);
}

// Exact sign of a sum of doubles: grow a non-overlapping expansion term by term; its most
// significant non-zero component carries the sign of the exact sum.
template <std::size_t N>
int exact_sum_sign(const std::array<double, N>& terms) {
    std::array<double, N> h{};
    std::size_t len = 0;
    for (const double t : terms) {
        double q = t;
        for (std::size_t i = 0; i < len; ++i) {
            double s = 0.0, e = 0.0;
            two_sum(q, h[i], s, e);
            h[i] = e;
            q = s;
        }
        h[len++] = q;
    }
    for (std::size_t i = len; i-- > 0;) {
        if (h[i] > 0.0) return 1;
        if (h[i] < 0.0) return -1;
    }
    return 0;
}

// cross(b - a, c - a) expanded into six products so that no rounded difference enters:
// bx*cy - bx*ay - ax*cy - by*cx + by*ax + ay*cx (the ax*ay terms cancel).
int orientation_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
    std::array<double, 12> t{};
    const std::array<std::array<double, 3>, 6> prods = {{{b.x(), c.y(), 1.0},
                                                         {b.x(), a.y(), -1.0},
                                                         {a.x(), c.y(), -1.0},
                                                         {b.y(), c.x(), -1.0},
                                                         {b.y(), a.x(), 1.0},
                                                         {a.y(), c.x(), 1.0}}};
    for (std::size_t k = 0; k < prods.size(); ++k) {
        double p = 0.0, e = 0.0;
        two_product(prods[k][0], prods[k][1], p, e);
        t[2 * k] = prods[k][2] * p;
        t[2 * k + 1] = prods[k][2] * e;
    }
    return exact_sum_sign(t);
}

int fold_at(const Vec2& prev, const Vec2& mid, const Vec2& next) {
    // Adjacent edges prev->mid and mid->next overlap beyond their shared vertex when they are
    // collinear and the path turns back (or one of them has zero length).
    if (orientation(prev, mid, next) != 0) return 0;
    return on_segment(prev, mid, next) || on_segment(mid, next, prev) ? 1 : 0;
}

bool edges_adjacent(int i, int j, int n) {
    const int d = std::abs(i - j);
    return d == 1 || d == n - 1;
}

}  // namespace

int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
    const double l = (b.x() - a.x()) * (c.y() - a.y());
    const double r = (b.y() - a.y()) * (c.x() - a.x());
    const double det = l - r;
    // Shewchuk's orient2d error bound (3 + 16 eps) eps |l + r| for the fast estimate; we use
    // |l| + |r| which is never smaller.
    const double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return orientation_exact(a, b, c);
}

double signed_area(const Polygon& poly) {
    const std::size_t n = poly.size();
    if (n < 3) return 0.0;
    // Relative to the first vertex, so that far-away outlines keep their precision.
    const Vec2 o = poly[0];
    double twice = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) twice += cross(poly[i] - o, poly[i + 1] - o);
    return 0.5 * twice;
}

bool is_counter_clockwise(const Polygon& poly) {
    return signed_area(poly) > 0.0;
}

double perimeter(const Polygon& poly) {
    double s = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i)
        s += (poly[(i + 1) % poly.size()] - poly[i]).norm();
    return s;
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
    if (orientation(a, b, p) != 0) return false;
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const int o1 = orientation(a, b, c);
    const int o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a);
    const int o4 = orientation(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

PointLocation locate_point(const Polygon& poly, const Vec2& p) {
    const std::size_t n = poly.size();
    int winding = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % n];
        if (on_segment(a, b, p)) return PointLocation::Boundary;
        // Half-open rule on y so that a ray through a vertex is counted once.
        if (a.y() <= p.y()) {
            if (b.y() > p.y() && orientation(a, b, p) > 0) ++winding;
        } else if (b.y() <= p.y() && orientation(a, b, p) < 0) {
            --winding;
        }
    }
    return winding != 0 ? PointLocation::Inside : PointLocation::Outside;
}

std::optional<EdgePair> find_self_intersection(const Polygon& poly) {
    const int n = static_cast<int>(poly.size());
    if (n < 3) return std::nullopt;
    std::optional<EdgePair> best;
    auto consider = [&best](int i, int j) {
        const EdgePair e{std::min(i, j), std::max(i, j)};
        if (!best || e.first < best->first || (e.first == best->first && e.second < best->second))
            best = e;
    };
    auto vtx = [&](int k) -> const Vec2& {
        return poly[static_cast<std::size_t>(((k % n) + n) % n)];
    };

    // Adjacent edges k-1 and k share vertex k.
    for (int k = 0; k < n; ++k)
        if (fold_at(vtx(k - 1), vtx(k), vtx(k + 1))) consider((k - 1 + n) % n, k);

    // Non-adjacent edges: sweep over x so that only edges with overlapping boxes are tested.
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    auto xmin = [&](int e) { return std::min(vtx(e).x(), vtx(e + 1).x()); };
    auto xmax = [&](int e) { return std::max(vtx(e).x(), vtx(e + 1).x()); };
    std::sort(order.begin(), order.end(),
              [&](int p, int q) { return xmin(p) < xmin(q) || (xmin(p) == xmin(q) && p < q); });
    for (std::size_t s = 0; s < order.size(); ++s) {
        const int i = order[s];
        const double ylo = std::min(vtx(i).y(), vtx(i + 1).y());
        const double yhi = std::max(vtx(i).y(), vtx(i + 1).y());
        for (std::size_t t = s + 1; t < order.size() && xmin(order[t]) <= xmax(i); ++t) {
            const int j = order[t];
            if (edges_adjacent(i, j, n)) continue;
            if (std::max(vtx(j).y(), vtx(j + 1).y()) < ylo) continue;
            if (std::min(vtx(j).y(), vtx(j + 1).y()) > yhi) continue;
            if (segments_intersect(vtx(i), vtx(i + 1), vtx(j), vtx(j + 1))) consider(i, j);
        }
    }
    return best;
}

bool polygons_intersect(const Polygon& a, const Polygon& b) {
    if (a.empty() || b.empty()) return false;
    const Box2 ba = bounding_box(a);
    const Box2 bb = bounding_box(b);
    if (ba.max.x() < bb.min.x() || bb.max.x() < ba.min.x() || ba.max.y() < bb.min.y() ||
        bb.max.y() < ba.min.y())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            if (segments_intersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]))
                return true;
    // No boundary contact: either one contains the other or they are disjoint.
    return contains_point(b, a[0]) || contains_point(a, b[0]);
}

Box2 bounding_box(const std::vector<Vec2>& points) {
    Box2 box;
    if (points.empty()) return box;
    box.min = box.max = points[0];
    for (const Vec2& p : points) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    return box;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
    auto less = [](const Vec2& p, const Vec2& q) {
        return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
    };
    std::sort(pts.begin(), pts.end(), less);
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<Vec2> hull(2 * pts.size());
    std::size_t k = 0;
    for (const Vec2& p : pts) {  // lower chain
        while (k >= 2 && orientation(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, lo = k + 1; i-- > 0;) {  // upper chain
        while (k >= lo && orientation(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
        hull[k++] = pts[i];
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

double diameter(const std::vector<Vec2>& points) {
    // The farthest pair is a pair of hull vertices; outlines have few of them.
    const std::vector<Vec2> hull = convex_hull(points);
    double best2 = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i)
        for (std::size_t j = i + 1; j < hull.size(); ++j)
            best2 = std::max(best2, (hull[i] - hull[j]).squaredNorm());
    return std::sqrt(best2);
}

}  // namespace matrvo
