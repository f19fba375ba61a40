#pragma once
// Circumcircle of a triangle: the Delaunay triangles' circumcircles approximate medial circles
// (paper Sec. 3.3, Voronoi vertices of the boundary samples).
#include <optional>

#include "matrvo/types.hpp"

namespace matrvo {

// Circle through a, b and c; nullopt when the points are (numerically) collinear.
std::optional<Circle> circumcircle(const Vec2& a, const Vec2& b, const Vec2& c);

// Smallest disc containing the triangle: the circumcircle for non-obtuse triangles, otherwise the
// disc on the longest edge as diameter.
Circle triangle_enclosing_disc(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace matrvo
