// The editor's live run is the Box2D World of `sandbox run`: same poses, same exact counts and the
// same audit as the engine run directly; highlights from the exact and proxy tests.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "matrvo/audit.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/world.hpp"
#include "render/scene_view.hpp"
#include "ui/app.hpp"
#include "ui/scene_runner.hpp"

namespace matrvo::ui {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "runner" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

fs::path write(const fs::path& dir, const std::string& text) {
    const fs::path f = dir / "scene.json";
    std::ofstream(f) << text;
    return f;
}

// Eight mixed agents on a 9 m ring, each to the antipodal point: close encounters every tick.
std::string crossing_ring() {
    const char* shapes[] = {"sedan", "bus", "bicycle", "pedestrian"};
    std::ostringstream s;
    s.precision(17);
    s << R"({"name": "ring", "method": "matrvo", "params": {"tau": 3.0, "neighbour_dist": 10.0,
            "time_step": 0.1}, "agents": [)";
    for (int k = 0; k < 8; ++k) {
        const double a = 2.0 * 3.14159265358979 * k / 8.0;
        const double x = 9.0 * std::cos(a), y = 9.0 * std::sin(a);
        s << (k ? "," : "") << R"({"shape": ")" << shapes[k % 4] << R"(", "position": [)" << x
          << "," << y << R"(], "heading": )" << a + 3.14159265358979 << R"(, "goal": [)" << -x
          << "," << -y << "]}";
    }
    s << "]}";
    return s.str();
}

AppOptions options(const fs::path& scenario, const fs::path& out) {
    AppOptions o;
    o.scenario = scenario;
    o.width = 800;
    o.height = 500;
    o.headless = true;
    o.out_dir = out;
    return o;
}

TEST(EditorRun, MatchesTheWorldSteppedDirectly) {
    const fs::path dir = scratch("match");
    const fs::path scn = write(dir, crossing_ring());
    constexpr int kSteps = 80;
    App app(options(scn, dir));
    for (int i = 0; i < kSteps; ++i) app.editor().step_once();
    const SceneRunner& run = app.editor().runner();

    const LoadedScenario ls = load_scenario(scn, default_shapes_dir());
    World world(ls, WorldOptions{ls.scenario.params.method, 1});
    for (int i = 0; i < kSteps; ++i) world.step();

    ASSERT_EQ(run.agent_count(), world.agent_count());
    ASSERT_EQ(run.stats().steps, kSteps);
    double moved = 0.0;
    for (std::size_t k = 0; k < world.agent_count(); ++k) {
        // Bit-identical: the same engine on the same scenario is deterministic.
        EXPECT_EQ(run.position(k).x(), world.pose(k).position.x()) << k;
        EXPECT_EQ(run.position(k).y(), world.pose(k).position.y()) << k;
        EXPECT_EQ(run.heading(k), world.pose(k).angle) << k;
        moved = std::max(moved, (run.position(k) - ls.agents[k].position).norm());
    }
    EXPECT_GT(moved, 5.0);  // the agents really travelled
    EXPECT_EQ(run.stats().exact_collision_ticks,
              static_cast<long>(world.stats().exact_collision_ticks));
    EXPECT_EQ(run.stats().exact_collision_pairs,
              static_cast<int>(world.stats().exact_collision_pairs.size()));
    EXPECT_EQ(run.stats().at_goal, static_cast<int>(world.agents_at_goal()));

    // The false-positive statistics are the engine's audit of the same run.
    const AuditResult audit = run_audit(ls, ls.scenario.params.method, kSteps, 1);
    const matrvo::Representation reps[] = {matrvo::Representation::disc,
                                           matrvo::Representation::ellipse,
                                           matrvo::Representation::ctmat};
    for (int r = 0; r < kRepresentations; ++r) {
        const AuditCounts& c = audit.counts[static_cast<int>(reps[r])];
        EXPECT_EQ(run.stats().predicted[r], static_cast<long>(c.predicted)) << r;
        EXPECT_EQ(run.stats().false_positives[r], static_cast<long>(c.false_positives)) << r;
    }
    // Not vacuous: the discs predicted collisions, some of them false.
    EXPECT_GT(run.stats().predicted[0], 0);
    EXPECT_GT(run.stats().false_positives[0], 0);
}

TEST(EditorRun, HighlightsExactContactRedAndDiscFalsePositivesOrange) {
    const fs::path dir = scratch("highlight");
    // Two buses side by side 3.5 m apart (0.95 m gap between the 2.55 m wide bodies, bounding
    // discs of radius > 6 m overlap); two sedans overlapping (moved there after loading, as an
    // edit can do: the loader refuses overlapping starts); one pedestrian far away.
    const fs::path scn = write(dir, R"({"name": "hl", "method": "orca", "agents": [
        {"shape": "bus", "position": [0, 0]},
        {"shape": "bus", "position": [0, 3.5]},
        {"shape": "sedan", "position": [40, 0]},
        {"shape": "sedan", "position": [40, 8]},
        {"shape": "pedestrian", "position": [-40, 0]}]})");
    LoadedScenario ls = load_scenario(scn, default_shapes_dir());
    ls.agents[3].position = Vec2(40.5, 0.2);
    SceneRunner run;
    run.reset(ls, 1);
    render::SceneView v;
    run.fill_view(v, -1);
    ASSERT_EQ(v.agents.size(), 5u);
    EXPECT_EQ(v.agents[0].highlight, render::Highlight::false_positive);
    EXPECT_EQ(v.agents[1].highlight, render::Highlight::false_positive);
    EXPECT_EQ(v.agents[2].highlight, render::Highlight::exact_contact);
    EXPECT_EQ(v.agents[3].highlight, render::Highlight::exact_contact);
    EXPECT_EQ(v.agents[4].highlight, render::Highlight::none);
    EXPECT_EQ(run.stats().exact_contacts_now, 1);
    // After a tick the red comes from the World's own exact count of that tick.
    run.step();
    run.fill_view(v, -1);
    const World& w = *run.world();
    EXPECT_EQ(run.stats().exact_contacts_now, static_cast<int>(w.colliding_pairs().size()));
    for (const auto& [a, b] : w.colliding_pairs()) {
        EXPECT_EQ(v.agents[static_cast<std::size_t>(a)].highlight,
                  render::Highlight::exact_contact);
        EXPECT_EQ(v.agents[static_cast<std::size_t>(b)].highlight,
                  render::Highlight::exact_contact);
    }
    EXPECT_EQ(v.agents[4].highlight, render::Highlight::none);
}

}  // namespace
}  // namespace matrvo::ui
