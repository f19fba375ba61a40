// sandbox soak [--agents N] [--steps S] [--threads T] [--scene lattice|ring] [--method M]
//              [--scenario FILE] [--checkpoint K] [--max-growth-mb B] [--json]
// A long run that watches memory and numbers: the resident set and its peak at step K and at the
// last step, and whether any position, velocity or heading became NaN or infinite. Without
// --scenario, the steering simulation alone on a benchmark scene of mixed agents; with it, the
// Box2D world on that scenario to its end. Exit 1 if a non-finite value appeared or memory grew by
// more than B MB between the checkpoints.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "cli/progress.hpp"
#include "cli/soak_check.hpp"
#include "command.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/simulation.hpp"
#include "matrvo/world.hpp"
#include "shipped_dirs.hpp"

namespace {

using matrvo::InputError;
using matrvo::cli::MemorySample;

struct SoakArgs {
    int agents = 10000;
    long steps = 2000;
    int threads = 2;
    std::string scene = "lattice";
    std::string method;  // empty: the scenario's, or matrvo
    std::string scenario;
    long checkpoint = 200;
    double max_growth_mb = 8.0;
    double dt = 0.1;
    bool json = false;
};

MemorySample sample(long step) {
    MemorySample m;
    m.step = step;
    std::ifstream in("/proc/self/statm");
    std::string text;
    std::getline(in, text);
    m.rss_bytes = matrvo::cli::statm_resident_bytes(text, ::sysconf(_SC_PAGESIZE)).value_or(0);
    rusage ru{};
    ::getrusage(RUSAGE_SELF, &ru);
    m.max_rss_bytes = static_cast<long long>(ru.ru_maxrss) * 1024;  // Linux: kilobytes
    return m;
}

bool finite(const matrvo::Vec2& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y());
}

// What is soaked: one step at a time, and whether every agent's state is finite afterwards.
class Subject {
  public:
    virtual ~Subject() = default;
    virtual void step() = 0;
    virtual bool all_finite() const = 0;
    virtual std::size_t agents() const = 0;
};

class SteeringSubject final : public Subject {
  public:
    SteeringSubject(const std::vector<matrvo::AgentDef>& defs, const matrvo::SimParams& p,
                    double dt)
        : sim_(p), dt_(dt) {
        for (const auto& d : defs) ids_.push_back(sim_.add_agent(d));
    }
    void step() override { sim_.step(dt_); }
    bool all_finite() const override {
        for (const matrvo::AgentId id : ids_)
            if (!finite(sim_.position(id)) || !finite(sim_.velocity(id)) ||
                !std::isfinite(sim_.heading(id)))
                return false;
        return true;
    }
    std::size_t agents() const override { return ids_.size(); }

  private:
    matrvo::Simulation sim_;
    std::vector<matrvo::AgentId> ids_;
    double dt_;
};

class WorldSubject final : public Subject {
  public:
    WorldSubject(const matrvo::LoadedScenario& sc, const matrvo::WorldOptions& o) : world_(sc, o) {}
    void step() override { world_.step(); }
    bool all_finite() const override {
        for (std::size_t i = 0; i < world_.agent_count(); ++i) {
            const matrvo::Pose p = world_.pose(i);
            if (!finite(p.position) || !std::isfinite(p.angle) || !finite(world_.velocity(i)))
                return false;
        }
        return true;
    }
    std::size_t agents() const override { return world_.agent_count(); }

  private:
    matrvo::World world_;
};

matrvo::Method parse_method_option(const std::string& s) {
    const auto m = matrvo::parse_method(s);
    if (!m)
        throw InputError("", "--method",
                         "unknown method '" + s + "' (expected " + matrvo::method_names() + ")");
    return *m;
}

