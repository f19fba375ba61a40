#pragma once
// Scenarios: plain, editable data (the UI edits these structs and saves them with save_scenario).
// A scenario names shapes (assets/shapes/<name>.json), lists agents explicitly and/or through
// generators (ring, two streams, lattice, box groups), static obstacles (polygons), the method and
// its parameters, a seed and a duration. JSON format: docs/scenarios.md.
//
// Round trip: load -> save -> load gives equal structs (doubles are written with the shortest
// representation that reads back to the same value). Errors are InputError naming the file, the
// JSON path (/agents/3/goal) and the reason.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "matrvo/agent_def.hpp"
#include "matrvo/shape_model.hpp"
#include "matrvo/sim_params.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

struct ScenarioAgent {
    std::string shape;
    Vec2 position = Vec2::Zero();
    double heading = 0.0;
    std::optional<Vec2> goal;
    // Waypoints visited in order before the goal (a door, a junction): the agent steers to
    // via[0], then via[1], ... each counting as passed within Scenario::via_radius, then to goal.
    std::vector<Vec2> via;
    AgentParams params;
    bool operator==(const ScenarioAgent&) const = default;
};

enum class GeneratorKind { ring, two_streams, lattice, box };

// One generator; only the fields of its kind are used (and saved).
//   ring:        `count` agents evenly on a circle (center, radius), goal = antipodal point.
//   two_streams: `count` agents in two perpendicular blocks of rows x columns `spacing` apart;
//                block 1 starts `offset` left of `center` moving +x, block 2 `offset` below
//                moving +y; each goal is 2*offset + (cols-1)*spacing further along its direction,
//                so each block ends up past the crossing.
//   lattice:     rows x cols grid at `origin`, `spacing` apart; goal = position + goal_offset.
//   box:         `count` agents at seeded random, non-overlapping positions in [min, max];
//                goal = position translated by (goal_min - min). Several boxes = groups.
// Shapes are used cyclically; heading: toward the goal.
struct Generator {
    GeneratorKind kind = GeneratorKind::ring;
    std::vector<std::string> shapes;
    int count = 0;
    Vec2 center = Vec2::Zero();
    double radius = 0.0;
    double spacing = 0.0;
    double offset = 0.0;
    int rows = 0;
    int cols = 0;
    Vec2 origin = Vec2::Zero();
    Vec2 goal_offset = Vec2::Zero();
    Vec2 min = Vec2::Zero();
    Vec2 max = Vec2::Zero();
    Vec2 goal_min = Vec2::Zero();
    std::optional<AgentParams> params;  // none: the scenario's agent_defaults
    std::vector<Vec2> via;              // waypoints of every generated agent (ScenarioAgent::via)
    bool operator==(const Generator&) const = default;
};

struct Obstacle {
    Polygon vertices;  // world frame, either orientation
    bool operator==(const Obstacle&) const = default;
};

struct Scenario {
    std::string name;
    std::string description;
    std::string shapes_dir;  // relative to the scenario file; empty: search the defaults
    // Method and steering parameters ("method", "params"); threads and liveness.seed are not
    // read from the file: the world's options give the threads, `seed` the liveness seed.
    SimParams params;
    double time_step = 0.1;
    int max_tuples = 0;       // CTMAT tuple cap per shape (CtmatOptions::max_tuples); 0: no cap
    double via_radius = 1.0;  // m, a waypoint counts as passed within this distance
    std::uint64_t seed = 1;
    double duration = 60.0;  // s; steps = ceil(duration / time_step) unless max_steps > 0
    int max_steps = 0;
    AgentParams agent_defaults;
    std::vector<ScenarioAgent> agents;
    std::vector<Generator> generators;
    std::vector<Obstacle> obstacles;
    bool operator==(const Scenario&) const = default;

    int steps() const;
};

using ShapeSet = std::map<std::string, std::shared_ptr<const ShapeModel>>;

// A scenario ready to simulate: the data, the shapes it names, every agent (explicit first, then
// generated, in generator order).
struct LoadedScenario {
    std::filesystem::path file;
    Scenario scenario;
    ShapeSet shapes;
    std::vector<ScenarioAgent> agents;
};

Scenario parse_scenario(const std::string& json_text, const std::string& file_for_errors);
std::string scenario_to_json(const Scenario& s);  // pretty-printed, ends with a newline

// Reads, parses, resolves shapes, expands generators and validates (InputError on failure).
// Shapes named "x" are looked up as <dir>/x.json in: the scenario's shapes_dir (relative to the
// file), <file dir>/../shapes, <file dir>/shapes, then `fallback_shapes_dir` if not empty.
LoadedScenario load_scenario(const std::filesystem::path& file,
                             const std::filesystem::path& fallback_shapes_dir = {});
// The same from data already in memory (the editor); `file` names it in errors and anchors
// relative shapes_dir.
LoadedScenario prepare_scenario(const Scenario& s, const std::filesystem::path& file,
                                const std::filesystem::path& fallback_shapes_dir = {});

// Writes `s` to `file` with write_file_atomically (geometry/atomic_file.hpp), so that a failed
// save never destroys an existing file. Throws InputError naming the file and the reason.
void save_scenario(const Scenario& s, const std::filesystem::path& file);

std::string_view heading_policy_name(HeadingPolicy p);
std::string_view generator_kind_name(GeneratorKind k);

}  // namespace matrvo
