// The editor in a real SDL window (X11 driver) on a private Xvfb server, driven by real X input
// (xdotool, through XTEST): drag an agent, select with a click, undo with Ctrl+Z, save with
// Ctrl+S, quit with Ctrl+Q; the saved scenario holds the edit. Expected positions come from the
// camera worked out by hand for the scene below.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>

#include "frontend/x_server.hpp"
#include "matrvo/scenario.hpp"
#include "ui/app.hpp"
#include "ui/editor.hpp"

namespace matrvo::ui {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testx::XServer;

constexpr int kWidth = 1024, kHeight = 640;

// Two sedans (4.5 x 1.8 m, origin at the centre) and four small corner obstacles whose extreme
// points (+-20, +-12) frame the view: fit_view then sees the box [-20, 20] x [-12, 12] (agents and
// goals, padded by their bounding discs of about 2.5 m, lie inside it).
constexpr const char* kScene = R"({"name": "live", "agents": [
    {"shape": "sedan", "position": [-6, 2], "goal": [-6, 8]},
    {"shape": "sedan", "position": [6, -4], "goal": [6, -8]}],
  "obstacles": [
    {"vertices": [[-20, -12], [-18, -12], [-20, -10]]},
    {"vertices": [[20, -12], [20, -10], [18, -12]]},
    {"vertices": [[20, 12], [18, 12], [20, 10]]},
    {"vertices": [[-20, 12], [-20, 10], [-18, 12]]}]})";
const Vec2 kA(-6, 2), kB(6, -4);

// The camera by hand: the box is fitted into the strip between the panels (404 px wide at 1024
// px) with a 0.9 factor, limited by its width: 0.9 * 404 / 40 = 9.09 px per metre, the box centre
// at the strip centre x = 300 + 202 px, y = 320 px.
constexpr double kStripLeft = kLeftPanelWidth;
constexpr double kStrip = kWidth - kLeftPanelWidth - kRightPanelWidth;
constexpr double kPxPerM = 0.9 * kStrip / 40.0;
Vec2 to_pixel(const Vec2& w) {
    return Vec2(std::round(kStripLeft + 0.5 * kStrip + w.x() * kPxPerM),
                std::round(0.5 * kHeight - w.y() * kPxPerM));
}

struct SavedAgent {
    Vec2 position;
    double heading;
};

std::vector<SavedAgent> saved_agents(const fs::path& file) {
    std::vector<SavedAgent> out;
    const Scenario s = parse_scenario(testx::slurp(file), file.string());
    for (const ScenarioAgent& a : s.agents) out.push_back({a.position, a.heading});
    return out;
}

ino_t inode(const fs::path& f) {
    struct stat st {};
    return ::stat(f.c_str(), &st) == 0 ? st.st_ino : 0;
}

