// sandbox audit SCENARIO.json [--methods orca,ervo,matrvo] [--steps N] [--threads T]
//                            [--plot FILE.svg|png] [--json]
// The physics-validated false-positive audit (docs/audit.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/liveness_report.hpp"
#include "cli/option_checks.hpp"
#include "cli/plot_audit.hpp"
#include "cli/plot_canvas.hpp"
#include "cli/progress.hpp"
#include "command.hpp"
#include "matrvo/audit.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/report_json.hpp"
#include "matrvo/scenario.hpp"
#include "shipped_dirs.hpp"

namespace {

struct AuditArgs {
    std::string scenario;
    std::string methods = "orca,ervo,matrvo";
    int steps = 0;
    int threads = 1;
    std::string plot;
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

int audit(const AuditArgs& a) {
    const auto methods = parse_methods(a.methods);
    if (a.threads < 1) throw matrvo::InputError("", "--threads", "must be >= 1");
    std::optional<matrvo::cli::plot::PlotFile> plot;
    if (!a.plot.empty()) plot.emplace(a.plot, a.scenario);
    const matrvo::LoadedScenario sc =
        matrvo::load_scenario(a.scenario, matrvo::shipped_shapes_dir().string());
    const int steps = a.steps > 0 ? a.steps : sc.scenario.steps();
    std::vector<matrvo::AuditResult> results;
    for (matrvo::Method m : methods) {
        matrvo::cli::Progress bar("audit " + std::string(matrvo::method_name(m)));
        results.push_back(
            matrvo::run_audit(sc, m, steps, a.threads, [&](int d, int t) { bar.update(d, t); }));
    }
    if (plot) {
        std::vector<matrvo::Representation> steers;
        for (matrvo::Method m : methods) steers.push_back(matrvo::own_representation(m));
        matrvo::cli::plot::write_audit_plot(*plot, sc.scenario.name, results, steers);
    }
    if (a.json) {
        std::cout << matrvo::audit_json(sc, results).dump(2) << "\n";
        return 0;
    }
    std::printf("audit of %s (%zu agents, %d steps, tau %.3g s)\n", sc.scenario.name.c_str(),
                sc.agents.size(), steps, sc.scenario.params.tau);
    std::printf("%-7s %-8s %10s %10s %10s %8s %9s %9s\n", "method", "repr", "checked", "predicted",
                "false_pos", "fp_ratio", "overlaps", "false_neg");
    for (const auto& r : results) {
        for (matrvo::Representation rep : matrvo::kRepresentations) {
            const auto& c = r.counts[static_cast<int>(rep)];
            std::printf("%-7s %-8s %10zu %10zu %10zu %7.1f%% %9zu %9zu%s\n",
                        std::string(matrvo::method_name(r.method)).c_str(),
                        std::string(matrvo::representation_name(rep)).c_str(), c.checked,
                        c.predicted, c.false_positives, 100.0 * c.fp_ratio(), c.overlaps,
                        c.false_negatives,
                        rep == matrvo::own_representation(r.method) ? "  <- steers" : "");
        }
    }
    std::printf("\n%-7s %10s %12s %12s %14s\n", "method", "at goal", "exact pairs", "pair-ticks",
                "obstacle ticks");
    for (const auto& r : results)
        std::printf("%-7s %6zu/%-3zu %12zu %12zu %14zu\n",
                    std::string(matrvo::method_name(r.method)).c_str(), r.reached_goal, r.agents,
                    r.exact_collision_pairs, r.exact_collision_ticks, r.obstacle_collision_ticks);
    const auto ratio = [](double v) { return v >= 0.0 ? v : std::nan(""); };
    std::printf("\n%-7s %8s %10s %8s %8s %10s %10s\n", "method", "arrived", "completion", "stalled",
                "pushed", "med delay", "max delay");
    for (const auto& r : results) {
        const matrvo::LivenessSummary& l = r.liveness;
        std::printf("%-7s %4zu/%-3zu %9.1fs %8zu %8zu %10.2f %10.2f\n",
                    std::string(matrvo::method_name(r.method)).c_str(), l.arrived, l.agents,
                    l.complete ? l.completion_time : std::nan(""), l.stalled, l.pushed_off,
                    ratio(l.median_delay_ratio), ratio(l.max_delay_ratio));
    }
    if (!results.empty())
        std::printf(
            "(liveness, docs/liveness.md: stalled = not at goal and moved < %g m in the last "
            "%g s; pushed = away > %g s after arriving)\n",
            results.front().liveness_params.stall_distance,
            results.front().liveness_params.stall_window,
            results.front().liveness_params.stall_window);
    return 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand("audit",
                                   "False-positive audit of disc, ellipse and CTMAT "
                                   "against the exact outlines");
    auto args = std::make_shared<AuditArgs>();
    sub->add_option("scenario", args->scenario, "Scenario JSON file")->required();
    sub->add_option("--methods", args->methods, "Comma-separated methods to simulate");
    sub->add_option("--steps", args->steps,
                    "Ticks per method, at least 1 (default: the scenario's duration)")
        ->check(matrvo::cli::integer_in(1, matrvo::limits::kMaxSteps));
    sub->add_option("--threads", args->threads, "Steering threads")
        ->check(matrvo::cli::integer_in(1, matrvo::limits::kMaxThreads));
    sub->add_option("--plot", args->plot,
                    "Write the false-positive ratios as a chart (FILE.svg or FILE.png)");
    sub->add_flag("--json", args->json, "Print one JSON document");
    sub->callback([args] { matrvo::cli::exit_code() = audit(*args); });
});

}  // namespace
