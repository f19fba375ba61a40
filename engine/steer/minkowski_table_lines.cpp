#include "steer/minkowski_table_lines.hpp"

#include <tuple>

#include "steer/velocity_obstacle.hpp"

namespace matrvo {

namespace {

// An order of the agents that both agents of a pair agree on and that does not depend on dense
// indices, so results stay independent of insertion order (and of threads).
bool precedes(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    return std::tie(f.pos[a].x(), f.pos[a].y(), f.heading[a], f.kind[a]) <
           std::tie(f.pos[b].x(), f.pos[b].y(), f.heading[b], f.kind[b]);
}

}  // namespace

TablePair table_pair(const ConstraintFrame& f, const MinkowskiTable& table, std::uint32_t a,
                     std::uint32_t b) {
    TablePair t;
    t.ka0 = table.kind(static_cast<int>(f.kind[a]), 0);
    t.kb0 = table.kind(static_cast<int>(f.kind[b]), 0);
    t.flip = precedes(f, b, a);
    return t;
}

VoNearest table_tuple_pair_vo(const ConstraintFrame& f, const MinkowskiTable& table,
                              const TablePair& t, std::uint32_t a, std::uint32_t b, std::uint32_t i,
                              std::uint32_t j, TableHull& m) {
    // ORCA's reciprocity (Theorem 2) needs a and b to avoid the same velocity obstacle, i.e. b's
    // sum to be exactly -1 times a's. The entry for (a, b) sweeps b's tuple and the entry for
    // (b, a) sweeps a's: two different over-approximations, whose half-planes can have normals
    // far apart (other leg near the obstacle's axis), and then the pair's two halves of the
    // avoidance do not add up. So the pair is looked up from the agent that precedes, and the
    // other agent uses the point reflection of that sum (a half-turn keeps the hull order).
    //
    // The entry is an over-approximation, which is conservative for the velocity obstacle of two
    // tuples apart but not for the collision case: when the entry contains the origin while the
    // exact sum does not (the bin's sweep reaches over the other agent: the origin was up to
    // 0.75 m deep on the mixed ring), vo_nearest treats the tuples as overlapping and asks them
    // to leave the entry within one time step instead of avoiding the exact sum over the horizon.
    // In crowds that demand (depth / dt, e.g. 0.5 m/s for 5 cm) made programs infeasible and the
    // least-penetration fallback then let real outlines touch. So a pair whose entry contains
    // the origin is decided with the exact sum, as matrvo does: both agents see the same entry
    // (point reflection), so both take this branch, and the exact sums are reflections as well.
    const int ka = t.ka0 + static_cast<int>(i - f.tuple_begin[a]);
    const int kb = t.kb0 + static_cast<int>(j - f.tuple_begin[b]);
    const Vec2 rel = f.pos[b] - f.pos[a];
    if (t.flip) {
        table.lookup(kb, f.heading[b], f.cs[b], f.sn[b], ka, f.heading[a], f.cs[a], f.sn[a], -rel,
                     m);
        m.transform(-1.0, 0.0, Vec2::Zero());
    } else {
        table.lookup(ka, f.heading[a], f.cs[a], f.sn[a], kb, f.heading[b], f.cs[b], f.sn[b], rel,
                     m);
    }
    const Vec2 v = f.vel[a] - f.vel[b];
    // The same test that picks the collision case (no tangent legs), so nothing else does.
    const VoNearest r = vo_nearest(m.view(), v, f.tau, f.dt);
    if (!r.overlapping) return r;
    return exact_tuple_pair_vo(f, i, j, v);
}

void ctmat_table_agent_lines(const ConstraintFrame& f, const MinkowskiTable& table, std::uint32_t a,
                             std::uint32_t b, std::vector<HalfPlane>& out) {
    const VoQuery q = agent_vo_query(f, a, b);
    const double vmax = max_relative_speed(f, a, b);
    const std::uint32_t a0 = f.tuple_begin[a], a1 = f.tuple_begin[a + 1];
    const std::uint32_t b0 = f.tuple_begin[b], b1 = f.tuple_begin[b + 1];
    const bool single = (a1 - a0 == 1) && (b1 - b0 == 1);  // already tested at agent level
    const TablePair t = table_pair(f, table, a, b);
    TableHull m;
    for (std::uint32_t i = a0; i < a1; ++i)
        for (std::uint32_t j = b0; j < b1; ++j) {
            if (!single && !can_meet(f.tbound[i], f.tbound[j], vmax, f.tau)) continue;
            out.push_back(
                half_plane_from(q.v_a, table_tuple_pair_vo(f, table, t, a, b, i, j, m), q.share));
        }
}

}  // namespace matrvo
