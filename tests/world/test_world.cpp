// The Box2D world: bodies from outlines, determinism across thread counts, the audit on a
// hand-built pair with a known answer, and the shipped scenarios run to completion.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "matrvo/audit.hpp"
#include "matrvo/exact_contact.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"
#include "world/trajectory_recorder.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

fs::path tmp_dir() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "world";
    fs::create_directories(d / "shapes");
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::uint64_t fnv(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    return h;
}

TEST(World, BodiesStartAtTheScenarioPoses) {
    const LoadedScenario sc = load_scenario(kScenarios / "antipodal_mixed.json", kShapes);
    World w(sc, WorldOptions{Method::matrvo, 1});
    ASSERT_EQ(w.agent_count(), sc.agents.size());
    for (std::size_t i = 0; i < w.agent_count(); ++i) {
        EXPECT_NEAR((w.pose(i).position - sc.agents[i].position).norm(), 0.0, 1e-5);
        EXPECT_NEAR(std::remainder(w.pose(i).angle - sc.agents[i].heading, 2 * std::numbers::pi),
                    0.0, 1e-6);
        // The exact pieces cover the outline's area.
        double area = 0.0;
        for (const Polygon& p : w.local_pieces(i))
            for (std::size_t k = 0; k < p.size(); ++k)
                area += 0.5 * cross(p[k], p[(k + 1) % p.size()]);
        EXPECT_NEAR(area, w.shape(i).area, 1e-9 * w.shape(i).area);
    }
    EXPECT_TRUE(w.colliding_pairs().empty());
}

// The steering's velocity and heading are those of the agent's origin; Box2D moves the centre of
// mass. A 10 x 2 m plank given from its corner (centre of mass 5.1 m from the origin) turning
// from east to north at up to 1 rad/s: each tick the origin moves by the commanded velocity x dt
// and the heading becomes the commanded one. Were the commanded velocity put on the centre of
// mass, the origin would swing by w x 5.1 m x dt, up to 0.5 m a tick.
TEST(World, TheOriginMovesAtTheSteeringVelocityWhileTheBodyTurns) {
    const fs::path dir = tmp_dir();
    std::ofstream(dir / "shapes" / "plank_corner.json")
        << R"({"name": "plank_corner", "vertices": [[0, 0], [10, 0], [10, 2], [0, 2]]})";
    std::ofstream(dir / "plank.json") << R"({"name": "plank", "shapes_dir": "shapes",
        "duration": 10, "agent_defaults": {"heading_policy": "velocity", "max_turn_rate": 1.0,
        "max_speed": 2.0, "pref_speed": 1.5},
        "agents": [{"shape": "plank_corner", "position": [0, 0], "heading": 0, "goal": [0, 30]}]})";
    const LoadedScenario sc = load_scenario(dir / "plank.json", kShapes);
    World w(sc, WorldOptions{Method::matrvo, 1});
    const double dt = w.time_step();
    double max_turn = 0.0;
    for (int t = 0; t < 60; ++t) {
        const Pose before = w.pose(0);
        w.step();
        const Pose after = w.pose(0);
        const Vec2 v = w.simulation().new_velocity(w.agent_id(0));
        const double heading = w.simulation().new_heading(w.agent_id(0));
        // float32 body state: 1e-5 m and 1e-5 rad at these magnitudes.
        EXPECT_NEAR((after.position - (before.position + v * dt)).norm(), 0.0, 1e-4)
            << "tick " << t;
        EXPECT_NEAR(std::remainder(after.angle - heading, 2 * std::numbers::pi), 0.0, 1e-4)
            << "tick " << t;
        // The reported velocity is the origin's too (over the step; nothing touched the body).
        EXPECT_NEAR((w.velocity(0) - v).norm(), 0.0, 1e-3) << "tick " << t;
        max_turn = std::max(
            max_turn, std::abs(std::remainder(after.angle - before.angle, 2 * std::numbers::pi)));
    }
    EXPECT_GT(max_turn, 0.05);        // the body did turn at speed (0.1 rad a tick at most)
    EXPECT_GT(w.pose(0).angle, 1.0);  // most of the way from east to north
}

// Records a run to CSV and returns the file's hash.
std::uint64_t recorded_hash(const LoadedScenario& sc, Method m, int threads, int steps,
                            const std::string& name) {
    const fs::path out = tmp_dir() / name;
    World w(sc, WorldOptions{m, threads});
    TrajectoryRecorder rec(out, sc.file);
    rec.record(w);
    for (int t = 0; t < steps; ++t) {
        w.step();
        rec.record(w);
    }
    rec.finish();
    return fnv(slurp(out));
}

