#pragma once
// Test support for the editor in a real X window: a private Xvfb server, child processes with
// their own environment, xdotool (real X input through XTEST), and polling with deadlines.
//
// The external programs (Xvfb, xvfb-run, xdotool) are installed by setup.sh but are not build
// dependencies. A test that needs them starts with MATRVO_REQUIRE_PROGRAMS(...): it is skipped
// when one is missing, except in CI (MATRVO_CI=1), where a missing program fails the test, so
// that these tests can never be skipped silently there.
#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace matrvo::testx {

// The programs of `names` that are not executable files in any directory of `path_env` (a
// PATH-style list; names containing '/' are checked as paths).
std::vector<std::string> missing_programs(const std::vector<std::string>& names,
                                          const char* path_env);
// Whether missing programs fail rather than skip: `ci_env` is the value of MATRVO_CI (null if
// unset); "1" demands them.
bool programs_required(const char* ci_env);
// The message for missing programs ("Xvfb, xdotool"), empty when none is missing.
std::string describe_missing(const std::vector<std::string>& missing);

// Calls a function until it returns true or `timeout` passes (checking every `every`).
bool poll_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                std::chrono::milliseconds every = std::chrono::milliseconds(100));

// A child process: /bin/sh -c "exec COMMAND" with extra environment variables, stdout and stderr
// to `log`. The destructor kills it (SIGKILL) if it is still running.
class Child {
  public:
    Child(const std::string& command, const std::vector<std::string>& env,
          const std::filesystem::path& log);
    ~Child();
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    pid_t pid() const { return pid_; }
    // Waits up to `timeout` for the exit; the exit code, or nullopt if it is still running or
    // ended by a signal.
    std::optional<int> wait(std::chrono::milliseconds timeout);
    bool running();

  private:
    pid_t pid_ = -1;
    bool reaped_ = false;
    int status_ = 0;
};

// A private Xvfb (screen 1280x1024x24, no TCP). The server picks a free display number itself
// (-displayfd), so concurrent tests never race for one.
class XServer {
  public:
    explicit XServer(std::chrono::milliseconds timeout = std::chrono::seconds(20));
    ~XServer();
    XServer(const XServer&) = delete;
    XServer& operator=(const XServer&) = delete;
    bool ok() const { return display_ >= 0; }
    std::string display() const;  // ":N"
    const std::string& error() const { return error_; }

  private:
    pid_t pid_ = -1;
    int display_ = -1;
    std::string error_;
};

// Runs `xdotool ARGS` on `display` (at most `timeout`); its exit code and stdout.
struct ToolResult {
    int code = -1;
    std::string out;
};
ToolResult xdotool(const XServer& x, const std::string& args,
                   std::chrono::seconds timeout = std::chrono::seconds(20));

std::string slurp(const std::filesystem::path& f);

}  // namespace matrvo::testx

// Skip (or, with MATRVO_CI=1, fail) the current test when one of the programs is missing.
#define MATRVO_REQUIRE_PROGRAMS(...)                                                          \
    do {                                                                                      \
        const auto matrvo_missing_ =                                                          \
            ::matrvo::testx::missing_programs({__VA_ARGS__}, std::getenv("PATH"));            \
        if (!matrvo_missing_.empty()) {                                                       \
            const std::string matrvo_why_ =                                                   \
                "not installed: " + ::matrvo::testx::describe_missing(matrvo_missing_);       \
            if (::matrvo::testx::programs_required(std::getenv("MATRVO_CI")))                 \
                FAIL() << matrvo_why_ << " (MATRVO_CI=1 demands it; ./setup.sh installs it)"; \
            GTEST_SKIP() << matrvo_why_;                                                      \
        }                                                                                     \
    } while (0)
