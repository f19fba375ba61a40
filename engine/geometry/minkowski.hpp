#pragma once
// Minkowski sum B (+) (-A) of two circle hulls (paper Sec. 4.2, Fig. 4): again a circle hull
// whose circles have centre b_j - a_i and radius rb_j + ra_i, found by merging the two sequences
// of outward normals (like the Minkowski sum of convex polygons). -A is A reflected through the
// origin: the same circle order, normals negated.
#include <cmath>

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
// pairs: the order of the four edge normals from signs of cross products, the output one of
// three fixed sequences; near a tie of two normals (within ~1e-9 rad)
// tuple_hull_difference_by_angles. The same circles and normals as
// tuple_hull_difference_by_angles, bit for bit.
void tuple_hull_difference(const TupleHull& b, const TupleHull& a, TupleSum& out);
// The core of tuple_hull_difference for two 2-circle hulls, inline for the fused tuple-pair VO:
// writes the four circles and normals of the sum and returns true, unless two of the normals
// that the merge compares are within ~1e-9 rad of each other (a tie, or nearly: then it writes
// nothing and returns false, and the sum is tuple_hull_difference_by_angles). The merge order
// comes from signs of cross products: with the normals that far apart it is the order of their
// pseudo-angles (which differ by more than 4e-10, beyond the tie tolerance 1e-12 and rounding).
inline bool tuple_hull_difference_apart(const TupleHull& b, const TupleHull& a, Circle* circle,
                                        Vec2* normal);
// The merge of two normal pairs by three pseudo-angles: equal to minkowski_difference except where
// two normals are within the tie tolerance (then the zero-length edges may fall differently).
// tuple_hull_difference's fallback, and its reference in the tests.
void tuple_hull_difference_by_angles(const TupleHull& b, const TupleHull& a, TupleSum& out);

inline bool tuple_hull_difference_apart(const TupleHull& b, const TupleHull& a, Circle* circle,
                                        Vec2* normal) {
    // Angles are measured counter-clockwise from ref = B's normal(1) (the incoming normal of
    // B's circle 0), as in the merge: B's edges at normal(0) and at ref (last); -A's edges at
    // m0 = -A.normal(0) and m1 = -A.normal(1).
    const double rx = b.normal(1).x(), ry = b.normal(1).y();
    const double bx = b.normal(0).x(), by = b.normal(0).y();
    const double m0x = -a.normal(0).x(), m0y = -a.normal(0).y();
    const double m1x = -a.normal(1).x(), m1y = -a.normal(1).y();
    // cross(x, y) of the five pairs the merge compares.
    const double c_r0 = rx * m0y - ry * m0x, c_r1 = rx * m1y - ry * m1x;
    const double c_0b = m0x * by - m0y * bx, c_1b = m1x * by - m1y * bx;
    const double c_01 = m0x * m1y - m0y * m1x;
    // Apart: opposed, or more than 1e-9 rad between them. The normals are unit vectors (to a few
    // ulps), so |cross| > 1.000001e-9 is apart whatever the dot product; only otherwise (nearly
    // parallel or opposed, rare) are the dot products needed. False for NaN.
    constexpr double kApart = 1e-9;
    // (unsigned, not bool: bitwise & and |, no branch per comparison)
    const auto clear = [](double c) { return unsigned(std::abs(c) > 1.000001 * kApart); };
    if (!(clear(c_r0) & clear(c_r1) & clear(c_0b) & clear(c_1b) & clear(c_01))) {
        const auto apart = [](double c, double x0, double x1, double y0, double y1) {
            const double d = x0 * y0 + x1 * y1;
            return unsigned(d < 0.0) | unsigned(std::abs(c) > kApart * d);
        };
        if (!(apart(c_r0, rx, ry, m0x, m0y) & apart(c_r1, rx, ry, m1x, m1y) &
              apart(c_0b, m0x, m0y, bx, by) & apart(c_1b, m1x, m1y, bx, by) &
              apart(c_01, m0x, m0y, m1x, m1y)))
            return false;
    }
    // x comes before y (counter-clockwise from ref) when x is in the upper half-turn [0, pi] and
    // y in the lower one, or both in one half and y is counter-clockwise of x.
    const unsigned l0 = c_r0 < 0.0, l1 = c_r1 < 0.0, lb = (rx * by - ry * bx) < 0.0;
    const auto before = [](unsigned lx, unsigned ly, bool ccw) {
        const unsigned split = lx ^ ly;
        return (split & ly) | (~split & unsigned(ccw) & 1u);
    };
    // How many of -A's two edges come before B's normal(0): 0, 1 or 2.
    const unsigned k = before(l0, lb, c_0b > 0.0) + before(l1, lb, c_1b > 0.0);
    // The merge's sequence: the circle whose normal interval the sweep is in, then the edge that
    // leaves it; a_own is -A's circle owning ref (its outgoing edge m_first is the first of -A's
    // after ref), a_next the other one (leaving at m_second). The last element is always B's
    // circle 1 with a_own, leaving at ref.
    const auto fill = [&](const Circle& a_own, const Circle& a_next, const Vec2& m_first,
                          const Vec2& m_second) {
        const Circle& b0 = b.circle(0);
        const Circle& b1 = b.circle(1);
        const Circle s00{b0.c - a_own.c, b0.r + a_own.r}, s10{b1.c - a_own.c, b1.r + a_own.r};
        circle[3] = s10;
        normal[3] = b.normal(1);
        circle[0] = s00;
        if (k == 0) {  // B0, A, A, B1
            normal[0] = b.normal(0);
            circle[1] = s10;
            normal[1] = m_first;
            circle[2] = Circle{b1.c - a_next.c, b1.r + a_next.r};
            normal[2] = m_second;
        } else if (k == 1) {  // A, B0, A, B1
            normal[0] = m_first;
            circle[1] = Circle{b0.c - a_next.c, b0.r + a_next.r};
            normal[1] = b.normal(0);
            circle[2] = Circle{b1.c - a_next.c, b1.r + a_next.r};
            normal[2] = m_second;
        } else {  // A, A, B0, B1
            normal[0] = m_first;
            circle[1] = Circle{b0.c - a_next.c, b0.r + a_next.r};
            normal[1] = m_second;
            circle[2] = s00;
            normal[2] = b.normal(0);
        }
    };
    // -A's circle 0 owns ref when m0 comes first after ref (two branches, not selects: the
    // chosen circles then need no load whose address waits for the comparison).
    if (before(l0, l1, c_01 > 0.0))
        fill(a.circle(0), a.circle(1), Vec2(m0x, m0y), Vec2(m1x, m1y));
    else
        fill(a.circle(1), a.circle(0), Vec2(m1x, m1y), Vec2(m0x, m0y));
    return true;
}

}  // namespace matrvo
