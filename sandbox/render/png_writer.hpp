#pragma once
// PNG files of rendered frames (stb_image_write), written through an AtomicFile
// (geometry/atomic_file.hpp): an existing picture is replaced whole or not at all, and an output
// that is not a regular file is refused.
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace matrvo::render {

// `rgba` is top row first, width * height * 4 bytes. Throws InputError naming the file and `field`
// (the option that named it) when the file cannot be written, std::runtime_error on a short buffer.
void write_png(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgba, int width,
               int height, std::string_view field = {});

}  // namespace matrvo::render
