#pragma once
// The figures of one finished run as JSON: the document `sandbox run --json` prints, and the
// audit counts of one representation as `sandbox audit --json` lists them. One home for both, so
// that a sweep's rows and the single-run commands cannot drift apart.
#include <nlohmann/json.hpp>

#include "matrvo/audit.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo::cli {

// `sandbox run --json` for `world` after its run of `scenario` with `method` on `threads`.
nlohmann::json run_json(const LoadedScenario& scenario, Method method, const World& world,
                        int threads);

// One representation's audit counts (checked, predicted, false positives and negatives,
// fp_ratio, overlaps, overlap false positives).
nlohmann::json audit_counts_json(const AuditCounts& c);

}  // namespace matrvo::cli
