// Nothing of the user's is lost: every command's outputs, driven through the built `sandbox`.
// An output that is an input is refused, as is one that is not a regular file; the user's own
// files beside a target are untouched; a `run --record` killed mid-write leaves the old file as
// it was; session saves stay inside --out and their failures go to stderr.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(MATRVO_ASSETS_DIR) / "scenarios";

fs::path scratch() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "outputs";
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator(dir)) s.insert(e.path().filename().string());
    return s;
}

// Starts the sandbox with `args`, stdout and stderr to files in `dir`; stdin is /dev/null.
pid_t spawn(const std::vector<std::string>& args, const fs::path& dir) {
    std::vector<std::string> all = {MATRVO_SANDBOX_EXE};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, (dir / "stdout.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, (dir / "stderr.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // Default signal actions, as a shell gives them (a test run in the background inherits an
    // ignored SIGINT otherwise).
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t dfl;
    sigemptyset(&dfl);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&dfl, sig);
    posix_spawnattr_setsigdefault(&attr, &dfl);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), environ) != 0) pid = -1;
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&fa);
    return pid;
}

struct Outcome {
    int code = -1;
    std::string out, err;
};

// Runs to the end; the logs live in `logs` (a directory apart from the one under test).
Outcome sandbox(const std::vector<std::string>& args, const fs::path& logs) {
    fs::create_directories(logs);
    Outcome r;
    const pid_t pid = spawn(args, logs);
    if (pid < 0) return r;
    int status = 0;
    waitpid(pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(logs / "stdout.txt");
    r.err = slurp(logs / "stderr.txt");
    return r;
}

fs::path copy_scenario(const fs::path& dir, const std::string& name = "antipodal_bicycle.json") {
    fs::copy_file(kScenarios / name, dir / name, fs::copy_options::overwrite_existing);
    return dir / name;
}

// ---- an output that is an input -------------------------------------------------------------

TEST(Outputs, ShotRefusesToReplaceItsScenario) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d / "sub");
    const fs::path s = copy_scenario(d);
    const std::string before = slurp(s);
    fs::create_hard_link(s, d / "alias.json");
    // The same file under three spellings: itself, a path through "..", a hard link.
    for (const fs::path& out : {s, d / "sub" / ".." / s.filename(), d / "alias.json"}) {
        const Outcome r =
            sandbox({"shot", s.string(), "--out", out.string()}, d.parent_path() / "log");
        EXPECT_EQ(r.code, 2) << out;
        EXPECT_NE(r.err.find("--out: is the same file as the input"), std::string::npos) << r.err;
        EXPECT_EQ(slurp(s), before);
    }
    EXPECT_EQ(names_in(d), (std::set<std::string>{"alias.json", "antipodal_bicycle.json", "sub"}));
}

TEST(Outputs, RecordRefusesTheScenarioUnderAnotherName) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d);
    const fs::path s = copy_scenario(d);
    const std::string before = slurp(s);
    fs::create_symlink(s.filename(), d / "link.csv");
    const Outcome r =
        sandbox({"run", s.string(), "--steps", "2", "--record", (d / "link.csv").string()},
                d.parent_path() / "log");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--record: is the same file as the input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(s), before);
}

TEST(Outputs, SessionRecordingMayNotReplaceTheScriptOrTheScenario) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d);
    const fs::path s = copy_scenario(d);
    const fs::path script = d / "script.json";
    std::ofstream(script) << R"({"events": [{"type": "wait", "frames": 1}]})";
    const std::string before = slurp(script);
    for (const fs::path& rec : {script, s}) {
        const Outcome r = sandbox({"edit", s.string(), "--headless", "--script", script.string(),
                                   "--out", d.string(), "--record-session", rec.string()},
                                  d.parent_path() / "log");
        EXPECT_EQ(r.code, 2) << rec;
        EXPECT_NE(r.err.find("--record-session: is the same file as the input"), std::string::npos)
            << r.err;
    }
    EXPECT_EQ(slurp(script), before);
}

// A shape file whose picture would be written over it (DIR/<name>.svg is the input itself).
TEST(Outputs, CtmatRefusesAPictureOverItsShapeFile) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d);
    const fs::path shape = d / "sedan.svg";  // JSON inside, named "sedan"
    fs::copy_file(fs::path(MATRVO_ASSETS_DIR) / "shapes" / "sedan.json", shape);
    const std::string before = slurp(shape);
    const Outcome r =
        sandbox({"ctmat", shape.string(), "--svg", d.string()}, d.parent_path() / "log");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--svg: is the same file as the input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(shape), before);
    EXPECT_EQ(names_in(d), std::set<std::string>{"sedan.svg"});
}

// ---- outputs that are not regular files -----------------------------------------------------

