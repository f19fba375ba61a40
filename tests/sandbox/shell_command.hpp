// Runs a shell command line for the CLI tests: its exit code and everything it wrote to stdout.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace matrvo::test {

struct CommandOutput {
    int code = -1;  // the exit code; -1 when the command could not start or was killed
    std::string out;
};

inline CommandOutput run_shell(const std::string& command_line) {
    CommandOutput r;
    FILE* p = popen(command_line.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace matrvo::test
