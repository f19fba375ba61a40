#pragma once
// Validation of a user's outline (an agent's shape or a static obstacle) as a simple polygon that
// every later stage can take: the CTMAT triangulation, the convex decomposition for Box2D (CGAL's
// optimal partition crashes on a polygon that touches itself), the exact contact tests.
//
// Refused, with an InputError naming the vertex (`field`/i) and the reason:
// - a vertex typed twice: consecutive vertices closer than limits::kDuplicateVertexDistance, or
//   any two vertices exactly equal (a "keyhole" that returns to a corner it already visited);
// - all vertices on one line;
// - a spike: two consecutive edges that fold back onto each other, exactly or within an angle of
//   kMinSpikeAngle (dropping nearly collinear vertices, as the decomposition does, would turn a
//   sharper spike into an edge that runs back over its neighbour);
// - two edges that cross or touch (not simple);
// - an area below 1e-9 of the squared diameter (a polygon thinner than a hair).
#include <string>

#include "matrvo/types.hpp"

namespace matrvo {

inline constexpr double kMinSpikeAngle = 1e-9;  // rad

// `field` is the JSON path of the vertex list (/vertices, /obstacles/2/vertices).
void check_outline(const Polygon& poly, const std::string& file, const std::string& field);

}  // namespace matrvo