// One editor process in its own X server, on a copy of kScene in the test's scratch directory.
class LiveEditor : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::path(MATRVO_TEST_TMP) / "live";
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out");
        scene_ = dir_ / "scene.json";
        std::ofstream(scene_) << kScene;
    }

    // Starts the editor and waits for its window; false (with a failure) if it does not appear.
    void start(const std::string& extra = {}) {
        x_.emplace();
        ASSERT_TRUE(x_->ok()) << x_->error();
        log_ = dir_ / "editor.log";
        const std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" edit \"" +
                                scene_.string() + "\" --out \"" + (dir_ / "out").string() +
                                "\" --size " + std::to_string(kWidth) + "x" +
                                std::to_string(kHeight) + extra;
        editor_.emplace(
            cmd, std::vector<std::string>{"DISPLAY=" + x_->display(), "SDL_VIDEODRIVER=x11"}, log_);
        ASSERT_TRUE(testx::poll_until(
            [&] {
                return testx::slurp(log_).find("editor window open") != std::string::npos ||
                       !editor_->running();
            },
            40s))
            << "no window within 40 s:\n"
            << testx::slurp(log_);
        ASSERT_TRUE(editor_->running()) << testx::slurp(log_);
        const auto found =
            testx::xdotool(*x_, "search --sync --onlyvisible --name '^MATRVO Sandbox$'");
        ASSERT_EQ(found.code, 0) << found.out;
        window_ = found.out.substr(0, found.out.find('\n'));
        ASSERT_FALSE(window_.empty());
        // Keyboard focus to the window (there is no window manager to give it).
        do_x("windowfocus " + window_);
    }

    void do_x(const std::string& args) {
        const auto r = testx::xdotool(*x_, args);
        ASSERT_EQ(r.code, 0) << "xdotool " << args << ": " << r.out;
    }
    std::string at(const Vec2& px) const {
        return "mousemove --window " + window_ + " " + std::to_string(static_cast<int>(px.x())) +
               " " + std::to_string(static_cast<int>(px.y()));
    }
    // Runs the xdotool commands, then Ctrl+S, and waits until the scenario file was replaced.
    void then_save(const std::string& commands) {
        const ino_t before = inode(scene_);
        do_x(commands + " sleep 0.2 key ctrl+s");
        ASSERT_TRUE(testx::poll_until([&] { return inode(scene_) != before; }, 30s))
            << "Ctrl+S did not save " << scene_ << " within 30 s:\n"
            << testx::slurp(log_);
    }
    void quit() {
        do_x("key ctrl+q");
        const auto code = editor_->wait(30s);
        ASSERT_TRUE(code.has_value()) << "the editor did not quit on Ctrl+Q:\n"
                                      << testx::slurp(log_);
        EXPECT_EQ(*code, 0) << testx::slurp(log_);
    }

    fs::path dir_, scene_, log_;
    std::optional<XServer> x_;
    std::optional<testx::Child> editor_;
    std::string window_;
};

TEST_F(LiveEditor, DragMovesTheAgentByTheMouseTravelAndCtrlZUndoesIt) {
    MATRVO_REQUIRE_PROGRAMS("Xvfb", "xdotool");
    ASSERT_NO_FATAL_FAILURE(start());
    const Vec2 from = to_pixel(kA);  // on the sedan's centre, within a pixel
    const Vec2 to = from + Vec2(91, -45);
    const Vec2 mid = from + Vec2(40, -20);
    ASSERT_NO_FATAL_FAILURE(then_save(at(from) + " sleep 0.2 mousedown 1 sleep 0.2 " + at(mid) +
                                      " sleep 0.2 " + at(to) + " sleep 0.2 mouseup 1"));
    // Ctrl+S writes the scenario's own file, nothing into --out.
    EXPECT_TRUE(fs::is_empty(dir_ / "out"));
    auto s = saved_agents(scene_);
    ASSERT_EQ(s.size(), 2u);
    // 91 px right and 45 px up at 9.09 px/m: (10.011, 4.950) m.
    EXPECT_NEAR(s[0].position.x(), kA.x() + 91.0 / kPxPerM, 1e-9);
    EXPECT_NEAR(s[0].position.y(), kA.y() + 45.0 / kPxPerM, 1e-9);
    EXPECT_EQ(s[1].position, kB);

    ASSERT_NO_FATAL_FAILURE(then_save("key ctrl+z"));
    s = saved_agents(scene_);
    EXPECT_EQ(s[0].position, kA);  // the whole drag was one undo step
    EXPECT_EQ(s[1].position, kB);
    ASSERT_NO_FATAL_FAILURE(quit());
}

