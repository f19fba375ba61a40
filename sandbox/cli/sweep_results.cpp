#include "cli/sweep_results.hpp"

#include <fstream>

#include "geometry/atomic_file.hpp"
#include "matrvo/audit.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The run figures, as `sandbox run --json` names them, in column order (timing ones apart).
const std::vector<std::string> kRunFields{"scenario",
                                          "agents",
                                          "steps",
                                          "time",
                                          "liveness_layer",
                                          "reached_goal",
                                          "completion_time",
                                          "exact_collision_pairs",
                                          "exact_collision_ticks",
                                          "obstacle_collision_ticks",
                                          "skin_contact_ticks",
                                          "table_memory_bytes",
                                          "trajectory_hash"};
const std::vector<std::string> kLivenessFields{"agents",
                                               "arrived",
                                               "complete",
                                               "completion_time",
                                               "at_goal",
                                               "stalled",
                                               "pushed_off",
                                               "away_at_end",
                                               "median_delay_ratio",
                                               "max_delay_ratio",
                                               "median_path_ratio",
                                               "max_path_ratio",
                                               "time"};
const std::vector<std::string> kAuditFields{
    "checked",  "predicted", "false_positives",        "false_negatives",
    "fp_ratio", "overlaps",  "overlap_false_positives"};

struct Column {
    std::string name;
    json::json_pointer at;
    bool audit = false;  // absent when the spec has "audit": false
};

std::vector<Column> columns(const SweepSpec& spec) {
    std::vector<Column> c{{"job", json::json_pointer("/job")},
                          {"scenario", json::json_pointer("/combination/scenario")},
                          {"method", json::json_pointer("/combination/method")},
                          {"seed", json::json_pointer("/combination/seed")}};
    for (const auto& p : spec.params)
        c.push_back({"param_" + p.first, json::json_pointer("/combination/params/" + p.first)});
    for (const auto& f : kRunFields)
        c.push_back({f == "scenario" ? "name" : f, json::json_pointer("/run/" + f)});
    for (const auto& f : kLivenessFields)
        c.push_back({"liveness_" + f, json::json_pointer("/run/liveness/" + f)});
    for (Representation r : kRepresentations)
        for (const auto& f : kAuditFields) {
            const std::string rep(representation_name(r));
            c.push_back(
                {"audit_" + rep + "_" + f, json::json_pointer("/audit/" + rep + "/" + f), true});
        }
    c.push_back({"wall_s", json::json_pointer("/timing/wall_s")});
    c.push_back({"cpu_s", json::json_pointer("/timing/cpu_s")});
    c.push_back({"mean_step_ms", json::json_pointer("/run/mean_step_ms")});
    c.push_back({"max_step_ms", json::json_pointer("/run/max_step_ms")});
    return c;
}

std::string cell(const json& v) {
    if (v.is_null()) return "";
    if (v.is_string()) return csv_field(v.get<std::string>());
    return csv_field(v.dump());
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The first top-level key where two identities differ, for the refusal message.
std::string first_difference(const json& a, const json& b) {
    if (!a.is_object() || !b.is_object()) return "the whole file";
    for (const auto& part : {"spec", "scenario_files"}) {
        const json& x = a.contains(part) ? a[part] : json();
        const json& y = b.contains(part) ? b[part] : json();
        if (x == y) continue;
        if (x.is_object() && y.is_object()) {
            for (const auto& [k, v] : x.items())
                if (!y.contains(k) || y[k] != v) return std::string(part) + "/" + k;
            for (const auto& [k, v] : y.items())
                if (!x.contains(k)) return std::string(part) + "/" + k;
        }
        return part;
    }
    return "the whole file";
}

}  // namespace

void claim_sweep_directory(const fs::path& dir, const json& identity) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw InputError(dir.string(), "--out", "exists and is not a directory");
    fs::create_directories(dir / "jobs", ec);
    if (ec) throw InputError(dir.string(), "--out", "cannot create: " + ec.message());
    const fs::path file = dir / "sweep.json";
    if (fs::exists(file, ec)) {
        json old;
        try {
            old = json::parse(slurp(file));
        } catch (const json::parse_error&) {
            old = json();
        }
        if (old == identity) return;
        throw InputError(file.string(), "--out",
                         "this directory holds a sweep of a different spec (" +
                             first_difference(old, identity) +
                             " differs); use another --out directory, or delete " + dir.string() +
                             " to start over");
    }
    write_file_atomically(file, identity.dump(2) + "\n", "--out");
}

std::optional<json> read_job_record(const fs::path& file, std::size_t index,
                                    const json& combination, bool audit) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return std::nullopt;
    json r;
    try {
        r = json::parse(slurp(file));
    } catch (const json::parse_error&) {
        return std::nullopt;
    }
    if (!r.is_object() || r.value("job", json()) != json(index) ||
        r.value("combination", json()) != combination || !r.contains("run") ||
        !r.contains("timing"))
        return std::nullopt;
    const SweepSpec none;
    for (const Column& c : columns(none))
        if ((!c.audit || audit) && !r.contains(c.at)) return std::nullopt;
    return r;
}

std::vector<std::string> result_columns(const SweepSpec& spec) {
    std::vector<std::string> names;
    for (const Column& c : columns(spec)) names.push_back(c.name);
    return names;
}

std::string result_row(const SweepSpec& spec, const json& record) {
    std::string line;
    bool first = true;
    for (const Column& c : columns(spec)) {
        if (!first) line += ',';
        first = false;
        line += record.contains(c.at) ? cell(record[c.at]) : std::string();
    }
    return line;
}

std::size_t write_results_csv(const fs::path& dir, const SweepSpec& spec) {
    std::string csv;
    for (const std::string& name : result_columns(spec))
        csv += (csv.empty() ? "" : ",") + csv_field(name);
    csv += '\n';
    const SweepAxes axes = spec.axes();
    const std::size_t n = job_count(axes);
    std::size_t rows = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto record = read_job_record(dir / "jobs" / job_file_name(i), i,
                                            job_combination(spec, job_coords(axes, i)), spec.audit);
        if (!record) continue;
        csv += result_row(spec, *record) + '\n';
        ++rows;
    }
    write_file_atomically(dir / "results.csv", csv, "--out");
    return rows;
}

}  // namespace matrvo::cli
