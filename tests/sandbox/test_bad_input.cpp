// Bad input through the built `sandbox` executable: input paths that are not regular files, and
// numeric options out of range, not numbers, NaN, infinite or past an integer's range. Every one
// exits with 2 and a message naming the path or the option, before any work is done.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include "sandbox/shell_command.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kScenario =
    (fs::path(MATRVO_ASSETS_DIR) / "scenarios" / "antipodal_bicycle.json").string();
const std::string kShape = (fs::path(MATRVO_ASSETS_DIR) / "shapes" / "sedan.json").string();

struct Result {
    int code = -1;
    std::string out, err;
};

// Runs the sandbox with `args` (stdin from /dev/null); captures stdout and stderr.
Result sandbox(const std::string& args) {
    const fs::path err = fs::path(MATRVO_TEST_TMP) / "stderr.txt";
    const std::string cmd = std::string("\"") + MATRVO_SANDBOX_EXE + "\" " + args +
                            " </dev/null 2>\"" + err.string() + "\"";
    const matrvo::test::CommandOutput o = matrvo::test::run_shell(cmd);
    Result r;
    r.code = o.code;
    r.out = o.out;
    std::ifstream in(err);
    r.err.assign(std::istreambuf_iterator<char>(in), {});
    return r;
}

bool has_subcommand(const std::string& name) {
    return sandbox(name + " --help").code == 0;
}

void expect_refused(const std::string& args, const std::string& named) {
    const Result r = sandbox(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << "\nstderr: " << r.err;
}

fs::path empty_dir() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "no_shapes_here";
    fs::create_directories(d);
    return d;
}

fs::path fifo() {
    const fs::path f = fs::path(MATRVO_TEST_TMP) / "pipe.json";
    fs::remove(f);
    if (mkfifo(f.c_str(), 0600) != 0) ADD_FAILURE() << "mkfifo failed";
    return f;
}

TEST(BadInput, CtmatDirectoryWithoutShapesIsAnError) {
    const fs::path d = empty_dir();
    const Result r = sandbox("ctmat " + d.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find(d.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("without shape files"), std::string::npos) << r.err;
    // A good file beside it is still processed (one row), the exit code still says 2.
    const Result both = sandbox("ctmat " + d.string() + " " + kShape + " --json");
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.out.find("\"sedan\""), std::string::npos) << both.out;
}

TEST(BadInput, CtmatNonRegularFilesAreErrors) {
    expect_refused("ctmat " + fifo().string(), "not a regular file");  // would block on a read
    expect_refused("ctmat /dev/null", "/dev/null: not a regular file");
    const fs::path sub = empty_dir() / "inner.json";  // a directory named like a shape file
    fs::create_directories(sub);
    expect_refused("ctmat " + empty_dir().string(), "inner.json: is a directory");
}

TEST(BadInput, ScenarioPathsThatAreNotRegularFiles) {
    const std::string dir = empty_dir().string();
    for (const std::string& cmd : {std::string("run"), std::string("audit")}) {
        expect_refused(cmd + " " + dir, dir + ": is a directory");
        expect_refused(cmd + " " + fifo().string(), "pipe.json: not a regular file");
        expect_refused(cmd + " /dev/zero", "/dev/zero: not a regular file");  // would never end
    }
    if (has_subcommand("shot")) {
        expect_refused("shot " + dir + " --out " + (fs::path(MATRVO_TEST_TMP) / "s.png").string(),
                       dir + ": is a directory");
    }
    if (has_subcommand("edit")) {
        expect_refused("edit " + dir + " --headless --out " + std::string(MATRVO_TEST_TMP),
                       dir + ": is a directory");
        expect_refused("edit " + kScenario + " --headless --script " + dir + " --out " +
                           std::string(MATRVO_TEST_TMP),
                       dir + ": is a directory");
    }
}

// The values that slip through CLI11's own conversions, for an option that takes an integer.
const std::vector<std::string> kBadIntegers = {"-1",  "1e400", "nan", "inf", "99999999999999999999",
                                               "1.5", "3x",    "0x10"};

