#pragma once
// Reading a user's input file (a shape, a scenario, a session script) with the checks that make
// a wrong path a clear error instead of an empty document or a blocked read: the path must name
// an existing regular file (not a directory, a FIFO or a device) no larger than
// limits::kMaxInputFileBytes. Errors are InputError naming the path and the reason.
#include <filesystem>
#include <string>

namespace matrvo {

std::string read_input_file(const std::filesystem::path& file);

}  // namespace matrvo
