// `sandbox sweep`: job numbering and shards, shards against the unsharded run, resuming after a
// SIGKILL, redoing a corrupt job file, the rows against `sandbox run` and `sandbox audit`, bad
// specs and a directory that belongs to another spec.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/sweep_jobs.hpp"
#include "sandbox/shell_command.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using matrvo::cli::JobCoords;
using matrvo::cli::SweepAxes;
using nlohmann::json;

const std::string kExe = MATRVO_SANDBOX_EXE;

struct Result {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Result sandbox(const std::string& args) {
    const fs::path err = fs::path(MATRVO_TEST_TMP) / "stderr.txt";
    const auto o =
        matrvo::test::run_shell("\"" + kExe + "\" " + args + " 2>\"" + err.string() + "\"");
    return {o.code, o.out, slurp(err)};
}

fs::path write_spec(const std::string& name, const json& spec) {
    const fs::path p = fs::path(MATRVO_TEST_TMP) / name;
    std::ofstream(p) << spec.dump(2);
    return p;
}

// A ring of six cars and bicycles, dense enough that the horizon changes every trajectory.
json ring_scenario(const std::string& name) {
    return {{"name", name},
            {"duration", 20},
            {"generators",
             {{{"type", "ring"},
               {"shapes", {"sedan", "bicycle"}},
               {"count", 6},
               {"center", {0, 0}},
               {"radius", 12}}}}};
}

// 12 jobs of a few tenths of a second each.
json small_spec() {
    return {{"scenarios", {ring_scenario("ring6")}},
            {"methods", {"orca", "matrvo"}},
            {"seeds", {1, 2, 3}},
            {"params", {{"tau", {2, 3}}}},
            {"steps", 30}};
}

// results.csv as rows keyed by job, without the timing columns (the last four).
std::map<int, std::string> csv_rows(const fs::path& dir) {
    std::istringstream in(slurp(dir / "results.csv"));
    std::string line;
    std::getline(in, line);  // header
    std::map<int, std::string> rows;
    while (std::getline(in, line)) {
        std::size_t cut = line.size();
        for (int k = 0; k < 4; ++k) cut = line.rfind(',', cut - 1);
        rows[std::stoi(line.substr(0, line.find(',')))] = line.substr(0, cut);
    }
    return rows;
}

// A directory of this test's scratch space, emptied: the scratch space outlives a test run.
fs::path fresh(const std::string& name) {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / name;
    fs::remove_all(d);
    return d;
}

std::set<std::string> job_files(const fs::path& dir) {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator(dir / "jobs"))
        if (e.path().extension() == ".json") s.insert(e.path().filename().string());
    return s;
}

TEST(SweepJobs, IndicesFollowTheDocumentedOrderMethodFastest) {
    const SweepAxes axes{2, 3, {2, 4}, 2};  // scenarios, seeds, params, methods
    ASSERT_EQ(matrvo::cli::job_count(axes), 2u * 3u * 2u * 4u * 2u);
    std::size_t index = 0;
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t seed = 0; seed < 3; ++seed)
            for (std::size_t p0 = 0; p0 < 2; ++p0)
                for (std::size_t p1 = 0; p1 < 4; ++p1)
                    for (std::size_t m = 0; m < 2; ++m) {
                        const JobCoords want{s, seed, m, {p0, p1}};
                        EXPECT_EQ(matrvo::cli::job_coords(axes, index), want) << index;
                        ++index;
                    }
    // By hand: 77 = ((((1 * 3 + 1) * 2 + 1) * 4 + 2) * 2 + 1).
    EXPECT_EQ(matrvo::cli::job_coords(axes, 77), (JobCoords{1, 1, 1, {1, 2}}));
}

TEST(SweepJobs, ShardsTakeEveryNthJobAndRefuseBadSlices) {
    const auto s = matrvo::cli::parse_shard("2/3");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 3u);
    EXPECT_TRUE(s.holds(1));
    EXPECT_TRUE(s.holds(4));
    EXPECT_FALSE(s.holds(2));
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/2x", ""})
        EXPECT_THROW(matrvo::cli::parse_shard(bad), matrvo::InputError) << bad;
    EXPECT_EQ(matrvo::cli::job_file_name(17), "000017.json");
    EXPECT_EQ(matrvo::cli::csv_field("a,\"b\""), "\"a,\"\"b\"\"\"");
}

