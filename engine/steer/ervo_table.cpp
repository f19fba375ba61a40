#include "steer/ervo_table.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/ellipse_polygon.hpp"
#include "geometry/minkowski.hpp"

namespace matrvo {

ErvoTable::ErvoTable(const Ellipse& a, const Ellipse& b, const ErvoTableOptions& options) {
    const int count = std::max(1, static_cast<int>(std::ceil(kTwoPi / options.bin - 1e-9)));
    bin_ = kTwoPi / count;  // equal bins that tile the full turn
    offset_b_ = b.c;
    const int k = std::clamp(options.polygon_vertices, 3, kCircleHullCapacity / 2);

    CircleHull hull_a;
    const Polygon poly_a = circumscribed_polygon(a, k);
    if (!convex_polygon_hull(poly_a, 0.0, hull_a))
        throw std::invalid_argument("ErvoTable: bad ellipse A");

    Ellipse qb = b;
    qb.c = Vec2::Zero();
    const Polygon poly_b = circumscribed_polygon(qb, k);
    double rho = 0.0;
    for (const Vec2& v : poly_b) rho = std::max(rho, v.norm());
    // Rotating by at most bin / 2 about B's origin moves a point at distance rho by at most
    // rho * 2 sin(bin / 4): the inflated polygon of the bin centre covers the whole bin.
    const double inflate = rho * 2.0 * std::sin(bin_ / 4.0);

    entries_.resize(static_cast<size_t>(count));
    Polygon rotated(poly_b.size());
    CircleHull hull_b;
    for (int i = 0; i < count; ++i) {
        const double phi = (i + 0.5) * bin_;
        const double cs = std::cos(phi), sn = std::sin(phi);
        for (size_t j = 0; j < poly_b.size(); ++j) rotated[j] = rotate(poly_b[j], cs, sn);
        if (!convex_polygon_hull(rotated, inflate, hull_b) ||
            !minkowski_difference(hull_b.view(), hull_a.view(), entries_[static_cast<size_t>(i)]))
            throw std::invalid_argument("ErvoTable: bad ellipse B");
    }
}

int ErvoTable::bin_of(double relative_heading) const {
    return angle_bin(relative_heading, bin_, bins());
}

void ErvoTable::lookup(const Vec2& pos_a, double heading_a, const Vec2& pos_b, double heading_b,
                       CircleHull& out) const {
    const CircleHull& e = entries_[static_cast<size_t>(bin_of(heading_b - heading_a))];
    const double ca = std::cos(heading_a), sa = std::sin(heading_a);
    // B's ellipse centre rotates exactly with B; the table holds the rest in A's frame.
    const Vec2 t = pos_b - pos_a + rotate(offset_b_, std::cos(heading_b), std::sin(heading_b));
    out.clear();
    for (int k = 0; k < e.size(); ++k) {
        const Circle& c = e.circle(k);
        out.push(Circle{rotate(c.c, ca, sa) + t, c.r}, rotate(e.normal(k), ca, sa));
    }
}

}  // namespace matrvo
