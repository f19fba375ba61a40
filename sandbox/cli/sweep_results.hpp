#pragma once
// The files of a sweep directory (docs/sweeps.md): DIR/sweep.json (which spec the directory
// belongs to), DIR/jobs/<index>.json (one finished job each) and DIR/results.csv (all of them).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/sweep_spec.hpp"

namespace matrvo::cli {

// Creates DIR and DIR/jobs and records the spec's identity in DIR/sweep.json; if DIR already
// belongs to another spec (or other scenario file contents), throws InputError naming what
// differs, before anything is written.
void claim_sweep_directory(const std::filesystem::path& dir, const nlohmann::json& identity);

// The job file of job `index` if it is complete and belongs to `combination`, else nullopt (a
// missing, truncated, corrupt or stale file: the job is run again).
std::optional<nlohmann::json> read_job_record(const std::filesystem::path& file, std::size_t index,
                                              const nlohmann::json& combination, bool audit);

// The CSV columns, in order: the combination, the results, then the timing columns (which
// differ from run to run and are excluded when rows are compared).
std::vector<std::string> result_columns(const SweepSpec& spec);
inline constexpr std::size_t kTimingColumns = 4;  // wall_s, cpu_s, mean_step_ms, max_step_ms
// One CSV line (without the line break) of a job record.
std::string result_row(const SweepSpec& spec, const nlohmann::json& record);

// Rewrites DIR/results.csv atomically from every valid job file present, in job order; returns
// the number of rows.
std::size_t write_results_csv(const std::filesystem::path& dir, const SweepSpec& spec);

}  // namespace matrvo::cli
