#include "matrvo/scene_run.hpp"

#include <chrono>

#include "matrvo/world.hpp"

namespace matrvo {

SceneOutcome run_scene(const LoadedScenario& scenario, Method method, int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    World world(scenario, WorldOptions{method, threads});
    const int steps = scenario.scenario.steps();
    for (int t = 0; t < steps; ++t) {
        world.step();
        if (world.agents_at_goal() == world.agent_count()) break;  // as `sandbox run`
    }
    SceneOutcome o;
    o.steps = world.tick();
    o.liveness = world.liveness().summary();
    for (std::size_t i = 0; i < world.agent_count(); ++i) {
        const double r = world.liveness().agent(i).delay_ratio;
        if (r >= 0.0) o.delay_ratios.push_back(r);
    }
    o.exact_collision_pairs = world.stats().exact_collision_pairs.size();
    o.exact_collision_ticks = world.stats().exact_collision_ticks;
    o.obstacle_collision_ticks = world.stats().obstacle_collision_ticks;
    o.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return o;
}

}  // namespace matrvo
