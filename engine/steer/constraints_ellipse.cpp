// ERVO baseline: elliptical agents; agent pairs use the precomputed Minkowski sums of the
// circumscribed ellipse polygons by relative orientation (ervo_table.hpp), obstacle edges the
// exact Minkowski sum of the edge and the agent's circumscribed polygon.
#include "geometry/minkowski.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/ervo_table.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

void ellipse_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                         ConstraintScratch& s, std::vector<HalfPlane>& out) {
    const std::size_t nk = f.kinds.size();
    const ErvoTable& table = *f.ervo[f.kind[a] * nk + f.kind[b]];
    table.lookup(f.pos[a], f.heading[a], f.pos[b], f.heading[b], s.hull);
    const VoQuery q = agent_vo_query(f, a, b);
    out.push_back(hull_half_plane(s.hull.view(), q));
}

void ellipse_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                            ConstraintScratch& s, std::vector<HalfPlane>& out) {
    // The agent's circumscribed polygon in the world frame, as a hull of radius-0 circles.
    const Polygon& local = f.kinds[f.kind[a]].ellipse_polygon;
    s.agent_hull.clear();
    {
        // convex_polygon_hull wants the vertices; transform into a fixed-size stack buffer.
        std::array<Vec2, kCircleHullCapacity> w;
        const std::size_t n = std::min<std::size_t>(local.size(), w.size());
        for (std::size_t k = 0; k < n; ++k) w[k] = rotate(local[k], f.cs[a], f.sn[a]) + f.pos[a];
        convex_polygon_hull(std::span<const Vec2>(w.data(), n), 0.0, s.agent_hull);
    }
    TupleHull edge;
    segment_hull(e.p, e.q, 0.0, edge);
    minkowski_difference(edge.view(), s.agent_hull.view(), s.sum);
    VoQuery q;
    q.v_a = f.vel[a];
    q.v_b = Vec2::Zero();
    q.tau = f.tau_obstacle;
    q.dt = f.dt;
    q.share = 1.0;
    out.push_back(hull_half_plane(s.sum.view(), q));
}

}  // namespace matrvo
