#pragma once
// The definition of one agent, with defaults, filled by name:
//     AgentDef d; d.shape = bus; d.position = {0, 0}; d.goal = Vec2(50, 0);
//     AgentId id = sim.add_agent(d);
#include <memory>
#include <optional>

#include "matrvo/shape_model.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

// How an agent's body orientation evolves.
enum class HeadingPolicy {
    fixed,     // the heading never changes by itself
    velocity,  // turn toward the new velocity, at most max_turn_rate (vehicles)
    fit,       // paper Sec. 6: keep the heading, turn to fit the clearance ahead (heading_fit.hpp),
               // back to the initial heading when that fits; turns are sweep-checked
};

// The motion parameters of one agent, with their defaults: the one home of these defaults. A
// scenario's agent_defaults, a generator's and an agent's "params" are AgentParams; an AgentDef is
// an AgentParams plus where the agent is.
struct AgentParams {
    double max_speed = 2.0;       // m/s, bound of the linear program
    double pref_speed = 1.5;      // m/s, cruise speed toward the goal
    double responsibility = 0.5;  // share of the avoidance effort (see below); > 0
    double goal_radius = 0.5;     // reached when the origin is this close to the goal
    double max_turn_rate = 1.0;   // rad/s, for HeadingPolicy::velocity and fit
    HeadingPolicy heading_policy = HeadingPolicy::fixed;
    double brake_decel = 1.0;  // m/s^2, slows the preferred speed near the goal
    bool operator==(const AgentParams&) const = default;
};

// responsibility: against B, agent A takes w_A / (w_A + w_B) of the correction (ORCA's 1/2 when
// both are equal).
struct AgentDef : AgentParams {
    std::shared_ptr<const ShapeModel> shape;  // required; shared between agents of one kind
    Vec2 position = Vec2::Zero();             // world position of the shape's local origin, m
    double heading = 0.0;                     // rad, the local +x axis in the world frame
    Vec2 velocity = Vec2::Zero();             // m/s
    std::optional<Vec2> goal;                 // none: the preferred velocity is zero
};

}  // namespace matrvo
