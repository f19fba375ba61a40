#pragma once
// Basic geometric value types shared by every layer. Units are metres and seconds; angles are
// radians, counter-clockwise from the +x axis (x is an agent's forward direction).
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace matrvo {

using Vec2 = Eigen::Vector2d;

// A closed disc.
struct Circle {
    Vec2 c = Vec2::Zero();
    double r = 0.0;
};

// The radius of the smallest disc about the origin that holds d: how far a body inside d
// reaches from its local origin.
inline double reach_from_origin(const Circle& d) {
    return d.r + d.c.norm();
}

// A filled ellipse: semi-axes a >= b, the a-axis at `angle` from +x.
struct Ellipse {
    Vec2 c = Vec2::Zero();
    double a = 0.0;
    double b = 0.0;
    double angle = 0.0;
};

// A simple polygon, counter-clockwise, without repeated closing vertex.
using Polygon = std::vector<Vec2>;

inline double cross(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}
inline Vec2 perp(const Vec2& a) {
    return Vec2(-a.y(), a.x());
}  // rotated +90 degrees
inline Vec2 rotate(const Vec2& a, double cs, double sn) {
    return Vec2(cs * a.x() - sn * a.y(), sn * a.x() + cs * a.y());
}
// How far a body-fixed point `local` moves when the body turns about its origin from angle
// `from` to angle `to` (radians): R(to) local - R(from) local.
inline Vec2 swing(const Vec2& local, double from, double to) {
    return rotate(local, std::cos(to), std::sin(to)) -
           rotate(local, std::cos(from), std::sin(from));
}

}  // namespace matrvo
