#include "geometry/outline_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/polygon.hpp"

namespace matrvo {
namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

void check_repeats(const Polygon& poly, const std::string& file, const std::string& field) {
    const int n = static_cast<int>(poly.size());
    auto at = [&](int i) { return field + "/" + std::to_string(i); };
    for (int i = 1; i < n; ++i)
        if ((poly[i] - poly[i - 1]).norm() < limits::kDuplicateVertexDistance)
            throw InputError(file, at(i),
                             "duplicate consecutive point: vertex " + std::to_string(i) +
                                 " repeats vertex " + std::to_string(i - 1));
    if ((poly[n - 1] - poly[0]).norm() < limits::kDuplicateVertexDistance)
        throw InputError(file, at(n - 1),
                         "the last vertex repeats the first; the polygon closes itself, "
                         "omit the closing vertex");
    // Any two equal vertices: sort the indices by coordinates, equal points become neighbours.
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](int i) { return std::make_pair(poly[i].x(), poly[i].y()); };
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
    int first = -1, second = -1;
    for (std::size_t k = 1; k < order.size(); ++k) {
        const int a = order[k - 1], b = order[k];
        if (key(a) != key(b)) continue;
        if (second < 0 || b < second) first = a, second = b;  // report the earliest repeat
    }
    if (second >= 0)
        throw InputError(file, at(second),
                         "vertex " + std::to_string(second) + " repeats vertex " +
                             std::to_string(first) + " (" + fmt(poly[first].x()) + ", " +
                             fmt(poly[first].y()) +
                             "): the outline touches itself; an obstacle with a hole needs two "
                             "obstacles");
}

void check_spikes(const Polygon& poly, const std::string& file, const std::string& field) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 in = poly[i] - poly[(i + n - 1) % n];
        const Vec2 out = poly[(i + 1) % n] - poly[i];
        // Turning back: the edges point in opposite directions and make (nearly) no angle.
        if (in.dot(out) >= 0.0) continue;
        if (std::abs(cross(in, out)) > std::sin(kMinSpikeAngle) * in.norm() * out.norm()) continue;
        throw InputError(
            file, field + "/" + std::to_string(i),
            "spike: the edges at vertex " + std::to_string(i) + " fold back onto each other");
    }
}

}  // namespace

void check_outline(const Polygon& poly, const std::string& file, const std::string& field) {
    const int n = static_cast<int>(poly.size());
    if (n < 3)
        throw InputError(file, field,
                         "a polygon needs at least 3 vertices, got " + std::to_string(n));
    check_repeats(poly, file, field);
    bool collinear = true;
    for (int i = 2; i < n && collinear; ++i)
        collinear = orientation(poly[0], poly[1], poly[i]) == 0;
    if (collinear) throw InputError(file, field, "zero area: all vertices are collinear");
    if (const auto e = find_self_intersection(poly)) {
        auto edge = [n](int k) {
            return std::to_string(k) + " (vertex " + std::to_string(k) + " to " +
                   std::to_string((k + 1) % n) + ")";
        };
        throw InputError(file, field + "/" + std::to_string(e->second),
                         "polygon is not simple: edge " + edge(e->first) + " and edge " +
                             edge(e->second) + " intersect");
    }
    const double diam = diameter(poly);
    const double a = area(poly);
    if (a <= 1e-9 * diam * diam)
        throw InputError(file, field, "zero area: the polygon area is " + fmt(a) + " m^2");
    check_spikes(poly, file, field);  // exact folds are reported above, as touching edges
}

}  // namespace matrvo
