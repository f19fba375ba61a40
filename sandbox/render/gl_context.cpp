#include "render/gl_context.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace matrvo::render {

GlContext::GlContext(int width, int height) {
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
        throw std::runtime_error("frame size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is out of range (1..8192)");
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create an OpenGL 4.5 core-profile context");
    resize(width, height);
}

GlContext::~GlContext() {
    if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void GlContext::make_current() {
    if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE,
                           width_, height_))
        throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
}

void GlContext::resize(int width, int height) {
    width_ = width;
    height_ = height;
    buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    make_current();
    glViewport(0, 0, width, height);
}

const std::vector<std::uint8_t>& GlContext::read_rgba() {
    glFinish();
    // OSMesa's buffer is bottom-up (OpenGL's convention); flip once so every consumer (PNG, SDL
    // texture, tests) sees the usual top-down image.
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    top_down_.resize(buffer_.size());
    for (int y = 0; y < height_; ++y)
        std::memcpy(top_down_.data() + static_cast<std::size_t>(y) * row,
                    buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
    return top_down_;
}

}  // namespace matrvo::render
