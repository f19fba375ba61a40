#pragma once
// Cover optimisation (paper Sec. 3.3, Eq. 2): move and grow the filtered medial circles as
// little as possible until the union of tuples contains the outline, then optionally merge
// tuples down to a cap. See docs/ctmat.md for the method and why it guarantees containment.
#include <array>
#include <vector>

#include "matrvo/tuple.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

using CoverEdge = std::array<int, 2>;  // a tuple as two circle indices; [i, i] is one circle

struct CoverProblem {
    std::vector<Vec2> points;  // boundary samples and interior check points to be covered
    // Segments that must lie in the union (outline edges and triangulation edges), checked and
    // repaired exactly at the end.
    std::vector<std::array<Vec2, 2>> segments;
    double size = 1.0;  // the shape's diameter, sets search steps and margins
    Polygon outline;    // for the hole search of repair_cover
};

std::vector<Tuple> tuples_of(const std::vector<Circle>& circles,
                             const std::vector<CoverEdge>& edges);

// Per-circle greedy search on a web of concentric rings x rays around the circle's centre (the
// paper's search web), refined level by level. For each candidate centre the radius is the
// smallest one that keeps every point assigned to the circle's tuples inside one of them
// (closed form, tuple_min_radius); the candidate minimising the local union area plus a small
// multiple of the paper's energy E = |c - c0|^2 + max(0, r - r0)^2 wins.
void optimise_cover(const CoverProblem& problem, const std::vector<Circle>& original,
                    std::vector<Circle>& circles, const std::vector<CoverEdge>& edges, int passes);

// Exact repair: every problem segment is checked against the union of tuples (interval
// arithmetic per tuple); each uncovered piece is put inside the tuple whose growth costs the
// least area by enlarging one of its circles. Radii only grow, so covered pieces stay covered.
// Then holes: a hole of the union inside the outline is bounded by tuple boundaries and so has a
// corner where two of them cross; just outside both tuples at every such crossing (1e-7 of the
// size away, along the sum of the two outward normals) a probe inside the outline must be
// covered, else it is added like an uncovered piece. Both steps repeat until nothing changes.
// Returns false only if the iteration cap was hit (never observed).
bool repair_cover(const CoverProblem& problem, std::vector<Circle>& circles,
                  const std::vector<CoverEdge>& edges);

// Drops, smallest first, every tuple that the others already cover (by repair_cover's exact
// test), then the circles no tuple uses. Run after repair_cover: containment is kept.
void prune_tuples(const CoverProblem& problem, std::vector<Circle>& circles,
                  std::vector<CoverEdge>& edges);

// Contract tuples (drop one circle of a tuple, its neighbours pass to the other, as in the
// Gamma filter) choosing each time the contraction whose re-optimised union area is smallest,
// until at most max_tuples tuples remain (never fewer than one).
void merge_tuples(const CoverProblem& problem, std::vector<Circle>& original,
                  std::vector<Circle>& circles, std::vector<CoverEdge>& edges, int max_tuples);

}  // namespace matrvo
