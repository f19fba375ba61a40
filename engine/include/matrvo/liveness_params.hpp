#pragma once
// The liveness layer's settings (SimParams::liveness) and what it decided for one agent
// (Simulation::liveness). The layer itself is steer/liveness.hpp; docs/liveness_layer.md.
#include <cstdint>

namespace matrvo {

struct LivenessParams {
    // On by default (measured on the shipped scenes and two corpora: docs/liveness_layer.md);
    // off gives the plain methods bit for bit (sidestep and back-off still apply).
    bool enabled = true;
    double window = 3.0;          // s, the stall window
    double stall_distance = 0.3;  // m: less progress to the goal over the window is a stall
    double turn_rate = 0.25;      // rad per second stalled: the right turn of the preference
    double max_turn = 1.3;        // rad, the largest turn
    double priority_gain = 1.0;   // weight factor of the last stalled agent (>= 1; 1: none)
    // Weight factor of an agent at its goal (> 0; 1: like anyone, the default). Below 1 it takes
    // the smaller share of each correction (0.25: a fifth against an agent of weight 1), above 1
    // the larger. Measured both ways on the corpora and the shipped scenes, neither is a better
    // default (docs/liveness_layer.md).
    double park_gain = 1.0;
    // Weight factor of an agent that is pushed back: held back, and farther from its goal than a
    // window ago by more than stall_distance. With 0.5 the agent pushing it takes two thirds of
    // each correction between them (in (0, 1]; 1: none, the default: measured, it moves which
    // corpus scenes fail without fewer failing; docs/liveness_layer.md).
    double retreat_weight = 1.0;
    // An agent whose last solved velocity was within free_tolerance x |preferred| of its
    // (turned) preferred velocity was not held back by anyone: its lack of progress is the
    // turn's own doing (an orbit around its goal), so it counts as progressing.
    double free_tolerance = 0.1;
    // Within near_goal x size of its goal the turn shrinks in proportion to the distance left:
    // a turned agent beside its goal orbits it instead of reaching it.
    double near_goal = 4.0;
    std::uint64_t seed = 1;  // the per-agent factors (a scenario's seed)
    bool operator==(const LivenessParams&) const = default;
};

// Throws std::invalid_argument naming the field for a non-finite or out-of-range value.
void check_liveness_params(const LivenessParams& p);

// What the layer decided for one agent this step (for tests, statistics and drawing).
struct LivenessStatus {
    bool stalled = false;
    bool parked = false;      // at its goal
    bool retreating = false;  // held back and pushed away from its goal (retreat_weight)
    double stall_time = 0.0;  // s, grows while stalled, shrinks as fast once moving again
    double turn = 0.0;        // rad, clockwise turn applied to the preferred velocity
    double weight = 1.0;      // factor on the responsibility weight
};

}  // namespace matrvo
