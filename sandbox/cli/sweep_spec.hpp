#pragma once
// A sweep spec (docs/sweeps.md): scenarios, methods, seeds and parameter values, read and checked
// before any job runs, so that a typo costs an error message instead of a night of runs.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli/sweep_jobs.hpp"
#include "matrvo/method.hpp"
#include "matrvo/scenario.hpp"

namespace matrvo::cli {

// One scenario of the sweep: a file, a scene of a corpus directory, or a scenario written inline.
struct ScenarioSource {
    std::string label;           // as the spec names it (the path as written, or the inline name)
    std::filesystem::path file;  // the file it came from (an inline one: the spec), for errors
    std::string where;           // the spec field (/scenarios/2) or the file, for errors
    nlohmann::json document;     // its scenario JSON, to which a job applies its seed and params
    std::uint64_t own_seed = 1;  // the scenario's seed, used when the spec lists none
    std::string file_hash;       // FNV-1a of the file's bytes (inline: empty)
};

struct SweepSpec {
    std::filesystem::path file;
    std::vector<ScenarioSource> scenarios;
    std::vector<Method> methods;
    std::vector<std::uint64_t> seeds;  // empty: each scenario's own seed
    // Values per parameter key (a key of a scenario's "params"), keys in alphabetical order.
    std::vector<std::pair<std::string, std::vector<nlohmann::json>>> params;
    int steps = 0;  // cap on each job's ticks; 0: the scenario's duration
    bool audit = true;
    nlohmann::json canonical;  // the spec as read (keys sorted)

    SweepAxes axes() const;
};

// Reads and checks `file`: its keys, every list, every method, every scenario (loaded with its
// shapes) and every parameter value against every scenario. Throws InputError naming the file,
// the field (/params/tau/1) and the reason.
SweepSpec read_sweep_spec(const std::filesystem::path& file, const std::filesystem::path& shapes);

// The scenario of one job: its source with the job's seed and parameter values applied.
Scenario job_scenario(const SweepSpec& spec, const JobCoords& c);
// What identifies a job in its file and in results.csv: scenario label, method, seed, params.
nlohmann::json job_combination(const SweepSpec& spec, const JobCoords& c);
// The spec and the contents of the scenario files it names: a sweep directory belongs to one.
nlohmann::json sweep_identity(const SweepSpec& spec);

}  // namespace matrvo::cli
