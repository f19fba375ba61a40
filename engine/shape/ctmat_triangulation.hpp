#pragma once
// The constrained Delaunay triangulation of a sampled outline (paper Sec. 3.3), behind a plain
// interface: this is the only translation unit that includes CGAL's triangulation headers.
#include <array>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

struct CdtMesh {
    std::vector<Vec2> points;              // the ring's samples first, then any Steiner points
    std::vector<std::array<int, 3>> tris;  // triangles inside the polygon, counter-clockwise
    // nbr[t][k]: the inside triangle across the edge opposite vertex k, or -1 when that edge is
    // on the polygon's boundary (a constrained edge).
    std::vector<std::array<int, 3>> nbr;
};

// `ring`: a simple counter-clockwise polygon (typically the densely sampled outline). Each
// consecutive pair is inserted as a constraint; the triangles inside are found by a flood fill
// from the infinite face that stops at constraints.
CdtMesh triangulate_polygon(const std::vector<Vec2>& ring);

}  // namespace matrvo
