#include "steer/pair_vos.hpp"

#include <algorithm>

#include "steer/minkowski_table_lines.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

bool PairVos::shares(Method method) {
    return method == Method::matrvo || method == Method::matrvo_pre;
}

void PairVos::start(const StepFrame& frame) {
    max_neighbours_ = frame.max_neighbours;
    const std::size_t slots = frame.size() * max_neighbours_;
    if (mirror_.size() < slots) {
        mirror_.resize(slots);
        first_.resize(slots);
        meet_.resize(slots);
    }
    if (base_.size() < frame.size() + 1) base_.resize(frame.size() + 1);
}

void PairVos::link(const StepFrame& frame, std::uint32_t a) {
    const std::span<const std::uint32_t> near = frame.neighbours(a);
    const std::size_t ta = frame.tuple_begin[a + 1] - frame.tuple_begin[a];
    std::uint32_t count = 0;
    for (std::size_t k = 0; k < near.size(); ++k) {
        const std::uint32_t b = near[k];
        const std::size_t s = a * max_neighbours_ + k;
        mirror_[s] = neighbour_slot(frame, b, a);
        if (!owns(a, b, k)) continue;
        first_[s] = count;
        count += static_cast<std::uint32_t>(ta * (frame.tuple_begin[b + 1] - frame.tuple_begin[b]));
    }
    base_[a + 1] = count;  // a's count until lay_out turns it into a prefix
}

void PairVos::lay_out(const StepFrame& frame) {
    base_[0] = 0;
    for (std::size_t a = 0; a < frame.size(); ++a) base_[a + 1] += base_[a];
    // The owned pairs vary a little from step to step: an eighth of headroom when the store must
    // grow, rather than the vector's doubling, keeps it near the largest step's need.
    const std::size_t need = base_[frame.size()];
    if (entries_.capacity() < need) entries_.reserve(need + need / 8);
    if (entries_.size() < need) entries_.resize(need);
}

void PairVos::compute_owned(const ConstraintFrame& f, const StepFrame& frame, std::uint32_t a,
                            double reach_tau, const MinkowskiTable* table) {
    const std::span<const std::uint32_t> near = frame.neighbours(a);
    TableHull m;
    for (std::size_t k = 0; k < near.size(); ++k) {
        const std::uint32_t b = near[k];
        if (!owns(a, b, k)) continue;  // b computes it
        const double vmax = max_relative_speed(f, a, b);
        const bool meet = can_meet(f.bound[a], f.bound[b], vmax, reach_tau);
        meet_[a * max_neighbours_ + k] = meet;
        if (!meet) continue;
        const Vec2 v = f.vel[a] - f.vel[b];
        Entry* e = &entries_[base_[a] + first_[a * max_neighbours_ + k]];
        const TablePair tp = table ? table_pair(f, *table, a, b) : TablePair{};
        // The loops and skips of ctmat_agent_lines, entry (i, j) at i * T_b + j.
        const std::uint32_t a0 = f.tuple_begin[a], a1 = f.tuple_begin[a + 1];
        const std::uint32_t b0 = f.tuple_begin[b], b1 = f.tuple_begin[b + 1];
        const bool single = (a1 - a0 == 1) && (b1 - b0 == 1);
        for (std::uint32_t i = a0; i < a1; ++i)
            for (std::uint32_t j = b0; j < b1; ++j, ++e) {
                e->line = single || can_meet(f.tbound[i], f.tbound[j], vmax, f.tau);
                if (!e->line) continue;
                const VoNearest r = table ? table_tuple_pair_vo(f, *table, tp, a, b, i, j, m)
                                          : exact_tuple_pair_vo(f, i, j, v);
                e->u = r.u;
                e->normal = r.normal;
            }
    }
}

void PairVos::agent_lines(const ConstraintFrame& f, const StepFrame& frame, std::uint32_t a,
                          std::vector<HalfPlane>& out) const {
    const std::span<const std::uint32_t> near = frame.neighbours(a);
    const std::size_t ta = tuples(f, a);
    for (std::size_t k = 0; k < near.size(); ++k) {
        const std::uint32_t b = near[k];
        const bool own = owns(a, b, k);
        // The owner's verdict of the skip test (compute_owned), from the owner's slot.
        const std::size_t slot =
            own ? a * max_neighbours_ + k
                : b * max_neighbours_ + static_cast<std::size_t>(mirror_[a * max_neighbours_ + k]);
        if (!meet_[slot]) continue;
        // pair_share, with the partner's slot that link found.
        const double share = pair_share(mirror_[a * max_neighbours_ + k] >= 0, f.responsibility[a],
                                        f.responsibility[b]);
        const std::size_t tb = tuples(f, b);
        if (own) {
            const Entry* e = entries_of(a, k);
            for (std::size_t n = 0; n < ta * tb; ++n)
                if (e[n].line)
                    out.push_back(half_plane_from(f.vel[a], VoNearest{e[n].u, e[n].normal}, share));
            continue;
        }
        // b's entries are (j, i) at j * T_a + i, for B against A: negated, they are A's.
        const Entry* e = entries_of(b, static_cast<std::size_t>(mirror_[a * max_neighbours_ + k]));
        for (std::size_t i = 0; i < ta; ++i)
            for (std::size_t j = 0; j < tb; ++j) {
                const Entry& x = e[j * ta + i];
                if (x.line)
                    out.push_back(half_plane_from(f.vel[a], VoNearest{-x.u, -x.normal}, share));
            }
    }
}

}  // namespace matrvo