TEST(BadInput, StepsOfRunAndAudit) {
    for (const std::string& cmd : {std::string("run"), std::string("audit")}) {
        // 0 and negative counts are refused, not read as "the whole duration".
        for (const std::string& v : {std::string("0"), std::string("-0"), std::string("-3")})
            expect_refused(cmd + " " + kScenario + " --steps " + v, "--steps");
        for (const std::string& v : kBadIntegers)
            expect_refused(cmd + " " + kScenario + " --steps " + v, "--steps");
        expect_refused(cmd + " " + kScenario + " --steps 10000001", "--steps");
        expect_refused(cmd + " " + kScenario + " --threads 100000", "--threads");
        expect_refused(cmd + " " + kScenario + " --threads 0", "--threads");
    }
    // The smallest accepted value runs exactly that many ticks.
    const Result one = sandbox("run " + kScenario + " --steps 1 --json");
    EXPECT_EQ(one.code, 0) << one.err;
    EXPECT_NE(one.out.find("\"steps\": 1,"), std::string::npos) << one.out;
}

TEST(BadInput, RunSeedAndFrames) {
    for (const std::string& v : {std::string("-1"), std::string("18446744073709551616"),
                                 std::string("1e3"), std::string("nan")})
        expect_refused("run " + kScenario + " --steps 1 --seed " + v, "--seed");
    EXPECT_EQ(sandbox("run " + kScenario + " --steps 1 --seed 18446744073709551615").code, 0);
    expect_refused("run " + kScenario + " --every 0", "--every");
    expect_refused("run " + kScenario + " --every 99999999999999999999", "--every");
    for (const std::string& v : {std::string("yes"), std::string("1"), std::string("ON")})
        expect_refused("run " + kScenario + " --steps 1 --liveness " + v, "--liveness");
    // The two accepted values reach the run (the scenario's own setting is overridden).
    for (const std::string& v : {std::string("on"), std::string("off")}) {
        const Result r = sandbox("run " + kScenario + " --steps 1 --json --liveness " + v);
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.out.find("\"liveness_layer\": " + std::string(v == "on" ? "true" : "false")),
                  std::string::npos)
            << r.out;
    }
}

TEST(BadInput, BenchOptions) {
    expect_refused("bench --steps 0", "--steps");
    expect_refused("bench --steps -1", "--steps");
    expect_refused("bench --agents 100000", "--agents");
    expect_refused("bench --agents 10,99999999999999999999", "--agents");
    expect_refused("bench --agents 10,-5", "--agents");
    expect_refused("bench --threads 100000", "--threads");
    expect_refused("bench --tuples -1", "--tuples");
    expect_refused("bench --tuples 1001", "--tuples");
    expect_refused("bench --horizon-backoff 1000", "--horizon-backoff");
    for (const std::string& v : {std::string("nan"), std::string("inf"), std::string("1e400"),
                                 std::string("-0"), std::string("0"), std::string("2")})
        expect_refused("bench --dt " + v, "--dt");
}

TEST(BadInput, CtmatOptions) {
    for (const std::string& v : {std::string("nan"), std::string("inf"), std::string("1e400"),
                                 std::string("-0"), std::string("0"), std::string("-1")})
        expect_refused("ctmat " + kShape + " --phi " + v, "--phi");
    expect_refused("ctmat " + kShape + " --max-tuples 99999999999999999999", "--max-tuples");
    expect_refused("ctmat " + kShape + " --max-tuples -1", "--max-tuples");
    // A spacing of 1e-300 m would ask for 1e301 boundary samples.
    for (const std::string& v :
         {std::string("1e-300"), std::string("nan"), std::string("-0.1"), std::string("1e400")})
        expect_refused("ctmat " + kShape + " --spacing " + v, "--spacing");
    EXPECT_EQ(sandbox("ctmat " + kShape + " --spacing 0 --phi 1e-3").code, 0);
}

TEST(BadInput, ShotAndEditOptions) {
    if (!has_subcommand("shot")) GTEST_SKIP() << "no front end in this build";
    const std::string out = (fs::path(MATRVO_TEST_TMP) / "shot.png").string();
    const std::string shot = "shot " + kScenario + " --out " + out;
    for (const std::string& v : kBadIntegers) expect_refused(shot + " --step " + v, "--step");
    expect_refused(shot + " --repeat 0", "--repeat");
    expect_refused(shot + " --threads 100000", "--threads");
    expect_refused(shot + " --size 99999999999999999999x720", "--size");
    expect_refused(shot + " --size -1280x720", "--size");
    EXPECT_FALSE(fs::exists(out));
    const std::string edit =
        "edit " + kScenario + " --headless --out " + std::string(MATRVO_TEST_TMP);
    expect_refused(edit + " --threads 0", "--threads");
    expect_refused(edit + " --live-frames -1", "--live-frames");
}

}  // namespace
