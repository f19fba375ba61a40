#pragma once
// One scenario run to its end the way `sandbox run` does it: the scenario's steps, or until every
// agent is at its goal at once. Its outcome: exact collisions and liveness (docs/liveness.md).
// Shared by `sandbox corpus-report` and the corpus tests.
#include <cstddef>
#include <vector>

#include "matrvo/liveness_metrics.hpp"
#include "matrvo/scenario.hpp"

namespace matrvo {

struct SceneOutcome {
    int steps = 0;
    LivenessSummary liveness;
    std::vector<double> delay_ratios;  // of every agent that arrived (free-flow time > 0)
    std::size_t exact_collision_pairs = 0;
    std::size_t exact_collision_ticks = 0;
    std::size_t obstacle_collision_ticks = 0;
    double wall_ms = 0.0;
};

SceneOutcome run_scene(const LoadedScenario& scenario, Method method, int threads = 1);

}  // namespace matrvo
