#pragma once
// Pure geometry of a CTMAT tuple: the convex hull of two discs (paper Fig. 2b), bounded by two
// circular arcs and two outer tangent segments. When one disc contains the other the tuple is
// the larger disc; a tuple of one circle repeated is that disc.
//
// Useful fact used throughout: hull(D(c1, r1), D(c2, r2)) is the union over t in [0, 1] of the
// discs D((1 - t) c1 + t c2, (1 - t) r1 + t r2); it is also D1 u D2 u Q, with Q the convex
// quadrilateral of the four tangent points.
#include <optional>
#include <span>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

struct Tuple {
    Circle a;
    Circle b;
};

// Exact Euclidean signed distance to the tuple's boundary: negative inside, positive outside.
double tuple_signed_distance(const Tuple& t, const Vec2& p);
inline bool tuple_contains(const Tuple& t, const Vec2& p, double tol = 0.0) {
    return tuple_signed_distance(t, p) <= tol;
}
// A tuple is convex, so a segment lies in it iff both ends do.
inline bool tuple_contains_segment(const Tuple& t, const Vec2& p, const Vec2& q, double tol = 0.0) {
    return tuple_contains(t, p, tol) && tuple_contains(t, q, tol);
}

// Exact area of the tuple.
double tuple_area(const Tuple& t);

// The tuple's outer tangent points: a1, b1 on one side, a2, b2 on the other (a* on disc a).
// nullopt when one disc contains the other (the tuple is a disc).
struct TangentPoints {
    Vec2 a1, b1, a2, b2;
};
std::optional<TangentPoints> tuple_tangent_points(const Tuple& t);

// Parameter interval {s in [0, 1] : p + s (q - p) within distance tol of the tuple}; nullopt if
// empty. Exact up to rounding (disc pieces solve a quadratic, the quadrilateral is clipped).
struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};
std::optional<Interval> tuple_segment_interval(const Tuple& t, const Vec2& p, const Vec2& q,
                                               double tol = 0.0);

// Every point of the segment lies within tol of the union of the tuples (the segment is split
// into the pieces each tuple covers: a segment need not lie in one single tuple).
bool tuples_cover_segment(std::span<const Tuple> tuples, const Vec2& p, const Vec2& q,
                          double tol = 0.0);
// Every vertex and every point of every edge of the closed polygon lies in the union.
bool tuples_cover_boundary(std::span<const Tuple> tuples, const Polygon& poly, double tol = 0.0);

// Outward unit normal of the tuple's boundary nearest to p (gradient of the signed distance).
Vec2 tuple_outward_normal(const Tuple& t, const Vec2& p);

// Points where the boundaries of two tuples cross (within a relative tolerance). Used to find
// holes in a union: a hole's boundary always has such a corner.
std::vector<Vec2> tuple_boundary_crossings(const Tuple& a, const Tuple& b);

// Smallest radius r >= 0 such that p lies in hull(D(c, r), other). Closed form: at the optimum p
// is on the boundary, either on the arc of the new disc (r = |p - c|) or on an outer tangent
// segment through p (r = distance from c to a tangent line from p to `other`).
double tuple_min_radius(const Vec2& c, const Circle& other, const Vec2& p);

// Area of the union of tuples by scanline integration: the union's cross-section at height y is
// a union of intervals computed exactly; the integral over y uses the midpoint rule on `rows`
// strips (error of order rows^-1.5 at the discs' top and bottom points; rows = 4096 keeps it
// below 1e-4 relative on every shape tested).
double tuples_union_area(std::span<const Tuple> tuples, int rows = 4096);

}  // namespace matrvo
