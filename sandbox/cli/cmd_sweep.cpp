// sandbox sweep SPEC.json --out DIR [--jobs J] [--shard I/N]
//     runs every combination of the spec's scenarios, seeds, parameter values and methods (one
//     job each), writes each finished job to DIR/jobs/<index>.json and merges them into
//     DIR/results.csv. A rerun skips finished jobs; --shard runs one deterministic slice, so that
//     machines without a shared scheduler split one spec (docs/sweeps.md).
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <list>
#include <memory>
#include <mutex>
#include <thread>

#include "cli/option_checks.hpp"
#include "cli/sweep_progress.hpp"
#include "cli/sweep_results.hpp"
#include "cli/sweep_spec.hpp"
#include "command.hpp"
#include "geometry/atomic_file.hpp"
#include "matrvo/audit.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/report_json.hpp"
#include "shipped_dirs.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace matrvo::cli;

struct SweepArgs {
    std::string spec, out;
    int jobs = 1;
    std::string shard = "1/1";
};

// Prepared scenes (shapes loaded, CTMAT built, generators expanded), shared by the jobs that
// differ only in the method. Jobs run in index order and methods vary fastest, so a few recent
// entries catch nearly every reuse; preparation is serialised, which keeps it off the question
// of whether shape building is safe to run concurrently.
class SceneCache {
  public:
    explicit SceneCache(std::size_t capacity) : capacity_(capacity) {}

    std::shared_ptr<const matrvo::LoadedScenario> get(const matrvo::Scenario& s,
                                                      const fs::path& file,
                                                      const fs::path& shapes) {
        matrvo::Scenario key_scenario = s;
        key_scenario.params.method =
            matrvo::Method::orca;  // the method is the job's, not the scene's
        const std::string key = matrvo::scenario_to_json(key_scenario) + file.string();
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = entries_.begin(); it != entries_.end(); ++it)
            if (it->first == key) {
                entries_.splice(entries_.begin(), entries_, it);
                return it->second;
            }
        auto scene = std::make_shared<const matrvo::LoadedScenario>(
            matrvo::prepare_scenario(s, file, shapes));
        entries_.emplace_front(key, scene);
        if (entries_.size() > capacity_) entries_.pop_back();
        return scene;
    }

  private:
    std::size_t capacity_;
    std::mutex mutex_;
    std::list<std::pair<std::string, std::shared_ptr<const matrvo::LoadedScenario>>> entries_;
};

