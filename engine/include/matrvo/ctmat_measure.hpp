#pragma once
// Measures of a finished CTMAT: its tuples as geometry, the area of their union (for the area
// ratio CTMAT / polygon) and the exact boundary-containment check of Theorem 1.
#include <vector>

#include "matrvo/shape_model.hpp"
#include "matrvo/tuple.hpp"

namespace matrvo {

std::vector<Tuple> ctmat_tuples(const Ctmat& ctmat);

// Area of the union of the tuples: scanline integration with exact cross-sections
// (tuples_union_area, 4096 strips; relative error below 1e-4, see tests/geometry/test_tuple.cpp).
double ctmat_area(const Ctmat& ctmat);

// Every vertex and every point of every edge of `outline` is within tol of the union.
bool ctmat_covers_boundary(const Ctmat& ctmat, const Polygon& outline, double tol = 0.0);

}  // namespace matrvo