TEST_F(LiveEditor, AClickSelectsTheAgentUnderThePointerAndEmptySpaceSelectsNone) {
    MATRVO_REQUIRE_PROGRAMS("Xvfb", "xdotool");
    ASSERT_NO_FATAL_FAILURE(start(" --record-session \"" + (dir_ / "rec.json").string() + "\""));
    const double step = std::numbers::pi / 12;  // Q / E rotate the selection by 15 degrees
    // Click B, Q: only B turns.
    ASSERT_NO_FATAL_FAILURE(then_save(at(to_pixel(kB)) + " sleep 0.2 click 1 sleep 0.2 key q"));
    auto s = saved_agents(scene_);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(s[1].heading, step, 1e-12);
    EXPECT_EQ(s[0].heading, 0.0);
    // Click on empty ground (above the scene), Q: nothing is selected, nothing turns.
    ASSERT_NO_FATAL_FAILURE(then_save(at(Vec2(502, 60)) + " sleep 0.2 click 1 sleep 0.2 key q"));
    s = saved_agents(scene_);
    EXPECT_NEAR(s[1].heading, step, 1e-12);
    EXPECT_EQ(s[0].heading, 0.0);
    // Click A, E: A turns the other way.
    ASSERT_NO_FATAL_FAILURE(then_save(at(to_pixel(kA)) + " sleep 0.2 click 1 sleep 0.2 key e"));
    s = saved_agents(scene_);
    EXPECT_NEAR(s[0].heading, -step, 1e-12);
    EXPECT_NEAR(s[1].heading, step, 1e-12);
    EXPECT_EQ(s[0].position, kA);  // clicks without motion move nothing
    EXPECT_EQ(s[1].position, kB);
    ASSERT_NO_FATAL_FAILURE(quit());

    // The recording of this real input replays off-screen to the same scenario. Its times are
    // dropped (nothing plays, so only the order matters): replaying them would render every
    // 1/30 s of the live run off-screen.
    const std::string window_saved = testx::slurp(scene_);
    nlohmann::json rec = nlohmann::json::parse(testx::slurp(dir_ / "rec.json"));
    ASSERT_TRUE(rec.contains("events"));
    EXPECT_GE(rec["events"].size(), 12u);  // 3 x (move, press, release, key, Ctrl, S) at least
    for (auto& e : rec["events"]) e.erase("t");
    std::ofstream(dir_ / "untimed.json") << rec.dump();
    const fs::path replay = dir_ / "replay.json";
    std::ofstream(replay) << kScene;
    const std::string cmd =
        std::string("SDL_VIDEODRIVER=dummy \"") + MATRVO_SANDBOX_EXE + "\" edit \"" +
        replay.string() + "\" --headless --script \"" + (dir_ / "untimed.json").string() +
        "\" --out \"" + (dir_ / "out").string() + "\" --size " + std::to_string(kWidth) + "x" +
        std::to_string(kHeight) + " > \"" + (dir_ / "replay.log").string() + "\" 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << testx::slurp(dir_ / "replay.log");
    EXPECT_EQ(testx::slurp(replay), window_saved);
}

TEST(LiveEditorHelpers, MissingProgramsAreFoundOnThePathOrReported) {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "bin";
    fs::create_directories(d);
    const fs::path tool = d / "tool";
    std::ofstream(tool) << "#!/bin/sh\n";
    fs::permissions(tool, fs::perms::owner_all);
    std::ofstream(d / "plain") << "not executable\n";
    fs::create_directories(d / "dir");
    const std::string path = "/nonexistent:" + d.string();
    EXPECT_TRUE(testx::missing_programs({"tool"}, path.c_str()).empty());
    EXPECT_EQ(testx::missing_programs({"plain", "tool", "dir", "absent"}, path.c_str()),
              (std::vector<std::string>{"plain", "dir", "absent"}));
    EXPECT_EQ(testx::missing_programs({"tool"}, nullptr), std::vector<std::string>{"tool"});
    EXPECT_TRUE(testx::missing_programs({tool.string()}, "").empty());
    EXPECT_EQ(testx::describe_missing({"Xvfb", "xdotool"}), "Xvfb, xdotool");
}

TEST(LiveEditorHelpers, OnlyMatrvoCiEqualToOneTurnsASkipIntoAFailure) {
    EXPECT_TRUE(testx::programs_required("1"));
    EXPECT_FALSE(testx::programs_required(nullptr));
    EXPECT_FALSE(testx::programs_required(""));
    EXPECT_FALSE(testx::programs_required("0"));
}

}  // namespace
}  // namespace matrvo::ui
