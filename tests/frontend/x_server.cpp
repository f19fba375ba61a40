#include "frontend/x_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace matrvo::testx {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<std::string> missing_programs(const std::vector<std::string>& names,
                                          const char* path_env) {
    std::vector<std::string> dirs;
    std::stringstream ss(path_env ? path_env : "");
    for (std::string d; std::getline(ss, d, ':');) dirs.push_back(d.empty() ? "." : d);
    std::vector<std::string> missing;
    for (const std::string& n : names) {
        bool found = false;
        if (n.find('/') != std::string::npos) {
            found = ::access(n.c_str(), X_OK) == 0 && fs::is_regular_file(n);
        } else {
            for (const std::string& d : dirs) {
                const fs::path p = fs::path(d) / n;
                std::error_code ec;
                if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) {
                    found = true;
                    break;
                }
            }
        }
        if (!found) missing.push_back(n);
    }
    return missing;
}

bool programs_required(const char* ci_env) {
    return ci_env && std::string(ci_env) == "1";
}

std::string describe_missing(const std::vector<std::string>& missing) {
    std::string s;
    for (const std::string& m : missing) s += (s.empty() ? "" : ", ") + m;
    return s;
}

bool poll_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                std::chrono::milliseconds every) {
    const auto end = Clock::now() + timeout;
    while (true) {
        if (done()) return true;
        if (Clock::now() >= end) return false;
        std::this_thread::sleep_for(every);
    }
}

Child::Child(const std::string& command, const std::vector<std::string>& env, const fs::path& log) {
    const std::string shell = "exec " + command;
    // The child's environment, built before fork (no allocation between fork and exec).
    std::vector<std::string> vars = env;
    auto overridden = [&](const char* e) {
        for (const std::string& kv : env)
            if (const auto eq = kv.find('='); std::strncmp(e, kv.c_str(), eq + 1) == 0) return true;
        return false;
    };
    for (char** e = environ; *e; ++e)
        if (!overridden(*e)) vars.emplace_back(*e);
    std::vector<char*> envp;
    for (std::string& v : vars) envp.push_back(v.data());
    envp.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::close(fd);
        }
        ::execle("/bin/sh", "sh", "-c", shell.c_str(), static_cast<char*>(nullptr), envp.data());
        ::_exit(127);
    }
}

Child::~Child() {
    if (pid_ > 0 && !reaped_) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status_, 0);
    }
}

bool Child::running() {
    if (pid_ <= 0 || reaped_) return false;
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    return !reaped_;
}

std::optional<int> Child::wait(std::chrono::milliseconds timeout) {
    poll_until([&] { return !running(); }, timeout, std::chrono::milliseconds(50));
    if (!reaped_ || !WIFEXITED(status_)) return std::nullopt;
    return WEXITSTATUS(status_);
}

XServer::XServer(std::chrono::milliseconds timeout) {
    int fds[2];
    if (::pipe(fds) != 0) {
        error_ = "pipe failed";
        return;
    }
    pid_ = ::fork();
    if (pid_ == 0) {
        ::close(fds[0]);
        const int null = ::open("/dev/null", O_WRONLY);
        if (null >= 0) {
            ::dup2(null, 1);
            ::dup2(null, 2);
        }
        const std::string fd = std::to_string(fds[1]);
        ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
                 "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(fds[1]);
    // The server writes its display number and a newline once it accepts connections.
    std::string got;
    const auto end = Clock::now() + timeout;
    while (got.find('\n') == std::string::npos) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
        if (left.count() <= 0) break;
        pollfd p{fds[0], POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
        std::array<char, 32> buf;
        const ssize_t n = ::read(fds[0], buf.data(), buf.size());
        if (n <= 0) break;
        got.append(buf.data(), static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    if (got.find('\n') == std::string::npos) {
        error_ = "Xvfb did not report a display within the timeout (got '" + got + "')";
        return;
    }
    display_ = std::atoi(got.c_str());
}

XServer::~XServer() {
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        int st = 0;
        if (!poll_until([&] { return ::waitpid(pid_, &st, WNOHANG) == pid_; },
                        std::chrono::seconds(5), std::chrono::milliseconds(20))) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &st, 0);
        }
    }
}

std::string XServer::display() const {
    std::string d(1, ':');  // appended, not ":" + ...: GCC 12 warns falsely (-Wrestrict) on that
    d += std::to_string(display_);
    return d;
}

ToolResult xdotool(const XServer& x, const std::string& args, std::chrono::seconds timeout) {
    const std::string cmd = "DISPLAY=" + x.display() + " timeout " +
                            std::to_string(timeout.count()) + " xdotool " + args + " 2>&1";
    ToolResult r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int st = ::pclose(p);
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace matrvo::testx
