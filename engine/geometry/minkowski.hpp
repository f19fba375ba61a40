#pragma once
// Minkowski sum B (+) (-A) of two circle hulls (paper Sec. 4.2, Fig. 4): again a circle hull
// whose circles have centre b_j - a_i and radius rb_j + ra_i, found by merging the two sequences
// of outward normals (like the Minkowski sum of convex polygons). -A is A reflected through the
// origin: the same circle order, normals negated.
#include "geometry/circle_hull.hpp"

namespace matrvo {

// General merge, O(|A| + |B|). Returns false if the result would exceed the capacity of `out`.
// `out` must not be the hull that `b` or `a` views.
bool minkowski_difference(const CircleHullView& b, const CircleHullView& a, CircleHull& out);

// Hot path for two tuples (at most four circles): B = hull(b0, b1), A = hull(a0, a1).
// A one-circle tuple passes the same circle twice. Never allocates.
void tuple_minkowski_difference(const Circle& b0, const Circle& b1, const Circle& a0,
                                const Circle& a1, TupleSum& out);

// The same from tuple hulls already built (e.g. moved into the world frame once per agent per
// step, so that the tangent normals are not recomputed per pair). Specialised merge of two normal
// pairs: three pseudo-angles, no search. Same result as minkowski_difference up to rounding.
void tuple_hull_difference(const TupleHull& b, const TupleHull& a, TupleSum& out);

}  // namespace matrvo
