// Editor tests: scripted sessions through the real UI (ImGui widgets, scene clicks), saving,
// undo, failure handling, and that the panels are drawn.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/shape_library.hpp"
#include "ui/app.hpp"
#include "ui/session.hpp"

namespace matrvo::ui {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "editor" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Two sedans facing each other 20 m apart.
fs::path write_scenario(const fs::path& dir) {
    const fs::path f = dir / "scene.json";
    std::ofstream(f) << R"({"name": "two", "agents": [
        {"shape": "sedan", "position": [-10, 0], "goal": [10, 0]},
        {"shape": "sedan", "position": [10, 0], "heading": 3.14159, "goal": [-10, 0]}]})";
    return f;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

AppOptions options(const fs::path& scenario, const fs::path& out) {
    AppOptions o;
    o.scenario = scenario;
    o.width = 1024;
    o.height = 640;
    o.headless = true;
    o.out_dir = out;
    return o;
}

TEST(EditorSession, AddingAnAgentByClicksAndSavingStoresItAtTheClickedPoint) {
    const fs::path dir = scratch("add");
    const fs::path scn = write_scenario(dir);
    App app(options(scn, dir));
    // A scene point inside the visible strip between the panels, away from the two sedans.
    const Vec2 where(2.375, 6.5);
    const Session s = parse_session(R"({"events": [
        {"type": "click", "widget": "Add agent"},
        {"type": "click", "scene": [2.375, 6.5]},
        {"type": "screenshot", "name": "added"},
        {"type": "save"}]})",
                                    "inline");
    std::ostringstream log;
    EXPECT_EQ(app.play(s, log), 0) << log.str();
    EXPECT_TRUE(fs::exists(dir / "added.png"));

    const LoadedScenario saved = load_scenario(scn, default_shapes_dir());
    ASSERT_EQ(saved.agents.size(), 3u) << slurp(scn);
    const ScenarioAgent& a = saved.agents.back();
    // The click went through float pixel coordinates: allow far less than one pixel.
    EXPECT_LT((a.position - where).norm(), 1e-3) << a.position.transpose();
    EXPECT_EQ(a.shape, ShapeLibrary(default_shapes_dir()).names().front());
    // The two original agents are untouched.
    EXPECT_EQ(saved.agents[0].position, Vec2(-10, 0));
    EXPECT_EQ(saved.agents[1].position, Vec2(10, 0));
}

TEST(EditorSession, DragMovesAnAgentAndUndoRestoresIt) {
    const fs::path dir = scratch("drag");
    const fs::path scn = write_scenario(dir);
    App app(options(scn, dir));
    const Session s = parse_session(R"({"events": [
        {"type": "drag", "from": {"scene": [-10, 0]}, "to": {"scene": [-6, 3]}, "steps": 5},
        {"type": "save", "path": "moved.json"},
        {"type": "key", "key": "Z", "ctrl": true},
        {"type": "save", "path": "undone.json"}]})",
                                    "inline");
    std::ostringstream log;
    EXPECT_EQ(app.play(s, log), 0) << log.str();
    const auto moved = load_scenario(dir / "moved.json", default_shapes_dir());
    EXPECT_LT((moved.agents[0].position - Vec2(-6, 3)).norm(), 1e-3)
        << moved.agents[0].position.transpose();
    const auto undone = load_scenario(dir / "undone.json", default_shapes_dir());
    EXPECT_EQ(undone.agents[0].position, Vec2(-10, 0));
    EXPECT_EQ(slurp(scn).find("-6"), std::string::npos);  // the user's file was not saved to
}

TEST(EditorSession, RunControlsAdvanceTheSimulation) {
    const fs::path dir = scratch("run");
    App app(options(write_scenario(dir), dir));
    const Session s = parse_session(R"({"events": [
        {"type": "click", "widget": "Step"}, {"type": "click", "widget": "Step"},
        {"type": "click", "widget": "Play"}, {"type": "wait", "frames": 10},
        {"type": "key", "key": "Space"}]})",
                                    "inline");
    std::ostringstream log;
    app.play(s, log);
    const int steps = app.editor().runner().stats().steps;
    EXPECT_GE(steps, 12);  // two single steps, then at least ten frames of play
    EXPECT_FALSE(app.editor().playing());
    // The agents moved toward their goals.
    EXPECT_GT(app.editor().runner().position(0).x(), -10.0);
}

