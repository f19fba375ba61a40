#include "matrvo/exact_contact.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace matrvo {
namespace {

constexpr int kMaxDiff = kMaxConvexVertices * kMaxConvexVertices;

// Andrew's monotone chain on a small fixed buffer; collinear points are dropped. Returns the
// hull size; the hull is written CCW to `hull`.
int convex_hull(std::array<Vec2, kMaxDiff>& pts, int n, std::array<Vec2, 2 * kMaxDiff>& hull) {
    std::sort(pts.begin(), pts.begin() + n, [](const Vec2& p, const Vec2& q) {
        return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
    });
    int k = 0;
    for (int i = 0; i < n; ++i) {
        while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
        hull[k++] = pts[i];
    }
    for (int i = n - 2, lo = k + 1; i >= 0; --i) {
        while (k >= lo && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
        hull[k++] = pts[i];
    }
    return std::max(1, k - 1);
}

double min_proj(const Polygon& p, const Vec2& n) {
    double m = std::numeric_limits<double>::infinity();
    for (const Vec2& v : p) m = std::min(m, n.dot(v));
    return m;
}

// Best separation of b from a along a's outward edge normals (not normalised by length would
// bias the max, so normals are unit).
double edge_separation(const Polygon& a, const Polygon& b) {
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, n = a.size(); i < n; ++i) {
        const Vec2 e = a[(i + 1) % n] - a[i];
        const double len = e.norm();
        if (len == 0.0) continue;
        const Vec2 normal(e.y() / len, -e.x() / len);  // outward for CCW
        best = std::max(best, min_proj(b, normal) - normal.dot(a[i]));
    }
    return best;
}

}  // namespace

void place_pieces(std::span<const Polygon> local, const Pose& pose, std::vector<Polygon>& out) {
    out.resize(local.size());
    const double cs = std::cos(pose.angle), sn = std::sin(pose.angle);
    for (std::size_t k = 0; k < local.size(); ++k) {
        out[k].resize(local[k].size());
        for (std::size_t i = 0; i < local[k].size(); ++i)
            out[k][i] = pose.position + rotate(local[k][i], cs, sn);
    }
}

double convex_separation(const Polygon& a, const Polygon& b) {
    return std::max(edge_separation(a, b), edge_separation(b, a));
}

bool convex_overlap(const Polygon& a, const Polygon& b) {
    return convex_separation(a, b) <= 0.0;
}

double convex_time_of_impact(const Polygon& a, const Polygon& b, const Vec2& d) {
    assert(a.size() <= kMaxConvexVertices && b.size() <= kMaxConvexVertices);
    // a + t d meets b  <=>  t d lies in M = b (-) a = {q - p}. M is the hull of vertex differences.
    std::array<Vec2, kMaxDiff> pts;
    int n = 0;
    for (const Vec2& q : b)
        for (const Vec2& p : a) pts[n++] = q - p;
    std::array<Vec2, 2 * kMaxDiff> hull;
    const int h = convex_hull(pts, n, hull);
    if (h < 3) return kNoImpact;  // degenerate input
    // Cyrus-Beck clipping of the segment {t d : t in [0,1]} against the half-planes of M.
    double t_enter = 0.0, t_exit = 1.0;
    for (int i = 0; i < h; ++i) {
        const Vec2& p0 = hull[i];
        const Vec2& p1 = hull[(i + 1) % h];
        const Vec2 e = p1 - p0;
        const Vec2 normal(e.y(), -e.x());  // outward, unnormalised: only signs and ratios matter
        const double offset = normal.dot(p0);  // inside: normal.x <= offset
        const double den = normal.dot(d);
        if (den == 0.0) {
            if (offset < 0.0) return kNoImpact;  // origin outside this edge, moving parallel
        } else if (den > 0.0) {
            t_exit = std::min(t_exit, offset / den);
        } else {
            t_enter = std::max(t_enter, offset / den);
        }
        if (t_enter > t_exit) return kNoImpact;
    }
    return t_enter;
}

bool outlines_overlap(std::span<const Polygon> a, std::span<const Polygon> b) {
    for (const Polygon& pa : a)
        for (const Polygon& pb : b)
            if (convex_overlap(pa, pb)) return true;
    return false;
}

double outlines_time_of_impact(std::span<const Polygon> a, std::span<const Polygon> b,
                               const Vec2& d) {
    double best = kNoImpact;
    for (const Polygon& pa : a)
        for (const Polygon& pb : b) best = std::min(best, convex_time_of_impact(pa, pb, d));
    return best;
}

bool outlines_collide_within(std::span<const Polygon> a, const Vec2& va, std::span<const Polygon> b,
                             const Vec2& vb, double tau) {
    return outlines_time_of_impact(a, b, (va - vb) * tau) <= 1.0;
}

}  // namespace matrvo
