#include "geometry/convex_decomposition.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <list>
#include <stdexcept>

namespace matrvo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Partition_traits_2<K>;
using CgalPolygon = Traits::Polygon_2;

// Optimal partition is O(n^4); beyond this size Hertel-Mehlhorn (at most 4x optimal) is used.
constexpr std::size_t kOptimalLimit = 64;

// Removes vertices whose two edges are collinear (|cross| tiny relative to the edge lengths).
Polygon drop_collinear(const Polygon& p) {
    Polygon out;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = p[(i + n - 1) % n];
        const Vec2& b = p[i];
        const Vec2& c = p[(i + 1) % n];
        const double scale = (b - a).norm() * (c - b).norm();
        if (std::abs(cross(b - a, c - b)) > 1e-12 * scale) out.push_back(b);
    }
    return out;
}

}  // namespace

double piece_signed_area(const Polygon& p) {
    double a = 0.0;
    for (std::size_t i = 0, n = p.size(); i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
    return 0.5 * a;
}

bool is_convex_piece(const Polygon& p, double eps) {
    const std::size_t n = p.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e0 = p[(i + 1) % n] - p[i];
        const Vec2 e1 = p[(i + 2) % n] - p[(i + 1) % n];
        if (cross(e0, e1) < -eps * e0.norm() * e1.norm()) return false;
    }
    return piece_signed_area(p) > 0.0;
}

std::vector<Polygon> split_convex(const Polygon& convex, int max_vertices) {
    // A fan from vertex 0: each piece takes vertex 0 plus a run of consecutive vertices; every
    // piece is a sub-polygon of a convex polygon, hence convex, and consecutive pieces share one
    // diagonal, so the union is the whole polygon.
    std::vector<Polygon> out;
    const int n = static_cast<int>(convex.size());
    if (n <= max_vertices) {
        out.push_back(convex);
        return out;
    }
    int start = 1;
    while (start < n - 1) {
        const int end = std::min(n - 1, start + max_vertices - 2);
        Polygon piece{convex[0]};
        for (int i = start; i <= end; ++i) piece.push_back(convex[static_cast<std::size_t>(i)]);
        out.push_back(std::move(piece));
        start = end;
    }
    return out;
}

std::vector<Polygon> convex_decomposition(const Polygon& outline, int max_vertices) {
    if (max_vertices < 3) throw std::invalid_argument("convex_decomposition: max_vertices < 3");
    Polygon ccw = drop_collinear(outline);
    if (ccw.size() < 3) throw std::invalid_argument("convex_decomposition: degenerate outline");
    // CGAL's partition silently returns garbage for clockwise input in release builds.
    if (piece_signed_area(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());

    std::vector<Polygon> convex_parts;
    if (is_convex_piece(ccw)) {
        convex_parts.push_back(ccw);
    } else {
        std::vector<Traits::Point_2> pts;
        pts.reserve(ccw.size());
        for (const Vec2& v : ccw) pts.emplace_back(v.x(), v.y());
        std::list<CgalPolygon> parts;
        if (pts.size() <= kOptimalLimit) {
            CGAL::optimal_convex_partition_2(pts.begin(), pts.end(), std::back_inserter(parts),
                                             Traits());
        } else {
            CGAL::approx_convex_partition_2(pts.begin(), pts.end(), std::back_inserter(parts),
                                            Traits());
        }
        for (const CgalPolygon& part : parts) {
            Polygon p;
            for (auto it = part.vertices_begin(); it != part.vertices_end(); ++it)
                p.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
            p = drop_collinear(p);
            if (p.size() < 3) continue;
            if (piece_signed_area(p) < 0.0) std::reverse(p.begin(), p.end());
            convex_parts.push_back(std::move(p));
        }
    }
    std::vector<Polygon> out;
    for (const Polygon& part : convex_parts)
        for (Polygon& piece : split_convex(part, max_vertices)) out.push_back(std::move(piece));
    return out;
}

}  // namespace matrvo
