// The editor in a real SDL window (X11 driver) under Xvfb: the same script gives the same frames
// and the same saved scenario as off-screen, the live loop runs and closes, and the recording is
// written. Needs xvfb-run and xauth (setup.sh installs them): skipped without them, failed without
// them in CI (MATRVO_CI=1, see frontend/x_server.hpp).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "frontend/x_server.hpp"
#include "ui/session.hpp"

namespace matrvo::ui {
namespace {

namespace fs = std::filesystem;

using testx::slurp;

int run(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(EditorWindow, ScriptInAnX11WindowMatchesOffScreen) {
    MATRVO_REQUIRE_PROGRAMS("xvfb-run", "xauth", "Xvfb");
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "window";
    fs::remove_all(dir);
    fs::create_directories(dir / "win");
    fs::create_directories(dir / "off");
    const fs::path scn = dir / "scene.json";
    std::ofstream(scn) << R"({"name": "two", "agents": [
        {"shape": "sedan", "position": [-10, 0], "goal": [10, 0]},
        {"shape": "sedan", "position": [10, 0], "heading": 3.14159, "goal": [-10, 0]}]})";
    const fs::path script = dir / "script.json";
    std::ofstream(script) << R"({"events": [
        {"type": "click", "widget": "Add agent"},
        {"type": "click", "scene": [2.375, 6.5]},
        {"type": "screenshot", "name": "added"},
        {"type": "save", "path": "saved.json"}]})";
    const std::string exe = MATRVO_SANDBOX_EXE;
    const std::string common =
        " edit " + scn.string() + " --script " + script.string() + " --size 1024x640";
    const fs::path log = dir / "win.log";
    const int rc = run("SDL_VIDEODRIVER=x11 xvfb-run -a " + exe + common + " --out " +
                       (dir / "win").string() + " --live-frames 5 --record-session " +
                       (dir / "rec.json").string() + " > " + log.string() + " 2>&1");
    const std::string out = slurp(log);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("editor window open"), std::string::npos) << out;
    EXPECT_EQ(out.find("cannot open a window"), std::string::npos) << out;
    ASSERT_EQ(run("SDL_VIDEODRIVER=dummy " + exe + common + " --headless --out " +
                  (dir / "off").string() + " > " + (dir / "off.log").string() + " 2>&1"),
              0)
        << slurp(dir / "off.log");
    // Same frames and same edit, window or not.
    const std::string shot = slurp(dir / "win" / "added.png");
    ASSERT_FALSE(shot.empty());
    EXPECT_EQ(shot, slurp(dir / "off" / "added.png"));
    const std::string saved = slurp(dir / "win" / "saved.json");
    ASSERT_FALSE(saved.empty());
    EXPECT_EQ(saved, slurp(dir / "off" / "saved.json"));
    // The live loop ended after its frames and wrote the (input-free) recording.
    ASSERT_TRUE(fs::exists(dir / "rec.json")) << out;
    EXPECT_NO_THROW(load_session((dir / "rec.json").string()));
}

}  // namespace
}  // namespace matrvo::ui
