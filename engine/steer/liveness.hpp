#pragma once
// The liveness layer and the fallback heuristics of the steering step (docs/liveness_layer.md).
//
// Everything here changes only what an agent *wants*: its preferred velocity and its share of
// the avoidance effort between two agents (w_A / (w_A + w_B) with both weights seen alike by both
// agents, so the two shares still sum to one). No half-plane is removed or loosened, so the
// linear program's feasible set, and with it Theorem 2, is what the constraint builders made.
//
// Per agent (serial, once per compute_velocities, O(N), no allocation after the first steps):
//   - a ring buffer of positions over SimParams::liveness.window: the agent is *stalled* when it
//     has a goal, is not at it and came less than stall_distance closer to its (current) goal
//     over the window -- standing still, or circling in a slowly turning pinwheel -- while
//     held back (an agent the last step gave its preferred velocity is free, not stalled);
//   - a stalled agent's preferred velocity turns to its right by an angle that grows with the
//     time stalled (a side convention every agent shares), scaled by a per-agent factor drawn
//     from the seed and the agent's slot (never from a global generator);
//   - stalled agents are ordered by remaining distance, then slot: the farther from its goal,
//     the larger its responsibility weight (up to priority_gain times its own; 1 by default);
//   - an agent at its goal (parked) takes park_gain times its weight (1 by default: measured, a
//     parked agent that yields more is pushed off its goal and others' in turn, and one that
//     yields less leaves shipped scenes incomplete);
//   - an agent held back and pushed away from its goal (retreating: farther from it than a window
//     ago by more than stall_distance) takes retreat_weight as its weight (1 by default; below 1
//     the agent pushing it takes the larger share of clearing the way).
//   - a stalled agent *pinned* at the full turn (it moved less than stall_distance over the window,
//     so turning its preference found no way round, as a forklift whose forks straddle a pillar's
//     corner) for a whole window backs away: its preference is reversed (a turn of pi) until the
//     step gives it that preference (then it is free, no longer stalled) or for at most another
//     window, after which the full turn is tried again; within near_goal x size of the goal only
//     an agent that has been at this same goal before (pushed off it) backs away, the reversal
//     scaled down like the turn.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "geometry/held_bytes.hpp"
#include "matrvo/half_plane.hpp"
#include "matrvo/liveness_params.hpp"
#include "matrvo/types.hpp"
#include "steer/lp2d.hpp"

namespace matrvo {

// The layer's per-agent memory, indexed by the caller's stable agent slot.
class LivenessLayer {
  public:
    // One call per agent slot when the slot is (re)used: forgets its history.
    void reset_slot(std::uint32_t slot);

    // The input of one live agent for update().
    struct AgentInput {
        std::uint32_t slot = 0;
        Vec2 pos = Vec2::Zero();
        bool has_goal = false;
        Vec2 goal = Vec2::Zero();
        bool at_goal = false;
        double remaining = 0.0;  // m to the goal
        bool free = false;       // the last step gave it its preferred velocity (see above)
        double size = 0.0;       // m, radius of the disc containing the body (near_goal)
    };

    // Advances the layer by dt for the live agents (any order; results depend on slots only).
    void update(const LivenessParams& p, std::span<const AgentInput> agents, double dt);

    // The status of a slot after the last update (default: nothing changed). Inline: it is read
    // twice per agent per step.
    const LivenessStatus& status(std::uint32_t slot) const {
        return slot < memory_.size() ? memory_[slot].status : kNone;
    }
    std::size_t memory_bytes() const { return held_bytes(memory_, order_, key_); }

  private:
    static constexpr int kSamples = 8;
    static inline const LivenessStatus kNone{};
    struct Memory {
        std::array<Vec2, kSamples> samples{};
        int count = 0, next = 0;
        double since_sample = 0.0;
        double stuck = 0.0;              // s pinned at the full turn, then backing away (see above)
        std::optional<Vec2> arrived_at;  // the goal it last stood at since the slot was (re)used
        LivenessStatus status;
    };
    std::vector<Memory> memory_;
    std::vector<std::uint32_t> order_;  // stalled agents, reused between steps
    std::vector<double> key_;           // remaining distance by slot, reused
};

// The layer's factor on the responsibility weight of a slot (1 when the layer is off).
double liveness_weight(const LivenessLayer& layer, const LivenessParams& p, std::uint32_t slot);

// A built-in preferred velocity turned by the layer for a slot (as is when the layer is off).
Vec2 liveness_preferred(const LivenessLayer& layer, const LivenessParams& p, std::uint32_t slot,
                        const Vec2& pref);

// The per-agent factor in [0.75, 1.25] drawn from (seed, slot) by a fixed integer hash.
double liveness_agent_factor(std::uint64_t seed, std::uint32_t slot);

// `v` turned clockwise (to the right of its direction) by `angle` radians.
Vec2 turn_right(const Vec2& v, double angle);

// SimParams::sidestep: when the solved velocity v makes less than a quarter of the preferred
// speed along the preferred velocity, solve the same lines again with the preference turned 45
// degrees away from the nearest neighbour (right when exactly aligned). The second answer is kept
// only if that program is feasible; `lp.feasible` stays true either way. Only the objective
// changes: the answer satisfies every line the first solve had.
Vec2 sidestep(std::span<const HalfPlane> lines, std::size_t n_obst, double max_speed,
              const Vec2& pref, const Vec2& v, const Vec2& self_centre, const Vec2* nearest_centre,
              LpScratch& lp);

// SimParams::horizon_backoff: while infeasible, halve the agents' horizon (never below dt) and
// solve again, at most `backoff` times; the obstacle lines ([0, n_obst)) and their horizon are
// kept. rebuild(tau) must cut `lines` back to n_obst and append the agent lines at horizon tau.
// From the second halving on, the preference shrinks with the horizon, pref * min(1, 2 tau' /
// tau), and `pref` is left holding the one of the last solve: an agent that can keep clear only
// over a quarter of its horizon also slows, rather than running on at full speed until no
// horizon has an answer (docs/liveness_layer.md). When every shorter horizon is infeasible too,
// the answer is the least-penetration point of the shortest one.
template <class RebuildAgentLines>
Vec2 solve_with_shorter_horizons(int backoff, double tau, double dt, Vec2 v,
                                 std::vector<HalfPlane>& lines, std::size_t n_obst,
                                 double max_speed, Vec2& pref, LpScratch& lp,
                                 RebuildAgentLines&& rebuild) {
    const double tau0 = tau;
    const Vec2 pref0 = pref;
    for (int h = 0; h < backoff && !lp.feasible && tau > dt; ++h) {
        tau = std::max(dt, 0.5 * tau);
        rebuild(tau);
        pref = std::min(1.0, 2.0 * tau / tau0) * pref0;
        v = solve_velocity(lines, n_obst, max_speed, pref, lp);
    }
    return v;
}

}  // namespace matrvo
