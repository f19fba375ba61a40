#pragma once
// PNG files of rendered frames (stb_image_write). Frames are written to a temporary file in the
// same directory and renamed, so an existing picture is never left half-written.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace matrvo::render {

// `rgba` is top row first, width * height * 4 bytes. Throws std::runtime_error naming the file.
void write_png(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgba, int width,
               int height);

}  // namespace matrvo::render