TEST(CmdSweep, TheUnionOfTheShardsIsTheUnshardedRunRowForRow) {
    const fs::path spec = write_spec("spec.json", small_spec());
    const fs::path tmp = MATRVO_TEST_TMP;
    const Result whole =
        sandbox("sweep " + spec.string() + " --out " + fresh("whole").string() + " --jobs 2");
    ASSERT_EQ(whole.code, 0) << whole.err;
    const auto all = csv_rows(tmp / "whole");
    ASSERT_EQ(all.size(), 12u);
    std::map<int, std::string> united;
    for (int i = 1; i <= 3; ++i) {
        const fs::path dir = fresh("shard" + std::to_string(i));
        const Result r = sandbox("sweep " + spec.string() + " --out " + dir.string() + " --shard " +
                                 std::to_string(i) + "/3");
        ASSERT_EQ(r.code, 0) << r.err;
        const auto rows = csv_rows(dir);
        EXPECT_EQ(rows.size(), 4u);
        for (const auto& [job, row] : rows) {
            EXPECT_EQ(job % 3, i - 1) << "shard " << i << " ran job " << job;
            EXPECT_TRUE(united.emplace(job, row).second) << "job " << job << " in two shards";
        }
    }
    EXPECT_EQ(united, all);
    // The parameter reached the runs: the two horizons give different trajectories.
    EXPECT_NE(all.at(0), all.at(2));
}

pid_t spawn_sweep(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> argv{kExe, "sweep"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, kExe.c_str(), &fa, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
}

struct FileId {
    ino_t inode;
    timespec mtime;
    std::string bytes;
};

TEST(CmdSweep, AKilledSweepResumesWithoutRedoingOrLosingJobs) {
    const fs::path spec = write_spec("spec.json", small_spec());
    const fs::path dir = fresh("killed");
    const pid_t pid = spawn_sweep({spec.string(), "--out", dir.string(), "--jobs", "1"},
                                  fs::path(MATRVO_TEST_TMP) / "first.txt");
    ASSERT_GT(pid, 0);
    // Kill it once three jobs are on disk (a few tenths of a second each).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline &&
           (!fs::exists(dir / "jobs") || job_files(dir).size() < 3))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
    const auto before = job_files(dir);
    ASSERT_GE(before.size(), 3u);
    ASSERT_LT(before.size(), 12u) << "every job finished before the kill";
    std::map<std::string, FileId> ids;
    for (const auto& f : before) {
        struct stat st {};
        ASSERT_EQ(stat((dir / "jobs" / f).c_str(), &st), 0);
        ids[f] = {st.st_ino, st.st_mtim, slurp(dir / "jobs" / f)};
    }

    const Result again = sandbox("sweep " + spec.string() + " --out " + dir.string() + " --jobs 2");
    ASSERT_EQ(again.code, 0) << again.err;
    const std::string ran = "ran " + std::to_string(12 - before.size()) + " ";
    const std::string skipped = "skipped " + std::to_string(before.size()) + " finished";
    EXPECT_NE(again.out.find(ran), std::string::npos) << again.out;
    EXPECT_NE(again.out.find(skipped), std::string::npos) << again.out;
    for (const auto& [f, id] : ids) {
        struct stat st {};
        ASSERT_EQ(stat((dir / "jobs" / f).c_str(), &st), 0);
        EXPECT_EQ(st.st_ino, id.inode) << f << " was rewritten";
        EXPECT_EQ(st.st_mtim.tv_sec, id.mtime.tv_sec) << f;
        EXPECT_EQ(st.st_mtim.tv_nsec, id.mtime.tv_nsec) << f;
        EXPECT_EQ(slurp(dir / "jobs" / f), id.bytes) << f;
    }
    EXPECT_EQ(job_files(dir).size(), 12u);

    // The same rows as a sweep that was never interrupted.
    const fs::path clean = fresh("clean");
    ASSERT_EQ(sandbox("sweep " + spec.string() + " --out " + clean.string() + " --jobs 2").code, 0);
    EXPECT_EQ(csv_rows(dir), csv_rows(clean));

    // A third run has nothing left to do.
    const Result third = sandbox("sweep " + spec.string() + " --out " + dir.string());
    EXPECT_NE(third.out.find("ran 0 "), std::string::npos) << third.out;
}

TEST(CmdSweep, APartialJobFileIsRunAgain) {
    json s = small_spec();
    s["seeds"] = {1};
    const fs::path spec = write_spec("spec.json", s);
    const fs::path dir = fresh("out");
    ASSERT_EQ(sandbox("sweep " + spec.string() + " --out " + dir.string()).code, 0);
    const auto rows = csv_rows(dir);
    ASSERT_EQ(rows.size(), 4u);
    const fs::path victim = dir / "jobs" / "000002.json";
    const std::string whole = slurp(victim);
    std::ofstream(victim, std::ios::trunc) << whole.substr(0, whole.size() / 2);
    const Result r = sandbox("sweep " + spec.string() + " --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ran 1 (1 of them redone"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("skipped 3 finished"), std::string::npos) << r.out;
    EXPECT_EQ(csv_rows(dir), rows);
}

