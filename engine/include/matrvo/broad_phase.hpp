#pragma once
// Sort-and-sweep over bounding discs: every pair (i < j) whose discs come within `margin` of each
// other. Used for the exact collision count and the audit's neighbour range, independently of
// Box2D's broad phase (the ground truth should not depend on the engine it checks).
#include <utility>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

class BroadPhase {
  public:
    // centres[i], radii[i]: bounding disc of item i. `out` is cleared and filled, sorted by (i, j).
    void pairs(const std::vector<Vec2>& centres, const std::vector<double>& radii, double margin,
               std::vector<std::pair<int, int>>& out);

  private:
    std::vector<int> order_;  // reused between calls
};

}  // namespace matrvo
