// Scenario JSON: exact round trip of every shipped scenario, every validation error (JSON path
// and reason), atomic save, generators.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "matrvo/generators.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

fs::path tmp_dir() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "world_scenario";
    fs::create_directories(d);
    return d;
}

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = tmp_dir() / name;
    std::ofstream(p) << text;
    return p;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Loads `text` and returns the InputError it must raise.
InputError load_error(const std::string& text) {
    const fs::path p = write("bad.json", text);
    try {
        load_scenario(p, kShapes);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << text;
    return InputError("", "", "");
}

void expect_error(const std::string& text, const std::string& field, const std::string& reason) {
    const InputError e = load_error(text);
    EXPECT_EQ(e.field(), field) << text;
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
}

const char* kAgent0 = R"({"shape": "sedan", "position": [0, 0], "goal": [20, 0]})";

std::string with_agents(const std::string& agents, const std::string& extra = "") {
    return R"({"name": "t", )" + extra + R"("agents": [)" + agents + "]}";
}

TEST(Scenario, ShippedScenariosRoundTripExactly) {
    int n = 0;
    for (const auto& entry : fs::directory_iterator(kScenarios)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        const LoadedScenario a = load_scenario(entry.path(), kShapes);
        EXPECT_FALSE(a.agents.empty());
        const fs::path out = tmp_dir() / entry.path().filename();
        save_scenario(a.scenario, out);
        const LoadedScenario b = load_scenario(out, kShapes);
        EXPECT_EQ(a.scenario, b.scenario);
        EXPECT_EQ(a.agents, b.agents);
        EXPECT_EQ(scenario_to_json(b.scenario), slurp(out));  // save is a fixed point
        ++n;
    }
    EXPECT_GE(n, 9);
}

TEST(Scenario, DoublesRoundTripBitExactly) {
    Scenario s;
    s.name = "precise";
    s.params.tau = 0.1 + 0.2;  // not representable in short decimal form
    ScenarioAgent a;
    a.shape = "pedestrian";
    a.position = Vec2(std::nextafter(1.0, 2.0), -1.0 / 3.0);
    a.heading = std::numbers::pi / 7;
    a.goal = Vec2(1e-300, 12345.678901234567);
    s.agents.push_back(a);
    const Scenario back = parse_scenario(scenario_to_json(s), "mem");
    EXPECT_EQ(back, s);
}

TEST(Scenario, ValidationErrorsNameThePathAndReason) {
    expect_error(with_agents(R"({"shape": "hovercraft", "position": [0, 0]})"), "/agents/0/shape",
                 "unknown shape 'hovercraft'");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, "nan"]})"),
                 "/agents/0/position/1", "expected a number");
    expect_error(with_agents(R"({"shape": "sedan", "position": [1e999, 0]})"), "/",
                 "number overflow");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [NaN, 0]})"), "/",
                 "invalid JSON");
    expect_error(with_agents(std::string(kAgent0) + R"(, {"shape": "bus", "position": [3, 0.5]})"),
                 "/agents/1/position", "overlaps /agents/0");
    expect_error(with_agents(kAgent0, R"("method": "rvo3", )"), "/method", "unknown method 'rvo3'");
    expect_error(with_agents(kAgent0, R"("params": {"tua": 2}, )"), "/params/tua", "unknown field");
    expect_error(with_agents(kAgent0, R"("params": {"tau": -1}, )"), "/params/tau", "must be > 0");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_park_gain": 0}, )"),
                 "/params/liveness_park_gain", "must be > 0");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_retreat_weight": 0}, )"),
                 "/params/liveness_retreat_weight", "must be > 0");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_retreat_weight": 1.5}, )"),
                 "/params/liveness_retreat_weight", "out of range");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "max_speed": 0})"),
                 "/agents/0/max_speed", "must be > 0");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "heading_policy": "x"})"),
                 "/agents/0/heading_policy", "unknown heading policy");
    const std::string wall =
        R"("obstacles": [{"vertices": [[10, -5], [12, -5], [12, 5], [10, 5]]}], )";
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [11, 0]})", wall),
                 "/agents/0/goal", "goal inside obstacle 0");
    expect_error(with_agents(R"({"shape": "sedan", "position": [9, 0], "goal": [0, 0]})", wall),
                 "/agents/0/position", "inside obstacle 0");
    expect_error(
        with_agents(kAgent0, R"("obstacles": [{"vertices": [[0, 5], [3, 8], [3, 5], [0, 7]]}], )"),
        "/obstacles/0/vertices/2", "not simple");
    expect_error(with_agents(kAgent0, R"("obstacles": [{"vertices": [[0, 5], [2, 5]]}], )"),
                 "/obstacles/0/vertices", "at least 3");
    expect_error(R"({"name": "t", "generators": [{"type": "spiral", "shapes": ["sedan"]}]})",
                 "/generators/0/type", "unknown generator 'spiral'");
    expect_error(R"({"name": "t", "generators": [{"type": "box", "shapes": ["bus"], "count": 3,
                   "min": [0, 0], "max": [5, 5], "goal_min": [50, 0]}]})",
                 "/generators/0", "box too small");
    expect_error(R"({"name": "t", "generators": [{"type": "ring", "shapes": ["sedan"], "count": 10,
                   "radius": 3}]})",
                 "/generators/0 (agent 1)/position", "overlaps /generators/0 (agent 0)");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [20, 0],
                                 "via": [[5, 0], [11, 1]]})",
                             wall),
                 "/agents/0/via/1", "waypoint inside obstacle 0");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "via": [[5, 0]]})"),
                 "/agents/0/via", "waypoints need a goal");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [20, 0],
                                 "via": [[5, "x"]]})"),
                 "/agents/0/via/0/1", "expected a number");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [20, 0],
                                 "via": 3})"),
                 "/agents/0/via", "expected a list");
    expect_error(with_agents(kAgent0, R"("params": {"ctmat_margin": -0.1}, )"),
                 "/params/ctmat_margin", "must be >= 0");
    expect_error(with_agents(kAgent0, R"("params": {"ctmat_margin_time": -1}, )"),
                 "/params/ctmat_margin_time", "must be >= 0");
    expect_error(with_agents(kAgent0, R"("params": {"horizon_backoff": -1}, )"),
                 "/params/horizon_backoff", "out of range");
    expect_error(with_agents(kAgent0, R"("params": {"via_radius": 0}, )"), "/params/via_radius",
                 "must be > 0");
    expect_error(with_agents(kAgent0, R"("params": {"liveness": 1}, )"), "/params/liveness",
                 "expected true or false");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_priority_gain": 0.5}, )"),
                 "/params/liveness_priority_gain", "out of range");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_free_tolerance": 1.5}, )"),
                 "/params/liveness_free_tolerance", "out of range");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_near_goal": -1}, )"),
                 "/params/liveness_near_goal", "out of range");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_max_turn": 4}, )"),
                 "/params/liveness_max_turn", "out of range");
    expect_error(with_agents(kAgent0, R"("params": {"liveness_window": 0}, )"),
                 "/params/liveness_window", "must be > 0");
    expect_error(R"({"name": "t"})", "/agents", "no agents");
    expect_error("{", "/", "invalid JSON");
}

