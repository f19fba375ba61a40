#pragma once
// The checks at the Simulation's door: each throws std::invalid_argument naming the structure or
// call and the field, so that bad input never reaches a step.
#include "matrvo/agent_def.hpp"
#include "matrvo/simulation.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

bool finite(const Vec2& v);

void check_agent_def(const AgentDef& d);
void check_sim_params(const SimParams& p);
// add_obstacle: at least 3 vertices, all finite.
void check_obstacle(const Polygon& world_polygon);

}  // namespace matrvo