TEST(EditorSave, UnwritablePathFailsCleanlyAndKeepsTheDocument) {
    const fs::path dir = scratch("unwritable");
    const fs::path scn = write_scenario(dir);
    const std::string before = slurp(scn);
    App app(options(scn, dir));
    // A path below a regular file can never be created, whoever runs the test.
    const fs::path bad = scn / "sub" / "x.json";
    EXPECT_FALSE(app.editor().save(bad.string()));
    EXPECT_NE(app.editor().status().find(bad.string()), std::string::npos) << app.editor().status();
    EXPECT_EQ(slurp(scn), before);
    // The session reports the failed save on the error stream, with the reason, and counts it.
    std::ostringstream log, errors;
    const Session s = parse_session(
        R"({"events": [{"type": "save", "path": "scene.json/sub/x.json"}]})", "inline");
    EXPECT_EQ(app.play(s, log, errors), 1);
    EXPECT_NE(errors.str().find("inline: /events/0: save failed: "), std::string::npos)
        << errors.str();
    EXPECT_NE(errors.str().find(std::strerror(ENOTDIR)), std::string::npos) << errors.str();
    EXPECT_EQ(log.str().find("save failed"), std::string::npos) << log.str();
    EXPECT_EQ(slurp(scn), before);
}

// Ctrl+S in a script is a save like the save step: its failure is counted and reported.
TEST(EditorSave, AFailedCtrlSIsCountedInASession) {
    const fs::path dir = scratch("ctrl_s");
    const fs::path scn = write_scenario(dir);
    App app(options(scn, dir));
    const Session add = parse_session(R"({"events": [
        {"type": "click", "widget": "Add agent"}, {"type": "click", "scene": [0, 5]}]})",
                                      "inline");
    std::ostringstream log, errors;
    ASSERT_EQ(app.play(add, log, errors), 0) << errors.str();
    // The scenario's own file replaced by a directory: the save must fail, not replace it.
    fs::remove(scn);
    fs::create_directories(scn / "inner");
    const Session save =
        parse_session(R"({"events": [{"type": "key", "key": "S", "ctrl": true}]})", "inline");
    EXPECT_EQ(app.play(save, log, errors), 1);
    EXPECT_NE(errors.str().find("is a directory, not a regular file"), std::string::npos)
        << errors.str();
    EXPECT_TRUE(fs::is_directory(scn / "inner"));
}

TEST(EditorSession, SavePathsOutsideOutAreRefusedWhenTheScriptIsRead) {
    for (const char* p : {"../x.json", "a/../../x.json", "/tmp/x.json"}) {
        try {
            parse_session(std::string(R"({"events": [{"type": "save", "path": ")") + p + "\"}]}",
                          "s.json");
            ADD_FAILURE() << p << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "/events/0/path") << p;
        }
    }
    EXPECT_NO_THROW(parse_session(R"({"events": [{"type": "save", "path": "a/b..c.json"}]})", "s"));
}

TEST(EditorSave, FailedWriteLeavesTheOldFileIntact) {
    const fs::path dir = scratch("disk_full");
    const fs::path scn = write_scenario(dir);
    const std::string before = slurp(scn);
    App app(options(scn, dir));
    const Session add = parse_session(R"({"events": [
        {"type": "click", "widget": "Add agent"}, {"type": "click", "scene": [0, 5]}]})",
                                      "inline");
    std::ostringstream log;
    app.play(add, log);
    // Simulate a full disk: files may not grow beyond 64 bytes (works for root too).
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit tiny = old;
    tiny.rlim_cur = 64;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tiny), 0);
    const bool ok = app.editor().save();
    setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_FALSE(ok);
    EXPECT_EQ(slurp(scn), before);  // the old file is byte for byte what it was
    EXPECT_TRUE(app.editor().document().dirty());
    // No temporary file is left behind.
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

