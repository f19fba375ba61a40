#pragma once
// A small OpenGL 4.5 core-profile renderer of ImDrawData. ImGui's prebuilt OpenGL3 backend loads
// gl functions through glvnd/GLX, which does not work under OSMesa; this one calls libOSMesa's
// exported entry points directly.
#include <filesystem>

struct ImDrawData;

namespace matrvo::render {

class ImguiRenderer {
  public:
    // Requires a current context and an ImGui context whose font atlas is configured.
    explicit ImguiRenderer(const std::filesystem::path& shader_dir);
    ~ImguiRenderer();
    ImguiRenderer(const ImguiRenderer&) = delete;
    ImguiRenderer& operator=(const ImguiRenderer&) = delete;

    void render(const ImDrawData* data, int fb_width, int fb_height);

  private:
    unsigned program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0, font_tex_ = 0;
    int loc_display_ = -1, loc_tex_ = -1;
};

}  // namespace matrvo::render
