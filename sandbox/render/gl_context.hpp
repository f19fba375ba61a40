#pragma once
// An off-screen OpenGL 4.5 core-profile context (OSMesa, llvmpipe) rendering into a CPU buffer.
// Only libOSMesa provides gl entry points here: linking libGL beside it makes every call a no-op.
#include <cstdint>
#include <vector>

namespace matrvo::render {

class GlContext {
  public:
    GlContext(int width, int height);  // throws std::runtime_error when no core context exists
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    void make_current();
    // Changes the framebuffer size (re-binds the buffer; the context and its objects survive).
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    // Waits for rendering to finish and returns the RGBA pixels, top row first.
    const std::vector<std::uint8_t>& read_rgba();

  private:
    void* ctx_ = nullptr;  // OSMesaContext
    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint8_t> buffer_;    // OSMesa's colour buffer (bottom row first)
    std::vector<std::uint8_t> top_down_;  // the same pixels, top row first
};

}  // namespace matrvo::render
