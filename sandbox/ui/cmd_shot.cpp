// `sandbox shot SCENARIO.json --out FILE.png [--step N] [--size WxH]`: one picture of a scenario
// (after N simulation steps), rendered off-screen with the editor's panels.
#include <ctime>
#include <filesystem>
#include <iostream>

#include "cli/option_checks.hpp"
#include "command.hpp"
#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "render/scene_view.hpp"
#include "ui/app.hpp"
#include "ui/frame_size.hpp"

namespace {

struct ShotArgs {
    std::string scenario, out, size = "1280x720";
    int steps = 0;
    int repeat = 1;
    int threads = 1;
    bool no_panels = false;
    std::string layers;
};

// "--layers outlines,tuples,..." replaces the default set of drawn layers.
void apply_layers(const std::string& list, matrvo::render::Layers& L) {
    if (list.empty()) return;
    L = matrvo::render::Layers{};
    L.outlines = L.tuples = L.medial_axis = L.discs = L.ellipses = L.goals = L.velocities =
        L.trails = L.grid = false;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, end - start);
        bool* flag = name == "outlines"      ? &L.outlines
                     : name == "tuples"      ? &L.tuples
                     : name == "medial_axis" ? &L.medial_axis
                     : name == "discs"       ? &L.discs
                     : name == "ellipses"    ? &L.ellipses
                     : name == "goals"       ? &L.goals
                     : name == "velocities"  ? &L.velocities
                     : name == "trails"      ? &L.trails
                     : name == "grid"        ? &L.grid
                                             : nullptr;
        if (!flag)
            throw matrvo::InputError("", "--layers",
                                     "unknown layer '" + name +
                                         "' (outlines, tuples, medial_axis, discs, ellipses, "
                                         "goals, velocities, trails, grid)");
        *flag = true;
        start = end + 1;
    }
}

int run_shot(const ShotArgs& a) {
    using namespace matrvo;
    const auto [w, h] = ui::parse_frame_size(a.size);
    const std::filesystem::path out = a.out;
    if (out.has_parent_path() && !std::filesystem::is_directory(out.parent_path()))
        throw InputError(out.string(), "--out", "directory does not exist");
    // Refused before anything is rendered (write_png checks the target again when it writes).
    check_output_path(out, "--out");
    refuse_overwriting(out, a.scenario, "--out");
    ui::AppOptions o;
    o.scenario = a.scenario;
    o.width = w;
    o.height = h;
    o.headless = true;
    o.panels = !a.no_panels;
    o.threads = a.threads;
    ui::App app(o);
    apply_layers(a.layers, app.editor().layers());
    for (int i = 0; i < a.steps; ++i) app.editor().step_once();
    app.frame();  // panels computed once with the final state, then drawn
    // Process CPU time (every llvmpipe thread included): steadier than wall time on a busy machine.
    const auto cpu_ms = [] {
        timespec ts{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
    };
    const double cpu0 = cpu_ms();
    double scene = 0, total = 0, build = 0, ui = 0;
    for (int i = 0; i < a.repeat; ++i) {
        const ui::FrameTiming t = app.frame();
        scene += t.scene_ms;
        total += t.total_ms;
        build += t.build_ms;
        ui += t.ui_ms;
    }
    const double cpu = (cpu_ms() - cpu0) / std::max(1, a.repeat);
    app.screenshot(out, "--out");
    const auto& st = app.editor().runner().stats();
    std::cout << "wrote " << out.string() << " (" << w << "x" << h << ", " << st.agents
              << " agents, t = " << st.time << " s)\n"
              << "frame: " << total / a.repeat << " ms (scene " << scene / a.repeat
              << " ms, panels " << ui / a.repeat << " ms of which building " << build / a.repeat
              << " ms) mean of " << a.repeat << "; process CPU " << cpu << " ms per frame\n";
    return 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto args = std::make_shared<ShotArgs>();
    auto* sub = app.add_subcommand("shot", "Render one picture of a scenario (off-screen)");
    sub->add_option("scenario", args->scenario, "Scenario JSON")->required();
    sub->add_option("--out", args->out, "PNG file to write")->required();
    using matrvo::cli::integer_in;
    namespace limits = matrvo::limits;
    sub->add_option("--step", args->steps,
                    "Simulation steps before the picture (default 0: the initial state)")
        ->check(integer_in(0, limits::kMaxSteps));
    sub->add_option("--size", args->size, "Frame size WxH (default 1280x720)");
    sub->add_option("--repeat", args->repeat, "Render this many frames and report the mean time")
        ->check(integer_in(1, limits::kMaxRepeat));
    sub->add_option("--threads", args->threads, "Steering threads")
        ->check(integer_in(1, limits::kMaxThreads));
    sub->add_option("--layers", args->layers,
                    "Comma-separated layers to draw (outlines, tuples, medial_axis, discs, "
                    "ellipses, goals, velocities, trails, grid)");
    sub->add_flag("--no-panels", args->no_panels, "Scene only, without the editor panels");
    sub->callback([args] { matrvo::cli::exit_code() = run_shot(*args); });
});

}  // namespace
