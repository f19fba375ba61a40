#pragma once
// Polygons circumscribed about an ellipse, used by the ERVO baseline: every edge is tangent to
// the ellipse, so the polygon CONTAINS it (conservative). The polygon is the affine image of the
// regular k-gon circumscribed about the unit circle; affine maps keep tangency and containment.
#include "matrvo/types.hpp"

namespace matrvo {

// k >= 3 vertices, counter-clockwise, in the ellipse's own frame (uses e.c and e.angle).
Polygon circumscribed_polygon(const Ellipse& e, int k);

// Largest distance from the ellipse centre to a vertex of circumscribed_polygon(e, k):
// a / cos(pi / k) bounds it.
double circumscribed_polygon_radius(const Ellipse& e, int k);

// Exact point-in-ellipse test (closed ellipse) with a relative tolerance.
bool ellipse_contains(const Ellipse& e, const Vec2& p, double tol = 0.0);

}  // namespace matrvo