TEST(Scenario, LivenessParamsRoundTrip) {
    const std::string body = with_agents(
        kAgent0, R"("params": {"liveness": false, "liveness_window": 2, "liveness_park_gain": 5,
            "liveness_near_goal": 0, "liveness_free_tolerance": 0.25,
            "liveness_retreat_weight": 0.75}, )");
    const LoadedScenario sc = load_scenario(write("live.json", body), kShapes);
    EXPECT_TRUE(LivenessParams{}.enabled);  // on unless a scenario says otherwise
    EXPECT_FALSE(sc.scenario.params.liveness.enabled);
    EXPECT_EQ(sc.scenario.params.liveness.window, 2.0);
    EXPECT_EQ(sc.scenario.params.liveness.park_gain, 5.0);
    EXPECT_EQ(sc.scenario.params.liveness.near_goal, 0.0);
    EXPECT_EQ(sc.scenario.params.liveness.free_tolerance, 0.25);
    EXPECT_EQ(sc.scenario.params.liveness.retreat_weight, 0.75);
    const fs::path saved = tmp_dir() / "live_saved.json";
    save_scenario(sc.scenario, saved);
    EXPECT_EQ(load_scenario(saved, kShapes).scenario, sc.scenario);
}

// Every steering parameter a scenario file sets reaches the Simulation the world builds, and
// every agent parameter its agents' definitions: a field the world forgot to pass, or the
// parser to read, keeps its default here.
TEST(Scenario, EverySteeringParameterReachesTheSimulation) {
    const std::string body = R"({"name": "t", "method": "orca", "seed": 7,
        "params": {"tau": 2.5, "tau_obstacle": 0.75, "neighbour_dist": 7, "max_neighbours": 4,
                   "ctmat_margin": 0.05, "ctmat_margin_time": 0.01, "horizon_backoff": 2,
                   "sidestep": false, "liveness": false, "liveness_window": 2,
                   "liveness_stall_distance": 0.2, "liveness_turn_rate": 0.5,
                   "liveness_max_turn": 1, "liveness_priority_gain": 2, "liveness_park_gain": 3,
                   "liveness_free_tolerance": 0.2, "liveness_near_goal": 5,
                   "liveness_retreat_weight": 0.3},
        "agent_defaults": {"max_speed": 3, "pref_speed": 2, "responsibility": 0.25,
                           "goal_radius": 0.75, "max_turn_rate": 0.5, "heading_policy": "velocity",
                           "brake_decel": 2.5},
        "agents": [{"shape": "sedan", "position": [0, 0], "goal": [20, 0]}]})";
    const LoadedScenario sc = load_scenario(write("all_params.json", body), kShapes);
    const World world(sc, WorldOptions{Method::matrvo, 1});
    const SimParams& p = world.simulation().params();
    EXPECT_EQ(p.method, Method::matrvo);  // the world's option, not the file's
    EXPECT_EQ(p.tau, 2.5);
    EXPECT_EQ(p.tau_obstacle, 0.75);
    EXPECT_EQ(p.neighbour_dist, 7.0);
    EXPECT_EQ(p.max_neighbours, 4);
    EXPECT_EQ(p.ctmat_margin, 0.05);
    EXPECT_EQ(p.ctmat_margin_time, 0.01);
    EXPECT_EQ(p.horizon_backoff, 2);
    EXPECT_FALSE(p.sidestep);
    EXPECT_FALSE(p.liveness.enabled);
    EXPECT_EQ(p.liveness.window, 2.0);
    EXPECT_EQ(p.liveness.stall_distance, 0.2);
    EXPECT_EQ(p.liveness.turn_rate, 0.5);
    EXPECT_EQ(p.liveness.max_turn, 1.0);
    EXPECT_EQ(p.liveness.priority_gain, 2.0);
    EXPECT_EQ(p.liveness.park_gain, 3.0);
    EXPECT_EQ(p.liveness.free_tolerance, 0.2);
    EXPECT_EQ(p.liveness.near_goal, 5.0);
    EXPECT_EQ(p.liveness.retreat_weight, 0.3);
    EXPECT_EQ(p.liveness.seed, 7u);  // the scenario's seed
    const AgentDef& d = world.simulation().def(world.agent_id(0));
    EXPECT_EQ(d.max_speed, 3.0);
    EXPECT_EQ(d.pref_speed, 2.0);
    EXPECT_EQ(d.responsibility, 0.25);
    EXPECT_EQ(d.goal_radius, 0.75);
    EXPECT_EQ(d.max_turn_rate, 0.5);
    EXPECT_EQ(d.heading_policy, HeadingPolicy::velocity);
    EXPECT_EQ(d.brake_decel, 2.5);
    const fs::path saved = tmp_dir() / "all_params_saved.json";
    save_scenario(sc.scenario, saved);
    EXPECT_EQ(load_scenario(saved, kShapes).scenario, sc.scenario);
    expect_error(with_agents(kAgent0, R"("params": {"sidestep": 1}, )"), "/params/sidestep",
                 "expected true or false");
    expect_error(with_agents(R"({"shape": "sedan", "position": [0, 0], "goal": [20, 0],
                                 "brake_decel": 0})"),
                 "/agents/0/brake_decel", "must be > 0");
}