TEST(World, DeterministicAcrossThreadCounts) {
    const LoadedScenario sc = load_scenario(kScenarios / "antipodal_mixed.json", kShapes);
    for (Method m : all_methods()) {
        SCOPED_TRACE(std::string(method_name(m)));
        const auto h1 = recorded_hash(sc, m, 1, 150, "det1.csv");
        const auto h2 = recorded_hash(sc, m, 2, 150, "det2.csv");
        const auto h1b = recorded_hash(sc, m, 1, 150, "det1b.csv");
        EXPECT_EQ(h1, h2);
        EXPECT_EQ(h1, h1b);
    }
}

TEST(World, RecorderRefusesToOverwriteTheScenario) {
    const fs::path copy = tmp_dir() / "scenario_copy.json";
    fs::copy_file(kScenarios / "antipodal_mixed.json", copy, fs::copy_options::overwrite_existing);
    const std::string before = slurp(copy);
    EXPECT_THROW({ TrajectoryRecorder r(copy, copy); }, InputError);
    EXPECT_THROW({ TrajectoryRecorder r(tmp_dir() / "." / "scenario_copy.json", copy); },
                 InputError);
    EXPECT_EQ(slurp(copy), before);
}

// Two long thin agents (4 m x 0.3 m) passing side by side with a 0.5 m gap between their
// bodies: the discs (radius ~2 m) predict a collision, the exact outlines and CTMAT do not.
LoadedScenario thin_pair(double gap) {
    const fs::path d = tmp_dir();
    std::ofstream(d / "shapes" / "rod.json")
        << R"({"name": "rod", "vertices": [[-2, -0.15], [2, -0.15], [2, 0.15], [-2, 0.15]]})";
    Scenario s;
    s.name = "thin_pair";
    s.shapes_dir = "shapes";
    s.params.method = Method::matrvo;
    ScenarioAgent a;
    a.shape = "rod";
    a.position = Vec2(-8, 0);
    a.goal = Vec2(8, 0);
    ScenarioAgent b = a;
    b.position = Vec2(8, 0.3 + gap);
    b.goal = Vec2(-8, 0.3 + gap);
    b.heading = std::numbers::pi;
    s.agents = {a, b};
    return prepare_scenario(s, d / "thin_pair.json", kShapes);
}

TEST(Audit, ThinAgentsSideBySideKnownAnswer) {
    const LoadedScenario sc = thin_pair(0.5);
    const AuditResult r = run_audit(sc, Method::matrvo, 200, 1);
    const auto& disc = r.counts[static_cast<int>(Representation::disc)];
    const auto& ctmat = r.counts[static_cast<int>(Representation::ctmat)];
    const auto& exact = r.counts[static_cast<int>(Representation::exact)];
    EXPECT_GT(disc.checked, 0u);
    EXPECT_GT(disc.predicted, 0u);
    EXPECT_EQ(disc.false_positives, disc.predicted);  // every disc prediction is false
    EXPECT_DOUBLE_EQ(disc.fp_ratio(), 1.0);
    EXPECT_GT(disc.overlaps, 0u);  // the discs even overlap while passing
    EXPECT_EQ(exact.predicted, 0u);
    EXPECT_EQ(ctmat.predicted, 0u);
    EXPECT_EQ(ctmat.false_negatives, 0u);
    EXPECT_EQ(r.exact_collision_ticks, 0u);
    EXPECT_EQ(r.reached_goal, 2u);
}

TEST(Audit, ProxiesNeverMissAnExactPrediction) {
    // Conservative proxies: whenever the exact outlines collide within tau, so does every proxy.
    const LoadedScenario sc = load_scenario(kScenarios / "antipodal_bicycle.json", kShapes);
    for (Method m : all_methods()) {
        const AuditResult r = run_audit(sc, m, 60, 2);
        for (Representation rep : kRepresentations) {
            const auto& c = r.counts[static_cast<int>(rep)];
            EXPECT_EQ(c.false_negatives, 0u) << method_name(m) << " " << representation_name(rep);
        }
        // Not vacuous: the ring does bring pairs within tau of an exact collision.
        EXPECT_GT(r.counts[static_cast<int>(Representation::exact)].predicted, 0u)
            << method_name(m);
    }
}

