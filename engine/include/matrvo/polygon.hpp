#pragma once
// Pure functions on simple polygons (and point sets): area, orientation, point location,
// segment intersection, simplicity, bounding box, diameter. The combinatorial predicates
// (orientation, point location, segment intersection, simplicity) are exact: they decide on the
// sign of a determinant computed with error-free floating-point expansions when the fast
// estimate is too close to zero to trust, so a validated outline is really simple.
#include <optional>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

// Exact sign of cross(b - a, c - a): +1 if c lies left of the directed line a->b (a, b, c
// counter-clockwise), -1 if right, 0 if the three points are exactly collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c);

// Shoelace area, positive for counter-clockwise vertex order.
double signed_area(const Polygon& poly);
inline double area(const Polygon& poly) {
    const double a = signed_area(poly);
    return a < 0.0 ? -a : a;
}
bool is_counter_clockwise(const Polygon& poly);

// Perimeter of the closed polygon.
double perimeter(const Polygon& poly);

enum class PointLocation { Outside, Boundary, Inside };

// Exact location of p with respect to the closed polygon (non-zero winding rule, so it is also
// defined for non-simple input). Works for either vertex order.
PointLocation locate_point(const Polygon& poly, const Vec2& p);
// Inside or on the boundary.
inline bool contains_point(const Polygon& poly, const Vec2& p) {
    return locate_point(poly, p) != PointLocation::Outside;
}

// Exact: p lies on the closed segment [a, b].
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p);
// Exact: the closed segments [a, b] and [c, d] share at least one point.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Two edges of a polygon; edge k joins vertex k to vertex (k + 1) % n.
struct EdgePair {
    int first = 0;
    int second = 0;
    bool operator==(const EdgePair&) const = default;
};

// The lexicographically smallest pair of edges that violates simplicity: non-adjacent edges that
// touch or cross, or adjacent edges that fold back onto each other (collinear overlap). Returns
// nothing for a simple polygon. Consecutive collinear edges that continue forward are allowed.
// Repeated consecutive vertices (zero-length edges) are reported as a fold.
std::optional<EdgePair> find_self_intersection(const Polygon& poly);
inline bool is_simple(const Polygon& poly) {
    return poly.size() >= 3 && !find_self_intersection(poly).has_value();
}

// Exact: the closed regions of two simple polygons share at least one point.
bool polygons_intersect(const Polygon& a, const Polygon& b);

struct Box2 {
    Vec2 min = Vec2::Zero();
    Vec2 max = Vec2::Zero();
    Vec2 size() const { return max - min; }
    Vec2 center() const { return 0.5 * (min + max); }
};
// Axis-aligned bounding box of the vertices (empty input: a zero box at the origin).
Box2 bounding_box(const std::vector<Vec2>& points);

// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain with exact
// orientation tests). Fewer than three distinct points give those points.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

// Largest distance between two of the points (0 for fewer than two).
double diameter(const std::vector<Vec2>& points);

}  // namespace matrvo