// A goal exactly on an obstacle's edge is inside the closed obstacle (the exact point test). The
// crossing-number test it replaced counted a point on the right edge as outside.
TEST(Scenario, GoalOnAnObstacleEdgeIsRefused) {
    const std::string body = R"({"name": "t",
        "obstacles": [{"vertices": [[30, -5], [40, -5], [40, 5], [30, 5]]}],
        "agents": [{"shape": "pedestrian", "position": [0, 0], "goal": [40, 1]}]})";
    expect_error(body, "/agents/0/goal", "goal inside obstacle 0");
}

TEST(Scenario, WaypointsAndSteeringParamsRoundTrip) {
    const std::string body =
        R"({"name": "t", "params": {"ctmat_margin": 0.25, "ctmat_margin_time": 0.5, "horizon_backoff": 1,
        "via_radius": 2.5},
        "agents": [{"shape": "sedan", "position": [0, 0], "goal": [40, 0], "via": [[10, 5], [20, -5]]}],
        "generators": [{"type": "lattice", "shapes": ["pedestrian"], "rows": 1, "cols": 2,
                        "origin": [0, 20], "spacing": 3, "goal_offset": [30, 0], "via": [[15, 25]]}]})";
    const LoadedScenario sc = load_scenario(write("via.json", body), kShapes);
    EXPECT_EQ(sc.scenario.params.ctmat_margin, 0.25);
    EXPECT_EQ(sc.scenario.params.ctmat_margin_time, 0.5);
    EXPECT_EQ(sc.scenario.params.horizon_backoff, 1);
    EXPECT_EQ(sc.scenario.via_radius, 2.5);
    ASSERT_EQ(sc.agents.size(), 3u);
    EXPECT_EQ(sc.agents[0].via, (std::vector<Vec2>{Vec2(10, 5), Vec2(20, -5)}));
    EXPECT_EQ(sc.agents[1].via, (std::vector<Vec2>{Vec2(15, 25)}));
    // Generated agents face their first waypoint.
    const Vec2 d = Vec2(15, 25) - sc.agents[1].position;
    EXPECT_NEAR(sc.agents[1].heading, std::atan2(d.y(), d.x()), 1e-12);
    const fs::path saved = tmp_dir() / "via_saved.json";
    save_scenario(sc.scenario, saved);
    EXPECT_EQ(load_scenario(saved, kShapes).scenario, sc.scenario);
}

