#include "render/png_writer.hpp"

#include <stb_image_write.h>

#include <stdexcept>
#include <string>

#include "geometry/atomic_file.hpp"

namespace matrvo::render {
namespace {

extern "C" void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

}  // namespace

void write_png(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgba, int width,
               int height, std::string_view field) {
    if (rgba.size() < static_cast<std::size_t>(width) * height * 4)
        throw std::runtime_error(file.string() + ": frame buffer smaller than " +
                                 std::to_string(width) + "x" + std::to_string(height));
    // Encoded in memory first, so that the file is written (and can fail) in one place.
    // The pixels are already top-down (GlContext::read_rgba flips OSMesa's bottom-up rows).
    stbi_flip_vertically_on_write(0);
    std::string png;
    if (!stbi_write_png_to_func(append_bytes, &png, width, height, 4, rgba.data(), width * 4))
        throw std::runtime_error(file.string() + ": cannot encode the PNG");
    write_file_atomically(file, png, field);
}

}  // namespace matrvo::render