TEST(Outputs, AFifoOrADirectoryIsRefusedAndLeftAsItWas) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d / "dir.png" / "inner");
    const fs::path s = copy_scenario(d);
    const fs::path fifo = d / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const fs::path log = d.parent_path() / "log";
    Outcome r = sandbox({"shot", s.string(), "--out", fifo.string()}, log);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("pipe: --out: is a FIFO, not a regular file"), std::string::npos) << r.err;
    r = sandbox({"shot", s.string(), "--out", (d / "dir.png").string()}, log);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--out: is a directory"), std::string::npos) << r.err;
    r = sandbox({"run", s.string(), "--steps", "2", "--record", fifo.string()}, log);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--record: is a FIFO"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_TRUE(fs::is_directory(d / "dir.png" / "inner"));
    EXPECT_EQ(names_in(d), (std::set<std::string>{"antipodal_bicycle.json", "dir.png", "pipe"}));
}

// A device node like /dev/full, made here (the system's own would be at stake if the refusal
// ever broke). Needs CAP_MKNOD; skipped without it.
TEST(Outputs, ACharacterDeviceIsRefusedByShotAndRecord) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d);
    const fs::path s = copy_scenario(d);
    const fs::path dev = d / "full";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
        GTEST_SKIP() << "cannot create a device node here";
    const fs::path log = d.parent_path() / "log";
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"shot", s.string(), "--out", dev.string()},
             {"run", s.string(), "--steps", "2", "--record", dev.string()}}) {
        const Outcome r = sandbox(args, log);
        EXPECT_EQ(r.code, 2) << args[0];
        EXPECT_NE(r.err.find("is a character device, not a regular file"), std::string::npos)
            << r.err;
        EXPECT_TRUE(fs::is_character_file(dev));
    }
}

// ---- the user's own files beside the target ------------------------------------------------

TEST(Outputs, FilesNamedLikeTemporariesBesideTheTargetAreUntouched) {
    const fs::path d = scratch() / "w";
    fs::create_directories(d);
    const fs::path s = copy_scenario(d, "hallway.json");
    const std::set<std::string> theirs = {"X.csv.tmp-record", "X.csv.tmp", "X.png.tmp",
                                          "X.png.tmp-save"};
    for (const auto& n : theirs) std::ofstream(d / n) << "mine: " << n;
    std::ofstream(d / "X.csv") << "old trajectory";
    std::ofstream(d / "X.png") << "old picture";
    const fs::path log = d.parent_path() / "log";
    ASSERT_EQ(
        sandbox({"run", s.string(), "--steps", "3", "--record", (d / "X.csv").string()}, log).code,
        0);
    ASSERT_EQ(sandbox({"shot", s.string(), "--out", (d / "X.png").string(), "--size", "64x64",
                       "--no-panels"},
                      log)
                  .code,
              0);
    for (const auto& n : theirs) EXPECT_EQ(slurp(d / n), "mine: " + n) << n;
    EXPECT_EQ(slurp(d / "X.csv").rfind("tick,time,agent,", 0), 0u);
    EXPECT_EQ(slurp(d / "X.png").substr(1, 3), "PNG");
    std::set<std::string> expected = theirs;
    expected.insert({"X.csv", "X.png", "hallway.json"});
    EXPECT_EQ(names_in(d), expected);
}

// ---- a recording killed mid-write -----------------------------------------------------------

// Starts a long `run --record` over an existing file and waits until its temporary holds data.
struct KilledRecord {
    fs::path dir, file;
    std::string old;
    pid_t pid = -1;
    fs::path temporary;

