#pragma once
// The figures of finished runs as JSON: the documents `sandbox run --json` and `sandbox audit
// --json` print, which the sweep's rows and the Python module's run() and audit() return as well.
// One home, so that the commands, the sweeps and the bindings cannot drift apart. Undefined
// values (< 0: never arrived, no ratio) are null. Fields: docs/output_files.md, docs/liveness.md.
#include <vector>

#include <nlohmann/json.hpp>

#include "matrvo/audit.hpp"
#include "matrvo/liveness_metrics.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo {

// The liveness summary of a run, and one row per agent.
nlohmann::json liveness_json(const LivenessSummary& s);
nlohmann::json liveness_agents_json(const LivenessTracker& t);

// `sandbox run --json` for `world` after its run of `scenario` on `threads` steering threads.
nlohmann::json run_json(const LoadedScenario& scenario, const World& world, int threads);

// One representation's audit counts (checked, predicted, false positives and negatives,
// fp_ratio, overlaps, overlap false positives).
nlohmann::json audit_counts_json(const AuditCounts& c);

// `sandbox audit --json`: a row per method and representation, the exact collisions per method
// and each method's run.
nlohmann::json audit_json(const LoadedScenario& scenario, const std::vector<AuditResult>& results);

}  // namespace matrvo
