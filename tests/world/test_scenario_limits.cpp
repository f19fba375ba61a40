// Scenario numbers past the documented limits (matrvo/limits.hpp) are refused at load with the
// JSON path and the limit; the inputs that used to crash Box2D or CGAL, hang or exhaust memory
// are refused the same way; and the near-linear checks that replaced all-pairs loops give the
// answers of the brute force.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"
#include "matrvo/scenario.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";

fs::path write(const std::string& text) {
    const fs::path p = fs::path(MATRVO_TEST_TMP) / "limits.json";
    std::ofstream(p) << text;
    return p;
}

InputError load_error(const std::string& text) {
    try {
        load_scenario(write(text), kShapes);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << text;
    return InputError("", "", "");
}

void expect_error(const std::string& text, const std::string& field, const std::string& reason) {
    const InputError e = load_error(text);
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_NE(e.file().find("limits.json"), std::string::npos) << e.what();
}

const char* kAgent = R"({"shape": "pedestrian", "position": [0, 0], "goal": [20, 0]})";

std::string scenario(const std::string& extra, const std::string& agents = kAgent) {
    return R"({"name": "t", )" + extra + R"("agents": [)" + agents + "]}";
}

std::string generator(const std::string& body) {
    return R"({"name": "t", "generators": [)" + body + "]}";
}

TEST(ScenarioLimits, KeyholeObstacleIsRefusedNamingTheRepeatedVertex) {
    const std::string keyhole = R"("obstacles": [{"vertices": [[-10,-10],[10,-10],[10,10],[-10,10],
        [-10,-9],[9,-9],[9,9],[-9,9],[-9,9],[-9,-9],[-10,-9]]}], )";
    const std::string far = R"({"shape": "pedestrian", "position": [30, 0], "goal": [40, 0]})";
    expect_error(scenario(keyhole, far), "/obstacles/0/vertices/8", "vertex 8 repeats vertex 7");
    // Without the doubled vertex the walk still returns to (-10, -9), vertex 4.
    const std::string slit = R"("obstacles": [{"vertices": [[-10,-10],[10,-10],[10,10],[-10,10],
        [-10,-9],[9,-9],[9,9],[-9,9],[-9,-9],[-10,-9]]}], )";
    expect_error(scenario(slit, far), "/obstacles/0/vertices/9", "vertex 9 repeats vertex 4");
}

TEST(ScenarioLimits, NumbersThatAbortedBox2DAreRefused) {
    expect_error(generator(R"({"type": "box", "shapes": ["pedestrian"], "count": 2,
                               "min": [0, -1e308], "max": [10, 10], "goal_min": [20, 0]})"),
                 "/generators/0/min/1", "out of range");
    expect_error(scenario("", R"({"shape": "pedestrian", "position": [0, 0], "heading": 1e308})"),
                 "/agents/0/heading", "out of range (|value| <= 1000 rad)");
    expect_error(scenario("", R"({"shape": "pedestrian", "position": [9223372036854775808, 0]})"),
                 "/agents/0/position/0", "out of range (|value| <= 100000 m)");
    expect_error(
        scenario("", R"({"shape": "pedestrian", "position": [0, 0], "goal": [0, 1e5001]})"), "/",
        "invalid JSON");  // nlohmann refuses a number no double can hold
}

TEST(ScenarioLimits, NumbersThatGaveMessagesWithoutAFieldAreRefusedAtLoad) {
    expect_error(scenario(R"("agent_defaults": {"max_speed": 1e308}, )"),
                 "/agent_defaults/max_speed", "100 m/s");
    expect_error(scenario(R"("params": {"time_step": 1e308}, )"), "/params/time_step", "1 s");
    expect_error(scenario(R"("params": {"time_step": 1e-5}, )"), "/params/time_step",
                 "below the limit");
    expect_error(scenario(R"("params": {"tau": 1e6}, )"), "/params/tau", "1000 s");
    expect_error(
        scenario("", R"({"shape": "pedestrian", "position": [0, 0], "responsibility": 2})"),
        "/agents/0/responsibility", "out of range");
    expect_error(scenario(R"("params": {"ctmat_margin": 1e300}, )"), "/params/ctmat_margin",
                 "out of range");
    expect_error(scenario(R"("duration": 1e9, )"), "/duration", "out of range");
    // 2^63 does not fit a long long: refused, not wrapped to a negative number.
    expect_error(scenario(R"("max_steps": 9223372036854775808, )"), "/max_steps", "out of range");
}

TEST(ScenarioLimits, ResourceLimitsNameTheFieldAndTheLimit) {
    expect_error(scenario(R"("params": {"max_neighbours": 10000000}, )"), "/params/max_neighbours",
                 "out of range (0..256)");
    expect_error(scenario(R"("params": {"neighbour_dist": 9223372036854775808}, )"),
                 "/params/neighbour_dist", "1000 m");
    expect_error(scenario(R"("params": {"horizon_backoff": 1000000}, )"), "/params/horizon_backoff",
                 "out of range (0..20)");
    expect_error(generator(R"({"type": "ring", "shapes": ["pedestrian"], "count": 10000000,
                               "radius": 45})"),
                 "/generators/0/count", "out of range (1..50000)");
    expect_error(generator(R"({"type": "lattice", "shapes": ["pedestrian"], "rows": 100000,
                               "cols": 100000, "spacing": 1, "goal_offset": [0, 10]})"),
                 "/generators/0/rows", "out of range (1..50000)");
    // Each generator within the limit, together past it: refused before anything is expanded.
    expect_error(generator(R"({"type": "lattice", "shapes": ["pedestrian"], "rows": 1000,
                               "cols": 1000, "spacing": 1, "goal_offset": [0, 10]})"),
                 "/generators/0/rows", "the limit is 50000");
    expect_error(
        generator(R"({"type": "ring", "shapes": ["pedestrian"], "count": 30000, "radius": 1e4},
                              {"type": "ring", "shapes": ["pedestrian"], "count": 30000, "radius": 2e4})"),
        "/generators/1/count", "the limit is 50000");
}