    KilledRecord() : dir(scratch() / "w"), file(dir / "traj.csv") {
        fs::create_directories(dir);
        old = "tick,time,agent,shape,x,y,heading,vx,vy\n0,0,0,sedan,1,2,0,0,0\n";
        std::ofstream(file, std::ios::binary) << old;
        pid = spawn({"run", (kScenarios / "two_streams_500.json").string(), "--steps", "2000",
                     "--record", file.string()},
                    scratch_logs());
    }
    static fs::path scratch_logs() {
        const fs::path l = fs::path(MATRVO_TEST_TMP) / "outputs_logs";
        fs::create_directories(l);
        return l;
    }
    // True once the temporary beside the target is at least `bytes` long, within four minutes:
    // under ASan on a busy machine the child needed over a minute to build the shapes and write
    // its first ticks (it returns as soon as the data is there).
    bool wait_for_data(std::uintmax_t bytes) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(240);
        while (std::chrono::steady_clock::now() < until) {
            for (const auto& e : fs::directory_iterator(dir)) {
                const std::string n = e.path().filename().string();
                std::error_code ec;
                if (n.rfind("traj.csv.tmp-", 0) == 0 && fs::file_size(e.path(), ec) >= bytes) {
                    temporary = e.path();
                    return true;
                }
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return false;
    }
    // The child's wait status; a child that outlives the signal by 30 s is killed (and fails).
    int kill_and_wait(int sig) {
        ::kill(pid, sig);
        int status = 0;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (::waitpid(pid, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > until) {
                ::kill(pid, SIGKILL);
                ::waitpid(pid, &status, 0);
                pid = -1;
                return -1;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        pid = -1;
        return status;
    }
    ~KilledRecord() {
        if (pid > 0) {  // an assertion failed before the kill
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    }
};

TEST(Outputs, SigtermDuringRecordKeepsTheOldFileAndLeavesNoTemporary) {
    KilledRecord k;
    ASSERT_GT(k.pid, 0);
    ASSERT_TRUE(k.wait_for_data(64 * 1024)) << "the recording never started";
    const int status = k.kill_and_wait(SIGTERM);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_EQ(slurp(k.file), k.old);
    EXPECT_EQ(names_in(k.dir), std::set<std::string>{"traj.csv"});
}

TEST(Outputs, SigintDuringRecordKeepsTheOldFileAndLeavesNoTemporary) {
    KilledRecord k;
    ASSERT_GT(k.pid, 0);
    ASSERT_TRUE(k.wait_for_data(64 * 1024)) << "the recording never started";
    const int status = k.kill_and_wait(SIGINT);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
    EXPECT_EQ(slurp(k.file), k.old);
    EXPECT_EQ(names_in(k.dir), std::set<std::string>{"traj.csv"});
}

// SIGKILL cannot be caught: the old file is intact, and what is left is the documented
// `<name>.tmp-XXXXXX` temporary.
TEST(Outputs, SigkillDuringRecordKeepsTheOldFile) {
    KilledRecord k;
    ASSERT_GT(k.pid, 0);
    ASSERT_TRUE(k.wait_for_data(64 * 1024)) << "the recording never started";
    const int status = k.kill_and_wait(SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
    EXPECT_EQ(slurp(k.file), k.old);
    for (const auto& n : names_in(k.dir)) {
        if (n == "traj.csv") continue;
        EXPECT_EQ(n.size(), std::string("traj.csv.tmp-XXXXXX").size()) << n;
        EXPECT_EQ(n.rfind("traj.csv.tmp-", 0), 0u) << n;
    }
}

// ---- session saves -------------------------------------------------------------------------

struct Edit {
    fs::path dir, out, scenario, outside;
    Edit() : dir(scratch()), out(dir / "out"), outside(dir / "outside") {
        fs::create_directories(out);
        fs::create_directories(outside);
        scenario = copy_scenario(dir, "hallway.json");
    }
    Outcome play(const std::string& events) {
        const fs::path script = dir / "script.json";
        std::ofstream(script) << R"({"events": [)" << events << "]}";
        return sandbox({"edit", scenario.string(), "--headless", "--size", "640x400", "--script",
                        script.string(), "--out", out.string()},
                       dir / "log");
    }
};

TEST(Outputs, SessionSavePathsThatLeaveOutAreRefusedAtLoad) {
    Edit e;
    const std::string before = slurp(e.scenario);
    for (const std::string& p : std::vector<std::string>{"../outside/x.json", "sub/../../x.json",
                                                         (e.outside / "x.json").string()}) {
        const Outcome r = e.play(R"({"type": "save", "path": ")" + p + R"("})");
        EXPECT_EQ(r.code, 2) << p;
        EXPECT_NE(r.err.find("/events/0/path: '" + p + "' leaves the --out directory"),
                  std::string::npos)
            << r.err;
    }
    EXPECT_TRUE(fs::is_empty(e.outside));
    EXPECT_FALSE(fs::exists(e.dir / "x.json"));
    EXPECT_EQ(slurp(e.scenario), before);
}

TEST(Outputs, ASessionSaveThroughASymlinkOutOfOutIsRefused) {
    Edit e;
    fs::create_directory_symlink(e.outside, e.out / "escape");
    const Outcome r =
        e.play(R"({"type": "save", "path": "escape/x.json"}, {"type": "save", "path": "in.json"})");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("outside --out"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("outside --out"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_empty(e.outside));
    EXPECT_TRUE(fs::is_regular_file(e.out / "in.json"));  // a path inside --out is saved
}

TEST(Outputs, FailedSessionSavesGoToStderrWithTheReason) {
    Edit e;
    ASSERT_EQ(::mkfifo((e.out / "pipe.json").c_str(), 0600), 0);
    const Outcome r = e.play(R"({"type": "save", "path": "pipe.json"})");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("/events/0: save failed: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("pipe.json: is a FIFO, not a regular file"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("error"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("save failed"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_fifo(e.out / "pipe.json"));
}

}  // namespace
