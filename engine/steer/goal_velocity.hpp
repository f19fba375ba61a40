#pragma once
// The built-in preferred velocity: straight for the goal at the preferred speed, braking so as to
// stop at it.
#include "matrvo/agent_def.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

// Toward def.goal from `pos` at def.pref_speed, at most the speed from which def.brake_decel
// stops the agent at the goal, and never so fast that one step of dt (> 0) overshoots it. Zero
// without a goal or at it.
Vec2 goal_velocity(const AgentDef& def, const Vec2& pos, double dt);

}  // namespace matrvo
