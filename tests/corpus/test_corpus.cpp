// The corpus of scenes nobody tuned for (engine/scenario/corpus.hpp): every file loads with the
// scenario loader, generation is deterministic per seed and varies with it, and a fast subset
// (the cheapest scene of every family, seed 1) is completed by matrvo and matrvo-pre with zero
// exact collisions. Scenes that do not pass yet are listed, with what fails, in
// tests/corpus/data/corpus_known_jams.json; a listed scene that now passes fails the test too, so
// that the list stays exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "matrvo/corpus.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/scene_run.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

CorpusOptions options(std::uint64_t seed, int count) {
    CorpusOptions o;
    o.seed = seed;
    o.count = count;
    o.shipped_shapes = fs::path(MATRVO_ASSETS_DIR) / "shapes";
    return o;
}

// One corpus per seed for the whole test program (generation validates every scene).
const std::vector<CorpusEntry>& corpus(std::uint64_t seed, fs::path* dir_out = nullptr) {
    static std::map<std::uint64_t, std::pair<fs::path, std::vector<CorpusEntry>>> cache;
    auto it = cache.find(seed);
    if (it == cache.end()) {
        const fs::path dir = fs::path(MATRVO_TEST_TMP) / ("corpus_seed" + std::to_string(seed));
        fs::remove_all(dir);
        it = cache.emplace(seed, std::make_pair(dir, write_corpus(dir, options(seed, 50)))).first;
    }
    if (dir_out) *dir_out = it->second.first;
    return it->second.second;
}

TEST(Corpus, FiftyScenesEveryFamilyAndPolicyAndEachFileLoads) {
    fs::path dir;
    const auto& entries = corpus(1, &dir);
    ASSERT_EQ(entries.size(), 50u);
    std::set<std::string> families, policies;
    double densest = 1e9;
    for (const CorpusEntry& e : entries) {
        SCOPED_TRACE(e.file);
        const LoadedScenario l = load_scenario(dir / e.file);  // no fallback: self-contained
        EXPECT_EQ(l.agents.size(), e.agents);
        EXPECT_GT(e.agents, 1u);
        families.insert(e.family);
        policies.insert(e.heading_policy);
        if (e.spacing > 0.0) densest = std::min(densest, e.spacing);
    }
    EXPECT_EQ(families.size(), corpus_families().size());
    EXPECT_EQ(policies, (std::set<std::string>{"fixed", "velocity", "fit"}));
    // The densest ring is at (or, when its outlines needed widening, just above) 1.3 widest bodies.
    EXPECT_GE(densest, 1.3 - 1e-9);
    EXPECT_LT(densest, 1.3 * 1.08 + 1e-9);
    // The index reads back.
    EXPECT_EQ(read_corpus_index(dir).size(), entries.size());
}

TEST(Corpus, LongBodiesAndDistantOriginsArePresent) {
    fs::path dir;
    const auto& entries = corpus(1, &dir);
    double longest = 0.0, farthest_origin = 0.0;
    for (const CorpusEntry& e : entries) {
        const LoadedScenario l = load_scenario(dir / e.file);
        for (const auto& [name, m] : l.shapes) {
            longest = std::max(longest, 2.0 * m->disc.r);
            farthest_origin = std::max(farthest_origin, m->disc.c.norm() / m->disc.r);
        }
    }
    EXPECT_GT(longest, 55.0);          // the hull (55 m long, 9 m beam)
    EXPECT_GT(farthest_origin, 0.95);  // an origin at (or beyond) the edge of its body
}