// Four rods (4 m x 0.3 m, all along x; disc radius sqrt(2^2 + 0.15^2) = 2.0056, minimum ellipse
// semi-axes 2 sqrt 2 = 2.83 and 0.15 sqrt 2 = 0.21) with max_neighbours 0, so that nothing steers:
// each agent drives at its preferred 1 m/s straight to its goal, 0.1 m per tick.
//   A (0, 0) -> +x,   B (0, 0.8) -> +x (beside A, 0.5 m between the bodies),
//   C (9, 0) -> -x (head-on with A),   D (0, 30) without a goal (out of everyone's range).
LoadedScenario four_rods() {
    const fs::path d = tmp_dir();
    std::ofstream(d / "shapes" / "rod.json")
        << R"({"name": "rod", "vertices": [[-2, -0.15], [2, -0.15], [2, 0.15], [-2, 0.15]]})";
    Scenario s;
    s.name = "four_rods";
    s.shapes_dir = "shapes";
    s.params.max_neighbours = 0;
    s.params.tau = 3.0;
    s.params.neighbour_dist = 10.0;
    s.agent_defaults.pref_speed = 1.0;
    s.agent_defaults.max_speed = 2.0;
    ScenarioAgent a;
    a.shape = "rod";
    a.params = s.agent_defaults;
    ScenarioAgent b = a, c = a, e = a;
    a.goal = Vec2(100, 0);
    b.position = Vec2(0, 0.8);
    b.goal = Vec2(100, 0.8);
    c.position = Vec2(9, 0);
    c.goal = Vec2(-100, 0);
    e.position = Vec2(0, 30);
    s.agents = {a, b, c, e};
    return prepare_scenario(s, d / "four_rods.json", kShapes);
}

// The audit's counts for ticks 0..10, worked out by hand. Pairs within range (bounding discs
// within neighbour_dist = 10 m): AB (gap < 0), AC (centres 9 - 0.2 t apart, gap <= 5), BC; never
// D (gap > 25). So checked = 3 pairs x 11 ticks = 33 for every representation.
//   AB, every tick: same velocity, so "collide within tau" = "overlap now". The discs overlap
//     (0.8 < 4.01); ellipses (0.8 > 2 x 0.21), CTMAT and bodies do not: disc yes, false.
//   AC, tick 0: at rest, apart: nobody predicts. Ticks 1..10: closing at 2 m/s with a gap
//     between the bodies of 5 - 0.2 t <= 4.8 m, so contact in <= 2.4 s < tau: everyone says yes,
//     rightly; no overlap yet.
//   BC, tick 0: at rest, apart. Ticks 1..10: 0.8 m lateral offset > 0.3 (bodies), > 0.42
//     (ellipses), > CTMAT width: no. The discs touch when the x gap is sqrt(4.011^2 - 0.8^2) =
//     3.93 m, i.e. after (9 - 0.2 t - 3.93) / 2 <= 2.4 s < tau: disc yes, false.
// disc: predicted 11 + 10 + 10 = 31, false 11 + 10 = 21, overlaps 11 (all false);
// ellipse, CTMAT, exact: predicted 10 (AC), nothing false, no overlap.
TEST(Audit, FourRodsCountedByHand) {
    const LoadedScenario sc = four_rods();
    World w(sc, WorldOptions{Method::matrvo, 1});
    Auditor audit;
    audit.observe(w);
    for (int t = 1; t <= 10; ++t) {
        w.step();
        audit.observe(w);
    }
    // The premise: nothing steered, each moved 1 m in 10 ticks.
    EXPECT_NEAR(w.pose(0).position.x(), 1.0, 1e-5);
    EXPECT_NEAR(w.pose(2).position.x(), 8.0, 1e-5);
    EXPECT_NEAR(w.pose(1).position.y(), 0.8, 1e-6);
    auto expect = [&](Representation rep, std::size_t predicted, std::size_t fp,
                      std::size_t overlaps) {
        const AuditCounts& c = audit.counts(rep);
        SCOPED_TRACE(std::string(representation_name(rep)));
        EXPECT_EQ(c.checked, 33u);
        EXPECT_EQ(c.predicted, predicted);
        EXPECT_EQ(c.false_positives, fp);
        EXPECT_EQ(c.false_negatives, 0u);
        EXPECT_EQ(c.overlaps, overlaps);
        EXPECT_EQ(c.overlap_false_positives, overlaps);
    };
    expect(Representation::disc, 31, 21, 11);
    expect(Representation::ellipse, 10, 0, 0);
    expect(Representation::ctmat, 10, 0, 0);
    expect(Representation::exact, 10, 0, 0);
    EXPECT_DOUBLE_EQ(audit.counts(Representation::disc).fp_ratio(), 21.0 / 31.0);
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

LoadedScenario scenario_text(const std::string& name, const std::string& text) {
    const fs::path p = tmp_dir() / name;
    std::ofstream(p) << text;
    return load_scenario(p, kShapes);
}

// A pedestrian whose goal lies straight behind a block: without routing it would press against
// the block; with it, it walks round and arrives, never touching the block.
TEST(World, AgentsRouteAroundObstaclesInTheirWay) {
    const LoadedScenario sc = scenario_text("route.json", R"({"name": "route", "duration": 60,
        "agents": [{"shape": "pedestrian", "position": [-10, 0], "goal": [10, 0]}],
        "obstacles": [{"vertices": [[-2, -4], [2, -4], [2, 4], [-2, 4]]}]})");
    World w(sc, WorldOptions{Method::matrvo, 1});
    double max_abs_y = 0.0;
    for (int t = 0; t < sc.scenario.steps() && !w.at_goal(0); ++t) {
        w.step();
        max_abs_y = std::max(max_abs_y, std::abs(w.pose(0).position.y()));
    }
    EXPECT_TRUE(w.at_goal(0));
    EXPECT_GT(max_abs_y, 4.0);  // went round a corner of the block
    EXPECT_EQ(w.stats().obstacle_collision_ticks, 0u);
}

