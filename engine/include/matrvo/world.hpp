#pragma once
// The physics world: every agent is a dynamic Box2D body whose fixtures are the convex pieces of
// its exact outline; static obstacles are static bodies; zero gravity. One tick:
//     read poses -> Simulation::compute_velocities -> set each body's linear velocity and the
//     angular velocity that reaches the new heading in one step -> b2World::Step -> write the
//     new poses back into the Simulation.
// Box2D's contact response resolves any real contact. Collisions are counted with the exact
// outlines (exact_contact.hpp), never with Box2D's 2 cm skin.
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "matrvo/broad_phase.hpp"
#include "matrvo/exact_contact.hpp"
#include "matrvo/liveness_metrics.hpp"
#include "matrvo/route_follower.hpp"
#include "matrvo/route_planner.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/simulation.hpp"

namespace matrvo {

struct WorldOptions {
    Method method = Method::matrvo;
    int threads = 1;
};

// One pair of agents whose exact outlines intersected: when first, and for how many ticks.
struct PairCollision {
    int first_tick = 0;     // the tick (1-based, as RunStats::ticks) of the first overlap
    std::size_t ticks = 0;  // ticks with the outlines intersecting
};

// Cumulative counters since the world was created.
struct RunStats {
    int ticks = 0;
    std::size_t exact_collision_ticks = 0;  // pair-ticks whose exact outlines intersect
    // Distinct agent pairs (i < j, agent indices in scenario order) that ever intersected.
    std::map<std::pair<int, int>, PairCollision> exact_collision_pairs;
    std::size_t obstacle_collision_ticks = 0;  // agent-obstacle pair-ticks, exact outlines
    std::size_t skin_contact_ticks = 0;        // agent pairs Box2D reports touching (2 cm skin)
    double total_step_ms = 0.0;                // steering + physics, all ticks
    double max_step_ms = 0.0;
    double completion_time = -1.0;     // first time every agent was at its goal; < 0: not yet
    std::vector<double> arrival_time;  // per agent, first time at its goal; < 0: not yet
};

class World {
  public:
    World(const LoadedScenario& scenario, const WorldOptions& options);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    void step();  // one tick of scenario().time_step

    const Scenario& scenario() const { return scenario_; }
    Method method() const { return options_.method; }
    double time_step() const { return scenario_.time_step; }
    double time() const;
    int tick() const { return stats_.ticks; }
    const RunStats& stats() const { return stats_; }
    // Arrivals, time away, path lengths, stalls and push-offs (docs/liveness.md), fed every tick.
    const LivenessTracker& liveness() const { return live_; }

    std::size_t agent_count() const { return agents_.size(); }
    Pose pose(std::size_t i) const;
    Vec2 velocity(std::size_t i) const;
    const ShapeModel& shape(std::size_t i) const { return *agents_[i].shape; }
    std::optional<Vec2> goal(std::size_t i) const { return agents_[i].goal; }
    bool at_goal(std::size_t i) const;
    std::size_t agents_at_goal() const;
    // Convex pieces of agent i's outline in its local frame / at its current pose.
    std::span<const Polygon> local_pieces(std::size_t i) const { return *agents_[i].local; }
    const std::vector<Polygon>& placed_pieces(std::size_t i) const { return placed_[i]; }
    const std::vector<std::vector<Polygon>>& obstacle_pieces() const { return obstacle_pieces_; }
    // Bounding disc of agent i about its current origin.
    double reach(std::size_t i) const { return reach_[i]; }

    // Agent pairs whose exact outlines intersect after the last tick (i < j).
    const std::vector<std::pair<int, int>>& colliding_pairs() const { return colliding_; }

    // Read-only: the world owns the steering state (it writes the poses every tick).
    const Simulation& simulation() const { return *sim_; }
    AgentId agent_id(std::size_t i) const { return agents_[i].id; }

    // FNV-1a hash of every pose at every tick so far (bit-exact), for determinism tests.
    std::uint64_t trajectory_hash() const { return hash_; }

  private:
    struct Agent {
        AgentId id;
        std::shared_ptr<const ShapeModel> shape;
        std::shared_ptr<const std::vector<Polygon>> local;
        std::optional<Vec2> goal;               // the final goal (at_goal)
        std::vector<Vec2> via;                  // waypoints before it (ScenarioAgent::via)
        std::size_t next_via = 0;               // the steering goal is via[next_via] while < size
        const RoutePlanner* planner = nullptr;  // none without obstacles
        RouteMemory route;                      // its route targets (follow_route)
        double goal_radius = 0.5;
        void* body = nullptr;  // b2Body*, kept opaque so that Box2D stays out of this header
    };
    void refresh_poses();
    void count_contacts();
    void update_arrivals();
    // The goal the steering heads for: the next waypoint or the goal, or on the way there the
    // next corner of the route around obstacles.
    void update_steering_goals();

    Scenario scenario_;
    WorldOptions options_;
    struct Box2D;
    std::unique_ptr<Box2D> b2_;
    std::unique_ptr<Simulation> sim_;
    std::vector<Agent> agents_;
    std::vector<std::vector<Polygon>> placed_;
    std::map<const ShapeModel*, RoutePlanner> planners_;
    std::vector<int> route_scratch_;
    std::vector<std::vector<Polygon>> obstacle_pieces_;
    std::vector<Vec2> obstacle_centre_;
    std::vector<double> obstacle_reach_;
    std::vector<double> reach_;
    std::vector<Vec2> centres_;
    BroadPhase broad_;
    std::vector<std::pair<int, int>> near_, colliding_;
    RunStats stats_;
    LivenessTracker live_;
    std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace matrvo
