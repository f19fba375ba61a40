#pragma once
// Subcommands register themselves with the CLI at static-initialisation time, so that each lives
// in its own file (cli/cmd_*.cpp, ui/cmd_*.cpp) and main.cpp never changes.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace matrvo::cli {

using Registrar = std::function<void(CLI::App& app)>;

inline std::vector<Registrar>& registrars() {
    static std::vector<Registrar> r;
    return r;
}

// Exit code that the running subcommand asks for (0 success, 1 failure, 2 bad input).
inline int& exit_code() {
    static int code = 0;
    return code;
}

struct Register {
    explicit Register(Registrar r) { registrars().push_back(std::move(r)); }
};

}  // namespace matrvo::cli
