#pragma once
// The steering simulation: agents of any outline, static polygon obstacles, one of the methods of
// method.hpp. Independent of Box2D: it can integrate positions itself (step) or leave integration
// to a physics world:
//     sim.set_state(id, pose...)      for every agent (read from the physics bodies)
//     sim.compute_velocities(dt)      all new velocities from that state
//     sim.new_velocity(id), sim.new_heading(id)  -> set the bodies' velocities, step physics
//
// Determinism: compute_velocities reads only the previous state, so the result does not depend on
// the order in which agents were added nor on the thread count (bit-identical; tested).
// No allocation in the per-step hot path once buffers have grown to the scene's size.
//
// Handles, not pointers: an AgentId stays valid until remove_agent; a stale or null id passed to
// any call throws std::invalid_argument.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/types.hpp"
#include "steer/agent_def.hpp"
#include "steer/half_plane.hpp"
#include "steer/liveness.hpp"
#include "steer/method.hpp"

namespace matrvo {

// slot = index - 1, so that the zero id is null; generation detects reuse of a slot.
struct AgentId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    bool is_null() const { return index == 0; }
    bool operator==(const AgentId&) const = default;
};

struct ObstacleId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    bool is_null() const { return index == 0; }
    bool operator==(const ObstacleId&) const = default;
};

struct SimParams {
    Method method = Method::matrvo;
    double tau = 3.0;              // s, time horizon against agents
    double tau_obstacle = 1.5;     // s, time horizon against static obstacles
    double neighbour_dist = 10.0;  // m, between bounding discs (surface to surface)
    int max_neighbours = 10;       // nearest first
    int threads = 1;               // worker threads for compute_velocities (>= 1)
    // Reciprocal methods stall when a flat face blocks the preferred direction head-on: the
    // point of the permitted region closest to the preferred velocity is "stop", sideways motion
    // only moves away from it. When an agent's progress falls below a quarter of its preferred
    // speed, it re-solves the same program with the preferred velocity turned 45 degrees away
    // from its nearest neighbour (to its right when exactly aligned). The constraints are
    // unchanged, so collision avoidance is unaffected; set false for the plain behaviour.
    bool sidestep = true;
    // Clearance added to the radius of every CTMAT circle when matrvo and matrvo-pre steer (and
    // when the heading policies measure widths and check turns): ctmat_margin (m) plus
    // ctmat_margin_time (s) times the agent's max_speed, so that faster agents keep more room
    // (0.2 m at 3 m/s, 0.1 m at 1.5 m/s by default). A CTMAT fits its outline to within
    // millimetres, so without a margin the least-penetration fallback of a crowded step turns
    // straight into outline contact; discs and ellipses carry that slack by construction. Audits
    // always judge the bare CTMAT. Both 0 give the paper's plain representation.
    double ctmat_margin = 0.0;
    double ctmat_margin_time = 0.2 / 3.0;
    // When an agent's program is infeasible, re-solve with the horizon halved, up to this many
    // times (never below the time step), before the least-penetration fallback: a velocity that
    // is collision-free over a shorter horizon is preferred to one that penetrates the longer one
    // (Theorem 2 then holds for the shorter horizon). 0 gives ORCA's plain fallback.
    int horizon_backoff = 3;
    // Stall detection, symmetry breaking, priorities and parked agents yielding (liveness.hpp,
    // docs/liveness_layer.md): only preferred velocities and responsibility weights change.
    LivenessParams liveness;
};

// The clearance the CTMAT steering tuples of an agent with this max speed carry
// (SimParams::ctmat_margin + ctmat_margin_time * max_speed).
double ctmat_steering_margin(const SimParams& params, double max_speed);

// Counters of the last compute_velocities call (cheap; for tests and benchmarks).
struct StepStats {
    std::size_t agents = 0;
    std::size_t neighbour_pairs = 0;   // sum over agents of neighbours kept
    std::size_t half_planes = 0;       // agent + obstacle lines handed to the LP
    std::size_t shortened = 0;         // agents infeasible at the full horizon (horizon_backoff)
    std::size_t infeasible = 0;        // agents that needed the least-penetration fallback
};