TEST(Corpus, SameSeedSameFilesOtherSeedOtherScenes) {
    const fs::path a = fs::path(MATRVO_TEST_TMP) / "corpus_det_a";
    const fs::path b = fs::path(MATRVO_TEST_TMP) / "corpus_det_b";
    fs::remove_all(a);
    fs::remove_all(b);
    const auto ea = write_corpus(a, options(7, 12));
    const auto eb = write_corpus(b, options(7, 12));
    ASSERT_EQ(ea.size(), 12u);
    ASSERT_EQ(eb.size(), 12u);
    for (std::size_t i = 0; i < ea.size(); ++i)
        EXPECT_EQ(slurp(a / ea[i].file), slurp(b / eb[i].file)) << ea[i].file;
    // Seed 8: the same recipes, other draws (counts, densities, speeds).
    const fs::path c = fs::path(MATRVO_TEST_TMP) / "corpus_det_c";
    fs::remove_all(c);
    const auto ec = write_corpus(c, options(8, 12));
    std::size_t differing = 0;
    for (std::size_t i = 0; i < ea.size(); ++i)
        differing += slurp(a / ea[i].file) != slurp(c / ec[i].file);
    EXPECT_EQ(differing, ea.size());
}

TEST(Corpus, RefusesAnUnwritableDirectoryAndABadCount) {
    EXPECT_THROW(write_corpus(fs::path(MATRVO_TEST_TMP) / "corpus_bad", options(1, 0)), InputError);
    const fs::path file = fs::path(MATRVO_TEST_TMP) / "corpus_is_a_file";
    std::ofstream(file) << "x";
    EXPECT_THROW(write_corpus(file, options(1, 3)), InputError);
    EXPECT_EQ(slurp(file), "x");  // untouched
}

