#pragma once
// Convex decomposition of an agent outline into pieces Box2D can hold: Box2D polygons are convex
// with at most b2_maxPolygonVertices (8) vertices, and b2PolygonShape::Set silently replaces a
// non-convex outline by its hull. CGAL stays in the .cpp.
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

inline constexpr int kMaxPieceVertices = 8;  // b2_maxPolygonVertices

// Splits a simple polygon (either orientation) into convex counter-clockwise pieces of at most
// `max_vertices` vertices whose union is the polygon and whose interiors are disjoint.
// Collinear vertices are dropped from the pieces (they add nothing to a convex shape).
std::vector<Polygon> convex_decomposition(const Polygon& outline,
                                          int max_vertices = kMaxPieceVertices);

// Helpers exposed for tests and for callers that need them.
double piece_signed_area(const Polygon& p);                  // > 0 for counter-clockwise
bool is_convex_piece(const Polygon& p, double eps = 1e-12);  // strictly convex-or-flat, CCW
// Fan split of a convex CCW polygon into convex pieces of at most max_vertices vertices.
std::vector<Polygon> split_convex(const Polygon& convex, int max_vertices);

}  // namespace matrvo