double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One job, single-threaded: the run exactly as `sandbox run` does it (the scenario's ticks, or
// the spec's cap, stopping once every agent is at its goal), audited on the same ticks as
// `sandbox audit --steps <ticks run>` audits them.
json run_job(const SweepSpec& spec, std::size_t index, SceneCache& cache, const fs::path& shapes) {
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_seconds();
    const JobCoords c = job_coords(spec.axes(), index);
    const matrvo::Scenario s = job_scenario(spec, c);
    const auto scene = cache.get(s, spec.scenarios[c.scenario].file, shapes);
    const matrvo::Method method = spec.methods[c.method];
    const int steps = spec.steps > 0 ? std::min(spec.steps, s.steps()) : s.steps();
    matrvo::World world(*scene, matrvo::WorldOptions{method, 1});
    matrvo::Auditor auditor;
    for (int t = 0; t < steps; ++t) {
        if (spec.audit) auditor.observe(world);
        world.step();
        if (world.agents_at_goal() == world.agent_count()) break;
    }
    json audit = nullptr;
    if (spec.audit) {
        audit = json::object();
        for (matrvo::Representation r : matrvo::kRepresentations)
            audit[std::string(matrvo::representation_name(r))] =
                matrvo::audit_counts_json(auditor.counts(r));
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return {{"job", index},
            {"combination", job_combination(spec, c)},
            {"run", matrvo::run_json(*scene, world, 1)},
            {"audit", audit},
            {"timing", {{"wall_s", wall_s}, {"cpu_s", thread_cpu_seconds() - cpu0}}}};
}

std::string job_summary(const json& r) {
    const json& c = r["combination"];
    std::string s = job_file_name(r["job"].get<std::size_t>()) + " " +
                    c["scenario"].get<std::string>() + " " + c["method"].get<std::string>() +
                    " seed " + c["seed"].dump();
    for (const auto& [k, v] : c["params"].items()) s += " " + k + "=" + v.dump();
    const json& run = r["run"];
    return s + ": " + run["reached_goal"].dump() + "/" + run["agents"].dump() + " at goal, " +
           run["exact_collision_ticks"].dump() + " pair-ticks";
}

struct Plan {
    std::vector<std::size_t> todo;
    std::size_t in_shard = 0, finished = 0, redone = 0;
};

// The jobs of this shard that have no valid file yet (missing, or partial/corrupt: redone).
Plan plan_jobs(const SweepSpec& spec, const fs::path& jobs_dir, const Shard& shard) {
    Plan p;
    const SweepAxes axes = spec.axes();
    const std::size_t n = job_count(axes);
    for (std::size_t i = shard.index - 1; i < n; i += shard.count) {
        ++p.in_shard;
        const fs::path file = jobs_dir / job_file_name(i);
        if (read_job_record(file, i, job_combination(spec, job_coords(axes, i)), spec.audit)) {
            ++p.finished;
            continue;
        }
        std::error_code ec;
        if (fs::exists(file, ec)) ++p.redone;
        p.todo.push_back(i);
    }
    return p;
}

// Runs the jobs on `workers` threads; each job's file is written as soon as it finishes, so a
// kill loses only the jobs in flight. Returns the number of jobs that failed.
std::size_t run_jobs(const SweepSpec& spec, const std::vector<std::size_t>& todo,
                     const fs::path& jobs_dir, int workers) {
    const fs::path shapes = matrvo::shipped_shapes_dir();
    SceneCache cache(2 * static_cast<std::size_t>(workers) + 2);
    std::atomic<std::size_t> next{0};
    std::size_t done = 0, failed = 0;
    std::mutex report;
    SweepProgress progress(todo.size());
    auto worker = [&] {
        for (std::size_t k; (k = next++) < todo.size();) {
            const std::size_t index = todo[k];
            std::string what;
            try {
                const json record = run_job(spec, index, cache, shapes);
                matrvo::write_file_atomically(jobs_dir / job_file_name(index),
                                              record.dump(2) + "\n", "--out");
                what = job_summary(record);
            } catch (const std::exception& e) {
                what = job_file_name(index) + " failed: " + e.what();
                std::lock_guard<std::mutex> lock(report);
                ++failed;
            }
            std::lock_guard<std::mutex> lock(report);
            progress.finished(++done, what);
        }
    };
    std::vector<std::thread> pool;
    const std::size_t threads =
        std::min<std::size_t>(static_cast<std::size_t>(workers), todo.size());
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    return failed;
}

int sweep(const SweepArgs& a) {
    const Shard shard = parse_shard(a.shard);
    const SweepSpec spec = read_sweep_spec(a.spec, matrvo::shipped_shapes_dir());
    const fs::path dir = a.out;
    claim_sweep_directory(dir, sweep_identity(spec));
    const Plan plan = plan_jobs(spec, dir / "jobs", shard);
    const std::size_t failed = run_jobs(spec, plan.todo, dir / "jobs", a.jobs);
    const std::size_t rows = write_results_csv(dir, spec);
    std::printf(
        "sweep: %zu jobs in the spec, %zu in shard %zu/%zu: ran %zu (%zu of them redone: a "
        "partial or stale file), skipped %zu finished, %zu failed; %s: %zu rows\n",
        job_count(spec.axes()), plan.in_shard, shard.index, shard.count, plan.todo.size() - failed,
        plan.redone, plan.finished, failed, (dir / "results.csv").string().c_str(), rows);
    return failed ? 1 : 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand(
        "sweep", "Run every combination of scenarios, methods, seeds and parameters; resumable");
    auto args = std::make_shared<SweepArgs>();
    sub->add_option("spec", args->spec, "Sweep spec JSON (docs/sweeps.md)")->required();
    sub->add_option("--out", args->out, "Sweep directory: jobs/, results.csv, sweep.json")
        ->required();
    sub->add_option("--jobs", args->jobs, "Jobs run in parallel (each single-threaded)")
        ->check(integer_in(1, matrvo::limits::kMaxThreads));
    sub->add_option("--shard", args->shard,
                    "I/N: run only the jobs whose index % N == I - 1 (1 <= I <= N)");
    sub->callback([args] { matrvo::cli::exit_code() = sweep(*args); });
});

}  // namespace