// Into a directory that holds anything (an older corpus, a user's file): an error naming the
// directory, and every file in it as it was; an empty directory is fine.
TEST(Corpus, RefusesANonEmptyDirectoryAndChangesNothing) {
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "corpus_not_empty";
    fs::remove_all(dir);
    const auto first = write_corpus(dir, options(3, 4));
    ASSERT_EQ(first.size(), 4u);
    const std::string index = slurp(dir / "corpus.json");
    const std::string scene = slurp(dir / first[0].file);
    try {
        write_corpus(dir, options(4, 2));
        ADD_FAILURE() << "a non-empty directory was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(dir / "corpus.json"), index);
    EXPECT_EQ(slurp(dir / first[0].file), scene);
    const fs::path other = fs::path(MATRVO_TEST_TMP) / "corpus_user_dir";
    fs::remove_all(other);
    fs::create_directories(other);
    std::ofstream(other / "notes.txt") << "mine";
    EXPECT_THROW(write_corpus(other, options(1, 2)), InputError);
    EXPECT_EQ(slurp(other / "notes.txt"), "mine");
    EXPECT_FALSE(fs::exists(other / "corpus.json"));
    const fs::path empty = fs::path(MATRVO_TEST_TMP) / "corpus_empty_dir";
    fs::remove_all(empty);
    fs::create_directories(empty);
    EXPECT_EQ(write_corpus(empty, options(1, 2)).size(), 2u);
}

// Without the shipped shape library there is nothing to build from: an error naming the
// directory, and no output directory left behind.
TEST(Corpus, AMissingShapeLibraryIsAnErrorAndWritesNothing) {
    const fs::path dir = fs::path(MATRVO_TEST_TMP) / "corpus_no_library";
    fs::remove_all(dir);
    CorpusOptions o = options(1, 2);
    o.shipped_shapes = fs::path(MATRVO_TEST_TMP) / "no_such_library" / "shapes";
    try {
        write_corpus(dir, o);
        ADD_FAILURE() << "a missing shape library was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(o.shipped_shapes.string()), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(dir));
}

// ---- the CI subset ------------------------------------------------------------------------

struct KnownJam {
    std::string why;
};

std::map<std::pair<std::string, std::string>, KnownJam> known_jams() {
    const fs::path f =
        fs::path(MATRVO_TEST_SOURCE_DIR) / "corpus" / "data" / "corpus_known_jams.json";
    const nlohmann::json j = nlohmann::json::parse(slurp(f));
    std::map<std::pair<std::string, std::string>, KnownJam> out;
    for (const auto& e : j.at("known_jams"))
        out[{e.at("file").get<std::string>(), e.at("method").get<std::string>()}] =
            KnownJam{e.at("fails").get<std::string>()};
    return out;
}

// The cheapest scene of every family (fewest agents x duration; the first on a tie): 8 scenes,
// one per kind of difficulty, chosen by size alone.
std::vector<CorpusEntry> subset(const fs::path& dir, const std::vector<CorpusEntry>& all) {
    std::map<std::string, std::pair<double, CorpusEntry>> best;
    for (const CorpusEntry& e : all) {
        const double cost =
            static_cast<double>(e.agents) * parse_scenario(slurp(dir / e.file), e.file).duration;
        auto it = best.find(e.family);
        if (it == best.end() || cost < it->second.first) best[e.family] = {cost, e};
    }
    std::vector<CorpusEntry> out;
    for (const auto& [family, b] : best) out.push_back(b.second);
    return out;
}

// Two held-out scenes that `matrvo` used to leave incomplete, each for a reason traced from its
// recorded targets (docs/liveness_layer.md, "Tried, kept, dropped"):
// - seed 5 c46_pillars: a wheelchair beside a pillar's corner, its route target flipping between
//   the corner's node and the next one for the whole run (kept by the route follower now);
// - seed 4 c45_pillars: a forklift whose forks straddle a pillar's corner, pinned at the full
//   turn (backs away now).
// Every agent arrives, with no exact collision and none with an obstacle.
TEST(Corpus, HeldOutPillarScenesWithAFlipAndAHookComplete) {
    for (const auto& [seed, file] :
         {std::pair<std::uint64_t, std::string>{5, "c46_pillars.json"},
          std::pair<std::uint64_t, std::string>{4, "c45_pillars.json"}}) {
        SCOPED_TRACE(file);
        fs::path dir;
        const auto& all = corpus(seed, &dir);
        const auto it = std::find_if(all.begin(), all.end(),
                                     [&](const CorpusEntry& e) { return e.file == file; });
        ASSERT_NE(it, all.end());
        const SceneOutcome o = run_scene(load_scenario(dir / it->file), Method::matrvo);
        EXPECT_TRUE(o.liveness.complete) << o.liveness.arrived << "/" << o.liveness.agents;
        EXPECT_EQ(o.exact_collision_ticks, 0u);
        EXPECT_EQ(o.obstacle_collision_ticks, 0u);
    }
}

class CorpusSubset : public ::testing::TestWithParam<Method> {};

TEST_P(CorpusSubset, CompletesEverySceneWithZeroExactCollisions) {
    fs::path dir;
    const auto& all = corpus(1, &dir);
    const auto jams = known_jams();
    const std::string method(method_name(GetParam()));
    for (const CorpusEntry& e : subset(dir, all)) {
        SCOPED_TRACE(e.file + " " + method);
        const SceneOutcome o = run_scene(load_scenario(dir / e.file), GetParam());
        const bool passes = o.liveness.complete && o.exact_collision_ticks == 0;
        std::ostringstream what;
        what << o.liveness.arrived << "/" << o.liveness.agents << " arrived, "
             << o.exact_collision_ticks << " exact-collision pair-ticks, " << o.liveness.stalled
             << " stalled, " << o.liveness.pushed_off << " pushed off";
        const auto jam = jams.find({e.file, method});
        if (jam != jams.end()) {
            // Listed: it must still fail (else the list is out of date), and it is reported.
            std::cout << "[ known jam ] " << e.file << " " << method << ": " << what.str()
                      << " (listed: " << jam->second.why << ")\n";
            EXPECT_FALSE(passes) << "passes now (" << what.str()
                                 << "): remove it from corpus_known_jams.json";
            continue;
        }
        EXPECT_TRUE(o.liveness.complete) << what.str();
        EXPECT_EQ(o.exact_collision_ticks, 0u) << what.str();
        EXPECT_EQ(o.obstacle_collision_ticks, 0u) << what.str();
    }
}

INSTANTIATE_TEST_SUITE_P(Ctmat, CorpusSubset, ::testing::Values(Method::matrvo, Method::matrvo_pre),
                         [](const auto& info) {
                             return info.param == Method::matrvo ? std::string("matrvo")
                                                                 : std::string("matrvo_pre");
                         });

}  // namespace
}  // namespace matrvo
