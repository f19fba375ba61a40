// sandbox: the MATRVO Sandbox command line. Each subcommand lives in its own file and registers
// itself (see command.hpp).
#include <exception>
#include <iostream>

#include "command.hpp"
#include "matrvo/input_error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"MATRVO Sandbox: reciprocal collision avoidance between heterogeneous agents"};
    app.require_subcommand(1);
    for (auto& reg : matrvo::cli::registrars()) reg(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    } catch (const matrvo::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return matrvo::cli::exit_code();
}