TEST(ScenarioLimits, ObstacleCountAndVerticesAreBounded) {
    std::string many = R"("obstacles": [)";
    for (int i = 0; i <= limits::kMaxObstacles; ++i) {
        const std::string x = std::to_string(100 + 3 * i);
        many += std::string(i ? "," : "") + R"({"vertices": [[)" + x + ",0],[" + x + ".5,0],[" + x +
                ",1]]}";
    }
    expect_error(scenario(many + "], "), "/obstacles", "the limit is 32");
    // One obstacle of 200 vertices (a fine circle) is past the total of 128.
    std::string circle = R"("obstacles": [{"vertices": [)";
    for (int i = 0; i < 200; ++i) {
        const double a = 2 * 3.14159265358979 * i / 200;
        circle += std::string(i ? "," : "") + "[" + std::to_string(100 + 10 * std::cos(a)) + "," +
                  std::to_string(10 * std::sin(a)) + "]";
    }
    expect_error(scenario(circle + "]}], "), "/obstacles/0/vertices", "128");
}

TEST(ScenarioLimits, GeneratedAgentsStayWithinTheCoordinateLimit) {
    // Each field within range, but the far end of the stream (its goal) is not: 100 agents per
    // stream in 10 rows x 10 columns; agent 0 starts at x = -offset = -95 000 and travels
    // 2 offset + 9 spacing = 199 000 m, to x = 104 000 > 1e5.
    expect_error(generator(R"({"type": "two_streams", "shapes": ["pedestrian"], "count": 200,
                               "spacing": 1000, "offset": 95000})"),
                 "/generators/0 (agent 0)/goal", "out of range");
}

TEST(ScenarioLimits, ScenarioPathThatIsADirectoryIsRefused) {
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "a_directory.json";
    fs::create_directories(dir);
    try {
        load_scenario(dir, kShapes);
        FAIL() << "a directory was loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), dir.string());
        EXPECT_NE(e.reason().find("is a directory"), std::string::npos) << e.what();
    }
}

// The box generator tests a candidate against the discs of nearby grid cells only; the result
// must be what testing every placed disc gives: no two bounding discs closer than r + r' + 0.1.
TEST(ScenarioLimits, DenseBoxGroupHasNoOverlapByBruteForce) {
    const LoadedScenario sc = load_scenario(
        write(generator(R"({"type": "box", "shapes": ["pedestrian", "wheelchair"], "count": 400,
                            "min": [0, 0], "max": [40, 40], "goal_min": [100, 0]})")),
        kShapes);
    ASSERT_EQ(sc.agents.size(), 400u);
    auto reach = [&](const ScenarioAgent& a) {
        const ShapeModel& m = *sc.shapes.at(a.shape);
        return m.disc.r + m.disc.c.norm();
    };
    for (std::size_t i = 0; i < sc.agents.size(); ++i)
        for (std::size_t k = i + 1; k < sc.agents.size(); ++k)
            ASSERT_GE((sc.agents[i].position - sc.agents[k].position).norm(),
                      reach(sc.agents[i]) + reach(sc.agents[k]) + 0.1 - 1e-12)
                << i << " " << k;
}

// The start-overlap check sweeps over x (BroadPhase) instead of testing all pairs: an overlap
// between the first and the last of 3001 agents is still found and named.
TEST(ScenarioLimits, OverlapIsFoundAmongManyAgents) {
    const std::string lattice = R"({"type": "lattice", "shapes": ["pedestrian"], "rows": 30,
        "cols": 100, "origin": [0, 0], "spacing": 2, "goal_offset": [0, 100]})";
    const std::string text = R"({"name": "t", "agents": [{"shape": "pedestrian",
        "position": [198.1, 58.1]}], "generators": [)" +
                             lattice + "]}";
    expect_error(text, "/generators/0 (agent 2999)/position", "overlaps /agents/0 at the start");
}

// The largest scenario the limits allow loads in near-linear time: 50000 agents on a lattice.
TEST(ScenarioLimits, LargestScenarioLoadsQuickly) {
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedScenario sc = load_scenario(
        write(generator(R"({"type": "lattice", "shapes": ["pedestrian"], "rows": 200, "cols": 250,
                            "origin": [0, 0], "spacing": 2, "goal_offset": [0, 1000]})")),
        kShapes);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(sc.agents.size(), static_cast<std::size_t>(limits::kMaxAgents));
    EXPECT_LT(s, 30.0);  // all pairs took minutes; the sweep takes well under a second
}

}  // namespace
}  // namespace matrvo
