#include "cli/liveness_report.hpp"

#include <cstdio>
#include <string>

namespace matrvo::cli {
namespace {

nlohmann::json or_null(double v) {
    return v >= 0.0 ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string fixed(double v, const char* unit = "") {
    if (v < 0.0) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f%s", v, unit);
    return buf;
}

}  // namespace

nlohmann::json liveness_json(const LivenessSummary& s) {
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

nlohmann::json liveness_agents_json(const LivenessTracker& t) {
    nlohmann::json rows = nlohmann::json::array();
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

void print_liveness(std::ostream& out, const LivenessSummary& s, const LivenessMetricParams& p) {
    out << "arrived:           " << s.arrived << "/" << s.agents
        << (s.complete ? " (complete at " + fixed(s.completion_time, " s") + ")"
                       : std::string(" (not complete)"))
        << "\n"
        << "stalled:           " << s.stalled << " (not at goal, moved < " << p.stall_distance
        << " m in the last " << p.stall_window << " s)\n"
        << "pushed off:        " << s.pushed_off << " (away > " << p.stall_window
        << " s after arriving); away at the end: " << s.away_at_end << "\n"
        << "delay ratio:       median " << fixed(s.median_delay_ratio) << ", max "
        << fixed(s.max_delay_ratio) << " (arrival / free-flow time)\n"
        << "path-length ratio: median " << fixed(s.median_path_ratio) << ", max "
        << fixed(s.max_path_ratio) << " (path to arrival / route length)\n";
}

}  // namespace matrvo::cli
