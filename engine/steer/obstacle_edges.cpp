#include "steer/obstacle_edges.hpp"

namespace matrvo {

void append_edges(const Polygon& polygon, std::vector<ObstacleEdge>& out) {
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2& p = polygon[k];
        const Vec2& q = polygon[(k + 1) % n];
        out.push_back(ObstacleEdge{p, q, Circle{0.5 * (p + q), 0.5 * (q - p).norm()}});
    }
}

}  // namespace matrvo
