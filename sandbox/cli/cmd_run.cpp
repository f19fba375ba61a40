// sandbox run SCENARIO.json [--method M] [--steps N] [--threads T] [--seed S] [--record CSV]
//                          [--liveness on|off] [--plot FILE.svg|png] [--json]
//                          [--frames DIR] [--video FILE.mp4 [--fps F]] [--every K] [--size WxH]
// Runs the Box2D world headless and prints a summary (or one JSON document with --json).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "cli/liveness_report.hpp"
#include "cli/option_checks.hpp"
#include "cli/plot_canvas.hpp"
#include "cli/plot_run.hpp"
#include "cli/progress.hpp"
#include "command.hpp"
#include "geometry/input_file.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/report_json.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"
#include "shipped_dirs.hpp"
#include "world/trajectory_recorder.hpp"

namespace {

struct RunArgs {
    std::string scenario;
    std::string method;
    int steps = 0;
    int threads = 1;
    std::optional<std::uint64_t> seed;
    std::string record;
    std::string plot;
    std::string liveness;  // "on" | "off" | "" (the scenario's)
    bool json = false;
};

matrvo::LoadedScenario load(const RunArgs& a) {
    matrvo::Scenario s = matrvo::parse_scenario(matrvo::read_input_file(a.scenario), a.scenario);
    if (a.seed) s.seed = *a.seed;
    if (!a.liveness.empty()) s.params.liveness.enabled = a.liveness == "on";
    return matrvo::prepare_scenario(s, a.scenario, matrvo::shipped_shapes_dir().string());
}

// --frames DIR / --video FILE [--fps F] [--every K] [--size WxH]: PNG frames and a video (front
// end; defined at the end of this file).
void frames_step(const matrvo::World& world, int tick);  // the state after tick `tick`
// The state before tick `tick` runs, so that a video of N ticks has ceil(N / K) frames, frame k
// standing for the K ticks from k * K on.
void video_step(const matrvo::World& world, int tick);
std::string video_finish();  // "FILE (N frames at F fps)", or "" without --video
// Files no frame or video may replace (the scenario, the trajectory).
void frames_protect(const std::vector<std::string>& inputs);

int run(const RunArgs& a) {
    const matrvo::LoadedScenario sc = load(a);
    matrvo::Method method = sc.scenario.params.method;
    if (!a.method.empty()) {
        const auto m = matrvo::parse_method(a.method);
        if (!m)
            throw matrvo::InputError(
                "", "--method",
                "unknown method '" + a.method + "' (expected " + matrvo::method_names() + ")");
        method = *m;
    }
    if (a.threads < 1) throw matrvo::InputError("", "--threads", "must be >= 1");
    const int steps = a.steps > 0 ? a.steps : sc.scenario.steps();
    std::optional<matrvo::TrajectoryRecorder> rec;
    if (!a.record.empty()) rec.emplace(a.record, a.scenario);
    std::optional<matrvo::cli::plot::PlotFile> plot;
    if (!a.plot.empty()) plot.emplace(a.plot, a.scenario);
    frames_protect({a.scenario, a.record});

    matrvo::World world(sc, matrvo::WorldOptions{method, a.threads});
    std::optional<matrvo::cli::plot::RunTrace> trace;
    if (plot) trace.emplace(world, steps);
    if (rec) rec->record(world);
    if (trace) trace->observe(world);
    frames_step(world, 0);
    {
        matrvo::cli::Progress bar(std::string(matrvo::method_name(method)));
        for (int t = 0; t < steps; ++t) {
            video_step(world, t);
            world.step();
            if (rec) rec->record(world);
            if (trace) trace->observe(world);
            frames_step(world, t + 1);
            bar.update(t + 1, steps);
            if (world.agents_at_goal() == world.agent_count()) break;  // everyone has arrived
        }
    }
    if (rec) rec->finish();
    const std::string video = video_finish();
    if (plot) matrvo::cli::plot::write_run_plot(*plot, *trace, world);

    const matrvo::RunStats& st = world.stats();
    const double mean_ms = st.ticks ? st.total_step_ms / st.ticks : 0.0;
    if (a.json) {
        const nlohmann::json j = matrvo::run_json(sc, world, a.threads);
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "scenario:          " << sc.scenario.name << " (" << a.scenario << ")\n"
                  << "method:            " << matrvo::method_name(method) << ", " << a.threads
                  << " thread(s), liveness layer "
                  << (sc.scenario.params.liveness.enabled ? "on" : "off") << "\n"
                  << "agents:            " << world.agent_count() << "\n"
                  << "steps:             " << st.ticks << " (" << world.time()
                  << " s simulated, dt " << sc.scenario.time_step << " s)\n"
                  << "agents at goal:    " << world.agents_at_goal() << "/" << world.agent_count()
                  << "\n"
                  << "completion time:   "
                  << (st.completion_time >= 0.0 ? std::to_string(st.completion_time) + " s"
                                                : std::string("not completed"))
                  << "\n"
                  << "exact collisions:  " << st.exact_collision_pairs.size() << " pairs, "
                  << st.exact_collision_ticks
                  << " pair-ticks (agent-obstacle pair-ticks: " << st.obstacle_collision_ticks
                  << ")\n";
        // The first pairs (by agent index); --json lists every one.
        constexpr std::size_t kListed = 20;
        std::size_t listed = 0;
        for (const auto& [pr, c] : st.exact_collision_pairs) {
            if (listed++ == kListed) break;
            std::cout << "  agents " << pr.first << " and " << pr.second << ": from "
                      << c.first_tick * sc.scenario.time_step << " s, " << c.ticks
                      << (c.ticks == 1 ? " tick\n" : " ticks\n");
        }
        if (st.exact_collision_pairs.size() > kListed)
            std::cout << "  ... and " << st.exact_collision_pairs.size() - kListed
                      << " more pairs (--json lists them all)\n";
        std::cout << "box2d skin contacts: " << st.skin_contact_ticks
                  << " fixture-pair-ticks (gap < 2 cm; not collisions)\n"
                  << "step time:         mean " << mean_ms << " ms, max " << st.max_step_ms
                  << " ms\n";
        matrvo::cli::print_liveness(std::cout, world.liveness().summary(),
                                    world.liveness().params());
        if (const std::size_t bytes = world.simulation().table_memory_bytes())
            std::cout << "tables:            " << static_cast<double>(bytes) / 1e6
                      << " MB (ERVO sums / matrvo-pre Minkowski sums)\n";
        if (!a.record.empty()) std::cout << "trajectory:        " << a.record << "\n";
        if (!a.plot.empty()) std::cout << "plot:              " << a.plot << "\n";
        if (!video.empty()) std::cout << "video:             " << video << "\n";
    }
    return 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto* sub = app.add_subcommand("run", "Run a scenario headless in the Box2D world");
    auto args = std::make_shared<RunArgs>();
    sub->add_option("scenario", args->scenario, "Scenario JSON file")->required();
    sub->add_option("--method", args->method, "orca | ervo | matrvo (default: the scenario's)");
    using matrvo::cli::integer_in;
    namespace limits = matrvo::limits;
    sub->add_option("--steps", args->steps,
                    "Ticks to run, at least 1 (default: the scenario's duration)")
        ->check(integer_in(1, limits::kMaxSteps));
    sub->add_option("--threads", args->threads, "Steering threads")
        ->check(integer_in(1, limits::kMaxThreads));
    sub->add_option("--seed", args->seed, "Override the scenario's seed (generators)")
        ->check(matrvo::cli::unsigned_integer());
    sub->add_option("--record", args->record, "Write every agent's pose per tick (CSV)");
    sub->add_option("--plot", args->plot,
                    "Write a chart of the run (FILE.svg or FILE.png): trajectories, outlines, "
                    "collisions, stalls");
    sub->add_option("--liveness", args->liveness,
                    "on | off: the liveness layer (default: the scenario's params.liveness)")
        ->check(CLI::IsMember({"on", "off"}));
    sub->add_flag("--json", args->json, "Print one JSON document");
    sub->callback([args] { matrvo::cli::exit_code() = run(*args); });
});

}  // namespace

