#pragma once
// Exact contact between agents' real outlines, with no skin: Box2D keeps a 2 cm polygon radius
// around every fixture and reports "touching" up to that gap, which must not count as contact in
// the audit. Every query here works on the convex pieces of the outlines (convex_decomposition)
// placed in the world frame, in double precision, without allocation.
//
// Linear sweep: over the horizon the pieces translate (no rotation) at constant velocities, which
// is the motion every velocity-obstacle method assumes (paper Sec. 4, VO^tau).
#include <limits>
#include <span>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

struct Pose {
    Vec2 position = Vec2::Zero();
    double angle = 0.0;
};

// An agent's outline as convex CCW pieces, each of at most kMaxConvexVertices vertices.
inline constexpr int kMaxConvexVertices = 8;

// Places local pieces at `pose`. `out` is resized to match (no allocation once it has grown).
void place_pieces(std::span<const Polygon> local, const Pose& pose, std::vector<Polygon>& out);

inline constexpr double kNoImpact = std::numeric_limits<double>::infinity();

// Earliest t in [0, 1] at which convex piece `a`, translated by t*d, meets convex piece `b`
// (closed sets: touching counts); 0 if they intersect already; kNoImpact if never within [0, 1].
// Exact up to floating-point rounding: a ray cast (Cyrus-Beck) against the Minkowski difference
// b - a, the convex hull of the vertex differences.
double convex_time_of_impact(const Polygon& a, const Polygon& b, const Vec2& d);

// Whether two convex pieces intersect (closed sets). Separating axis test on edge normals.
bool convex_overlap(const Polygon& a, const Polygon& b);

// Signed gap along the best separating edge normal: > 0 iff the pieces are disjoint (then it is
// a lower bound of their distance), <= 0 iff they intersect.
double convex_separation(const Polygon& a, const Polygon& b);

// Whole outlines (unions of world-frame pieces).
bool outlines_overlap(std::span<const Polygon> a, std::span<const Polygon> b);
// Earliest fraction t in [0,1] of the relative displacement d (a moves by t*d relative to b)
// at which the outlines meet; kNoImpact if they do not within [0, 1].
double outlines_time_of_impact(std::span<const Polygon> a, std::span<const Polygon> b,
                               const Vec2& d);
// "At these velocities, do a and b collide within tau?"
bool outlines_collide_within(std::span<const Polygon> a, const Vec2& va, std::span<const Polygon> b,
                             const Vec2& vb, double tau);

}  // namespace matrvo
