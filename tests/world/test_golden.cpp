// Golden trajectories: every shipped scenario under every method, run for a fixed number of
// ticks with 1 and with 2 threads, hashed bit-exactly and compared with the hashes committed in
// tests/world/data/golden_hashes.json. Any change to what the engine computes fails here; when
// the change is intended, regenerate the file (docs/testing.md):
//     MATRVO_UPDATE_GOLDEN=1 build/tests/test_world --gtest_filter='Golden/*'
// and say in the commit why the trajectories changed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/atomic_file.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;
const fs::path kShapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";
const fs::path kGoldenFile = fs::path(MATRVO_TEST_SOURCE_DIR) / "world/data/golden_hashes.json";

// Ticks per scenario: the 50-agent rings to 10 s (the crowd reaching the centre), the rest to
// their first crowded phase; fewer for the large scenes, so that the whole suite stays within
// about a minute on two cores (docs/testing.md lists them).
struct GoldenScene {
    const char* name;
    int ticks;
};
constexpr GoldenScene kScenes[] = {
    {"antipodal_bicycle", 100}, {"antipodal_bus", 100},  {"antipodal_mixed", 100},
    {"antipodal_sedan", 100},   {"four_square_160", 60}, {"hallway", 300},
    {"narrow_door_50", 150},    {"road_crossing", 120},  {"two_streams_500", 20}};

// FNV-1a, 64 bit, over the bytes of each value.
struct Fnv {
    std::uint64_t h = 0xcbf29ce484222325ull;
    template <class T>
    void add(T v) {
        unsigned char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        for (unsigned char c : b) {
            h ^= c;
            h *= 0x100000001b3ull;
        }
    }
};

// The state after `ticks` ticks: every body's position, heading and velocity, the steering's
// last new velocity and heading (doubles, before Box2D rounds them to float), and the world's
// hash of every pose at every tick.
std::uint64_t run_hash(const LoadedScenario& sc, Method m, int threads, int ticks) {
    World w(sc, WorldOptions{m, threads});
    for (int t = 0; t < ticks; ++t) w.step();
    Fnv f;
    for (std::size_t i = 0; i < w.agent_count(); ++i) {
        const Pose p = w.pose(i);
        const Vec2 v = w.velocity(i);
        const AgentId id = w.agent_id(i);
        const Vec2 nv = w.simulation().new_velocity(id);
        for (double x : {p.position.x(), p.position.y(), p.angle, v.x(), v.y(), nv.x(), nv.y(),
                         w.simulation().new_heading(id)})
            f.add(x);
    }
    f.add(w.trajectory_hash());
    return f.h;
}

std::string hex(std::uint64_t h) {
    std::ostringstream s;
    s << "0x" << std::hex << h;
    return s.str();
}

nlohmann::json read_golden() {
    std::ifstream in(kGoldenFile);
    if (!in) return nlohmann::json::object();
    return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
}

bool updating() {
    const char* e = std::getenv("MATRVO_UPDATE_GOLDEN");
    return e && std::string(e) == "1";
}

struct GoldenCase {
    GoldenScene scene;
    Method method;
};

void PrintTo(const GoldenCase& c, std::ostream* os) {
    *os << c.scene.name << " " << method_name(c.method) << " " << c.scene.ticks << " ticks";
}

std::vector<GoldenCase> all_cases() {
    std::vector<GoldenCase> out;
    for (const GoldenScene& s : kScenes)
        for (Method m : all_methods()) out.push_back({s, m});
    return out;
}

class GoldenTrajectory : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTrajectory, HashMatchesTheCommittedOne) {
    const GoldenCase& c = GetParam();
    const LoadedScenario sc =
        load_scenario(kScenarios / (std::string(c.scene.name) + ".json"), kShapes);
    const std::uint64_t one = run_hash(sc, c.method, 1, c.scene.ticks);
    const std::uint64_t two = run_hash(sc, c.method, 2, c.scene.ticks);
    EXPECT_EQ(hex(one), hex(two)) << "1 and 2 threads differ";
    const std::string key = std::string(c.scene.name) + "/" + std::string(method_name(c.method));
    if (updating()) {
        // One process runs the cases one after the other: read, change one entry, write back.
        nlohmann::json j = read_golden();
        j["about"] =
            "FNV-1a of the state after `ticks` ticks, 1 and 2 threads alike; see docs/testing.md";
        j["ticks"][c.scene.name] = c.scene.ticks;
        j["hashes"][key] = hex(one);
        write_file_atomically(kGoldenFile, j.dump(2) + "\n");
        return;
    }
    const nlohmann::json j = read_golden();
    ASSERT_TRUE(j.contains("hashes") && j["hashes"].contains(key))
        << "no golden hash for " << key << " in " << kGoldenFile.string()
        << "; MATRVO_UPDATE_GOLDEN=1 build/tests/test_world --gtest_filter='Golden/*' writes it";
    EXPECT_EQ(j["ticks"][c.scene.name].get<int>(), c.scene.ticks) << "tick count changed";
    EXPECT_EQ(j["hashes"][key].get<std::string>(), hex(one))
        << key << ": the trajectory changed. If that is intended, run "
        << "MATRVO_UPDATE_GOLDEN=1 build/tests/test_world --gtest_filter='Golden/*' and say why in "
        << "the commit (docs/testing.md).";
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenTrajectory, ::testing::ValuesIn(all_cases()),
                         [](const auto& info) {
                             std::string s = std::string(info.param.scene.name) + "_" +
                                             std::string(method_name(info.param.method));
                             for (char& ch : s)
                                 if (ch == '-') ch = '_';
                             return s;
                         });

}  // namespace
}  // namespace matrvo
