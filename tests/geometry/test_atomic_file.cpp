// The one writer of user files: unique temporaries, refusal of targets that are not regular files,
// errno reasons, permissions, symbolic links, and removal of temporaries on SIGTERM.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
    const fs::path d = fs::path(MATRVO_TEST_TMP) / "atomic";
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void put(const fs::path& f, const std::string& text) {
    std::ofstream(f, std::ios::binary) << text;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator(dir)) s.insert(e.path().filename().string());
    return s;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(AtomicFile, ReplacesTheFileAndKeepsItsPermissions) {
    const fs::path d = scratch();
    const fs::path f = d / "out.txt";
    put(f, "old");
    ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
    write_file_atomically(f, "new text");
    EXPECT_EQ(slurp(f), "new text");
    struct stat st = {};
    ASSERT_EQ(::stat(f.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(names_in(d), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, ANewFileGetsTheUmaskPermissionsNotMkstemps) {
    const fs::path f = scratch() / "new.txt";
    const mode_t old = ::umask(027);
    write_file_atomically(f, "x");
    ::umask(old);
    struct stat st = {};
    ASSERT_EQ(::stat(f.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);  // 0666 & ~027; mkstemp alone gives 0600
}

// Files that look like the temporaries of older versions (fixed suffixes) belong to the user.
TEST(AtomicFile, TheUsersOwnFilesWithTemporaryLikeNamesAreNeverTouched) {
    const fs::path d = scratch();
    const fs::path f = d / "X.csv";
    const std::set<std::string> theirs = {"X.csv.tmp-record", "X.csv.tmp", "X.csv.tmp-save",
                                          "X.csv.tmp-XXXXXX", ".X.csv.tmp0"};
    for (const auto& n : theirs) put(d / n, "user data " + n);
    put(f, "old");
    write_file_atomically(f, "new");
    EXPECT_EQ(slurp(f), "new");
    for (const auto& n : theirs) EXPECT_EQ(slurp(d / n), "user data " + n) << n;
    std::set<std::string> expected = theirs;
    expected.insert("X.csv");
    EXPECT_EQ(names_in(d), expected);  // nothing renamed away, nothing left behind
}

TEST(AtomicFile, TemporariesAreUniqueAndBesideTheTarget) {
    const fs::path d = scratch();
    const fs::path f = d / "out.csv";
    AtomicFile a(f), b(f);
    EXPECT_NE(a.temporary(), b.temporary());
    for (const AtomicFile* x : {&a, &b}) {
        EXPECT_EQ(x->temporary().parent_path(), d);
        const std::string n = x->temporary().filename().string();
        EXPECT_EQ(n.rfind("out.csv.tmp-", 0), 0u) << n;
        EXPECT_EQ(n.size(), std::string("out.csv.tmp-").size() + 6) << n;
        EXPECT_TRUE(fs::is_regular_file(x->temporary()));
    }
    EXPECT_FALSE(fs::exists(f));  // nothing at the target before commit()
    a.write("first");
    b.write("second");
    a.commit();
    EXPECT_EQ(slurp(f), "first");
    b.commit();
    EXPECT_EQ(slurp(f), "second");
    EXPECT_EQ(names_in(d), std::set<std::string>{"out.csv"});
}

TEST(AtomicFile, LargeWritesArriveWholeThroughTheBuffer) {
    const fs::path f = scratch() / "big.bin";
    std::string expected;
    {
        AtomicFile out(f);
        for (int i = 0; i < 5000; ++i) {  // small lines across many 64 KiB buffers
            const std::string line = std::to_string(i * 7919) + ",abc\n";
            out.write(line);
            expected += line;
        }
        const std::string block(200000, 'z');  // one block larger than the buffer
        out.write(block);
        expected += block;
        out.write("end\n");
        expected += "end\n";
        out.commit();
    }
    EXPECT_EQ(slurp(f), expected);
}

TEST(AtomicFile, DestroyedWithoutCommitItLeavesTheOldFileAndNoTemporary) {
    const fs::path d = scratch();
    const fs::path f = d / "keep.json";
    put(f, "the old file");
    {
        AtomicFile out(f);
        out.write("half of a new fi");
        EXPECT_TRUE(fs::exists(out.temporary()));
    }
    EXPECT_EQ(slurp(f), "the old file");
    EXPECT_EQ(names_in(d), std::set<std::string>{"keep.json"});
}

TEST(AtomicFile, RefusesADirectoryAndAFifoAndLeavesThemAlone) {
    const fs::path d = scratch();
    const fs::path dir = d / "dir.png";
    fs::create_directories(dir / "inner");
    EXPECT_NE(error_of([&] {
                  write_file_atomically(dir, "x", "--out");
              }).find("dir.png: --out: is a directory, not a regular file; refusing to replace it"),
              std::string::npos);
    EXPECT_TRUE(fs::is_directory(dir / "inner"));
    const fs::path fifo = d / "pipe.csv";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(error_of([&] { write_file_atomically(fifo, "x"); }).find("is a FIFO"),
              std::string::npos);
    EXPECT_NE(error_of([&] { check_output_path(fifo, "--record"); }).find("--record: is a FIFO"),
              std::string::npos);
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(names_in(d), (std::set<std::string>{"dir.png", "pipe.csv"}));
}

// A character device of our own (the same numbers as /dev/full): creating one needs CAP_MKNOD, so
// the test skips where it cannot, rather than risk the system's /dev/full.
TEST(AtomicFile, RefusesACharacterDevice) {
    const fs::path d = scratch();
    const fs::path dev = d / "full";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
        GTEST_SKIP() << "cannot create a device node here: " << std::strerror(errno);
    EXPECT_NE(error_of([&] {
                  write_file_atomically(dev, "x", "--out");
              }).find("is a character device, not a regular file"),
              std::string::npos);
    EXPECT_TRUE(fs::is_character_file(dev));
    EXPECT_EQ(names_in(d), std::set<std::string>{"full"});
}

TEST(AtomicFile, WritesThroughASymbolicLinkAndKeepsTheLink) {
    const fs::path d = scratch();
    fs::create_directories(d / "real");
    put(d / "real" / "scene.json", "old");
    fs::create_symlink("real/scene.json", d / "link.json");
    write_file_atomically(d / "link.json", "new");
    EXPECT_TRUE(fs::is_symlink(d / "link.json"));
    EXPECT_EQ(slurp(d / "real" / "scene.json"), "new");
    EXPECT_EQ(names_in(d / "real"), std::set<std::string>{"scene.json"});
    // A link to nothing is refused, not replaced by a file.
    fs::create_symlink("real/missing.json", d / "dangling.json");
    EXPECT_NE(error_of([&] {
                  write_file_atomically(d / "dangling.json", "x");
              }).find("symbolic link to a missing file"),
              std::string::npos);
    EXPECT_TRUE(fs::is_symlink(d / "dangling.json"));
    EXPECT_FALSE(fs::exists(d / "real" / "missing.json"));
}

TEST(AtomicFile, AFailedWriteReportsTheErrnoReason) {
    const fs::path d = scratch();
    const fs::path f = d / "full.csv";
    put(f, "old contents");
    // A full disk, simulated: no file may grow beyond 16 bytes (works for root too).
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit tiny = old;
    tiny.rlim_cur = 16;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tiny), 0);
    const std::string msg = error_of([&] { write_file_atomically(f, std::string(100, 'x')); });
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, SIG_DFL);
    EXPECT_NE(msg.find(std::string("cannot write: ") + std::strerror(EFBIG)), std::string::npos)
        << msg;
    EXPECT_EQ(msg.find("Success"), std::string::npos) << msg;
    EXPECT_EQ(slurp(f), "old contents");
    EXPECT_EQ(names_in(d), std::set<std::string>{"full.csv"});
}

TEST(AtomicFile, AFailedRenameReportsTheErrnoReason) {
    const fs::path d = scratch();
    const fs::path f = d / "out.txt";
    put(f, "old");
    AtomicFile out(f);
    out.write("new");
    fs::remove(out.temporary());  // the rename will find nothing to move
    const std::string msg = error_of([&] { out.commit(); });
    EXPECT_NE(msg.find(std::string("cannot replace the file: ") + std::strerror(ENOENT)),
              std::string::npos)
        << msg;
    EXPECT_EQ(slurp(f), "old");
}

TEST(AtomicFile, MissingDirectoryIsAClearError) {
    const fs::path f = scratch() / "no" / "such" / "out.txt";
    const std::string msg = error_of([&] { write_file_atomically(f, "x"); });
    EXPECT_NE(msg.find(std::strerror(ENOENT)), std::string::npos) << msg;
}

TEST(AtomicFile, ATargetThatBecameADirectoryIsRefusedAtCommit) {
    const fs::path d = scratch();
    const fs::path f = d / "late.txt";
    AtomicFile out(f);
    out.write("x");
    fs::create_directories(f / "inner");
    EXPECT_NE(error_of([&] { out.commit(); }).find("is a directory"), std::string::npos);
    EXPECT_TRUE(fs::is_directory(f / "inner"));
    EXPECT_EQ(names_in(d), std::set<std::string>{"late.txt"});
}

TEST(AtomicFile, SameFileComparesIdentityNotSpelling) {
    const fs::path d = scratch();
    fs::create_directories(d / "sub");
    put(d / "a.json", "a");
    put(d / "b.json", "a");
    fs::create_hard_link(d / "a.json", d / "hard.json");
    fs::create_symlink("a.json", d / "soft.json");
    EXPECT_TRUE(same_file(d / "a.json", d / "sub" / ".." / "a.json"));
    EXPECT_TRUE(same_file(d / "a.json", d / "hard.json"));
    EXPECT_TRUE(same_file(d / "soft.json", d / "a.json"));
    EXPECT_FALSE(same_file(d / "a.json", d / "b.json"));  // equal contents, different files
    EXPECT_FALSE(same_file(d / "a.json", d / "missing.json"));
    EXPECT_NE(error_of([&] {
                  refuse_overwriting(d / "hard.json", d / "a.json", "--out");
              }).find("--out: is the same file as the input"),
              std::string::npos);
    EXPECT_NO_THROW(refuse_overwriting(d / "new.png", d / "a.json", "--out"));
}

// The handler: a child writing a file is ended by SIGTERM; its temporary goes, the old file
// stays, and the child dies of the signal (the default action, re-raised).
TEST(AtomicFile, SigtermRemovesTheTemporaryAndEndsTheProcessAsTheSignalWould) {
    const fs::path d = scratch();
    const fs::path f = d / "traj.csv";
    put(f, "the old trajectory");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::close(ready[0]);
        AtomicFile out(f);
        out.write(std::string(100000, 'x'));  // past the buffer: on disk
        (void)!::write(ready[1], "r", 1);
        for (;;) ::pause();
    }
    ::close(ready[1]);
    char c = 0;
    ASSERT_EQ(::read(ready[0], &c, 1), 1);
    ::close(ready[0]);
    EXPECT_EQ(names_in(d).size(), 2u);  // the temporary exists while the child writes
    ::kill(child, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(slurp(f), "the old trajectory");
    EXPECT_EQ(names_in(d), std::set<std::string>{"traj.csv"});
}

// The handler is there only while a temporary is open: the program's signal dispositions are
// otherwise its own.
TEST(AtomicFile, TheSignalHandlerIsInstalledOnlyWhileATemporaryIsOpen) {
    const auto handler = [] {
        struct sigaction now = {};
        sigaction(SIGTERM, nullptr, &now);
        return now.sa_handler;
    };
    ASSERT_EQ(handler(), SIG_DFL);
    {
        AtomicFile out(scratch() / "x.txt");
        EXPECT_NE(handler(), SIG_DFL);
        out.commit();
        EXPECT_EQ(handler(), SIG_DFL);
    }
    std::signal(SIGTERM, SIG_IGN);  // a program that ignores SIGTERM keeps ignoring it
    {
        AtomicFile out(scratch() / "y.txt");
        EXPECT_EQ(handler(), SIG_IGN);
    }
    std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace matrvo
