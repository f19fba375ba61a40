// `sandbox soak`: the memory verdict as pure functions (statm parsing, growth bound, checkpoints)
// and the command's report on tiny runs (fields present, memory figures plausible, bad input).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include "sandbox/shell_command.hpp"

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/soak_check.hpp"

namespace {

using matrvo::cli::MemorySample;

TEST(SoakCheck, ResidentSetIsTheSecondStatmFieldInPages) {
    EXPECT_EQ(matrvo::cli::statm_resident_bytes("1000 25 3 10 0 400 0\n", 4096), 25 * 4096LL);
    EXPECT_EQ(matrvo::cli::statm_resident_bytes("7 0", 4096), 0LL);
    EXPECT_FALSE(matrvo::cli::statm_resident_bytes("", 4096));
    EXPECT_FALSE(matrvo::cli::statm_resident_bytes("1000", 4096));
    EXPECT_FALSE(matrvo::cli::statm_resident_bytes("1000 x", 4096));
    EXPECT_FALSE(matrvo::cli::statm_resident_bytes("1000 -5", 4096));
    EXPECT_FALSE(matrvo::cli::statm_resident_bytes("1000 25", 0));
}

TEST(SoakCheck, GrowthIsTheLargerOfResidentAndPeakGrowthAndIsBoundedInclusively) {
    const MemorySample a{200, 70'000'000, 72'000'000};
    // Resident grows by 3 MB, the peak by 1 MB: 3 MB.
    const MemorySample b{2000, 73'000'000, 73'000'000};
    EXPECT_EQ(matrvo::cli::memory_growth_bytes(a, b), 3'000'000);
    EXPECT_TRUE(matrvo::cli::memory_growth_ok(a, b, 3'000'000));
    EXPECT_FALSE(matrvo::cli::memory_growth_ok(a, b, 2'999'999));
    // Resident falls back, the peak grew by 9 MB (a transient spike): 9 MB.
    const MemorySample c{2000, 65'000'000, 81'000'000};
    EXPECT_EQ(matrvo::cli::memory_growth_bytes(a, c), 9'000'000);
    EXPECT_FALSE(matrvo::cli::memory_growth_ok(a, c, 8'000'000));
    // Both fall (memory returned to the system): negative growth passes a zero bound.
    const MemorySample d{2000, 60'000'000, 72'000'000};
    EXPECT_EQ(matrvo::cli::memory_growth_bytes(a, d), 0);
    EXPECT_TRUE(matrvo::cli::memory_growth_ok(a, d, 0));
}

TEST(SoakCheck, CheckpointsAreClampedToTheRun) {
    auto cp = matrvo::cli::soak_checkpoints(200, 2000);
    EXPECT_EQ(cp.first, 200);
    EXPECT_EQ(cp.last, 2000);
    cp = matrvo::cli::soak_checkpoints(200, 50);
    EXPECT_EQ(cp.first, 50);
    EXPECT_EQ(cp.last, 50);
    cp = matrvo::cli::soak_checkpoints(-3, 10);
    EXPECT_EQ(cp.first, 0);
}

struct Result {
    int code = -1;
    std::string out;
};

Result sandbox(const std::string& args) {
    const std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" " + args + " 2>/dev/null";
    const matrvo::test::CommandOutput o = matrvo::test::run_shell(cmd);
    Result r;
    r.code = o.code;
    r.out = o.out;
    return r;
}

void expect_plausible_checkpoints(const nlohmann::json& j, std::vector<long> steps) {
    ASSERT_TRUE(j.contains("checkpoints"));
    ASSERT_EQ(j["checkpoints"].size(), steps.size()) << j.dump(2);
    long long prev_peak = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const auto& c = j["checkpoints"][k];
        EXPECT_EQ(c["step"].get<long>(), steps[k]);
        const long long rss = c["rss_bytes"].get<long long>();
        const long long peak = c["max_rss_bytes"].get<long long>();
        // A process holding the shape library and the simulation is more than 1 MB and far less
        // than 4 GB; the peak is not below the current resident set (up to the kernel's
        // per-thread batching of its counters, 64 pages a thread) nor below an earlier peak.
        EXPECT_GT(rss, 1'000'000);
        EXPECT_LT(rss, 4'000'000'000LL);
        EXPECT_GE(peak, rss - 1'000'000);
        EXPECT_GE(peak, prev_peak);
        prev_peak = peak;
    }
}

TEST(CmdSoak, TinySteeringSoakReportsBothCheckpointsAndNoNaN) {
    const Result r = sandbox("soak --agents 24 --steps 30 --checkpoint 10 --threads 2 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["agents"].get<int>(), 24);
    EXPECT_EQ(j["steps"].get<int>(), 30);
    EXPECT_EQ(j["threads"].get<int>(), 2);
    EXPECT_FALSE(j["non_finite"].get<bool>());
    EXPECT_TRUE(j["first_non_finite_step"].is_null());
    expect_plausible_checkpoints(j, {10, 30});
    const auto& c = j["checkpoints"];
    const long long growth =
        std::max(c[1]["rss_bytes"].get<long long>() - c[0]["rss_bytes"].get<long long>(),
                 c[1]["max_rss_bytes"].get<long long>() - c[0]["max_rss_bytes"].get<long long>());
    EXPECT_EQ(j["growth_bytes"].get<long long>(), growth);
    EXPECT_EQ(j["max_growth_bytes"].get<long long>(), 8'000'000);
    EXPECT_EQ(j["memory_ok"].get<bool>(), growth <= 8'000'000);
    EXPECT_TRUE(j["ok"].get<bool>());
}

TEST(CmdSoak, ScenarioSoakRunsTheWorldToTheEndOfItsDuration) {
    // hallway: 2 agents, 90 s at 0.1 s = 900 ticks.
    const Result r = sandbox(std::string("soak --scenario ") + MATRVO_ASSETS_DIR +
                             "/scenarios/hallway.json --checkpoint 100 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["agents"].get<int>(), 2);
    EXPECT_EQ(j["steps"].get<int>(), 900);
    EXPECT_FALSE(j["non_finite"].get<bool>());
    expect_plausible_checkpoints(j, {100, 900});
}

TEST(CmdSoak, BadOptionsAreRefusedWithExitTwo) {
    EXPECT_EQ(sandbox("soak --agents 0").code, 2);
    EXPECT_EQ(sandbox("soak --steps 0").code, 2);
    EXPECT_EQ(sandbox("soak --threads 0").code, 2);
    EXPECT_EQ(sandbox("soak --scene spiral --steps 1").code, 2);
    EXPECT_EQ(sandbox("soak --method nope --steps 1").code, 2);
    EXPECT_EQ(sandbox("soak --max-growth-mb -1").code, 2);
    EXPECT_EQ(sandbox("soak --scenario /nonexistent.json").code, 2);
}

}  // namespace