// ---- PNG frames and video of the run (front end: sandbox/render/frame_writer.hpp,
// video_writer.hpp) ----
// Kept in one block so that the run command above stays about the world. MATRVO_WITH_FRONTEND is
// the CMake option MATRVO_BUILD_FRONTEND (1 when the OSMesa front end is built); without it the
// options are refused with a clear message.
#if MATRVO_WITH_FRONTEND
#include "render/frame_writer.hpp"
#include "render/video_writer.hpp"
#include "ui/frame_size.hpp"
#endif

namespace {

struct FrameArgs {
    std::string dir, video;
    std::vector<std::string> protect;
    int every = 1;
    // 1 / time_step for the usual 0.1 s tick: with --every 1 the video plays in real time.
    double fps = 10.0;
    std::string size = "1280x720";
#if MATRVO_WITH_FRONTEND
    std::unique_ptr<matrvo::render::FrameWriter> writer;
    std::unique_ptr<matrvo::render::VideoWriter> video_writer;
    matrvo::render::SceneView view;
#endif
};

FrameArgs& frame_args() {
    static FrameArgs f;
    return f;
}

void frames_protect(const std::vector<std::string>& inputs) {
    for (const std::string& p : inputs)
        if (!p.empty()) frame_args().protect.push_back(p);
}

#if MATRVO_WITH_FRONTEND
void fill_view(const matrvo::World& world, matrvo::render::SceneView& v) {
    v.agents.resize(world.agent_count());
    for (std::size_t i = 0; i < world.agent_count(); ++i) {
        auto& a = v.agents[i];
        a.shape = &world.shape(i);
        a.position = world.pose(i).position;
        a.heading = world.pose(i).angle;
        a.velocity = world.velocity(i);
        a.has_goal = world.goal(i).has_value();
        a.goal = world.goal(i).value_or(matrvo::Vec2::Zero());
        a.highlight = matrvo::render::Highlight::none;
    }
    for (const auto& [i, j] : world.colliding_pairs())
        v.agents[static_cast<std::size_t>(i)].highlight =
            v.agents[static_cast<std::size_t>(j)].highlight =
                matrvo::render::Highlight::exact_contact;
    v.obstacles.clear();
    for (const auto& o : world.scenario().obstacles) v.obstacles.push_back(o.vertices);
    v.layers.trails = false;
}
#endif

void frames_step(const matrvo::World& world, int tick) {
    FrameArgs& f = frame_args();
    if (f.dir.empty()) return;
#if MATRVO_WITH_FRONTEND
    if (!f.writer) {
        const auto [w, h] = matrvo::ui::parse_frame_size(f.size);
        const std::string protect = f.protect.empty() ? std::string() : f.protect.front();
        f.writer = std::make_unique<matrvo::render::FrameWriter>(f.dir, f.every, w, h, protect);
    }
    if (!f.writer->due(tick)) return;
    fill_view(world, f.view);
    f.writer->write(tick, f.view);
#else
    (void)world;
    (void)tick;
    throw matrvo::InputError("", "--frames",
                             "this build has no front end (MATRVO_BUILD_FRONTEND=OFF)");
#endif
}

void video_step(const matrvo::World& world, int tick) {
    FrameArgs& f = frame_args();
    if (f.video.empty()) return;
#if MATRVO_WITH_FRONTEND
    if (!f.video_writer) {
        const auto [w, h] = matrvo::ui::parse_frame_size(f.size);
        const std::vector<std::filesystem::path> protect(f.protect.begin(), f.protect.end());
        f.video_writer =
            std::make_unique<matrvo::render::VideoWriter>(f.video, f.every, f.fps, w, h, protect);
    }
    if (!f.video_writer->due(tick)) return;
    fill_view(world, f.view);
    f.video_writer->write(f.view);
#else
    (void)world;
    (void)tick;
    throw matrvo::InputError("", "--video",
                             "this build has no front end (MATRVO_BUILD_FRONTEND=OFF)");
#endif
}

std::string video_finish() {
#if MATRVO_WITH_FRONTEND
    FrameArgs& f = frame_args();
    if (!f.video_writer) return {};
    // Released before finishing: if ffmpeg fails, the writer (and its temporary) is gone with it.
    const std::unique_ptr<matrvo::render::VideoWriter> video = std::move(f.video_writer);
    video->finish();
    char fps[32];
    std::snprintf(fps, sizeof(fps), "%g", f.fps);
    return f.video + " (" + std::to_string(video->written()) + " frames at " + fps + " fps)";
#else
    return {};
#endif
}

matrvo::cli::Register frames_reg([](CLI::App& app) {
    CLI::App* run = app.get_subcommand("run");  // registered above, in this file
    run->add_option("--frames", frame_args().dir,
                    "Write PNG frames of the run into this directory");
    auto* video =
        run->add_option("--video", frame_args().video,
                        "Encode the run as a video (FILE.mp4 or FILE.mkv) with the ffmpeg program");
    run->add_option("--fps", frame_args().fps,
                    "With --video: frames per second (default 10: real time for 0.1 s ticks)")
        ->check(matrvo::cli::number_in(1, 240))
        ->needs(video);
    run->add_option("--every", frame_args().every,
                    "With --frames or --video: one frame every K ticks (default 1)")
        ->check(matrvo::cli::integer_in(1, matrvo::limits::kMaxSteps));
    run->add_option("--size", frame_args().size,
                    "With --frames or --video: frame size WxH (default 1280x720)");
});

}  // namespace
