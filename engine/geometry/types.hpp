#pragma once
// Basic geometric value types shared by every layer. Units are metres and seconds; angles are
// radians, counter-clockwise from the +x axis (x is an agent's forward direction).
#include <Eigen/Core>
#include <vector>

namespace matrvo {

using Vec2 = Eigen::Vector2d;

// A closed disc.
struct Circle {
    Vec2 c = Vec2::Zero();
    double r = 0.0;
};

// A filled ellipse: semi-axes a >= b, the a-axis at `angle` from +x.
struct Ellipse {
    Vec2 c = Vec2::Zero();
    double a = 0.0;
    double b = 0.0;
    double angle = 0.0;
};

// A simple polygon, counter-clockwise, without repeated closing vertex.
using Polygon = std::vector<Vec2>;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }  // rotated +90 degrees
inline Vec2 rotate(const Vec2& a, double cs, double sn) {
    return Vec2(cs * a.x() - sn * a.y(), sn * a.x() + cs * a.y());
}

}  // namespace matrvo
