// `sandbox audit`: the JSON table is complete, and right on an encounter counted by hand.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

std::pair<int, std::string> run_audit(const std::string& args) {
    const std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" audit " + args + " 2>&1";
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(CmdAudit, JsonRowsForEveryMethodAndRepresentation) {
    const auto [code, out] =
        run_audit((kScenarios / "antipodal_bicycle.json").string() + " --steps 60 --json");
    ASSERT_EQ(code, 0) << out;
    const auto j = nlohmann::json::parse(out);
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& row : j["rows"]) {
        seen.emplace(row["method"], row["representation"]);
        // Conservative proxies: never "no" where the exact outlines say "yes".
        EXPECT_EQ(row["false_negatives"], 0);
    }
    EXPECT_EQ(seen.size(), 12u);  // 3 methods x (disc, ellipse, ctmat, exact)
    for (const char* m : {"orca", "ervo", "matrvo"}) EXPECT_TRUE(j["exact_collisions"].contains(m));
}

// Four rods (4 m x 0.3 m along x) that nothing steers (max_neighbours 0), audited for 2 ticks:
// A (0, 0) and B (0, 0.8) drive to +x side by side, C (9, 0) drives head-on at A, D (0, 30) stands
// out of range. Pairs within range: AB, AC, BC at ticks 0 and 1, so checked = 6.
//   tick 0 (all at rest, "collide within tau" = "overlap now"): only the discs of A and B overlap
//     (centres 0.8 apart, radii 2.0056); the ellipses (semi-minor 0.21), CTMATs and bodies do not.
//   tick 1 (A, B at +1 m/s, C at -1 m/s): AB as at tick 0 (same velocity); AC 4.8 m apart closing
//     at 2 m/s, contact at 2.4 s < tau = 3 s, everyone says yes, rightly; BC: 0.8 m lateral offset
//     keeps bodies, ellipses and CTMATs apart, the discs touch after (8.8 - 3.93) / 2 = 2.4 s.
// disc: predicted 2 + 1 + 1 = 4, false positives 3 (AB twice, BC), overlaps 2 (AB, both false);
// ellipse, ctmat, exact: predicted 1 (AC at tick 1), no false positive, no overlap. The same for
// every method, since nothing steers.
TEST(CmdAudit, FourRodsCountedByHand) {
    const fs::path dir = fs::path(MATRVO_TEST_TMP);
    fs::create_directories(dir / "shapes");
    std::ofstream(dir / "shapes" / "rod.json")
        << R"({"name": "rod", "vertices": [[-2, -0.15], [2, -0.15], [2, 0.15], [-2, 0.15]]})";
    std::ofstream(dir / "four_rods.json") << R"({
      "name": "four_rods", "shapes_dir": "shapes", "duration": 60,
      "params": {"tau": 3.0, "neighbour_dist": 10.0, "max_neighbours": 0, "time_step": 0.1},
      "agent_defaults": {"max_speed": 2.0, "pref_speed": 1.0},
      "agents": [
        {"shape": "rod", "position": [0, 0], "goal": [100, 0]},
        {"shape": "rod", "position": [0, 0.8], "goal": [100, 0.8]},
        {"shape": "rod", "position": [9, 0], "goal": [-100, 0]},
        {"shape": "rod", "position": [0, 30]}]})";
    const auto [code, out] = run_audit((dir / "four_rods.json").string() + " --steps 2 --json");
    ASSERT_EQ(code, 0) << out;
    const auto j = nlohmann::json::parse(out);
    struct Want {
        std::size_t predicted, false_positives, overlaps;
    };
    const std::map<std::string, Want> want{
        {"disc", {4, 3, 2}}, {"ellipse", {1, 0, 0}}, {"ctmat", {1, 0, 0}}, {"exact", {1, 0, 0}}};
    ASSERT_EQ(j["rows"].size(), 12u);
    for (const auto& row : j["rows"]) {
        const std::string rep = row["representation"];
        SCOPED_TRACE(row["method"].get<std::string>() + " " + rep);
        const Want& w = want.at(rep);
        EXPECT_EQ(row["checked"], 6);
        EXPECT_EQ(row["predicted"], w.predicted);
        EXPECT_EQ(row["false_positives"], w.false_positives);
        EXPECT_EQ(row["false_negatives"], 0);
        EXPECT_EQ(row["overlaps"], w.overlaps);
        EXPECT_EQ(row["overlap_false_positives"], w.overlaps);
        EXPECT_DOUBLE_EQ(row["fp_ratio"].get<double>(), rep == "disc" ? 0.75 : 0.0);
    }
    for (const char* m : {"orca", "ervo", "matrvo"}) EXPECT_EQ(j["exact_collisions"][m], 0);
}

TEST(CmdAudit, MethodSubsetAndBadMethod) {
    auto [code, out] =
        run_audit((kScenarios / "hallway.json").string() + " --methods matrvo --steps 5 --json");
    ASSERT_EQ(code, 0) << out;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["rows"].size(), 4u);
    EXPECT_EQ(j["exact_collisions"].size(), 1u);
    std::tie(code, out) = run_audit((kScenarios / "hallway.json").string() + " --methods orca,rvo");
    EXPECT_EQ(code, 2);
    EXPECT_NE(out.find("--methods: unknown method 'rvo'"), std::string::npos) << out;
}

}  // namespace
