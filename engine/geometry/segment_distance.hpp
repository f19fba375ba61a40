#pragma once
// Distances between points and segments in the plane, for the neighbour choice's capsule gaps
// (StepFrame::tuple_gap, once per tuple pair of every candidate neighbour: inline, and one square
// root per segment pair). Eigen and CGAL have no segment-to-segment distance for plain 2D vectors
// (CGAL's squared_distance needs its own kernel types), so these few lines are written here.
#include <algorithm>
#include <cmath>

#include "matrvo/types.hpp"

namespace matrvo {

// Squared distance from p to the segment [a, b] (a == b: to the point).
inline double point_segment_distance2(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).squaredNorm();
}

// Distance from p to the segment [a, b].
inline double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
    return std::sqrt(point_segment_distance2(p, a, b));
}

// Distance between the segments [a0, a1] and [b0, b1]: zero when they cross, else the least of
// the four end-to-segment distances (touching: zero).
inline double segment_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                       const Vec2& b1) {
    const auto side = [](const Vec2& a, const Vec2& b, const Vec2& p) {
        const Vec2 ab = b - a, ap = p - a;
        return ab.x() * ap.y() - ab.y() * ap.x();
    };
    // A proper crossing: each segment's ends strictly on opposite sides of the other's line.
    const double s0 = side(a0, a1, b0), s1 = side(a0, a1, b1);
    const double s2 = side(b0, b1, a0), s3 = side(b0, b1, a1);
    if (((s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0)) &&
        ((s2 > 0.0 && s3 < 0.0) || (s2 < 0.0 && s3 > 0.0)))
        return 0.0;
    return std::sqrt(std::min(
        std::min(point_segment_distance2(a0, b0, b1), point_segment_distance2(a1, b0, b1)),
        std::min(point_segment_distance2(b0, a0, a1), point_segment_distance2(b1, a0, a1))));
}

}  // namespace matrvo
