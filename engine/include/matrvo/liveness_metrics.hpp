#pragma once
// Liveness of a run: does every agent get home, how late, by how long a path, and does it stay
// there? A pure accumulator fed once per tick with the agents' positions (the origin of each
// body, the point the goal radius is measured from); it knows nothing of bodies or methods, so it
// can be checked on hand-made tracks. Every metric is defined in docs/liveness.md.
//
// Sample k is taken at time k * dt (the first observe() is t = 0, the initial state). A sample
// stands for the tick that ends at it: "time away from the goal" is dt times the number of
// samples after the first arrival that lie outside the goal radius.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "matrvo/types.hpp"

namespace matrvo {

class RoutePlanner;

// The two thresholds of the stall and push-off tests, in one place.
struct LivenessMetricParams {
    // An agent not at its goal whose position at the end is less than `stall_distance` from its
    // position `stall_window` seconds earlier is stalled; an arrived agent outside its goal radius
    // for longer than `stall_window` at a stretch has been pushed off.
    double stall_window = 10.0;   // s (rounded to whole ticks)
    double stall_distance = 1.0;  // m
};

// What the tracker needs to know about one agent.
struct LivenessAgentSpec {
    std::optional<Vec2> goal;  // none: the agent is always at its goal
    double goal_radius = 0.5;  // at the goal when |position - goal| <= goal_radius
    // Length of the shortest route from the start through the waypoints to the goal, m
    // (free_flow_route_length); < 0 when there is none.
    double route_length = -1.0;
    double pref_speed = 1.5;  // m/s
};

// Per agent, at the current sample.
struct AgentLiveness {
    double arrival_time = -1.0;     // s, first sample inside the goal radius; < 0: never
    bool at_goal = false;           // inside the goal radius at the last sample
    double time_away = 0.0;         // s, outside the goal radius after the first arrival
    double longest_away = 0.0;      // s, the longest such stretch (the current one included)
    double path_length = 0.0;       // m, travelled by the origin over the whole run
    double path_to_arrival = -1.0;  // m, travelled up to the first arrival; < 0: not arrived
    double free_flow_time = -1.0;   // s, route_length / pref_speed; < 0: no route or no goal
    double delay_ratio = -1.0;      // arrival_time / free_flow_time; < 0: undefined
    double path_ratio = -1.0;       // path_to_arrival / route_length; < 0: undefined
    bool stalled = false;           // see LivenessMetricParams
    bool pushed_off = false;        // see LivenessMetricParams
};

// Per run, at the current sample. Medians of an even count are the mean of the middle two;
// ratios are over the agents for which they are defined (zero of them: median and max are -1).
struct LivenessSummary {
    std::size_t agents = 0;
    std::size_t arrived = 0;        // reached the goal radius at least once
    bool complete = false;          // every agent arrived
    double completion_time = -1.0;  // s, the last first arrival when complete; < 0 otherwise
    std::size_t at_goal = 0;        // inside the goal radius at the last sample
    std::size_t stalled = 0;
    std::size_t pushed_off = 0;
    std::size_t away_at_end = 0;  // arrived, but outside the goal radius at the last sample
    double median_delay_ratio = -1.0;
    double max_delay_ratio = -1.0;
    double median_path_ratio = -1.0;
    double max_path_ratio = -1.0;
    double time = 0.0;  // s, time of the last sample
};

class LivenessTracker {
  public:
    LivenessTracker() = default;
    LivenessTracker(std::vector<LivenessAgentSpec> agents, double dt,
                    LivenessMetricParams params = {});

    // One sample: positions[i] is agent i's origin. Allocation-free.
    void observe(std::span<const Vec2> positions);

    std::size_t agent_count() const { return specs_.size(); }
    int samples() const { return samples_; }
    double time() const { return samples_ > 0 ? (samples_ - 1) * dt_ : 0.0; }
    const LivenessMetricParams& params() const { return params_; }
    AgentLiveness agent(std::size_t i) const;
    LivenessSummary summary() const;

  private:
    struct State {
        double arrival_time = -1.0;
        bool inside = false;
        long away_ticks = 0;
        long stretch_ticks = 0;
        long longest_ticks = 0;
        double path_length = 0.0;
        double path_to_arrival = -1.0;
    };
    std::vector<LivenessAgentSpec> specs_;
    std::vector<State> state_;
    double dt_ = 0.1;
    LivenessMetricParams params_;
    long window_ticks_ = 0;
    // The last window_ticks_ + 1 positions of every agent, a ring per agent (history_[i * len +
    // k]).
    std::vector<Vec2> history_;
    int samples_ = 0;
};

// Length of the shortest route from `start` through `via` to `goal`: each leg the planner's
// route length, or the straight distance without a planner. < 0 when a leg has no route; 0
// without a goal.
double free_flow_route_length(const RoutePlanner* planner, const Vec2& start,
                              std::span<const Vec2> via, const std::optional<Vec2>& goal);

// Median (mean of the middle two for an even count) and maximum of `values`; -1 when empty.
// Reorders `values`.
double median_of(std::vector<double>& values);
double max_of(const std::vector<double>& values);

}  // namespace matrvo
