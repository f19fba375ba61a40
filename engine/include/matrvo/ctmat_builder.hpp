#pragma once
// CTMAT construction (paper Sec. 3.3): boundary sampling -> constrained Delaunay triangulation
// -> T/S/J triangles -> medial circles -> Gamma filter -> tuples -> cover optimisation.
// The union of the returned tuples contains the polygon (Theorem 1). CGAL stays in the .cpp.
#include "matrvo/shape_model.hpp"

namespace matrvo {

// `outline` must be a validated simple counter-clockwise polygon (see shape_file.hpp).
Ctmat build_ctmat(const Polygon& outline, const CtmatOptions& options = {});

}  // namespace matrvo
