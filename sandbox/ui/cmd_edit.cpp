// `sandbox edit SCENARIO.json [--script SESSION.json] [--out DIR] [--record-session FILE]
//  [--live-frames N] [--video FILE.mp4 [--fps F] [--every K]]`:
// the scenario editor. In a window when a display exists; otherwise off-screen, driven by the
// session script (screenshots go to --out).
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/option_checks.hpp"
#include "command.hpp"
#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "render/video_writer.hpp"
#include "ui/app.hpp"
#include "ui/frame_size.hpp"
#include "ui/session.hpp"

namespace {

struct EditArgs {
    std::string scenario, script, out = ".", record, size = "1280x720", video;
    // A session's frames are 1/30 s apart: 30 frames per second play it at its own pace.
    double fps = 30.0;
    int every = 1;
    int threads = 1;
    long live_frames = -1;  // < 0: until the window is closed
    bool headless = false;
};

int run_edit(const EditArgs& a) {
    using namespace matrvo;
    const auto [w, h] = ui::parse_frame_size(a.size);
    std::optional<ui::Session> session;
    if (!a.script.empty()) session = ui::load_session(a.script);  // bad script: exit 2 early
    if (!a.record.empty()) {  // refused now rather than after the whole session
        check_output_path(a.record, "--record-session");
        refuse_overwriting(a.record, a.scenario, "--record-session");
        refuse_overwriting(a.record, a.script, "--record-session");
    }
    if (!a.video.empty() && !session)
        throw InputError("", "--video", "needs --script (the frames of a scripted session)");
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (!std::filesystem::is_directory(a.out))
        throw InputError(a.out, "--out", "cannot create the output directory");
    ui::AppOptions o;
    o.scenario = a.scenario;
    o.width = w;
    o.height = h;
    o.headless = a.headless;
    o.threads = a.threads;
    o.out_dir = a.out;
    // Before the App, so that a bad --video fails before any rendering.
    std::unique_ptr<render::VideoEncoder> video;
    if (!a.video.empty())
        video = std::make_unique<render::VideoEncoder>(
            a.video, a.fps, w, h,
            std::vector<std::filesystem::path>{a.scenario, a.script, a.record});
    ui::App app(o);
    long rendered = 0;
    if (video)
        app.on_frame([&] {
            if (rendered++ % a.every == 0) video->write(app.pixels());
        });
    int failures = 0;
    if (session) failures = app.play(*session, std::cout);
    if (video) {
        app.on_frame({});  // the live window that may follow is not part of the video
        video->finish();
        std::cout << "video " << a.video << " (" << video->frames() << " frames at " << a.fps
                  << " fps)\n";
    }
    if (app.has_window()) {
        std::cout << "editor window open (F12: screenshot into " << a.out << ")" << std::endl;
        app.run_window(
            a.record.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.record),
            a.live_frames);
        if (!a.record.empty()) std::cout << "recorded session " << a.record << "\n";
    } else {
        if (!a.record.empty())
            std::cerr << "note: no display, nothing to record (--record-session ignored)\n";
        if (!session) {
            const auto file = std::filesystem::path(a.out) / "edit.png";
            refuse_overwriting(file, a.scenario, "--out");
            app.frame();
            app.screenshot(file, "--out");
            std::cout << "no display: wrote " << file.string()
                      << " (pass --script SESSION.json to drive the editor off-screen)\n";
        }
    }
    return failures > 0 ? 1 : 0;
}

matrvo::cli::Register reg([](CLI::App& app) {
    auto args = std::make_shared<EditArgs>();
    auto* sub = app.add_subcommand("edit", "Scenario editor (window, or off-screen with a script)");
    sub->add_option("scenario", args->scenario, "Scenario JSON")->required();
    sub->add_option("--script", args->script, "Session script to replay through the UI");
    sub->add_option("--out", args->out, "Directory for screenshots (default .)");
    sub->add_option("--record-session", args->record, "Record live input to this session file");
    sub->add_option("--size", args->size, "Frame size WxH (default 1280x720)");
    auto* video = sub->add_option(
        "--video", args->video,
        "With --script: encode the session's frames as a video (FILE.mp4 or FILE.mkv, ffmpeg)");
    sub->add_option("--fps", args->fps, "With --video: frames per second (default 30)")
        ->check(matrvo::cli::number_in(1, 240))
        ->needs(video);
    sub->add_option("--every", args->every, "With --video: keep every K-th frame (default 1)")
        ->check(matrvo::cli::integer_in(1, matrvo::limits::kMaxSteps))
        ->needs(video);
    sub->add_option("--threads", args->threads, "Steering threads")
        ->check(matrvo::cli::integer_in(1, matrvo::limits::kMaxThreads));
    sub->add_flag("--headless", args->headless, "Never open a window");
    sub->add_option("--live-frames", args->live_frames,
                    "Close the window after this many live frames (after the script)")
        ->check(matrvo::cli::integer_in(0, matrvo::limits::kMaxSteps));
    sub->callback([args] { matrvo::cli::exit_code() = run_edit(*args); });
});

}  // namespace
