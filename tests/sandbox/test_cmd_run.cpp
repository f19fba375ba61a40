// `sandbox run`: JSON summary, recorded trajectory, bad input, and never overwriting the scenario.
#include <gtest/gtest.h>

#include "sandbox/shell_command.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

struct Result {
    int code = -1;
    std::string out;
};

// Runs the sandbox with `args`; stdout is captured, stderr goes to `err_file` (if given).
Result sandbox(const std::string& args, const fs::path& err_file = {}) {
    std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" " + args;
    cmd += err_file.empty() ? " 2>/dev/null" : " 2>\"" + err_file.string() + "\"";
    const matrvo::test::CommandOutput o = matrvo::test::run_shell(cmd);
    Result r;
    r.code = o.code;
    r.out = o.out;
    return r;
}

fs::path tmp_dir() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "cmd_run";
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CmdRun, JsonSummaryHasTheRequiredFields) {
    const auto r = sandbox("run " + (kScenarios / "antipodal_bicycle.json").string() +
                           " --method orca --steps 20 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], "orca");
    EXPECT_EQ(j["agents"], 50);
    EXPECT_EQ(j["steps"], 20);
    for (const char* k : {"reached_goal", "exact_collision_pairs", "exact_collision_ticks",
                          "mean_step_ms", "max_step_ms", "completion_time"})
        EXPECT_TRUE(j.contains(k)) << k;
    // 20 ticks are 2 s: at 3 m/s at most, nobody has crossed the 50 m ring to the antipode.
    EXPECT_EQ(j["reached_goal"], 0);
    EXPECT_TRUE(j["completion_time"].is_null());
    EXPECT_DOUBLE_EQ(j["time"].get<double>(), 20 * 0.1);
    EXPECT_EQ(j["table_memory_bytes"], 0);  // orca has no tables
}

// Two rods that nothing steers (max_neighbours 0, 10 m apart) each drive 5 m at their preferred
// 1 m/s (braking starts only within 0.5 m of the goal: sqrt(2 * 1 m/s^2 * 0.5 m) = 1 m/s) and
// count as arrived within 0.55 m: after 45 ticks of 0.1 m (0.5 m left), not after 44 (0.6 m).
// The run stops there: 45 steps, completion at 4.5 s, both at their goals, no collision.
TEST(CmdRun, TwoRodsArriveWhenComputedByHand) {
    const fs::path dir = tmp_dir() / "rods";
    fs::create_directories(dir / "shapes");
    std::ofstream(dir / "shapes" / "rod.json")
        << R"({"name": "rod", "vertices": [[-2, -0.15], [2, -0.15], [2, 0.15], [-2, 0.15]]})";
    std::ofstream(dir / "two_rods.json") << R"({
      "name": "two_rods", "shapes_dir": "shapes", "duration": 60,
      "params": {"max_neighbours": 0, "time_step": 0.1},
      "agent_defaults": {"max_speed": 2.0, "pref_speed": 1.0, "goal_radius": 0.55},
      "agents": [
        {"shape": "rod", "position": [0, 0], "goal": [5, 0]},
        {"shape": "rod", "position": [0, 10], "heading": 1.5707963267948966, "goal": [0, 15]}]})";
    const auto r = sandbox("run " + (dir / "two_rods.json").string() + " --steps 60 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["steps"], 45);
    EXPECT_EQ(j["reached_goal"], 2);
    EXPECT_NEAR(j["completion_time"].get<double>(), 4.5, 1e-9);
    EXPECT_EQ(j["exact_collision_pairs"], 0);
}

