#include "geometry/circle_hull.hpp"

namespace matrvo {
double CircleHullView::support(const Vec2&) const { return 0.0; }
BoundaryPoint nearest_boundary_point(const CircleHullView&, const Vec2& p) { return {p, Vec2::UnitX(), false}; }
double signed_distance(const CircleHullView&, const Vec2&) { return 0.0; }
Vec2 outer_tangent_normal(const Circle&, const Circle&) { return Vec2::UnitX(); }
bool circle_hull(std::span<const Circle>, CircleHull& out) { out.clear(); return false; }
void tuple_hull(const Circle& a, const Circle&, TupleHull& out) { out.clear(); out.push(a, Vec2::UnitX()); }
void disc_hull(const Circle& a, TupleHull& out) { out.clear(); out.push(a, Vec2::UnitX()); }
void segment_hull(const Vec2& p, const Vec2&, double r, TupleHull& out) { out.clear(); out.push({p, r}, Vec2::UnitX()); }
bool convex_polygon_hull(std::span<const Vec2>, double, CircleHull& out) { out.clear(); return false; }
}  // namespace matrvo
