#pragma once
// Convex hull of finitely many circles (paper Sec. 4.1-4.2): the shape of a CTMAT tuple (two
// circles), of a disc (one circle), of a polygon (radius-0 circles at its vertices) and of the
// Minkowski sum of any two of these. The boundary alternates circular arcs and outer tangent
// segments. The hull is stored as the circles that appear on the boundary, in counter-clockwise
// order of their outward normals, plus normal[k] = outward normal of the tangent segment from
// circle k to circle k+1 (cyclic). Circle k owns the outward normals from normal[k-1] to
// normal[k] (counter-clockwise); a one-circle hull owns all of them and has no segment.
// Support function: h(n) = max_k (c_k . n + r_k).
//
// Storage is a fixed-capacity array (no heap), so hulls can live in per-tick scratch.
#include <array>
#include <span>

#include "matrvo/types.hpp"

namespace matrvo {

// Read-only view used by the algorithms, independent of the capacity of the owner.
struct CircleHullView {
    const Circle* circle = nullptr;
    const Vec2* normal = nullptr;  // normal[k]: segment from circle k to circle (k+1) % size
    int size = 0;

    double support(const Vec2& n) const;  // h(n), n unit
};

// Result of a nearest-boundary-point query.
struct BoundaryPoint {
    Vec2 point = Vec2::Zero();
    Vec2 normal = Vec2::UnitX();  // outward normal of the hull at `point`
    bool inside = false;          // the query point is inside the closed hull
};

// Nearest point of the hull's boundary to p (exact, valid for p inside and outside).
BoundaryPoint nearest_boundary_point(const CircleHullView& hull, const Vec2& p);

// Signed distance from p to the hull (negative inside).
double signed_distance(const CircleHullView& hull, const Vec2& p);

// A number in [0, 4) that increases with the counter-clockwise angle from unit vector `from` to
// `to` (0 when equal). Cheaper than atan2 and exact enough to order normals.
inline double ccw_pseudo_angle(const Vec2& from, const Vec2& to) {
    const double x = from.dot(to);
    const double y = cross(from, to);
    if (y >= 0.0) return x >= 0.0 ? (y == 0.0 && x >= 0.0 ? 0.0 : y / (x + y)) : 1.0 - x / (y - x);
    return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

// True when direction d (any length > 0) lies in the counter-clockwise normal interval from unit
// vector a to unit vector b. Only signs of cross and dot products are used.
inline bool in_normal_interval(const Vec2& d, const Vec2& a, const Vec2& b) {
    const double ab = cross(a, b);
    if (ab > 0.0 || (ab == 0.0 && a.dot(b) > 0.0)) {
        // Interval shorter than pi: d must be left of a and right of b, on a's side.
        return cross(a, d) >= 0.0 && cross(d, b) >= 0.0 &&
               (ab > 0.0 || d.dot(a) > 0.0 || d.dot(b) > 0.0);
    }
    // Interval of pi or more: d is in it unless strictly inside the complement (b -> a).
    return !(cross(b, d) > 0.0 && cross(d, a) > 0.0);
}

// Outward normal of the outer tangent segment going counter-clockwise from circle a to circle b.
// Requires |a.c - b.c| > |a.r - b.r| (neither circle inside the other).
Vec2 outer_tangent_normal(const Circle& a, const Circle& b);

template <int N>
class CircleHullN {
  public:
    static constexpr int kCapacity = N;

    CircleHullN() = default;

    int size() const { return n_; }
    bool empty() const { return n_ == 0; }
    const Circle& circle(int k) const { return c_[k]; }
    const Vec2& normal(int k) const { return nrm_[k]; }
    std::span<const Circle> circles() const { return {c_.data(), static_cast<size_t>(n_)}; }
    CircleHullView view() const { return {c_.data(), nrm_.data(), n_}; }
    double support(const Vec2& n) const { return view().support(n); }
    bool contains(const Vec2& p, double tol = 0.0) const {
        return signed_distance(view(), p) <= tol;
    }

    void clear() { n_ = 0; }
    // Appends a boundary circle and the normal of the segment that leaves it. The caller keeps the
    // counter-clockwise invariant (used by the constructors and the Minkowski sum).
    void push(const Circle& c, const Vec2& leaving_normal) {
        c_[n_] = c;
        nrm_[n_] = leaving_normal;
        ++n_;
    }
    void set_normal(int k, const Vec2& n) { nrm_[k] = n; }

    // Rigid motion x -> R x + t (R rotation by angle with cos cs, sin sn); keeps the order.
    void transform(double cs, double sn, const Vec2& t) {
        for (int k = 0; k < n_; ++k) {
            c_[k].c = rotate(c_[k].c, cs, sn) + t;
            nrm_[k] = rotate(nrm_[k], cs, sn);
        }
    }
    // Uniform scale about the origin (s > 0): scales centres and radii.
    void scale(double s) {
        for (int k = 0; k < n_; ++k) {
            c_[k].c *= s;
            c_[k].r *= s;
        }
    }

  private:
    std::array<Circle, N> c_{};
    std::array<Vec2, N> nrm_{};
    int n_ = 0;
};

inline constexpr int kCircleHullCapacity = 64;
using CircleHull = CircleHullN<kCircleHullCapacity>;
using TupleHull = CircleHullN<2>;  // a CTMAT tuple or a disc
using TupleSum = CircleHullN<4>;   // Minkowski sum of two tuples

// Convex hull of arbitrary circles (radius >= 0). Circles contained in others or in the hull are
// dropped. Returns false (and leaves `out` empty) if the input is empty, holds non-finite values
// or the hull would need more than `out`'s capacity.
bool circle_hull(std::span<const Circle> circles, CircleHull& out);

// Hull of one or two circles (a tuple; one circle when a contains b or vice versa).
void tuple_hull(const Circle& a, const Circle& b, TupleHull& out);
void disc_hull(const Circle& a, TupleHull& out);
// A segment p-q with radius r (r = 0: the bare segment, e.g. an obstacle edge).
void segment_hull(const Vec2& p, const Vec2& q, double r, TupleHull& out);
// A convex polygon (counter-clockwise) whose vertices are circles of radius r.
bool convex_polygon_hull(std::span<const Vec2> ccw_vertices, double r, CircleHull& out);

}  // namespace matrvo
