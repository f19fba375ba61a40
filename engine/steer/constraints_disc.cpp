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

void disc_agent_lines(const ConstraintFrame& f, std::uint32_t a,
                      std::span<const std::uint32_t> neighbours, double reach_tau,
                      std::vector<HalfPlane>& out) {
    // One loop for all of a's pairs, with the disc VO inline: the pair is a few dozen operations,
    // so a's disc is read once and no call is made per pair.
    const Circle da = world_disc(f, a);
    for (const std::uint32_t b : neighbours) {
        if (!can_meet(f.bound[a], f.bound[b], max_relative_speed(f, a, b), reach_tau)) continue;
        out.push_back(disc_pair_half_plane(da, world_disc(f, b), agent_vo_query(f, a, b)));
    }
}

void disc_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                         std::vector<HalfPlane>& out) {
    const Circle d = world_disc(f, a);
    out.push_back(obstacle_segment_half_plane(d, d, e.p, e.q, f.vel[a], f.tau_obstacle, f.dt));
}

}  // namespace matrvo
