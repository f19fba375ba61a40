#include "cli/run_report.hpp"

#include "cli/liveness_report.hpp"

namespace matrvo::cli {

nlohmann::json run_json(const LoadedScenario& sc, Method method, const World& world, int threads) {
    const RunStats& st = world.stats();
    const double mean_ms = st.ticks ? st.total_step_ms / st.ticks : 0.0;
    return {{"scenario", sc.scenario.name},
            {"method", std::string(method_name(method))},
            {"agents", world.agent_count()},
            {"steps", st.ticks},
            {"time", world.time()},
            {"threads", threads},
            {"liveness_layer", sc.scenario.params.liveness.enabled},
            {"reached_goal", world.agents_at_goal()},
            {"completion_time", st.completion_time >= 0.0 ? nlohmann::json(st.completion_time)
                                                          : nlohmann::json(nullptr)},
            {"exact_collision_pairs", st.exact_collision_pairs.size()},
            {"exact_collision_ticks", st.exact_collision_ticks},
            {"obstacle_collision_ticks", st.obstacle_collision_ticks},
            {"skin_contact_ticks", st.skin_contact_ticks},
            {"mean_step_ms", mean_ms},
            {"max_step_ms", st.max_step_ms},
            {"table_memory_bytes", world.simulation().table_memory_bytes()},
            {"trajectory_hash", world.trajectory_hash()},
            {"liveness", liveness_json(world.liveness().summary())},
            {"liveness_agents", liveness_agents_json(world.liveness())}};
}

nlohmann::json audit_counts_json(const AuditCounts& c) {
    return {{"checked", c.checked},
            {"predicted", c.predicted},
            {"false_positives", c.false_positives},
            {"false_negatives", c.false_negatives},
            {"fp_ratio", c.fp_ratio()},
            {"overlaps", c.overlaps},
            {"overlap_false_positives", c.overlap_false_positives}};
}

}  // namespace matrvo::cli
