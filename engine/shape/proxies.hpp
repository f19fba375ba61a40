#pragma once
// Conservative proxies used by the baselines: ORCA's disc and ERVO's ellipse.
#include "matrvo/types.hpp"

namespace matrvo {

Circle min_enclosing_disc(const Polygon& outline);      // CGAL Min_circle_2
Ellipse min_enclosing_ellipse(const Polygon& outline);  // CGAL Min_ellipse_2

}  // namespace matrvo
