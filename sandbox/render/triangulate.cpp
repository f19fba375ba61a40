#include "render/triangulate.hpp"

#include <algorithm>
#include <numeric>

namespace matrvo::render {
namespace {

double signed_area(const Polygon& p) {
    double a = 0.0;
    for (std::size_t i = 0, n = p.size(); i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
    return 0.5 * a;
}

// Point strictly inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate(const Polygon& poly) {
    std::vector<std::array<int, 3>> out;
    const int n = static_cast<int>(poly.size());
    if (n < 3) return out;
    std::vector<int> idx(static_cast<std::size_t>(n));
    std::iota(idx.begin(), idx.end(), 0);
    if (signed_area(poly) < 0.0) std::reverse(idx.begin(), idx.end());
    out.reserve(static_cast<std::size_t>(n - 2));

    // An ear is a convex vertex whose triangle holds no other remaining vertex. A simple polygon
    // always has one; the guard stops on numerically degenerate input instead of looping.
    int guard = 0;
    std::size_t i = 0;
    while (idx.size() > 3 && guard < 2 * n * n) {
        ++guard;
        const std::size_t m = idx.size();
        const int ia = idx[(i + m - 1) % m], ib = idx[i % m], ic = idx[(i + 1) % m];
        const Vec2 &a = poly[ia], &b = poly[ib], &c = poly[ic];
        bool ear = cross(b - a, c - b) > 0.0;
        for (std::size_t k = 0; ear && k < m; ++k) {
            const int v = idx[k];
            if (v == ia || v == ib || v == ic) continue;
            if (poly[v] == a || poly[v] == b || poly[v] == c) continue;
            if (in_triangle(poly[v], a, b, c)) ear = false;
        }
        if (ear) {
            out.push_back({ia, ib, ic});
            idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i % m));
            i = (i % m + m - 2) % (m - 1);  // step back: the previous vertex may have become an ear
        } else {
            i = (i + 1) % m;
        }
    }
    if (idx.size() == 3) out.push_back({idx[0], idx[1], idx[2]});
    return out;
}

}  // namespace matrvo::render
