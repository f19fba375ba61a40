#pragma once
// A tuple rotated over an angle interval (paper Sec. 5, Fig. 9), kept as a few circles whose
// convex hull contains every rotated copy, and the support-function tools that build, measure
// and check such hulls exactly.
//
// Why circles and not the paper's contour with the extra arc e-e': the paper's arc (centre P^b,
// radius |P^b P^s| + r^s) is not a circle of the hull, so the Minkowski-sum and VO code would
// need a third kind of boundary piece. Replacing the swept small circle by its end positions with
// the radius grown by the sagitta d (1 - cos(alpha / 2)) keeps the result a plain circle hull and
// is still conservative: every intermediate centre lies within the sagitta of the chord between
// the end centres. For alpha = pi/36 the growth is 0.1 % of the pivot distance.
//
// Support function of the convex hull of circles: h(n) = max_k (c_k . n + r_k), n a unit vector.
// Its upper envelope over the normal angle is a cyclic sequence of arcs, one circle each. The sum
// of two envelopes is the support function of a Minkowski sum, and its minimum over all
// directions is the signed depth of the origin: > 0 inside, minus the distance outside.
// Radii may be negative in these tools (a "circle" of radius -r is a sinusoid like any other),
// which turns containment checks into minimum-support queries.
#include <span>
#include <vector>

#include "geometry/angles.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

// One arc of a support envelope: `circle` is extreme for the outward normals from angle `begin`
// (in [0, 2pi)) counter-clockwise up to the next arc's begin; the last arc wraps to the first.
struct SupportArc {
    Circle circle;
    double begin = 0.0;
};

// Largest input of the allocation-free envelope.
inline constexpr int kMaxEnvelopeCircles = 32;

// h(n) = max_k (c_k . n + r_k); -infinity for no circles.
double support(std::span<const Circle> circles, const Vec2& n);

// Upper envelope of the circles' support functions, arcs sorted by begin. `out` needs room for
// 2 * circles.size() arcs; returns the number written (0 for no circles). No allocation.
// circles.size() <= kMaxEnvelopeCircles.
int support_envelope(std::span<const Circle> circles, std::span<SupportArc> out);
std::vector<SupportArc> support_envelope(std::span<const Circle> circles);

// Support value of an envelope at normal angle phi.
double envelope_value(std::span<const SupportArc> env, double phi);

// min over all unit n of h_a(n) + h_b(n) (b may be empty: min of h_a). Exact: on every interval
// between the merged breakpoints the sum is one sinusoid, whose minimum is at an end or at its
// single stationary point. `argmin` (optional) receives the minimising normal angle.
double min_support_sum(std::span<const SupportArc> a, std::span<const SupportArc> b,
                       double* argmin = nullptr);

// Signed depth of the origin in hull(circles): > 0 inside, -distance outside.
double origin_depth(std::span<const Circle> circles);

// Distance between hull(a) and hull(b) when disjoint, minus the penetration depth otherwise.
// a.size() * b.size() <= kMaxEnvelopeCircles is not required: the envelopes are built per side.
double hull_separation(std::span<const Circle> a, std::span<const Circle> b);

// True iff disc c lies inside hull(hull) up to tol (h_hull(n) >= c.n + r - tol for every n).
bool hull_contains_circle(std::span<const Circle> hull, const Circle& c, double tol = 1e-12);

// Circles whose hull contains circle c rotated about `pivot` by every angle in [a0, a1]
// (a1 >= a0). The arc is cut into at least `segments` pieces of at most pi/2 each; the circles
// sit at the piece ends with the radius grown by the piece's sagitta. A circle centred on the
// pivot is returned unchanged. Writes at most swept_circle_count(...) circles; no allocation.
int swept_circle_count(double a0, double a1, int segments);
int swept_circle(const Circle& c, const Vec2& pivot, double a0, double a1, int segments,
                 std::span<Circle> out);

// The tuple hull(a, b) rotated about `pivot` over [a0, a1]: the swept circles of a and of b.
int swept_tuple(const Circle& a, const Circle& b, const Vec2& pivot, double a0, double a1,
                int segments, std::span<Circle> out);
// Paper Fig. 9: the pivot is the centre of the larger circle, which then does not move.
std::vector<Circle> swept_tuple(const Circle& a, const Circle& b, double a0, double a1,
                                int segments = 1);

}  // namespace matrvo
