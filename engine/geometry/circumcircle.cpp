#include "geometry/circumcircle.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

std::optional<Circle> circumcircle(const Vec2& a, const Vec2& b, const Vec2& c) {
    // Work relative to a so that the formula does not lose digits far from the origin.
    const Vec2 ab = b - a, ac = c - a;
    const double d = 2.0 * cross(ab, ac);
    const double scale = std::max(ab.squaredNorm(), ac.squaredNorm());
    if (!(std::abs(d) > 1e-14 * scale)) return std::nullopt;
    const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
    const Vec2 o((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
    Circle out;
    out.c = a + o;
    // The largest of the three distances, so that the rounded circle really passes through or
    // around every vertex.
    out.r = std::max({(a - out.c).norm(), (b - out.c).norm(), (c - out.c).norm()});
    return out;
}

Circle triangle_enclosing_disc(const Vec2& a, const Vec2& b, const Vec2& c) {
    const Vec2* p[3] = {&a, &b, &c};
    // Longest edge (i, j) opposite vertex k; obtuse or right at k iff k lies in its diametral disc.
    int k = 0;
    double best = -1.0;
    for (int i = 0; i < 3; ++i) {
        const double len = (*p[(i + 1) % 3] - *p[(i + 2) % 3]).squaredNorm();
        if (len > best) best = len, k = i;
    }
    const Vec2& u = *p[(k + 1) % 3];
    const Vec2& v = *p[(k + 2) % 3];
    const Vec2& w = *p[k];
    if ((u - w).dot(v - w) <= 0.0 || !circumcircle(a, b, c)) {
        Circle out;
        out.c = 0.5 * (u + v);
        out.r = std::max({(u - out.c).norm(), (v - out.c).norm(), (w - out.c).norm()});
        return out;
    }
    return *circumcircle(a, b, c);
}

}  // namespace matrvo
