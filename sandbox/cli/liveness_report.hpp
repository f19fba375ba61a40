#pragma once
// The liveness metrics (engine/world/liveness.hpp, docs/liveness.md) as text, shared by
// `sandbox run`, `sandbox audit` and `sandbox corpus-report` (as JSON: matrvo/report_json.hpp).
#include <ostream>

#include "matrvo/liveness_metrics.hpp"

namespace matrvo::cli {

// A few aligned lines in the style of `sandbox run`.
void print_liveness(std::ostream& out, const LivenessSummary& s, const LivenessMetricParams& p);

}  // namespace matrvo::cli