TEST(EditorPanels, PanelsAreDrawnWithText) {
    const fs::path dir = scratch("panels");
    App app(options(write_scenario(dir), dir));
    app.frame();
    app.frame();
    const auto& px = app.pixels();
    const auto& panels = app.editor().panels();
    ASSERT_TRUE(panels.count("Scenario") && panels.count("Run") && panels.count("Shape view"));
    const render::Rgba bg = render::SceneView{}.background;
    for (const auto& [title, r] : panels) {
        long differ = 0, bright = 0, total = 0;
        for (int y = static_cast<int>(r.y0) + 1; y < static_cast<int>(r.y1) - 1; ++y)
            for (int x = static_cast<int>(r.x0) + 1; x < static_cast<int>(r.x1) - 1; ++x) {
                const std::size_t i = (static_cast<std::size_t>(y) * app.width() + x) * 4;
                const render::Rgba p = render::rgba(px[i], px[i + 1], px[i + 2], px[i + 3]);
                differ += p != bg;
                bright += px[i] > 180 && px[i + 1] > 180 && px[i + 2] > 180;  // text
                ++total;
            }
        EXPECT_GT(differ, total * 9 / 10) << title;
        EXPECT_GT(bright, 200) << title;
    }
    // Outside the panels, in the middle of the scene strip far from the agents: background or
    // grid only, no panel pixels.
    const int x =
        (static_cast<int>(panels.at("Scenario").x1) + static_cast<int>(panels.at("Run").x0)) / 2;
    const Vec2 s = app.editor().camera().to_screen(Vec2(0, 0));
    const int y = static_cast<int>(s.y()) - 100;
    const std::size_t i = (static_cast<std::size_t>(y) * app.width() + x) * 4;
    EXPECT_LT(px[i], 60);
}

TEST(SessionFile, BadEventsAreReportedWithTheirPath) {
    try {
        parse_session(R"({"events": [{"type": "click", "scene": [0, 0]}, {"type": "jump"}]})",
                      "s.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "s.json");
        EXPECT_EQ(e.field(), "/events/1/type");
    }
    EXPECT_THROW(parse_session(R"({"events": [{"type": "key", "key": "NoSuchKey"}]})", "s"),
                 InputError);
    EXPECT_THROW(parse_session(R"({"events": [{"type": "move"}]})", "s"), InputError);
    EXPECT_THROW(parse_session(R"({"events": [{"type": "screenshot", "name": "../x"}]})", "s"),
                 InputError);
    EXPECT_THROW(parse_session("[1, 2", "s"), InputError);
    const Session ok = parse_session(
        R"([{"type": "wait", "seconds": 0.5}, {"type": "key", "key": "Space"}])", "s");
    ASSERT_EQ(ok.steps.size(), 2u);
    EXPECT_EQ(ok.steps[1].key, key_from_name("Space"));
}

TEST(SessionFile, RecordedEventsReplayAsTheSameSteps) {
    SessionRecorder rec;
    InputEvent e;
    e.kind = InputKind::mouse_down;
    e.screen = Vec2(100, 200);
    rec.add(e, 0.5);
    e.kind = InputKind::key_down;
    e.key = key_from_name("Delete");
    rec.add(e, 1.0);
    const fs::path f = scratch("record") / "rec.json";
    rec.save(f);
    const Session s = load_session(f);
    ASSERT_EQ(s.steps.size(), 2u);
    EXPECT_EQ(s.steps[0].kind, SessionStep::Kind::press);
    EXPECT_EQ(s.steps[0].target.p, Vec2(100, 200));
    EXPECT_DOUBLE_EQ(*s.steps[0].at, 0.5);
    EXPECT_EQ(s.steps[1].kind, SessionStep::Kind::key);
    EXPECT_EQ(s.steps[1].key, key_from_name("Delete"));
}

}  // namespace
}  // namespace matrvo::ui
