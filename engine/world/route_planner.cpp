#include "matrvo/route_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace matrvo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 outward_normal(const Vec2& a, const Vec2& b) {  // of edge a -> b of a CCW polygon
    const Vec2 e = (b - a).normalized();
    return Vec2(e.y(), -e.x());
}

}  // namespace

RoutePlanner::RoutePlanner(const std::vector<Polygon>& obstacles, double clearance) {
    if (!(clearance > 0.0) || !std::isfinite(clearance))
        throw std::invalid_argument("RoutePlanner: clearance must be > 0");
    clearance_ = clearance;
    for (Polygon p : obstacles) {
        if (p.size() < 3) throw std::invalid_argument("RoutePlanner: obstacle with < 3 vertices");
        if (!is_counter_clockwise(p)) std::reverse(p.begin(), p.end());
        obstacles_.push_back(std::move(p));
    }
    // A node at distance `clearance` from both edges of every convex corner (on the bisector;
    // at most 2 clearances out for sharp corners), kept when it is outside every obstacle.
    for (const Polygon& p : obstacles_) {
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2& prev = p[(i + n - 1) % n];
            const Vec2& v = p[i];
            const Vec2& nxt = p[(i + 1) % n];
            if (orientation(prev, v, nxt) <= 0) continue;  // reflex or flat: never on a route
            corners_.push_back(v);
            const Vec2 n1 = outward_normal(prev, v), n2 = outward_normal(v, nxt);
            const double scale =
                std::min(2.0, 1.0 / std::max(1e-9, std::sqrt(0.5 * (1.0 + n1.dot(n2)))));
            const Vec2 node = v + clearance * scale * (n1 + n2).normalized();
            bool free = true;
            for (const Polygon& q : obstacles_) free = free && !contains_point(q, node);
            if (free) nodes_.push_back(node);
        }
    }
    const std::size_t m = nodes_.size();
    dist_.assign(m * m, kInf);
    for (std::size_t i = 0; i < m; ++i) {
        dist_[i * m + i] = 0.0;
        for (std::size_t j = i + 1; j < m; ++j)
            if (sight_clear(nodes_[i], nodes_[j]))
                dist_[i * m + j] = dist_[j * m + i] = (nodes_[i] - nodes_[j]).norm();
    }
    for (std::size_t k = 0; k < m; ++k)
        for (std::size_t i = 0; i < m; ++i) {
            const double dik = dist_[i * m + k];
            if (dik == kInf) continue;
            for (std::size_t j = 0; j < m; ++j)
                dist_[i * m + j] = std::min(dist_[i * m + j], dik + dist_[k * m + j]);
        }
}

bool RoutePlanner::visible(const Vec2& p, const Vec2& q) const {
    for (const Polygon& o : obstacles_) {
        const std::size_t n = o.size();
        for (std::size_t i = 0; i < n; ++i)
            if (segments_intersect(p, q, o[i], o[(i + 1) % n])) return false;
        if (contains_point(o, p) || contains_point(o, 0.5 * (p + q))) return false;
    }
    return true;
}

bool RoutePlanner::sight_clear(const Vec2& p, const Vec2& q, double pass) const {
    if (!visible(p, q)) return false;
    const double rho = 0.5 * clearance_;
    const Vec2 d = q - p;
    const double len2 = d.squaredNorm();
    if (len2 <= 0.0) return true;
    for (const Vec2& c : corners_) {
        if ((c - p).norm() < rho || (c - q).norm() < rho) continue;
        const double t = (c - p).dot(d) / len2;
        if (t <= 0.0 || t >= 1.0) continue;  // then the nearest point is an end, >= rho away
        if (std::abs(cross(d, c - p)) < pass * std::sqrt(len2)) return false;
    }
    return true;
}

RoutePlanner::Best RoutePlanner::best(const Vec2& from, const Vec2& to,
                                      std::vector<int>& seen_to) const {
    Best b;
    if (sight_clear(from, to)) {
        b.length = (to - from).norm();
        return b;
    }
    const std::size_t m = nodes_.size();
    // Nodes seen from `to`, once.
    seen_to.clear();
    for (std::size_t j = 0; j < m; ++j)
        if (sight_clear(nodes_[j], to)) seen_to.push_back(static_cast<int>(j));
    double best_len = kInf;
    for (std::size_t i = 0; i < m; ++i) {
        const double a = (nodes_[i] - from).norm();
        if (a < 0.5 * clearance_ || a >= best_len || !sight_clear(from, nodes_[i])) continue;
        for (const int sj : seen_to) {
            const auto j = static_cast<std::size_t>(sj);
            const double len = a + dist_[i * m + j] + (to - nodes_[j]).norm();
            if (len < best_len) {
                best_len = len;
                b.first = static_cast<int>(i);
            }
        }
    }
    if (b.first >= 0) b.length = best_len;
    return b;
}

Vec2 RoutePlanner::next(const Vec2& from, const Vec2& to, std::vector<int>& scratch) const {
    const Best b = best(from, to, scratch);
    return b.first < 0 ? to : nodes_[static_cast<std::size_t>(b.first)];
}

double RoutePlanner::route_length(const Vec2& from, const Vec2& to) const {
    std::vector<int> scratch;
    return best(from, to, scratch).length;
}

}  // namespace matrvo
