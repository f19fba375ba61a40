#pragma once
// Static obstacles as the constraint builders see them: every edge of every polygon, a segment
// of radius 0 with its bounding disc for the skip test.
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

// An obstacle edge p -> q (a segment, radius 0) with its bounding disc.
struct ObstacleEdge {
    Vec2 p, q;
    Circle bound;
};

// Appends the edges of a closed polygon, in vertex order (the last one closes it).
void append_edges(const Polygon& polygon, std::vector<ObstacleEdge>& out);

}  // namespace matrvo
