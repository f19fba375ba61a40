// `--plot FILE.svg|png` of run, audit and bench, through the built sandbox: the SVG is well formed
// and holds one trajectory per agent, the PNG has the size the chart declares, collisions are
// marked exactly when there are any, and a bad target fails before the run and leaves nothing.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/plot_audit.hpp"
#include "cli/plot_bench.hpp"
#include "cli/plot_run.hpp"
#include "sandbox/shell_command.hpp"

namespace {

namespace fs = std::filesystem;
using matrvo::test::CommandOutput;

struct Result {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Result sandbox(const std::string& args) {
    const fs::path err = fs::path(MATRVO_TEST_TMP) / "stderr.txt";
    const CommandOutput o = matrvo::test::run_shell(std::string("\"") + MATRVO_SANDBOX_EXE + "\" " +
                                                    args + " 2>\"" + err.string() + "\"");
    return Result{o.code, o.out, slurp(err)};
}

std::string quoted(const fs::path& p) {
    return "\"" + p.string() + "\"";
}

// Three discs of radius 0.5 that nothing steers (max_neighbours 0), each driving to its goal at
// 1 m/s. `collide`: the first two start 6 m apart on the x axis, each with the other's start as
// goal, so they meet head on after about 2.5 s; otherwise they drive along parallel lines 10 m
// apart and never touch.
fs::path write_scene(const fs::path& dir, bool collide) {
    fs::create_directories(dir / "shapes");
    std::ofstream(dir / "shapes" / "puck.json")
        << R"({"name": "puck", "vertices": [[0.5, 0], [0.35, 0.35], [0, 0.5], [-0.35, 0.35],
              [-0.5, 0], [-0.35, -0.35], [0, -0.5], [0.35, -0.35]]})";
    const std::string second = collide
                                   ? R"({"shape": "puck", "position": [6, 0], "goal": [0, 0]})"
                                   : R"({"shape": "puck", "position": [0, 10], "goal": [6, 10]})";
    const fs::path scene = dir / (collide ? "collide.json" : "apart.json");
    std::ofstream(scene) << R"({"name": "pucks", "shapes_dir": "shapes", "duration": 8,
      "params": {"max_neighbours": 0, "time_step": 0.1},
      "agent_defaults": {"max_speed": 1.0, "pref_speed": 1.0, "goal_radius": 0.2},
      "agents": [{"shape": "puck", "position": [0, 0], "goal": [6, 0]}, )"
                         << second << R"(,
        {"shape": "puck", "position": [0, -10], "goal": [6, -10]}]})";
    return scene;
}

// Well formed in the sense that matters here: every element opened is closed in order, and the
// one root is <svg>. (Comments, the XML declaration and CDATA are skipped.)
::testing::AssertionResult balanced_svg(const std::string& s) {
    std::vector<std::string> open;
    int roots = 0;
    for (std::size_t k = s.find('<'); k != std::string::npos; k = s.find('<', k + 1)) {
        const std::size_t end = s.find('>', k);
        if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag";
        const std::string tag = s.substr(k + 1, end - k - 1);
        if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
        const std::string name =
            tag.substr(tag[0] == '/', tag.find_first_of(" \t\n/", 1) - (tag[0] == '/'));
        if (tag[0] == '/') {
            if (open.empty() || open.back() != name)
                return ::testing::AssertionFailure() << "</" << name << "> closes nothing open";
            open.pop_back();
        } else if (tag.back() != '/') {
            if (open.empty()) ++roots;
            if (open.empty() && name != "svg")
                return ::testing::AssertionFailure() << "root element <" << name << ">";
            open.push_back(name);
        }
    }
    if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> not closed";
    if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
    return ::testing::AssertionSuccess();
}

// Strokes of exactly `width` pixels (cairo writes "stroke-width:W;" in each path's style).
int strokes_of_width(const std::string& svg, double width) {
    std::ostringstream w;
    w << "stroke-width:" << width << ";";
    int n = 0;
    for (std::size_t k = svg.find(w.str()); k != std::string::npos; k = svg.find(w.str(), k + 1))
        ++n;
    return n;
}

