#include "matrvo/report_json.hpp"

#include <string>

namespace matrvo {

namespace {
using json = nlohmann::json;

json or_null(double v) {
    return v >= 0.0 ? json(v) : json(nullptr);
}

// The agent pairs whose exact outlines intersected, in pair order.
json collisions_json(const RunStats& st, double dt) {
    json rows = json::array();
    for (const auto& [pr, c] : st.exact_collision_pairs)
        rows.push_back({{"a", pr.first},
                        {"b", pr.second},
                        {"first_time", c.first_tick * dt},
                        {"ticks", c.ticks}});
    return rows;
}
}  // namespace

json liveness_json(const LivenessSummary& s) {
    return {{"agents", s.agents},
            {"arrived", s.arrived},
            {"complete", s.complete},
            {"completion_time", or_null(s.completion_time)},
            {"at_goal", s.at_goal},
            {"stalled", s.stalled},
            {"pushed_off", s.pushed_off},
            {"away_at_end", s.away_at_end},
            {"median_delay_ratio", or_null(s.median_delay_ratio)},
            {"max_delay_ratio", or_null(s.max_delay_ratio)},
            {"median_path_ratio", or_null(s.median_path_ratio)},
            {"max_path_ratio", or_null(s.max_path_ratio)},
            {"time", s.time}};
}

json liveness_agents_json(const LivenessTracker& t) {
    json rows = json::array();
    for (std::size_t i = 0; i < t.agent_count(); ++i) {
        const AgentLiveness a = t.agent(i);
        rows.push_back({{"arrival_time", or_null(a.arrival_time)},
                        {"at_goal", a.at_goal},
                        {"time_away", a.time_away},
                        {"longest_away", a.longest_away},
                        {"path_length", a.path_length},
                        {"free_flow_time", or_null(a.free_flow_time)},
                        {"delay_ratio", or_null(a.delay_ratio)},
                        {"path_ratio", or_null(a.path_ratio)},
                        {"stalled", a.stalled},
                        {"pushed_off", a.pushed_off}});
    }
    return rows;
}

json run_json(const LoadedScenario& sc, const World& world, int threads) {
    const RunStats& st = world.stats();
    return {{"scenario", sc.scenario.name},
            {"method", std::string(method_name(world.method()))},
            {"agents", world.agent_count()},
            {"steps", st.ticks},
            {"time", world.time()},
            {"threads", threads},
            {"liveness_layer", sc.scenario.params.liveness.enabled},
            {"reached_goal", world.agents_at_goal()},
            {"completion_time", or_null(st.completion_time)},
            {"exact_collision_pairs", st.exact_collision_pairs.size()},
            {"exact_collision_ticks", st.exact_collision_ticks},
            {"collisions", collisions_json(st, world.time_step())},
            {"obstacle_collision_ticks", st.obstacle_collision_ticks},
            {"skin_contact_ticks", st.skin_contact_ticks},
            {"mean_step_ms", st.ticks ? st.total_step_ms / st.ticks : 0.0},
            {"max_step_ms", st.max_step_ms},
            {"table_memory_bytes", world.simulation().table_memory_bytes()},
            {"trajectory_hash", world.trajectory_hash()},
            {"liveness", liveness_json(world.liveness().summary())},
            {"liveness_agents", liveness_agents_json(world.liveness())}};
}

json audit_counts_json(const AuditCounts& c) {
    return {{"checked", c.checked},
            {"predicted", c.predicted},
            {"false_positives", c.false_positives},
            {"false_negatives", c.false_negatives},
            {"fp_ratio", c.fp_ratio()},
            {"overlaps", c.overlaps},
            {"overlap_false_positives", c.overlap_false_positives}};
}

json audit_json(const LoadedScenario& sc, const std::vector<AuditResult>& results) {
    json rows = json::array(), exact = json::object(), runs = json::array();
    for (const AuditResult& r : results) {
        const std::string name(method_name(r.method));
        for (Representation rep : kRepresentations) {
            json row = {{"method", name},
                        {"representation", std::string(representation_name(rep))},
                        {"own", rep == own_representation(r.method)}};
            row.update(audit_counts_json(r.counts[static_cast<int>(rep)]));
            rows.push_back(std::move(row));
        }
        exact[name] = r.exact_collision_ticks;
        runs.push_back({{"method", name},
                        {"agents", r.agents},
                        {"steps", r.steps},
                        {"reached_goal", r.reached_goal},
                        {"exact_collision_pairs", r.exact_collision_pairs},
                        {"exact_collision_ticks", r.exact_collision_ticks},
                        {"obstacle_collision_ticks", r.obstacle_collision_ticks},
                        {"liveness", liveness_json(r.liveness)}});
    }
    return {{"scenario", sc.scenario.name},
            {"rows", rows},
            {"exact_collisions", exact},
            {"runs", runs}};
}

}  // namespace matrvo
