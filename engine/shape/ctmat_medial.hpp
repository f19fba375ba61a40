#pragma once
// From the inside triangles of the outline's CDT to the filtered graph of medial circles
// (paper Sec. 3.3): T/S/J classification, circles of the T and J triangles, adjacency through
// chains of S triangles, and the Gamma filter (paper Eq. 1).
#include <array>
#include <vector>

#include "matrvo/types.hpp"
#include "shape/ctmat_triangulation.hpp"

namespace matrvo {

// T: two boundary edges (end of a branch), S: one (inside a branch), J: none (a junction).
// A lone triangle with three boundary edges is classed T.
enum class TriangleKind { T, S, J };

TriangleKind classify_triangle(const CdtMesh& mesh, int tri);

struct MedialGraph {
    std::vector<Circle> circles;
    std::vector<TriangleKind> kinds;    // T or J
    std::vector<std::vector<int>> adj;  // sorted neighbour lists
    std::vector<bool> alive;
};

// One node per T and J triangle. The circle is the triangle's circumcircle (its centre is the
// Voronoi vertex of the three samples, an approximate medial point); for an obtuse triangle the
// circumcentre leaves the triangle and can be far outside a thin shape, so the smallest disc
// holding the triangle is used instead. Two nodes are adjacent when their triangles are joined
// by a chain (possibly empty) of S triangles.
MedialGraph medial_graph(const CdtMesh& mesh);

// Paper Eq. 1, evaluated with the larger circle first (r_i >= r_j):
// Gamma = (d(c_i, c_j) + r_j) / (r_i + r_j); with phi = 1 a pair is merged exactly when the
// smaller circle's centre lies inside the larger circle.
double gamma_ratio(const Circle& a, const Circle& b);

// Repeatedly takes the adjacent pair with the smallest Gamma below phi and deletes one circle:
// the T circle if the kinds differ, otherwise the smaller one (ties: the later index). The
// deleted circle's neighbours become the kept circle's neighbours.
void gamma_filter(MedialGraph& graph, double phi);

// The alive circles (renumbered in order) and one tuple per remaining edge; a lone circle gives
// the tuple [i, i].
void graph_to_ctmat(const MedialGraph& graph, std::vector<Circle>& circles,
                    std::vector<std::array<int, 2>>& edges);

}  // namespace matrvo
