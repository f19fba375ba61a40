// MATRVO: one half-plane per pair of CTMAT tuples (paper Sec. 4.3, Theorem 2), skipping pairs
// whose bounding discs provably cannot meet within the horizon.
#include "steer/constraints_frame.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

void ctmat_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                       std::vector<HalfPlane>& out) {
    const VoQuery q = agent_vo_query(f, a, b);
    const double vmax = max_relative_speed(f, a, b);
    const std::uint32_t a0 = f.tuple_begin[a], a1 = f.tuple_begin[a + 1];
    const std::uint32_t b0 = f.tuple_begin[b], b1 = f.tuple_begin[b + 1];
    const bool single = (a1 - a0 == 1) && (b1 - b0 == 1);  // already tested at agent level
    for (std::uint32_t i = a0; i < a1; ++i) {
        for (std::uint32_t j = b0; j < b1; ++j) {
            if (!single && !can_meet(f.tbound[i], f.tbound[j], vmax, f.tau)) continue;
            out.push_back(
                half_plane_from(q.v_a, exact_tuple_pair_vo(f, i, j, q.v_a - q.v_b), q.share));
        }
    }
}

void ctmat_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                          std::vector<HalfPlane>& out) {
    const double vmax = f.speed_bound[a];
    const std::uint32_t a0 = f.tuple_begin[a], a1 = f.tuple_begin[a + 1];
    for (std::uint32_t i = a0; i < a1; ++i) {
        if (a1 - a0 > 1 && !can_meet(f.tbound[i], e.bound, vmax, f.tau_obstacle)) continue;
        out.push_back(obstacle_segment_half_plane(f.t0[i], f.t1[i], e.p, e.q, f.vel[a],
                                                  f.tau_obstacle, f.dt));
    }
}

}  // namespace matrvo
