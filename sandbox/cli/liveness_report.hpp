#pragma once
// The liveness metrics (engine/world/liveness.hpp, docs/liveness.md) as JSON and as text, shared
// by `sandbox run`, `sandbox audit` and `sandbox corpus-report`.
#include <nlohmann/json.hpp>
#include <ostream>

#include "matrvo/liveness_metrics.hpp"

namespace matrvo::cli {

// Undefined values (< 0: never arrived, no ratio) are null.
nlohmann::json liveness_json(const LivenessSummary& s);
nlohmann::json liveness_agents_json(const LivenessTracker& t);
// A few aligned lines in the style of `sandbox run`.
void print_liveness(std::ostream& out, const LivenessSummary& s, const LivenessMetricParams& p);

}  // namespace matrvo::cli
