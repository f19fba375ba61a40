#include "geometry/ellipse_polygon.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

Polygon circumscribed_polygon(const Ellipse& e, int k) {
    k = std::max(k, 3);
    // Regular k-gon about the unit circle: tangent points at 2 pi i / k, vertices half-way
    // between them at distance 1 / cos(pi / k). Map x -> c + R(angle) diag(a, b) x.
    const double rv = 1.0 / std::cos(kPi / k);
    const double cs = std::cos(e.angle), sn = std::sin(e.angle);
    Polygon out;
    out.reserve(static_cast<size_t>(k));
    for (int i = 0; i < k; ++i) {
        const double t = (2.0 * i + 1.0) * kPi / k;
        const Vec2 local(e.a * rv * std::cos(t), e.b * rv * std::sin(t));
        out.push_back(e.c + rotate(local, cs, sn));
    }
    return out;
}

double circumscribed_polygon_radius(const Ellipse& e, int k) {
    double r = 0.0;
    for (const Vec2& v : circumscribed_polygon(e, k)) r = std::max(r, (v - e.c).norm());
    return r;
}

bool ellipse_contains(const Ellipse& e, const Vec2& p, double tol) {
    const Vec2 q = rotate(p - e.c, std::cos(e.angle), -std::sin(e.angle));
    const double x = q.x() / e.a, y = q.y() / e.b;
    return x * x + y * y <= 1.0 + tol;
}

}  // namespace matrvo