TEST(Scenario, MaxTuplesCapsEveryShapeAndRoundTrips) {
    const std::string body = with_agents(kAgent0, R"("params": {"max_tuples": 2}, )");
    const LoadedScenario capped = load_scenario(write("capped.json", body), kShapes);
    const LoadedScenario full = load_scenario(write("full.json", with_agents(kAgent0)), kShapes);
    EXPECT_EQ(capped.scenario.max_tuples, 2);
    const auto& sedan_capped = *capped.shapes.at("sedan");
    const auto& sedan_full = *full.shapes.at("sedan");
    EXPECT_LE(sedan_capped.ctmat.tuples.size(), 2u);
    EXPECT_GT(sedan_full.ctmat.tuples.size(), 2u);  // the shipped sedan has more without a cap
    const fs::path saved = tmp_dir() / "capped_saved.json";
    save_scenario(capped.scenario, saved);
    EXPECT_EQ(load_scenario(saved, kShapes).scenario, capped.scenario);
    expect_error(with_agents(kAgent0, R"("params": {"max_tuples": -1}, )"), "/params/max_tuples",
                 "");
}

TEST(Scenario, SaveNeverDestroysTheOldFile) {
    Scenario s;
    s.name = "x";
    ScenarioAgent a;
    a.shape = "sedan";
    s.agents.push_back(a);
    // The target is a directory: refused, nothing is left behind.
    const fs::path dir = tmp_dir() / "occupied.json";
    fs::create_directories(dir / "inner");
    EXPECT_THROW(save_scenario(s, dir), InputError);
    EXPECT_TRUE(fs::is_directory(dir / "inner"));
    for (const auto& e : fs::directory_iterator(tmp_dir()))
        EXPECT_EQ(e.path().filename().string().find("occupied.json.tmp"), std::string::npos);
    // A directory that does not exist: clear error.
    EXPECT_THROW(save_scenario(s, tmp_dir() / "no" / "such" / "dir.json"), InputError);
    // A normal save replaces the file.
    const fs::path ok = write("replace.json", "old");
    save_scenario(s, ok);
    EXPECT_EQ(slurp(ok), scenario_to_json(s));
}