// The text report lists the colliding pairs, the first 20 by agent index, then how many more:
// 25 pairs of pedestrians walking head-on 3 m apart with no neighbour seen, every pair collides
// and no other (the rows are 3 m apart), so 20 lines and "... and 5 more pairs".
TEST(CmdRun, TextListsTheFirstTwentyCollidingPairsThenHowManyMore) {
    const fs::path scene = tmp_dir() / "head_on_rows.json";
    nlohmann::json agents = nlohmann::json::array();
    for (int i = 0; i < 25; ++i)
        agents.push_back({{"shape", "pedestrian"}, {"position", {0, 3 * i}}, {"goal", {6, 3 * i}}});
    for (int i = 0; i < 25; ++i)
        agents.push_back({{"shape", "pedestrian"},
                          {"position", {6, 3 * i}},
                          {"goal", {0, 3 * i}},
                          {"heading", 3.14159}});
    std::ofstream(scene) << nlohmann::json{
        {"name", "rows"},
        {"duration", 8},
        {"params", {{"max_neighbours", 0}}},
        {"agents", agents}}.dump();
    const Result r = sandbox("run '" + scene.string() + "'");
    ASSERT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("exact collisions:  25 pairs"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  agents 0 and 25: from "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  agents 19 and 44: from "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("  agents 20 and 45: from "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  ... and 5 more pairs (--json lists them all)"), std::string::npos)
        << r.out;
}

// A scenario that names no shapes_dir and has no shapes beside it takes its shapes from the
// shipped library, which $MATRVO_ASSETS_DIR replaces (the editor and every command alike).
TEST(CmdRun, ShapesComeFromMatrvoAssetsDirWhenItIsSet) {
    const fs::path dir = tmp_dir() / "assets_env";
    fs::remove_all(dir);
    fs::create_directories(dir / "assets" / "shapes");
    fs::create_directories(dir / "scenes" / "s");
    std::ofstream(dir / "assets" / "shapes" / "plank.json")
        << R"({"name": "plank", "vertices": [[-2, -0.15], [2, -0.15], [2, 0.15], [-2, 0.15]]})";
    const fs::path scene = dir / "scenes" / "s" / "one_plank.json";
    std::ofstream(scene) << R"({
      "name": "one_plank", "duration": 10, "params": {"time_step": 0.1},
      "agent_defaults": {"max_speed": 2.0, "pref_speed": 1.0, "goal_radius": 0.55},
      "agents": [{"shape": "plank", "position": [0, 0], "goal": [3, 0]}]})";
    // The shipped library has no "plank": without the variable the scenario does not load.
    const fs::path err = dir / "err.txt";
    const auto without = sandbox("run '" + scene.string() + "' --json", err);
    EXPECT_EQ(without.code, 2);
    std::ifstream in(err);
    const std::string message((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(message.find("plank"), std::string::npos) << message;
    const auto r = matrvo::test::run_shell("MATRVO_ASSETS_DIR='" + (dir / "assets").string() +
                                           "' \"" + MATRVO_SANDBOX_EXE + "\" run '" +
                                           scene.string() + "' --json 2>/dev/null");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["reached_goal"], 1);
}

// matrvo-pre reports the memory of its Minkowski-sum tables; matrvo has none.
TEST(CmdRun, ReportsTableMemory) {
    const std::string scen = (kScenarios / "antipodal_sedan.json").string();
    const auto pre = sandbox("run " + scen + " --method matrvo-pre --steps 2 --json");
    const auto exact = sandbox("run " + scen + " --method matrvo --steps 2 --json");
    ASSERT_EQ(pre.code, 0);
    ASSERT_EQ(exact.code, 0);
    const auto jp = nlohmann::json::parse(pre.out), je = nlohmann::json::parse(exact.out);
    // One sedan kind: 5 x 5 tuple pairs x 72 bins of up to 16 circles; at least a circle each.
    EXPECT_GT(jp["table_memory_bytes"].get<std::size_t>(), 25u * 72u * 24u);
    EXPECT_EQ(je["table_memory_bytes"], 0);
}

TEST(CmdRun, RecordWritesEveryAgentEveryTickAndIsReproducible) {
    const fs::path a = tmp_dir() / "a.csv", b = tmp_dir() / "b.csv";
    const std::string scen = (kScenarios / "antipodal_mixed.json").string();
    ASSERT_EQ(sandbox("run " + scen + " --steps 30 --record " + a.string()).code, 0);
    ASSERT_EQ(sandbox("run " + scen + " --steps 30 --threads 2 --record " + b.string()).code, 0);
    const std::string text = slurp(a);
    EXPECT_EQ(text, slurp(b));  // same scenario and seed, 1 vs 2 threads: identical trajectory
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n';
    EXPECT_EQ(lines, 1u + 31u * 50u);  // header + (initial + 30 ticks) x 50 agents
    EXPECT_EQ(
        text.rfind("tick,time,agent,shape,x,y,heading,vx,vy,target_x,target_y,stalled,turn\n", 0),
        0u);
    for (const auto& e : fs::directory_iterator(tmp_dir()))  // no temporary left behind
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// One sedan, a 2 m block on the straight line to its goal: the recorded target is a route node
// beside the block (not the goal; outside the block, above or below it) while the block is in
// the way, and the goal itself once the sedan has passed it and arrived.
TEST(CmdRun, RecordHasTheSteeringTargetAndTheLayersDecision) {
    const fs::path scen = tmp_dir() / "block.json", csv = tmp_dir() / "block.csv";
    std::ofstream(scen)
        << R"({"name": "block", "method": "matrvo", "duration": 40, "shapes_dir": ")"
        << (fs::path(MATRVO_ASSETS_DIR) / "shapes").string() << R"(",
        "obstacles": [{"vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]]}],
        "agents": [{"shape": "sedan", "position": [-12, 0.2], "goal": [12, 0.2]}]})";
    ASSERT_EQ(sandbox("run " + scen.string() + " --record " + csv.string()).code, 0);
    std::istringstream in(slurp(csv));
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::istringstream cs(line);
        for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
        ASSERT_EQ(cells.size(), 13u) << line;
        rows.push_back(cells);
    }
    ASSERT_GT(rows.size(), 10u);
    const auto num = [](const std::string& s) { return std::stod(s); };
    // Tick 0: the block is in the way.
    const double tx = num(rows[0][9]), ty = num(rows[0][10]);
    EXPECT_FALSE(tx == 12.0 && ty == 0.2);
    EXPECT_TRUE(std::abs(tx) > 1.0 || std::abs(ty) > 1.0);  // outside the block
    EXPECT_GT(std::abs(ty), 1.0);                           // beside it, above or below
    // The end: the goal, reached.
    const auto& last = rows.back();
    EXPECT_EQ(num(last[9]), 12.0);
    EXPECT_EQ(num(last[10]), 0.2);
    EXPECT_LT(std::hypot(num(last[4]) - 12.0, num(last[5]) - 0.2), 0.5);
    for (const auto& r : rows) {
        EXPECT_TRUE(r[11] == "0" || r[11] == "1") << r[11];
        EXPECT_TRUE(std::isfinite(num(r[12])));
    }
}

