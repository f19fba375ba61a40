#include "geometry/atomic_file.hpp"

#include <fstream>
#include <string>
#include <system_error>

#include "geometry/input_error.hpp"

namespace matrvo {

void write_file_atomically(const std::filesystem::path& file, std::string_view text,
                           std::string_view temp_suffix) {
    std::filesystem::path tmp = file;
    tmp += std::string(temp_suffix);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(file.string(), "", "cannot write (directory not writable?)");
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw InputError(file.string(), "", "write failed");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw InputError(file.string(), "", "cannot replace the file: " + ec.message());
    }
}

}  // namespace matrvo