// Red strokes: the collision crosses and the legend's sample of one (cairo writes the colour as
// percentages).
int red_strokes(const std::string& svg) {
    const std::regex red("stroke:rgb\\(85%,5%,5%\\)");
    return static_cast<int>(
        std::distance(std::sregex_iterator(svg.begin(), svg.end(), red), std::sregex_iterator()));
}

struct PngSize {
    bool signature = false;
    std::uint32_t width = 0, height = 0;
};

// The 8-byte signature, then the IHDR chunk: length, "IHDR", width, height (big-endian).
PngSize png_size(const std::string& b) {
    PngSize s;
    if (b.size() < 24) return s;
    s.signature = b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && b.compare(12, 4, "IHDR") == 0;
    auto be32 = [&](std::size_t k) {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(b[k + i]);
        return v;
    };
    s.width = be32(16);
    s.height = be32(20);
    return s;
}

bool has_temporaries(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    return false;
}

TEST(CmdPlot, RunSvgHasOneTrajectoryPerAgentAndIsWellFormed) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, false), svg = dir / "run.svg";
    const Result r = sandbox("run " + quoted(scene) + " --steps 30 --plot " + quoted(svg));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string s = slurp(svg);
    ASSERT_EQ(s.rfind("<?xml", 0), 0u);
    EXPECT_TRUE(balanced_svg(s));
    EXPECT_NE(s.find("width=\"" + std::to_string(matrvo::cli::plot::kRunWidth) + "px\""),
              std::string::npos);
    EXPECT_EQ(strokes_of_width(s, matrvo::cli::plot::kTrajectoryWidth), 3);
    EXPECT_EQ(red_strokes(s), 1);  // nobody touched: only the legend's cross
    EXPECT_FALSE(has_temporaries(dir));
}

TEST(CmdPlot, RunMarksTheCollisionsTheJsonCounts) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, true), svg = dir / "run.svg";
    const Result r = sandbox("run " + quoted(scene) + " --steps 60 --json --plot " + quoted(svg));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // The two head-on pucks touch (one pair); the third never meets anyone.
    ASSERT_EQ(j["exact_collision_pairs"], 1);
    ASSERT_EQ(j["collisions"].size(), 1u);  // the pair, when first, and for how long
    EXPECT_EQ(j["collisions"][0]["a"], 0);
    EXPECT_EQ(j["collisions"][0]["b"], 1);
    EXPECT_EQ(j["collisions"][0]["ticks"], j["exact_collision_ticks"]);
    EXPECT_GT(j["collisions"][0]["first_time"].get<double>(), 2.0);  // 5 m apart at 2 m/s
    const std::string s = slurp(svg);
    EXPECT_TRUE(balanced_svg(s));
    EXPECT_EQ(strokes_of_width(s, matrvo::cli::plot::kTrajectoryWidth), 3);
    EXPECT_GE(red_strokes(s), 2);  // the legend's and at least one collision's
}

TEST(CmdPlot, PngsHaveTheSignatureAndTheDeclaredSize) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, true);
    namespace plot = matrvo::cli::plot;
    struct Case {
        std::string args;
        int w, h;
    } cases[] = {{"run " + quoted(scene) + " --steps 10 --plot " + quoted(dir / "run.PNG"),
                  plot::kRunWidth, plot::kRunHeight},
                 {"audit " + quoted(scene) + " --methods orca,matrvo --steps 10 --plot " +
                      quoted(dir / "audit.png"),
                  plot::kAuditWidth, plot::kAuditHeight},
                 {"bench --agents 4,40 --methods orca,matrvo --scenes ring --steps 2 --plot " +
                      quoted(dir / "bench.png"),
                  plot::kBenchWidth, plot::kBenchHeight}};
    for (const Case& c : cases) {
        const Result r = sandbox(c.args);
        ASSERT_EQ(r.code, 0) << c.args << "\n" << r.err;
    }
    for (const auto& [name, k] : {std::pair("run.PNG", 0), {"audit.png", 1}, {"bench.png", 2}}) {
        const PngSize s = png_size(slurp(dir / name));
        EXPECT_TRUE(s.signature) << name;
        EXPECT_EQ(s.width, static_cast<std::uint32_t>(cases[k].w)) << name;
        EXPECT_EQ(s.height, static_cast<std::uint32_t>(cases[k].h)) << name;
    }
}

