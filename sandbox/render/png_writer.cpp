#include "render/png_writer.hpp"

#include <stb_image_write.h>

#include <stdexcept>
#include <system_error>

namespace matrvo::render {

void write_png(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgba, int width,
               int height) {
    if (rgba.size() < static_cast<std::size_t>(width) * height * 4)
        throw std::runtime_error(file.string() + ": frame buffer smaller than " +
                                 std::to_string(width) + "x" + std::to_string(height));
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    // The pixels are already top-down (GlContext::read_rgba flips OSMesa's bottom-up rows).
    stbi_flip_vertically_on_write(0);
    if (!stbi_write_png(tmp.string().c_str(), width, height, 4, rgba.data(), width * 4)) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(file.string() + ": cannot write PNG (directory missing or not writable?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(file.string() + ": cannot rename temporary PNG: " + ec.message());
    }
}

}  // namespace matrvo::render
