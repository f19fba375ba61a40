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
#include <string>
#include <vector>

#include "matrvo/agent_def.hpp"
#include "matrvo/half_plane.hpp"
#include "matrvo/method.hpp"
#include "matrvo/sim_params.hpp"
#include "matrvo/types.hpp"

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

// Counters of the last compute_velocities call (cheap; for tests and benchmarks).
struct StepStats {
    std::size_t agents = 0;
    std::size_t neighbour_pairs = 0;  // sum over agents of neighbours kept
    std::size_t half_planes = 0;      // agent + obstacle lines handed to the LP
    std::size_t shortened = 0;        // agents infeasible at the full horizon (horizon_backoff)
    std::size_t infeasible = 0;       // agents that needed the least-penetration fallback
};

// Memory a simulation holds (bytes; capacities of its arrays, so what was allocated, not what the
// last step used). Reported by `sandbox bench --json` (docs/performance.md).
struct MemoryUse {
    std::size_t agent_bytes = 0;  // per-agent state and the per-step frame, grid and scratch
    std::size_t table_bytes = 0;  // the precomputed tables (= Simulation::table_memory_bytes())
    // One per shape kind (a shape with its steering margin), in order of first use.
    struct Kind {
        std::string shape;            // ShapeModel::name
        double margin = 0.0;          // steering margin of the kind's tuples
        std::size_t agents = 0;       // live agents of this kind
        std::size_t table_bytes = 0;  // table entries whose first (own) kind is this one
    };
    std::vector<Kind> kinds;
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
    // What the simulation holds: per-agent state and step buffers, and the tables per kind.
    MemoryUse memory_use() const;
    const StepStats& stats() const;

    // The velocity constraints that agent `id` would receive now (obstacle lines first, then
    // agent lines), for tests, debugging and drawing. Allocates; not for the hot path. Changes
    // nothing (neighbours(), preferred_velocity() etc. still describe the last step) and may be
    // called from several threads at once: it fills a private per-step frame from the state,
    // O(agents), and writes nothing shared; before the first step of ervo or matrvo-pre, when
    // their tables are not built yet, it builds private ones each call.
    std::vector<HalfPlane> constraints(AgentId id, double dt) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace matrvo
