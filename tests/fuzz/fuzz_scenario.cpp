// libFuzzer target: scenario JSON -> parsed and validated scenario -> World -> a few ticks
// (docs/fuzzing.md). Shapes come from the shipped library. Bad input must be refused with
// InputError; any other exception or a sanitizer report is a crash. Inputs beyond the budget
// below (many agents, huge magnitudes) are skipped so that one input runs in milliseconds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace {

constexpr long kMaxAgents = 12;
constexpr std::size_t kMaxObstacles = 8;
constexpr std::size_t kMaxObstacleVertices = 64;
constexpr int kMaxNeighbours = 16;
constexpr double kMaxMagnitude = 1e6;  // any number in the file
constexpr int kTicks = 3;

// Every number of the document is within kMaxMagnitude.
bool moderate(const nlohmann::json& j) {
    if (j.is_number()) return std::abs(j.get<double>()) <= kMaxMagnitude;
    if (j.is_array() || j.is_object()) {
        for (const auto& v : j)
            if (!moderate(v)) return false;
    }
    return true;
}

long generated_agents(const matrvo::Generator& g) {
    using K = matrvo::GeneratorKind;
    if (g.kind == K::lattice) return long(std::max(g.rows, 0)) * long(std::max(g.cols, 0));
    return std::max(g.count, 0);
}

bool within_budget(const matrvo::Scenario& s) {
    long agents = static_cast<long>(s.agents.size());
    for (const matrvo::Generator& g : s.generators) agents += generated_agents(g);
    if (agents > kMaxAgents || s.params.max_neighbours > kMaxNeighbours) return false;
    if (s.obstacles.size() > kMaxObstacles) return false;
    for (const matrvo::Obstacle& o : s.obstacles)
        if (o.vertices.size() > kMaxObstacleVertices) return false;
    return true;
}

std::filesystem::path scenario_path() {
    // Relative shapes_dir values resolve against the shipped scenarios directory.
    return std::filesystem::path(MATRVO_ASSETS_DIR) / "scenarios" / "fuzz.json";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !moderate(j)) return 0;
    try {
        const matrvo::Scenario s = matrvo::parse_scenario(text, "fuzz.json");
        if (!within_budget(s)) return 0;
        const matrvo::LoadedScenario loaded = matrvo::prepare_scenario(
            s, scenario_path(), std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes");
        matrvo::World world(loaded, matrvo::WorldOptions{s.params.method, 1});
        for (int k = 0; k < kTicks; ++k) world.step();
    } catch (const matrvo::InputError&) {
    }
    return 0;
}