class Simulation {
public:
    explicit Simulation(const SimParams& params = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;
    Simulation(Simulation&&) noexcept;
    Simulation& operator=(Simulation&&) noexcept;

    const SimParams& params() const;
    // Method, horizons, neighbours and threads may change between steps.
    void set_params(const SimParams& params);

    // ---- agents ----
    // Throws std::invalid_argument for a missing shape or non-finite / non-positive values.
    AgentId add_agent(const AgentDef& def);
    void remove_agent(AgentId id);
    bool valid(AgentId id) const;
    std::size_t agent_count() const;
    // Live agents in slot order (not insertion order once slots are reused).
    std::vector<AgentId> agents() const;

    const AgentDef& def(AgentId id) const;  // position/heading/velocity fields are the initial ones
    const ShapeModel& shape(AgentId id) const;
    // The clearance its CTMAT steering tuples carry (ctmat_steering_margin of its max speed).
    double steering_margin(AgentId id) const;
    Vec2 position(AgentId id) const;
    double heading(AgentId id) const;
    Vec2 velocity(AgentId id) const;
    // Results of the last compute_velocities (the current velocity/heading before the first one).
    Vec2 new_velocity(AgentId id) const;
    double new_heading(AgentId id) const;
    // The preferred velocity used by the last compute_velocities.
    Vec2 preferred_velocity(AgentId id) const;
    // Neighbours chosen by the last compute_velocities, nearest first.
    std::vector<AgentId> neighbours(AgentId id) const;

    void set_state(AgentId id, const Vec2& position, double heading, const Vec2& velocity);
    void set_goal(AgentId id, std::optional<Vec2> goal);
    std::optional<Vec2> goal(AgentId id) const;
    bool reached_goal(AgentId id) const;  // origin within goal_radius of the goal (or no goal)
    // Overrides the built-in preferred velocity (toward the goal) until reset with nullopt.
    void set_preferred_velocity(AgentId id, std::optional<Vec2> v);
    void set_responsibility(AgentId id, double w);
    void set_max_speed(AgentId id, double max_speed);
    // What the liveness layer decided for this agent in the last compute_velocities.
    LivenessStatus liveness(AgentId id) const;
    // The responsibility weight the constraints use now: the agent's own times the liveness
    // layer's factor (1 when the layer is off).
    double effective_responsibility(AgentId id) const;

    // ---- static obstacles: simple polygons in the world frame, convex or not ----
    // Throws std::invalid_argument for fewer than 3 vertices or non-finite coordinates.
    ObstacleId add_obstacle(const Polygon& world_polygon);
    void remove_obstacle(ObstacleId id);
    bool valid(ObstacleId id) const;
    const Polygon& obstacle(ObstacleId id) const;

    // ---- stepping ----
    // compute_velocities(dt) then integrate(dt).
    void step(double dt);
    // New velocity (and heading) of every agent from the current state; the state is unchanged.
    void compute_velocities(double dt);
    // position += new_velocity * dt, velocity = new_velocity, heading = new_heading.
    void integrate(double dt);
    double time() const;  // sum of the dt passed to integrate
    // Memory of the precomputed tables built so far (ERVO ellipse sums, matrvo-pre tuple sums).
    std::size_t table_memory_bytes() const;
    const StepStats& stats() const;

    // The velocity constraints that agent `id` would receive now (obstacle lines first, then
    // agent lines), for tests, debugging and drawing. Allocates; not for the hot path. Changes
    // nothing (neighbours(), preferred_velocity() etc. still describe the last step) and may be
    // called from several threads at once. Copies the state, O(agents); before the first step of
    // ervo or matrvo-pre, when their tables are not built yet, it builds private ones each call.
    std::vector<HalfPlane> constraints(AgentId id, double dt) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace matrvo