TEST(CmdPlot, AuditAndBenchSvgsAreWellFormed) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, true);
    ASSERT_EQ(sandbox("audit " + quoted(scene) + " --methods orca --steps 60 --plot " +
                      quoted(dir / "a.svg"))
                  .code,
              0);
    const std::string a = slurp(dir / "a.svg");
    EXPECT_TRUE(balanced_svg(a));
    EXPECT_GE(red_strokes(a), 2);  // the legend's, and the head-on pucks' (nothing steers)
    ASSERT_EQ(sandbox("bench --agents 4 --methods orca --scenes ring --steps 2 --plot " +
                      quoted(dir / "b.svg"))
                  .code,
              0);
    EXPECT_TRUE(balanced_svg(slurp(dir / "b.svg")));
}

TEST(CmdPlot, ABadTargetFailsBeforeTheRunNamingPlotAndLeavesNothing) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, false);
    const std::string before = slurp(scene);
    // The scenario under a picture's name: caught by file identity, not by name.
    fs::remove(dir / "scene.svg");  // left by an earlier run of the test
    fs::create_symlink(scene, dir / "scene.svg");
    const std::vector<fs::path> targets = {dir / "run.jpg", dir / "run", dir / "missing" / "r.svg",
                                           scene, dir / "scene.svg"};
    for (const fs::path& t : targets)
        for (const std::string cmd : {"run", "audit"}) {
            const Result r = sandbox(cmd + " " + quoted(scene) + " --steps 5 --plot " + quoted(t));
            EXPECT_EQ(r.code, 2) << cmd << " " << t;
            EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
            EXPECT_EQ(r.out.find("agents at goal"), std::string::npos) << "the run went ahead";
        }
    const Result b = sandbox("bench --agents 4 --steps 1 --plot " + quoted(dir / "b.gif"));
    EXPECT_EQ(b.code, 2);
    EXPECT_NE(b.err.find("--plot"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(dir / "run.jpg"));
    EXPECT_FALSE(fs::exists(dir / "run"));
    EXPECT_FALSE(fs::exists(dir / "missing"));
    EXPECT_FALSE(fs::exists(dir / "b.gif"));
    EXPECT_EQ(slurp(scene), before);
    EXPECT_FALSE(has_temporaries(dir));
}

TEST(CmdPlot, AnExistingFileIsReplacedOnlyOnSuccess) {
    const fs::path dir = MATRVO_TEST_TMP;
    const fs::path scene = write_scene(dir, false), svg = dir / "old.svg";
    std::ofstream(svg) << "old picture";
    // --size 3x3 is refused when the first frame is due, after the plot was opened.
    const Result bad = sandbox("run " + quoted(scene) + " --steps 5 --plot " + quoted(svg) +
                               " --frames " + quoted(dir / "frames") + " --size 3x3");
    EXPECT_EQ(bad.code, 2) << bad.err;
    EXPECT_EQ(slurp(svg), "old picture");
    EXPECT_FALSE(has_temporaries(dir));
    const Result good = sandbox("run " + quoted(scene) + " --steps 5 --plot " + quoted(svg));
    ASSERT_EQ(good.code, 0) << good.err;
    EXPECT_EQ(slurp(svg).rfind("<?xml", 0), 0u);
    EXPECT_FALSE(has_temporaries(dir));
}

}  // namespace
