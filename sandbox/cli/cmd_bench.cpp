// sandbox bench [--agents N,...] [--methods orca,ervo,matrvo,matrvo-pre] [--tuples K] [--threads
// T,...]
//               [--steps S] [--scenes ring,lattice] [--plot FILE.svg|png] [--json]
// Steering speed of every method on the same outlines: the antipodal circle and a dense lattice
// crossing. Methods are measured interleaved, step by step in one run, so that machine noise
// affects them alike; the first step (buffers growing) is not timed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "cli/option_checks.hpp"
#include "cli/plot_bench.hpp"
#include "cli/plot_canvas.hpp"
#include "command.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/simulation.hpp"
#include "shipped_dirs.hpp"

namespace {

using matrvo::InputError;

struct BenchArgs {
    std::string agents = "1000,10000";
    std::string methods = "orca,ervo,matrvo";
    std::string threads = "1";
    std::string scenes = "ring,lattice";
    std::string shapes_dir = matrvo::shipped_shapes_dir().string();
    int tuples = 0;
    int steps = 50;
    double dt = 0.1;
    int horizon_backoff = matrvo::SimParams{}.horizon_backoff;
    std::string plot;
    bool json = false;
};

// The elongated outline of --tuples K.
const char* const kElongatedShape = "bus";

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

// A comma-separated list of integers, each within min..max (the same check as integer_in).
std::vector<int> parse_ints(const std::string& list, const std::string& field, int min, int max) {
    std::vector<int> out;
    for (std::string s : split(list)) {
        if (const std::string why = matrvo::cli::integer_in(min, max)(s); !why.empty())
            throw InputError("", field, why);
        out.push_back(std::stoi(s));
    }
    if (out.empty()) throw InputError("", field, "empty list");
    return out;
}

std::vector<matrvo::Method> parse_methods(const std::string& list) {
    std::vector<matrvo::Method> out;
    for (const std::string& s : split(list)) {
        const auto m = matrvo::parse_method(s);
        if (!m)
            throw InputError(
                "", "--methods",
                "unknown method '" + s + "' (expected " + matrvo::method_names() + ")");
        out.push_back(*m);
    }
    if (out.empty()) throw InputError("", "--methods", "empty list");
    return out;
}

struct Row {
    std::string scene;
    matrvo::Method method;
    int agents, threads, steps;
    double ms_per_step, us_per_agent_step, cpu_ms_per_step, neighbours, lines, infeasible;
    matrvo::MemoryUse memory;  // after the timed steps
};

// CPU time of the whole process (all threads): on a shared, loaded machine wall time includes
// waiting for a core; with one thread CPU time is the cost of the step itself.
double process_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

using Generator = std::vector<matrvo::AgentDef> (*)(std::span<const matrvo::ShapePtr>, int);

std::vector<matrvo::AgentDef> ring(std::span<const matrvo::ShapePtr> s, int n) {
    return matrvo::antipodal_ring(s, n);
}
std::vector<matrvo::AgentDef> lattice(std::span<const matrvo::ShapePtr> s, int n) {
    return matrvo::lattice_crossing(s, n);
}

// One scene at one size and thread count, every method interleaved step by step.
std::vector<Row> run_scene(const std::string& scene, Generator gen,
                           std::span<const matrvo::ShapePtr> shapes, int n, int threads,
                           const std::vector<matrvo::Method>& methods, const BenchArgs& a) {
    const std::vector<matrvo::AgentDef> defs = gen(shapes, n);
    std::vector<std::unique_ptr<matrvo::Simulation>> sims;
    for (matrvo::Method m : methods) {
        matrvo::SimParams p;
        p.method = m;
        p.threads = threads;
        p.horizon_backoff = a.horizon_backoff;
        auto sim = std::make_unique<matrvo::Simulation>(p);
        for (const auto& d : defs) sim->add_agent(d);
        sim->step(a.dt);  // warm-up: scratch buffers grow, tables are built
        sims.push_back(std::move(sim));
    }
    std::vector<double> seconds(methods.size(), 0.0), cpu(methods.size(), 0.0),
        neigh(methods.size(), 0.0), lines(methods.size(), 0.0), infeasible(methods.size(), 0.0);
    for (int s = 0; s < a.steps; ++s) {
        for (std::size_t k = 0; k < methods.size(); ++k) {
            const double c0 = process_cpu_seconds();
            const auto t0 = std::chrono::steady_clock::now();
            sims[k]->step(a.dt);
            const auto t1 = std::chrono::steady_clock::now();
            cpu[k] += process_cpu_seconds() - c0;
            seconds[k] += std::chrono::duration<double>(t1 - t0).count();
            const auto& st = sims[k]->stats();
            neigh[k] += static_cast<double>(st.neighbour_pairs);
            lines[k] += static_cast<double>(st.half_planes);
            infeasible[k] += static_cast<double>(st.infeasible);
        }
    }
    std::vector<Row> rows;
    const double agent_steps = static_cast<double>(n) * a.steps;
    for (std::size_t k = 0; k < methods.size(); ++k) {
        rows.push_back(Row{scene, methods[k], n, threads, a.steps, 1e3 * seconds[k] / a.steps,
                           1e6 * seconds[k] / agent_steps, 1e3 * cpu[k] / a.steps,
                           neigh[k] / agent_steps, lines[k] / agent_steps,
                           infeasible[k] / agent_steps, sims[k]->memory_use()});
    }
    return rows;
}

double bytes_per_agent(const matrvo::MemoryUse& m, int agents) {
    return agents > 0 ? static_cast<double>(m.agent_bytes) / agents : 0.0;
}

nlohmann::json memory_json(const matrvo::MemoryUse& m, int agents) {
    nlohmann::json kinds = nlohmann::json::array();
    for (const auto& k : m.kinds)
        kinds.push_back({{"shape", k.shape},
                         {"margin", k.margin},
                         {"agents", k.agents},
                         {"table_bytes", k.table_bytes}});
    return {{"agent_bytes", m.agent_bytes},
            {"bytes_per_agent", bytes_per_agent(m, agents)},
            {"table_bytes", m.table_bytes},
            {"kinds", kinds}};
}

void write_plot(matrvo::cli::plot::PlotFile& file, const std::vector<Row>& rows, int steps) {
    std::vector<matrvo::cli::plot::BenchPoint> points;
    for (const Row& x : rows)
        points.push_back({x.scene, std::string(matrvo::method_name(x.method)), x.agents, x.threads,
                          x.ms_per_step});
    matrvo::cli::plot::write_bench_plot(file, points, steps);
}

int bench(const BenchArgs& a) {
    const auto methods = parse_methods(a.methods);
    const auto agents = parse_ints(a.agents, "--agents", 1, matrvo::limits::kMaxAgents);
    const auto threads = parse_ints(a.threads, "--threads", 1, matrvo::limits::kMaxThreads);
    std::vector<std::pair<std::string, Generator>> scenes;
    for (const std::string& s : split(a.scenes)) {
        if (s == "ring")
            scenes.emplace_back(s, &ring);
        else if (s == "lattice")
            scenes.emplace_back(s, &lattice);
        else
            throw InputError("", "--scenes", "unknown scene '" + s + "' (expected ring, lattice)");
    }
    if (scenes.empty()) throw InputError("", "--scenes", "empty list");
    std::optional<matrvo::cli::plot::PlotFile> plot;
    // Opened before the runs, so that a bad --plot fails at once; bench reads no user file.
    if (!a.plot.empty()) plot.emplace(a.plot, std::filesystem::path());

    matrvo::ShapeLibrary lib(a.shapes_dir);
    std::vector<matrvo::ShapePtr> shapes;
    matrvo::CtmatOptions opt;
    if (a.tuples > 0) {
        opt.max_tuples = a.tuples;
        shapes.push_back(lib.get(kElongatedShape, opt));
    } else {
        shapes = matrvo::mixed_bench_shapes(lib);
    }

    std::vector<Row> rows;
    for (const auto& [scene, gen] : scenes)
        for (int n : agents)
            for (int t : threads) {
                auto r = run_scene(scene, gen, shapes, n, t, methods, a);
                rows.insert(rows.end(), r.begin(), r.end());
                if (!a.json) {
                    for (const Row& x : r)
                        std::printf(
                            "%-8s %-10s %7d agents %2d thr  %9.3f ms/step  %7.3f us/agent-step"
                            "  (cpu %9.3f ms/step)  %5.1f nbrs  %6.1f lines  %5.3f infeasible"
                            "  %6.0f B/agent  %8.1f KiB tables\n",
                            x.scene.c_str(), std::string(matrvo::method_name(x.method)).c_str(),
                            x.agents, x.threads, x.ms_per_step, x.us_per_agent_step,
                            x.cpu_ms_per_step, x.neighbours, x.lines, x.infeasible,
                            bytes_per_agent(x.memory, x.agents),
                            static_cast<double>(x.memory.table_bytes) / 1024.0);
                    std::fflush(stdout);
                }
            }
    if (plot) write_plot(*plot, rows, a.steps);
    if (a.json) {
        nlohmann::json out;
        out["rows"] = nlohmann::json::array();
        for (const Row& x : rows)
            out["rows"].push_back({{"scene", x.scene},
                                   {"method", std::string(matrvo::method_name(x.method))},
                                   {"agents", x.agents},
                                   {"threads", x.threads},
                                   {"steps", x.steps},
                                   {"ms_per_step", x.ms_per_step},
                                   {"us_per_agent_step", x.us_per_agent_step},
                                   {"cpu_ms_per_step", x.cpu_ms_per_step},
                                   {"neighbours_per_agent", x.neighbours},
                                   {"lines_per_agent", x.lines},
                                   {"infeasible_ratio", x.infeasible},
                                   {"memory", memory_json(x.memory, x.agents)}});
        out["shapes"] = nlohmann::json::array();
        for (const auto& s : shapes)
            out["shapes"].push_back({{"name", s->name}, {"tuples", s->ctmat.tuples.size()}});
        std::cout << out.dump(2) << "\n";
    } else {
        std::printf("shapes:");
        for (const auto& s : shapes)
            std::printf(" %s(%zu tuples)", s->name.c_str(), s->ctmat.tuples.size());
        std::printf("\n");
    }
    return 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand(
        "bench", "Steering speed per method: antipodal circle and lattice crossing");
    auto args = std::make_shared<BenchArgs>();
    using matrvo::cli::integer_in;
    namespace limits = matrvo::limits;
    sub->add_option("--agents", args->agents, "Comma-separated agent counts")
        ->capture_default_str();
    sub->add_option("--methods", args->methods, "Comma-separated methods")->capture_default_str();
    sub->add_option(
           "--tuples", args->tuples,
           "Use one elongated outline (bus) with CTMAT capped at K tuples (0: mixed shapes)")
        ->check(integer_in(0, limits::kMaxTuples))
        ->capture_default_str();
    sub->add_option("--threads", args->threads, "Comma-separated thread counts")
        ->capture_default_str();
    sub->add_option("--steps", args->steps, "Timed steps per run")
        ->check(integer_in(1, limits::kMaxSteps))
        ->capture_default_str();
    sub->add_option("--scenes", args->scenes, "ring, lattice")->capture_default_str();
    sub->add_option("--dt", args->dt, "Time step (s)")
        ->check(matrvo::cli::number_in(limits::kMinTimeStep, limits::kMaxTimeStep))
        ->capture_default_str();
    sub->add_option("--horizon-backoff", args->horizon_backoff,
                    "Re-solves with halved horizons before the fallback (0: ORCA's plain fallback)")
        ->check(integer_in(0, limits::kMaxHorizonBackoff))
        ->capture_default_str();
    sub->add_option("--shapes", args->shapes_dir, "Shape library directory")->capture_default_str();
    sub->add_option("--plot", args->plot,
                    "Write ms per step against agents as a chart (FILE.svg or FILE.png)");
    sub->add_flag("--json", args->json, "Print one JSON document");
    sub->callback([args] { matrvo::cli::exit_code() = bench(*args); });
});

}  // namespace
