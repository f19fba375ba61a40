#pragma once
// Writing a user's file without ever destroying it: the text goes to `<file><suffix>` first and
// replaces the file by a rename only once it is completely written. On failure the temporary is
// removed, the old file is untouched and an InputError names the file and the reason.
#include <filesystem>
#include <string_view>

namespace matrvo {

void write_file_atomically(const std::filesystem::path& file, std::string_view text,
                           std::string_view temp_suffix = ".tmp-save");

}  // namespace matrvo
