#pragma once
// The velocity constraints of one agent in one step, with the two method switches: which builder
// makes the obstacle lines and which the agent lines.
#include <cstdint>
#include <span>
#include <vector>

#include "matrvo/half_plane.hpp"
#include "matrvo/method.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/minkowski_table.hpp"
#include "steer/neighbour_grid.hpp"
#include "steer/pair_vos.hpp"

namespace matrvo {

// What the builders take from SimParams and the tables.
struct LineRules {
    Method method = Method::matrvo;
    // The agents' horizon of the skip test: the full one, also while the horizon back-off builds
    // lines at a shorter frame horizon, so that the same neighbours are kept.
    double reach_tau = 3.0;
    double neighbour_dist = 10.0;
    const MinkowskiTable* tuples = nullptr;  // matrvo-pre
};

// Per-thread working memory of the builders.
struct LineScratch {
    std::vector<Neighbour> neighbours;
    std::vector<HalfPlane> lines;
    ConstraintScratch cs;
};

// Lines of a against every obstacle edge it can reach within f.tau_obstacle, in edge order.
void obstacle_lines(Method method, const ConstraintFrame& f, std::uint32_t a, ConstraintScratch& cs,
                    std::vector<HalfPlane>& out);

// Lines of a against each of `neighbours` it can meet within rules.reach_tau, at the frame's
// horizon f.tau, in the order given.
void agent_lines(const LineRules& rules, const ConstraintFrame& f, std::uint32_t a,
                 std::span<const std::uint32_t> neighbours, ConstraintScratch& cs,
                 std::vector<HalfPlane>& out);

// The lines of agent a this step into w.lines: obstacle lines first (hard in the LP fallback),
// then agent lines nearest neighbour first, against the neighbours every agent has chosen in
// `frame` (of which f is the view; the shares ask the partners' lists: pair_share). With `pairs`
// (laid out and computed for this step: pair_vos.hpp) the agent lines are read from the shared
// pair VOs, the same lines. Returns the number of obstacle lines.
std::size_t chosen_step_lines(const LineRules& rules, const ConstraintFrame& f,
                              const StepFrame& frame, std::uint32_t a, LineScratch& w,
                              const PairVos* pairs);

}  // namespace matrvo
