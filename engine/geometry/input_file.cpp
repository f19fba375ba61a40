#include "geometry/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"

namespace matrvo {

std::string read_input_file(const std::filesystem::path& file) {
    namespace fs = std::filesystem;
    const std::string name = file.string();
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (!fs::exists(st)) throw InputError(name, "", "file not found");
    if (fs::is_directory(st)) throw InputError(name, "", "is a directory, not a file");
    // A FIFO would block the read and a device would never end: only regular files are input.
    if (!fs::is_regular_file(st)) throw InputError(name, "", "not a regular file");
    const std::uintmax_t bytes = fs::file_size(file, ec);
    if (!ec && bytes > limits::kMaxInputFileBytes)
        throw InputError(name, "",
                         "file too large (" + std::to_string(bytes) + " bytes; the limit is " +
                             std::to_string(limits::kMaxInputFileBytes) + ")");
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw InputError(name, "",
                         std::string("cannot open file for reading: ") + std::strerror(err));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(name, "", "read error");
    return text.str();
}

}  // namespace matrvo
