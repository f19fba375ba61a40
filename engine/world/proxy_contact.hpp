#pragma once
// The audit's question asked of each conservative representation, with the same linear sweep as
// exact_contact.hpp: "a moves at va, b at vb; do the two shapes meet within tau?" and "do they
// overlap now?". Shapes are in the world frame.
//
// All three answers come from one fact: a + t*D meets b for some t in [0,1] iff the origin lies in
// the convex set (b (-) a) (+) [-D, 0], and a point lies in a convex set S iff the support
// function h_S(u) >= 0 for every unit direction u.
//   disc pair   - closed form (segment-to-point distance),
//   CTMAT       - per tuple pair, S is the hull of 8 circles (paper Sec. 4.1: the Minkowski sum of
//                 two tuples is the hull of four circles; the sweep doubles them). The minimum of
//                 h_S over the unit circle is found exactly among finitely many candidates,
//   ellipse     - h_S is the sum of two ellipse support functions and the segment's; minimised
//                 numerically (dense sampling + golden-section refinement, accurate to ~1e-10 m).
#include <span>

#include "matrvo/shape_model.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

// min over unit u of max_k (c_k . u + r_k): >= 0 iff the origin lies in the hull of the circles
// (then it is the depth; otherwise minus the distance). Exact up to rounding.
double circle_hull_min_support(std::span<const Circle> circles);

bool discs_collide_within(const Circle& a, const Vec2& va, const Circle& b, const Vec2& vb,
                          double tau);
bool discs_overlap(const Circle& a, const Circle& b);

bool ellipses_collide_within(const Ellipse& a, const Vec2& va, const Ellipse& b, const Vec2& vb,
                             double tau);
bool ellipses_overlap(const Ellipse& a, const Ellipse& b);

// CTMAT agents: world-frame circles plus the tuple index pairs of each agent.
struct PlacedCtmat {
    std::span<const Circle> circles;
    std::span<const TupleIndex> tuples;
};
bool ctmats_collide_within(const PlacedCtmat& a, const Vec2& va, const PlacedCtmat& b,
                           const Vec2& vb, double tau);
bool ctmats_overlap(const PlacedCtmat& a, const PlacedCtmat& b);

// Local-frame proxies placed at a pose (position, angle).
Circle place_circle(const Circle& local, const Vec2& position, double angle);
Ellipse place_ellipse(const Ellipse& local, const Vec2& position, double angle);

}  // namespace matrvo
