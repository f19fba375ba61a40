// ORCA baseline: every agent is its minimum enclosing disc.
#include "steer/constraints_frame.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

namespace {
// The world disc shares its centre with the agent's bound (ShapeKind::bound is centred on it).
Circle world_disc(const ConstraintFrame& f, std::uint32_t a) {
    return Circle{f.bound[a].c, f.kinds[f.kind[a]].model->disc.r};
}
}  // namespace

void disc_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                      std::vector<HalfPlane>& out) {
    const VoQuery q = agent_vo_query(f, a, b);
    out.push_back(disc_pair_half_plane(world_disc(f, a), world_disc(f, b), q));
}

void disc_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                         std::vector<HalfPlane>& out) {
    const Circle d = world_disc(f, a);
    out.push_back(obstacle_segment_half_plane(d, d, e.p, e.q, f.vel[a], f.tau_obstacle, f.dt));
}

}  // namespace matrvo
