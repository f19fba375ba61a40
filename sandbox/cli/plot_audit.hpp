#pragma once
// `sandbox audit SCENARIO.json --plot FILE.svg|png`: the paper's Table 1 as a
// chart. One group of bars per simulated method, one bar per representation
// (disc, ellipse, CTMAT): the false-positive ratio of its "collide within tau"
// answers (docs/audit.md), the bar of the representation the method steers with
// outlined in bold; above each group the exact collisions of that run (the
// exact outlines intersecting), in red when there are any.
#include <span>
#include <string>
#include <vector>

#include "matrvo/audit.hpp"

namespace matrvo::cli::plot {

class PlotFile;

inline constexpr int kAuditWidth = 1000;
inline constexpr int kAuditHeight = 560;

// `steers[k]` is the representation results[k].method steers with.
void write_audit_plot(PlotFile& file, const std::string& scenario,
                      std::span<const AuditResult> results, std::span<const Representation> steers);

}  // namespace matrvo::cli::plot