TEST(CmdRun, RefusesToOverwriteTheScenarioFile) {
    const fs::path copy = tmp_dir() / "scenario.json";
    fs::copy_file(kScenarios / "antipodal_bicycle.json", copy,
                  fs::copy_options::overwrite_existing);
    const std::string before = slurp(copy);
    const fs::path err = tmp_dir() / "err.txt";
    const auto r = sandbox("run " + copy.string() + " --steps 2 --record " + copy.string(), err);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(slurp(err).find("refusing to overwrite"), std::string::npos) << slurp(err);
    EXPECT_EQ(slurp(copy), before);
}

TEST(CmdRun, BadInputIsAClearErrorWithExitCode2) {
    const fs::path err = tmp_dir() / "err.txt";
    const fs::path bad = tmp_dir() / "bad.json";
    std::ofstream(bad) << R"({"name": "b", "agents": [{"shape": "sedan", "position": [0, "x"]}]})";
    auto r = sandbox("run " + bad.string(), err);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(slurp(err).find("bad.json: /agents/0/position/1: expected a number"),
              std::string::npos)
        << slurp(err);
    r = sandbox("run " + (kScenarios / "hallway.json").string() + " --method boids", err);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(slurp(err).find("--method: unknown method 'boids'"), std::string::npos) << slurp(err);
    r = sandbox("run " + (tmp_dir() / "missing.json").string(), err);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(slurp(err).find("missing.json: file not found"), std::string::npos) << slurp(err);
}

TEST(CmdRun, TextSummaryAndNoProgressBarOnAPipe) {
    const fs::path err = tmp_dir() / "err.txt";
    const auto r = sandbox("run " + (kScenarios / "hallway.json").string() + " --steps 5", err);
    ASSERT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("agents at goal:"), std::string::npos);
    EXPECT_NE(r.out.find("exact collisions:"), std::string::npos);
    EXPECT_EQ(slurp(err), "");  // stderr is not a terminal: no progress bar
}

}  // namespace
