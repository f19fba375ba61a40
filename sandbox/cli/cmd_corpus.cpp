// sandbox corpus --out DIR [--seed S] [--count N]
//     writes a seeded corpus of scenes nobody tuned for (engine/scenario/corpus.hpp).
// sandbox corpus-report DIR [--methods orca,ervo,matrvo,matrvo-pre] [--jobs J]
//                            [--liveness on|off] [--json]
//     runs every scene of a corpus with every method and reports completion, exact collisions,
//     stalled and pushed-off agents and delay ratios (docs/liveness.md).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/liveness_report.hpp"
#include "command.hpp"
#include "matrvo/corpus.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/report_json.hpp"
#include "matrvo/scene_run.hpp"
#include "shipped_dirs.hpp"

namespace {

namespace fs = std::filesystem;

struct CorpusArgs {
    std::string out;
    std::uint64_t seed = 1;
    int count = 50;
};

int corpus(const CorpusArgs& a) {
    matrvo::CorpusOptions o;
    o.seed = a.seed;
    o.count = a.count;
    o.shipped_shapes = matrvo::shipped_shapes_dir();
    const auto entries = matrvo::write_corpus(a.out, o);
    std::size_t agents = 0;
    for (const auto& e : entries) agents += e.agents;
    std::cout << "wrote " << entries.size() << " scenes (" << agents << " agents, seed " << a.seed
              << ") to " << a.out << "\n";
    return 0;
}

struct ReportArgs {
    std::string dir;
    std::string methods = "orca,ervo,matrvo,matrvo-pre";
    int jobs = 1;
    std::string liveness;  // "on" | "off" | "" (each scene's own)
    bool json = false;
};

std::vector<matrvo::Method> parse_methods(const std::string& list) {
    std::vector<matrvo::Method> out;
    std::stringstream ss(list);
    std::string name;
    while (std::getline(ss, name, ',')) {
        const auto m = matrvo::parse_method(name);
        if (!m)
            throw matrvo::InputError(
                "", "--methods",
                "unknown method '" + name + "' (expected " + matrvo::method_names() + ")");
        out.push_back(*m);
    }
    if (out.empty()) throw matrvo::InputError("", "--methods", "empty list");
    return out;
}

// Per method over the whole corpus.
struct Totals {
    std::size_t scenes = 0, complete = 0, agents = 0, arrived = 0, at_goal = 0;
    std::size_t collision_scenes = 0, collision_pairs = 0, collision_ticks = 0, obstacle_ticks = 0;
    std::size_t stalled = 0, pushed_off = 0, away_at_end = 0;
    std::vector<double> delays;
};

int report(const ReportArgs& a) {
    const auto methods = parse_methods(a.methods);
    if (a.jobs < 1) throw matrvo::InputError("", "--jobs", "must be >= 1");
    const auto entries = matrvo::read_corpus_index(a.dir);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<matrvo::LoadedScenario> scenes;
    for (const auto& e : entries) {
        scenes.push_back(
            matrvo::load_scenario(fs::path(a.dir) / e.file, matrvo::shipped_shapes_dir()));
        if (!a.liveness.empty())
            scenes.back().scenario.params.liveness.enabled = a.liveness == "on";
    }

    // Jobs = scene x method, each single-threaded; results land in their own slot.
    const std::size_t n = scenes.size() * methods.size();
    std::vector<matrvo::SceneOutcome> out(n);
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex print;
    auto worker = [&] {
        for (std::size_t j; (j = next++) < n;) {
            out[j] = matrvo::run_scene(scenes[j / methods.size()], methods[j % methods.size()]);
            const std::size_t d = ++done;
            const auto& o = out[j];
            std::lock_guard<std::mutex> lock(print);  // one line per finished run, as they end
            std::fprintf(stderr,
                         "%zu/%zu %s %s: %zu/%zu arrived, %zu pair-ticks, %zu stalled, "
                         "%zu pushed off, %.1f s\n",
                         d, n, entries[j / methods.size()].file.c_str(),
                         std::string(matrvo::method_name(methods[j % methods.size()])).c_str(),
                         o.liveness.arrived, o.liveness.agents, o.exact_collision_ticks,
                         o.liveness.stalled, o.liveness.pushed_off, o.wall_ms / 1000.0);
        }
    };
    std::vector<std::thread> pool;
    for (int k = 0; k < std::min<int>(a.jobs, static_cast<int>(n)); ++k) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::vector<Totals> tot(methods.size());
    for (std::size_t j = 0; j < n; ++j) {
        const auto& o = out[j];
        Totals& t = tot[j % methods.size()];
        ++t.scenes;
        t.complete += o.liveness.complete ? 1 : 0;
        t.agents += o.liveness.agents;
        t.arrived += o.liveness.arrived;
        t.at_goal += o.liveness.at_goal;
        t.collision_scenes += o.exact_collision_ticks > 0 ? 1 : 0;
        t.collision_pairs += o.exact_collision_pairs;
        t.collision_ticks += o.exact_collision_ticks;
        t.obstacle_ticks += o.obstacle_collision_ticks;
        t.stalled += o.liveness.stalled;
        t.pushed_off += o.liveness.pushed_off;
        t.away_at_end += o.liveness.away_at_end;
        t.delays.insert(t.delays.end(), o.delay_ratios.begin(), o.delay_ratios.end());
    }

    if (a.json) {
        nlohmann::json rows = nlohmann::json::array(), sum = nlohmann::json::array();
        for (std::size_t j = 0; j < n; ++j) {
            const auto& o = out[j];
            rows.push_back(
                {{"file", entries[j / methods.size()].file},
                 {"family", entries[j / methods.size()].family},
                 {"method", std::string(matrvo::method_name(methods[j % methods.size()]))},
                 {"steps", o.steps},
                 {"exact_collision_pairs", o.exact_collision_pairs},
                 {"exact_collision_ticks", o.exact_collision_ticks},
                 {"obstacle_collision_ticks", o.obstacle_collision_ticks},
                 {"liveness", matrvo::liveness_json(o.liveness)}});
        }
        for (std::size_t m = 0; m < methods.size(); ++m) {
            Totals& t = tot[m];
            const double med = matrvo::median_of(t.delays);
            sum.push_back(
                {{"method", std::string(matrvo::method_name(methods[m]))},
                 {"scenes", t.scenes},
                 {"complete", t.complete},
                 {"completion_rate", t.scenes ? double(t.complete) / double(t.scenes) : 0.0},
                 {"agents", t.agents},
                 {"arrived", t.arrived},
                 {"at_goal", t.at_goal},
                 {"collision_scenes", t.collision_scenes},
                 {"exact_collision_pairs", t.collision_pairs},
                 {"exact_collision_ticks", t.collision_ticks},
                 {"obstacle_collision_ticks", t.obstacle_ticks},
                 {"stalled", t.stalled},
                 {"pushed_off", t.pushed_off},
                 {"away_at_end", t.away_at_end},
                 {"median_delay_ratio", med >= 0 ? nlohmann::json(med) : nlohmann::json(nullptr)},
                 {"max_delay_ratio", t.delays.empty() ? nlohmann::json(nullptr)
                                                      : nlohmann::json(matrvo::max_of(t.delays))}});
        }
        std::cout << nlohmann::json{{"corpus", a.dir},
                                    {"wall_s", wall_s},
                                    {"summary", sum},
                                    {"runs", rows}}
                         .dump(2)
                  << "\n";
        return 0;
    }
    // Per scene: arrived/agents and exact-collision pair-ticks for every method.
    std::printf("%-26s %6s", "scene", "agents");
    for (auto m : methods) std::printf(" %16s", std::string(matrvo::method_name(m)).c_str());
    std::printf("\n");
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        std::printf("%-26s %6zu", entries[s].file.substr(0, entries[s].file.size() - 5).c_str(),
                    scenes[s].agents.size());
        for (std::size_t m = 0; m < methods.size(); ++m) {
            const auto& o = out[s * methods.size() + m];
            char cell[64];
            std::snprintf(cell, sizeof cell, "%zu/%zu%s c%zu", o.liveness.arrived,
                          o.liveness.agents, o.liveness.complete ? "" : "!",
                          o.exact_collision_ticks);
            std::printf(" %16s", cell);
        }
        std::printf("\n");
    }
    std::printf("(cell: arrived/agents, ! = not complete, c = exact-collision pair-ticks)\n\n");
    std::printf("%-10s %9s %9s %15s %9s %9s %9s %9s %9s\n", "method", "complete", "arrived",
                "coll. scenes", "pairticks", "stalled", "pushed", "med delay", "max delay");
    for (std::size_t m = 0; m < methods.size(); ++m) {
        Totals& t = tot[m];
        const double med = matrvo::median_of(t.delays), mx = matrvo::max_of(t.delays);
        char comp[32], arr[32], cs[32];
        std::snprintf(comp, sizeof comp, "%zu/%zu", t.complete, t.scenes);
        std::snprintf(arr, sizeof arr, "%.1f%%",
                      t.agents ? 100.0 * double(t.arrived) / double(t.agents) : 0.0);
        std::snprintf(cs, sizeof cs, "%zu/%zu", t.collision_scenes, t.scenes);
        std::printf("%-10s %9s %9s %15s %9zu %9zu %9zu %9.2f %9.2f\n",
                    std::string(matrvo::method_name(methods[m])).c_str(), comp, arr, cs,
                    t.collision_ticks, t.stalled, t.pushed_off, med, mx);
    }
    std::printf("(%zu scenes x %zu methods in %.1f s wall, %d job(s))\n", scenes.size(),
                methods.size(), wall_s, a.jobs);
    return 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand("corpus", "Write a seeded corpus of varied scenes");
    auto args = std::make_shared<CorpusArgs>();
    sub->add_option("--out", args->out, "Output directory")->required();
    sub->add_option("--seed", args->seed, "Seed of the draws (default 1)");
    sub->add_option("--count", args->count, "Number of scenes (default 50)");
    sub->callback([args] { matrvo::cli::exit_code() = corpus(*args); });

    auto* rep = app.add_subcommand(
        "corpus-report", "Run every scene of a corpus with every method: liveness and collisions");
    auto rargs = std::make_shared<ReportArgs>();
    rep->add_option("dir", rargs->dir, "Corpus directory (written by `sandbox corpus`)")
        ->required();
    rep->add_option("--methods", rargs->methods, "Comma-separated methods");
    rep->add_option("--jobs", rargs->jobs, "Runs in parallel (each single-threaded)");
    rep->add_option("--liveness", rargs->liveness,
                    "on | off: the liveness layer for every scene (default: each scene's own)")
        ->check(CLI::IsMember({"on", "off"}));
    rep->add_flag("--json", rargs->json, "Print one JSON document");
    rep->callback([rargs] { matrvo::cli::exit_code() = report(*rargs); });
});

}  // namespace