// The per-pair collision record against a brute-force check of every pair at every tick: two
// pedestrians (0.30 m deep) walking head-on at up to 1 m/s each with no neighbour seen, a third
// far away. Their chests meet when the origins are about 0.3 m apart: not before 2.85 s (5.7 m at
// 2 m/s closing); Box2D then holds them in contact.
TEST(World, CollisionRecordsAreThoseOfABruteForceCheck) {
    const LoadedScenario sc = scenario_text("pucks.json", R"({"name": "pucks", "duration": 6,
        "params": {"max_neighbours": 0, "time_step": 0.1},
        "agent_defaults": {"max_speed": 1.0, "pref_speed": 1.0, "goal_radius": 0.2},
        "agents": [{"shape": "pedestrian", "position": [0, 0], "goal": [6, 0]},
                   {"shape": "pedestrian", "position": [6, 0], "goal": [0, 0], "heading": 3.14159},
                   {"shape": "pedestrian", "position": [0, -10], "goal": [6, -10]}]})");
    World w(sc, WorldOptions{Method::matrvo, 1});
    std::map<std::pair<int, int>, PairCollision> brute;
    std::size_t pair_ticks = 0;
    for (int t = 1; t <= sc.scenario.steps(); ++t) {
        w.step();
        for (std::size_t i = 0; i < w.agent_count(); ++i)
            for (std::size_t j = i + 1; j < w.agent_count(); ++j)
                if (outlines_overlap(w.placed_pieces(i), w.placed_pieces(j))) {
                    auto [it, first] = brute.try_emplace({int(i), int(j)});
                    if (first) it->second.first_tick = t;
                    ++it->second.ticks;
                    ++pair_ticks;
                }
    }
    const auto& rec = w.stats().exact_collision_pairs;
    ASSERT_EQ(rec.size(), brute.size());
    ASSERT_EQ(rec.size(), 1u);
    EXPECT_EQ(rec.begin()->first, std::make_pair(0, 1));
    for (const auto& [pr, c] : brute) {
        ASSERT_TRUE(rec.count(pr));
        EXPECT_EQ(rec.at(pr).first_tick, c.first_tick);
        EXPECT_EQ(rec.at(pr).ticks, c.ticks);
    }
    EXPECT_EQ(w.stats().exact_collision_ticks, pair_ticks);
    const double first = rec.begin()->second.first_tick * sc.scenario.time_step;
    EXPECT_GE(first, 2.8);  // not before the bodies can reach each other
    EXPECT_LE(first, 3.5);
}

// Waypoints are visited in order before the goal.
TEST(World, WaypointsAreVisitedInOrder) {
    const LoadedScenario sc = scenario_text("via.json", R"({"name": "via", "duration": 80,
        "params": {"via_radius": 0.8},
        "agents": [{"shape": "pedestrian", "position": [0, 0], "goal": [0, 1],
                    "via": [[8, 0], [8, 8]]}]})");
    World w(sc, WorldOptions{Method::matrvo, 1});
    int first = -1, second = -1;
    for (int t = 0; t < sc.scenario.steps() && !(second >= 0 && w.at_goal(0)); ++t) {
        w.step();
        const Vec2 p = w.pose(0).position;
        if (first < 0 && (p - Vec2(8, 0)).norm() <= 0.8) first = t;
        if (second < 0 && (p - Vec2(8, 8)).norm() <= 0.8) second = t;
    }
    ASSERT_GE(first, 0);
    ASSERT_GT(second, first);
    EXPECT_TRUE(w.at_goal(0));  // the goal, 1 m from the start, only after both waypoints
}

}  // namespace
}  // namespace matrvo
