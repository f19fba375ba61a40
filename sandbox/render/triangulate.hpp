#pragma once
// Ear-clipping triangulation of a simple polygon, done once per shape so that filled outlines
// (convex or not) are plain triangle lists on the GPU.
#include <array>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo::render {

// Triangles as vertex-index triples of `poly` (n - 2 of them for a simple polygon). Accepts either
// orientation. Degenerate input (fewer than 3 vertices) gives no triangles.
std::vector<std::array<int, 3>> triangulate(const Polygon& poly);

}  // namespace matrvo::render