TEST(CmdSweep, ARowHoldsWhatRunAndAuditReportForTheSameJob) {
    const fs::path scenario = write_spec("ring6.json", ring_scenario("ring6"));
    const fs::path spec = write_spec(
        "spec.json", {{"scenarios", {scenario.string()}}, {"methods", {"orca"}}, {"steps", 40}});
    const fs::path dir = fresh("out");
    ASSERT_EQ(sandbox("sweep " + spec.string() + " --out " + dir.string()).code, 0);
    const json job = json::parse(slurp(dir / "jobs" / "000000.json"));

    const Result run = sandbox("run " + scenario.string() + " --method orca --steps 40 --json");
    ASSERT_EQ(run.code, 0);
    const json r = json::parse(run.out);
    for (const char* k :
         {"agents", "steps", "reached_goal", "exact_collision_pairs", "exact_collision_ticks",
          "skin_contact_ticks", "trajectory_hash", "liveness"})
        EXPECT_EQ(job["run"][k], r[k]) << k;

    const Result audit = sandbox("audit " + scenario.string() + " --methods orca --steps " +
                                 job["run"]["steps"].dump() + " --json");
    ASSERT_EQ(audit.code, 0);
    std::size_t predicted = 0;
    const json audit_rows = json::parse(audit.out)["rows"];
    for (const json& row : audit_rows) {
        const json& mine = job["audit"][row["representation"].get<std::string>()];
        for (const char* k : {"checked", "predicted", "false_positives", "false_negatives",
                              "overlaps", "overlap_false_positives"})
            EXPECT_EQ(mine[k], row[k]) << row["representation"] << " " << k;
        predicted += row["predicted"].get<std::size_t>();
    }
    EXPECT_GT(predicted, 0u);  // the comparison saw some predictions
}

TEST(CmdSweep, BadSpecsNameTheFieldAndExitWith2) {
    const fs::path hallway = fs::path(MATRVO_ASSETS_DIR) / "scenarios" / "hallway.json";
    const json good{{"scenarios", {hallway.string()}}, {"methods", {"orca"}}};
    struct Case {
        std::string what, field;
        json spec;
    };
    std::vector<Case> cases;
    const auto with = [&](const std::string& key, json v) {
        json s = good;
        s[key] = std::move(v);
        return s;
    };
    cases.push_back({"unknown key", "/colour", with("colour", "red")});
    cases.push_back({"bad method", "/methods/1", with("methods", {"orca", "rvo2"})});
    cases.push_back({"empty list", "/seeds", with("seeds", json::array())});
    cases.push_back({"negative seed", "/seeds/0", with("seeds", {-1})});
    cases.push_back({"duplicate", "/methods/1", with("methods", {"orca", "orca"})});
    cases.push_back({"bad value", "/params/tau/1", with("params", {{"tau", {2, -1}}})});
    cases.push_back({"unknown param", "/params/speed", with("params", {{"speed", {1}}})});
    cases.push_back({"empty values", "/params/tau", with("params", {{"tau", json::array()}})});
    cases.push_back(
        {"missing file", "/scenarios/1", with("scenarios", {hallway.string(), "nope.json"})});
    cases.push_back({"zero steps", "/steps", with("steps", 0)});
    json no_methods = good;
    no_methods.erase("methods");
    cases.push_back({"missing methods", "/methods", no_methods});
    for (const Case& c : cases) {
        const fs::path spec = write_spec("bad.json", c.spec);
        const fs::path dir = fresh("never");
        const Result r = sandbox("sweep " + spec.string() + " --out " + dir.string());
        EXPECT_EQ(r.code, 2) << c.what;
        EXPECT_NE(r.err.find("bad.json: " + c.field + ":"), std::string::npos)
            << c.what << ": " << r.err;
        EXPECT_FALSE(fs::exists(dir)) << c.what << ": nothing is written for a bad spec";
    }
    const fs::path spec = write_spec("good.json", good);
    const Result shard = sandbox("sweep " + spec.string() + " --out x --shard 4/3");
    EXPECT_EQ(shard.code, 2);
    EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
}

TEST(CmdSweep, AnotherSpecIntoTheSameDirectoryIsRefused) {
    json s = small_spec();
    s["seeds"] = {1};
    s["methods"] = {"orca"};
    const fs::path dir = fresh("out");
    const fs::path first = write_spec("first.json", s);
    ASSERT_EQ(sandbox("sweep " + first.string() + " --out " + dir.string()).code, 0);
    const std::string csv = slurp(dir / "results.csv");
    const auto files = job_files(dir);
    s["seeds"] = {1, 2};
    const fs::path second = write_spec("second.json", s);
    const Result r = sandbox("sweep " + second.string() + " --out " + dir.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("different spec (spec/seeds differs)"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "results.csv"), csv);
    EXPECT_EQ(job_files(dir), files);
    // The same spec written differently (key order, spacing) is the same sweep.
    s["seeds"] = {1};
    std::ofstream(first, std::ios::trunc) << s.dump();
    EXPECT_EQ(sandbox("sweep " + first.string() + " --out " + dir.string()).code, 0);
}

}  // namespace
