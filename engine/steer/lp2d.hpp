#pragma once
// The velocity linear program of ORCA (van den Berg et al. 2011), used by every method: find the
// velocity inside the max-speed disc that satisfies all half-planes and is closest to the
// preferred velocity; when no velocity satisfies them, minimise the largest penetration of the
// agent lines while keeping the obstacle lines [0, num_obstacle_lines) hard (the "3D" program).
// Incremental algorithm in input order, as ORCA: each violated line costs one pass over the earlier
// lines, so O(n^2) in the worst case and close to linear for typical constraint sets.
#include <cstddef>
#include <span>
#include <vector>

#include "matrvo/half_plane.hpp"

namespace matrvo {

// Reused between calls so that the per-agent solve never allocates once it has capacity.
struct LpScratch {
    std::vector<HalfPlane> projected;
    bool feasible = true;  // set by solve_velocity: false when the 3D fallback ran
    void reserve(size_t lines) { projected.reserve(lines); }
};

// One-dimensional program on line `index` against lines [0, index). Returns false if infeasible.
bool linear_program1(std::span<const HalfPlane> lines, size_t index, double radius, const Vec2& opt,
                     bool direction_opt, Vec2& result);

// Incremental 2D program. direction_opt: opt is a unit direction and the result is the feasible
// point furthest along it (used by the 3D program). Returns lines.size() on success, else the
// index of the first line that could not be satisfied (result then holds the best point so far).
size_t linear_program2(std::span<const HalfPlane> lines, double radius, const Vec2& opt,
                       bool direction_opt, Vec2& result);

// Least-penetration fallback starting at begin_line (the failure index of linear_program2).
void linear_program3(std::span<const HalfPlane> lines, size_t num_obstacle_lines, size_t begin_line,
                     double radius, Vec2& result, LpScratch& scratch);

// The composition: 2D, then 3D if needed. Sets scratch.feasible.
Vec2 solve_velocity(std::span<const HalfPlane> lines, size_t num_obstacle_lines, double max_speed,
                    const Vec2& pref, LpScratch& scratch);

}  // namespace matrvo
