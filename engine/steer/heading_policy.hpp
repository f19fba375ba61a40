#pragma once
// The heading policies of AgentDef::heading_policy: what an agent's heading becomes for its new
// velocity (fixed, velocity, fit), from the step's frame only, so the answer does not depend on
// agent order or threads.
#include <cstdint>
#include <span>
#include <vector>

#include "matrvo/agent_def.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/heading_fit_frame.hpp"

namespace matrvo {

// How fast an agent may turn during a step, as its neighbours' sweep checks allow for it.
double policy_turn_rate(const AgentDef& def);

// Per-thread working memory.
struct HeadingScratch {
    std::vector<double> turn_rates;  // of the neighbours, in neighbour order
    FrameFitScratch fit;
};

// The new heading of agent a (defined by `def`, preferred velocity `pref`) for new velocity v.
// `neighbours` are a's neighbours of this step; `turn_rate` is policy_turn_rate of every agent by
// dense index.
//   fixed:    unchanged;
//   velocity: toward v at most max_turn_rate * dt, and only as far as the swept body stays clear
//             (checked_turn); unchanged when v is too slow to have a meaningful direction;
//   fit:      paper Sec. 6 (fit_heading), with the initial heading as the rest heading.
double heading_after(const ConstraintFrame& f, std::uint32_t a, const AgentDef& def,
                     const Vec2& pref, std::span<const std::uint32_t> neighbours,
                     std::span<const double> turn_rate, const Vec2& v, HeadingScratch& w);

}  // namespace matrvo
