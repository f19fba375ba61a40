#pragma once
// PNG frames of a headless run (`sandbox run ... --frames DIR [--every K] [--size WxH]`):
//     render::FrameWriter frames(dir, every, width, height);
//     for (int step = 0; ...; ++step) {
//         ... advance the world ...
//         if (frames.due(step)) { render::view_from_simulation(sim, view); frames.write(step,
//         view); }
//     }
// Files are DIR/frame_000000.png, ... , each written with write_png (an existing frame is replaced
// whole, never truncated). The camera frames the first picture's agents, goals and
// obstacles and then stays fixed, so that the frames make a steady animation.
#include <filesystem>
#include <memory>

#include "render/camera.hpp"
#include "render/scene_view.hpp"

namespace matrvo {
class Simulation;
}

namespace matrvo::render {

class GlContext;
class SceneRenderer;

class FrameWriter {
  public:
    // Creates `dir` if needed. Throws InputError (field --frames/--every/--size) on bad values or
    // an unwritable directory, ShaderError/runtime_error when no context can be made. A frame that
    // would replace `protect` (the scenario being run) is refused.
    FrameWriter(const std::filesystem::path& dir, int every, int width, int height,
                std::filesystem::path protect = {});
    ~FrameWriter();

    bool due(int step) const { return every_ > 0 && step % every_ == 0; }
    std::filesystem::path write(int step, const SceneView& view);
    int written() const { return written_; }
    const Camera& camera() const { return camera_; }

  private:
    std::filesystem::path dir_, protect_;
    int every_;
    std::unique_ptr<GlContext> gl_;
    std::unique_ptr<SceneRenderer> renderer_;
    Camera camera_;
    bool fitted_ = false;
    int written_ = 0;
};

// Fits `camera` to every agent (bounding disc), goal and obstacle of `view`.
void fit_camera(const SceneView& view, Camera& camera);

// A SceneView of a Simulation's current state (agents in slot order). Allocates; for frames.
void view_from_simulation(const Simulation& sim, SceneView& out);

}  // namespace matrvo::render