ShapeSet shapes_for(std::initializer_list<const char*> names) {
    Scenario s;
    s.name = "shapes";
    for (const char* n : names) {
        ScenarioAgent a;
        a.shape = n;
        a.position = Vec2(100.0 * static_cast<double>(s.agents.size()), 0);
        s.agents.push_back(a);
    }
    return prepare_scenario(s, tmp_dir() / "x.json", kShapes).shapes;
}

TEST(Generators, RingIsAntipodal) {
    Generator g;
    g.kind = GeneratorKind::ring;
    g.shapes = {"sedan", "bus"};
    g.count = 12;
    g.center = Vec2(1, 2);
    g.radius = 30;
    const auto agents =
        expand_generator(g, AgentParams{}, shapes_for({"sedan", "bus"}), 1, "f", "/g");
    ASSERT_EQ(agents.size(), 12u);
    for (std::size_t k = 0; k < agents.size(); ++k) {
        EXPECT_NEAR((agents[k].position - g.center).norm(), 30.0, 1e-12);
        EXPECT_NEAR((*agents[k].goal + agents[k].position - 2 * g.center).norm(), 0.0, 1e-12);
        EXPECT_EQ(agents[k].shape, k % 2 ? "bus" : "sedan");
        const Vec2 dir = (*agents[k].goal - agents[k].position).normalized();
        EXPECT_NEAR(std::cos(agents[k].heading), dir.x(), 1e-12);
    }
}

TEST(Generators, TwoStreamsEndPastTheCrossing) {
    Generator g;
    g.kind = GeneratorKind::two_streams;
    g.shapes = {"pedestrian"};
    g.count = 40;
    g.spacing = 2.0;
    g.offset = 10.0;
    g.rows = 4;
    const auto agents =
        expand_generator(g, AgentParams{}, shapes_for({"pedestrian"}), 1, "f", "/g");
    ASSERT_EQ(agents.size(), 40u);
    for (std::size_t k = 0; k < 20; ++k) {  // stream 1 moves +x from x <= -offset to x >= offset
        EXPECT_LE(agents[k].position.x(), -10.0 + 1e-12);
        EXPECT_GE(agents[k].goal->x(), 10.0 - 1e-12);
        EXPECT_EQ(agents[k].goal->y(), agents[k].position.y());
    }
    for (std::size_t k = 20; k < 40; ++k) {
        EXPECT_LE(agents[k].position.y(), -10.0 + 1e-12);
        EXPECT_GE(agents[k].goal->y(), 10.0 - 1e-12);
    }
}

TEST(Generators, BoxIsSeededAndInside) {
    Generator g;
    g.kind = GeneratorKind::box;
    g.shapes = {"pedestrian", "wheelchair"};
    g.count = 20;
    g.min = Vec2(0, 0);
    g.max = Vec2(10, 10);
    g.goal_min = Vec2(50, 0);
    const auto shapes = shapes_for({"pedestrian", "wheelchair"});
    const auto a = expand_generator(g, AgentParams{}, shapes, 7, "f", "/g");
    const auto b = expand_generator(g, AgentParams{}, shapes, 7, "f", "/g");
    const auto c = expand_generator(g, AgentParams{}, shapes, 8, "f", "/g");
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    for (const auto& ag : a) {
        EXPECT_GE(ag.position.minCoeff(), 0.0);
        EXPECT_LE(ag.position.maxCoeff(), 10.0);
        EXPECT_NEAR((*ag.goal - ag.position - Vec2(50, 0)).norm(), 0.0, 1e-12);
    }
}

TEST(Generators, LatticeCountsAndOffsets) {
    Generator g;
    g.kind = GeneratorKind::lattice;
    g.shapes = {"pedestrian"};
    g.rows = 3;
    g.cols = 4;
    g.spacing = 2.0;
    g.origin = Vec2(-1, -1);
    g.goal_offset = Vec2(0, 20);
    const auto a = expand_generator(g, AgentParams{}, shapes_for({"pedestrian"}), 1, "f", "/g");
    ASSERT_EQ(a.size(), 12u);
    EXPECT_EQ(a[5].position, Vec2(1, 1));
    EXPECT_EQ(*a[5].goal, Vec2(1, 21));
}

}  // namespace
}  // namespace matrvo
