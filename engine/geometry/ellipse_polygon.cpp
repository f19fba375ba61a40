#include "geometry/ellipse_polygon.hpp"

namespace matrvo {
Polygon circumscribed_polygon(const Ellipse&, int) { return {}; }
double circumscribed_polygon_radius(const Ellipse& e, int) { return e.a; }
bool ellipse_contains(const Ellipse&, const Vec2&, double) { return false; }
}  // namespace matrvo
