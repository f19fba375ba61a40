#pragma once
// Each neighbour pair's velocity obstacles computed once per step for both agents (matrvo,
// matrvo-pre). The VO of B seen from A and that of A seen from B are point reflections of each
// other: M_BA = -M_AB and v_BA = -v_AB, and every operation from the inputs to the nearest point
// is odd in them (differences, products of two negated factors, square roots of squares,
// comparisons of such), so the nearest point of one is the negated nearest point of the other
// bit for bit (tests/steer/test_pair_vos.cpp). When b is among a's neighbours and a among b's,
// the agent with the smaller index computes the pair and the other reads the negated answer;
// each agent still makes its own line through its own velocity with its own share, so the
// lines, the programs and the trajectories are exactly those of building every pair twice.
//
// matrvo-pre's table entries are shared the same way: both agents of a pair already look the
// entry up from the same one and the other takes its point reflection
// (minkowski_table_lines.hpp), so its answers are negations of each other too. ERVO's ellipse
// sums are looked up in each agent's own frame and are not; orca's closed-form disc pair (about
// 40 ns) costs no more than finding and reading the partner's answer, and sharing measured
// 10-15 % slower for it (docs/performance.md).
//
// Use per step: StepFrame::choose_neighbours for every agent, start, link for every agent (any
// order, any thread: each writes only its own slots), lay_out (serial), compute_owned for every
// agent (each writes only its own pairs), then agent_lines for every agent. The store holds the
// owned pairs only, T_a x T_b entries each.
#include <cstdint>
#include <vector>

#include "geometry/held_bytes.hpp"
#include "matrvo/half_plane.hpp"
#include "matrvo/method.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/minkowski_table.hpp"

namespace matrvo {

class PairVos {
  public:
    // Whether `method` steers through the shared pair VOs (matrvo, matrvo-pre).
    static bool shares(Method method);

    // Sizes the per-neighbour slots for `frame` (grow once, then reused).
    void start(const StepFrame& frame);
    // Which of a's pairs a owns, where b keeps a (for the partner's lookup) and how many entries
    // a's owned pairs take.
    void link(const StepFrame& frame, std::uint32_t a);
    // Each agent's first entry (a prefix over the agents, serial) and the store's size.
    void lay_out(const StepFrame& frame);

    // The pairs of agent a that a owns (see above), at horizon f.tau; `reach_tau` is the horizon
    // of the skip test (LineRules::reach_tau). With `table` (matrvo-pre) the sums come from it.
    void compute_owned(const ConstraintFrame& f, const StepFrame& frame, std::uint32_t a,
                       double reach_tau, const MinkowskiTable* table);

    // a's lines against its neighbours, in the order and with the skips of agent_lines() (the
    // agent-level skip as compute_owned decided it this step).
    void agent_lines(const ConstraintFrame& f, const StepFrame& frame, std::uint32_t a,
                     std::vector<HalfPlane>& out) const;

    std::size_t memory_bytes() const {
        return entries_.capacity() * sizeof(Entry) + held_bytes(mirror_, first_, meet_, base_);
    }

  private:
    struct Entry {
        Vec2 u = Vec2::Zero();
        Vec2 normal = Vec2::UnitX();
        bool line = false;  // false: the pair's skip test dropped this tuple pair
    };
    static std::size_t tuples(const ConstraintFrame& f, std::uint32_t a) {
        return f.tuple_begin[a + 1] - f.tuple_begin[a];
    }
    // a owns its pair with its k-th neighbour b unless b < a and b keeps a among its neighbours.
    bool owns(std::uint32_t a, std::uint32_t b, std::size_t k) const {
        return !(b < a && mirror_[a * max_neighbours_ + k] >= 0);
    }
    const Entry* entries_of(std::uint32_t a, std::size_t k) const {
        return &entries_[base_[a] + first_[a * max_neighbours_ + k]];
    }

    std::size_t max_neighbours_ = 0;
    // Per agent and neighbour slot: the slot of the agent in the neighbour's list (-1 when it is
    // not there: the agent then takes the whole share, pair_share), and the first of the pair's
    // entries relative to the agent's base (owned pairs).
    std::vector<int> mirror_;
    std::vector<std::uint32_t> first_;
    // Per owned slot: the pair passed the agent-level skip test (can_meet), decided once in
    // compute_owned for both agents (the test is symmetric in the pair).
    std::vector<std::uint8_t> meet_;
    std::vector<std::size_t> base_;  // per agent + 1: first entry (after lay_out)
    std::vector<Entry> entries_;
};

// The slot of a in b's neighbour list, or -1 (b's list as chosen this step).
inline int neighbour_slot(const StepFrame& frame, std::uint32_t b, std::uint32_t a) {
    return slot_in(frame.neighbours(b), a);
}

}  // namespace matrvo
