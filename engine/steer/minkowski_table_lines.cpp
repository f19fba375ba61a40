#include "steer/minkowski_table_lines.hpp"

#include "steer/velocity_obstacle.hpp"

namespace matrvo {

void ctmat_table_agent_lines(const ConstraintFrame& f, const MinkowskiTable& table,
                             std::uint32_t a, std::uint32_t b, std::vector<HalfPlane>& out) {
    const VoQuery q = agent_vo_query(f, a, b);
    const double vmax = max_relative_speed(f, a, b);
    const std::uint32_t a0 = f.tuple_begin[a], a1 = f.tuple_begin[a + 1];
    const std::uint32_t b0 = f.tuple_begin[b], b1 = f.tuple_begin[b + 1];
    const bool single = (a1 - a0 == 1) && (b1 - b0 == 1);  // already tested at agent level
    const int ka0 = table.kind(static_cast<int>(f.kind[a]), 0);
    const int kb0 = table.kind(static_cast<int>(f.kind[b]), 0);
    const Vec2 rel = f.pos[b] - f.pos[a];
    TableHull m;
    for (std::uint32_t i = a0; i < a1; ++i) {
        for (std::uint32_t j = b0; j < b1; ++j) {
            if (!single && !can_meet(f.tbound[i], f.tbound[j], vmax, f.tau)) continue;
            table.lookup(ka0 + static_cast<int>(i - a0), f.heading[a], f.cs[a], f.sn[a],
                         kb0 + static_cast<int>(j - b0), f.heading[b], f.cs[b], f.sn[b], rel, m);
            out.push_back(hull_half_plane(m.view(), q));
        }
    }
}

}  // namespace matrvo