int soak(const SoakArgs& a) {
    if (a.agents < 1 || a.agents > 1000000)
        throw InputError("", "--agents", "must be between 1 and 1000000");
    if (a.steps < 1 || a.steps > 100000000)
        throw InputError("", "--steps", "must be between 1 and 1e8");
    if (a.threads < 1 || a.threads > 256)
        throw InputError("", "--threads", "must be between 1 and 256");
    if (a.checkpoint < 0) throw InputError("", "--checkpoint", "must be >= 0");
    if (!(a.max_growth_mb >= 0) || !std::isfinite(a.max_growth_mb))
        throw InputError("", "--max-growth-mb", "must be a finite number >= 0");
    if (!(a.dt > 0) || !std::isfinite(a.dt))
        throw InputError("", "--dt", "must be a finite number > 0");

    if (a.scenario.empty() && a.scene != "lattice" && a.scene != "ring")
        throw InputError("", "--scene", "unknown scene '" + a.scene + "' (expected lattice, ring)");
    matrvo::Method method =
        a.method.empty() ? matrvo::Method::matrvo : parse_method_option(a.method);
    std::unique_ptr<Subject> subject;
    std::string label;
    long steps = a.steps;
    const auto t0 = std::chrono::steady_clock::now();
    if (!a.scenario.empty()) {
        const matrvo::LoadedScenario sc =
            matrvo::load_scenario(a.scenario, matrvo::shipped_shapes_dir().string());
        steps = sc.scenario.steps();  // to its end
        method = a.method.empty() ? sc.scenario.params.method : parse_method_option(a.method);
        subject = std::make_unique<WorldSubject>(sc, matrvo::WorldOptions{method, a.threads});
        label = sc.scenario.name + " (" + a.scenario + ")";
    } else {
        const matrvo::ShapeLibrary lib(matrvo::shipped_shapes_dir().string());
        const auto shapes = matrvo::mixed_bench_shapes(lib);
        const std::vector<matrvo::AgentDef> defs = a.scene == "ring"
                                                       ? matrvo::antipodal_ring(shapes, a.agents)
                                                       : matrvo::lattice_crossing(shapes, a.agents);
        matrvo::SimParams p;
        p.method = method;
        p.threads = a.threads;
        subject = std::make_unique<SteeringSubject>(defs, p, a.dt);
        label = a.scene + " of mixed agents";
    }

    const auto cp = matrvo::cli::soak_checkpoints(a.checkpoint, steps);
    std::vector<MemorySample> samples;
    if (cp.first == 0) samples.push_back(sample(0));
    long first_non_finite = -1;
    {
        matrvo::cli::Progress bar("soak");
        for (long s = 1; s <= steps; ++s) {
            subject->step();
            if (first_non_finite < 0 && !subject->all_finite()) first_non_finite = s;
            if (s == cp.first || s == cp.last) samples.push_back(sample(s));
            bar.update(static_cast<int>(s), static_cast<int>(steps));
        }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const MemorySample& first = samples.front();
    const MemorySample& last = samples.back();
    const long long bound = static_cast<long long>(a.max_growth_mb * 1e6);
    const long long growth = matrvo::cli::memory_growth_bytes(first, last);
    const bool memory_ok = matrvo::cli::memory_growth_ok(first, last, bound);
    const bool ok = memory_ok && first_non_finite < 0;

    const double mb = 1e-6;
    if (a.json) {
        nlohmann::json cps = nlohmann::json::array();
        for (const MemorySample& m : samples)
            cps.push_back(
                {{"step", m.step}, {"rss_bytes", m.rss_bytes}, {"max_rss_bytes", m.max_rss_bytes}});
        nlohmann::json j{
            {"subject", label},
            {"method", std::string(matrvo::method_name(method))},
            {"agents", subject->agents()},
            {"steps", steps},
            {"threads", a.threads},
            {"checkpoints", cps},
            {"non_finite", first_non_finite >= 0},
            {"first_non_finite_step",
             first_non_finite >= 0 ? nlohmann::json(first_non_finite) : nlohmann::json(nullptr)},
            {"growth_bytes", growth},
            {"max_growth_bytes", bound},
            {"memory_ok", memory_ok},
            {"ok", ok},
            {"wall_s", wall_s}};
        std::cout << j.dump(2) << "\n";
    } else {
        std::printf("soak: %s, %zu agents, %s, %d thread(s), %ld steps, %.1f s wall\n",
                    label.c_str(), subject->agents(),
                    std::string(matrvo::method_name(method)).c_str(), a.threads, steps, wall_s);
        for (const MemorySample& m : samples)
            std::printf("  step %7ld: rss %8.1f MB, max rss %8.1f MB\n", m.step, m.rss_bytes * mb,
                        m.max_rss_bytes * mb);
        std::printf("  growth %.1f MB (bound %.1f MB): %s\n", growth * mb, bound * mb,
                    memory_ok ? "ok" : "EXCEEDED");
        if (first_non_finite >= 0)
            std::printf("  NaN/inf: first at step %ld\n", first_non_finite);
        else
            std::printf("  NaN/inf: none\n");
    }
    return ok ? 0 : 1;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand("soak", "Long run: peak memory at two checkpoints, NaN watch");
    auto args = std::make_shared<SoakArgs>();
    sub->add_option("--agents", args->agents, "Agents of the benchmark scene")
        ->capture_default_str();
    sub->add_option("--steps", args->steps, "Steps (ignored with --scenario: its full duration)")
        ->capture_default_str();
    sub->add_option("--threads", args->threads, "Steering threads")->capture_default_str();
    sub->add_option("--scene", args->scene, "lattice or ring (benchmark scenes)")
        ->capture_default_str();
    sub->add_option("--method", args->method,
                    "Steering method (default: the scenario's, or matrvo)");
    sub->add_option("--scenario", args->scenario, "Soak this scenario in the Box2D world instead");
    sub->add_option("--checkpoint", args->checkpoint, "Step of the first memory sample")
        ->capture_default_str();
    sub->add_option("--max-growth-mb", args->max_growth_mb,
                    "Allowed memory growth between the checkpoints (MB)")
        ->capture_default_str();
    sub->add_option("--dt", args->dt, "Time step of the benchmark scene (s)")
        ->capture_default_str();
    sub->add_flag("--json", args->json, "Print one JSON document");
    sub->callback([args] { matrvo::cli::exit_code() = soak(*args); });
});

}  // namespace
