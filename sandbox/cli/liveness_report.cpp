#include "cli/liveness_report.hpp"

#include <cstdio>
#include <string>

namespace matrvo::cli {
namespace {

std::string fixed(double v, const char* unit = "") {
    if (v < 0.0) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f%s", v, unit);
    return buf;
}

}  // namespace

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
