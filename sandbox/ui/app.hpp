#pragma once
// The front end's frame loop: an OSMesa context, Dear ImGui, the scene renderer and the editor.
// Frames are shown in an SDL window when a display exists; otherwise (or with `headless`) they
// stay off-screen (SDL's dummy driver) and input comes from a session script.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ui/editor.hpp"
#include "ui/input_event.hpp"
#include "ui/session.hpp"

namespace matrvo::render {
class GlContext;
class SceneRenderer;
class ImguiRenderer;
}  // namespace matrvo::render

namespace matrvo::ui {

struct AppOptions {
    std::filesystem::path scenario;
    int width = 1280;
    int height = 720;
    bool headless = false;  // never open a window even if a display exists
    bool panels = true;     // draw the ImGui panels
    int threads = 1;
    std::filesystem::path out_dir = ".";  // screenshots of sessions
    std::filesystem::path shapes_dir;     // empty: the shipped assets/shapes
    std::filesystem::path shader_dir;     // empty: the shipped shaders/
};

struct FrameTiming {
    double scene_ms = 0.0;  // scene renderer, including glFinish
    double ui_ms = 0.0;     // ImGui build + draw
    double build_ms = 0.0;  // of which the editor's frame: widgets, input, simulation steps
    double total_ms = 0.0;
};

class App {
  public:
    explicit App(const AppOptions& options);  // throws InputError / ShaderError / runtime_error
    ~App();

    // Renders one frame after applying `events` (in order). Returns its timing.
    FrameTiming frame(const std::vector<InputEvent>& events = {});
    // Plays a session script through the UI. Returns the number of failed saves (a save step,
    // the Save button or Ctrl+S); progress goes to `log`, each failure and its reason to
    // `errors`. Save paths and screenshots stay inside options.out_dir: a path that resolves
    // outside it (through a symbolic link) is a failed save, a screenshot an InputError; neither
    // may replace the session script (nor a screenshot the scenario).
    int play(const Session& session, std::ostream& log, std::ostream& errors = std::cerr);
    // Live loop in the SDL window until it is closed, or after `max_frames` frames if >= 0 (for
    // demos and the window test); records input if `record` is set.
    void run_window(const std::optional<std::filesystem::path>& record, long max_frames = -1);
    bool has_window() const { return window_ != nullptr; }

    // Pixels of the last frame, top row first, RGBA.
    const std::vector<std::uint8_t>& pixels();
    // Throws InputError naming the file and `field` when it cannot be written.
    void screenshot(const std::filesystem::path& file, std::string_view field = {});
    // Called after every frame is rendered, its pixels ready in pixels() (a video of a session).
    void on_frame(std::function<void()> f) { on_frame_ = std::move(f); }
    Editor& editor() { return *editor_; }
    int width() const { return options_.width; }
    int height() const { return options_.height; }
    double time() const { return frames_ / 30.0; }

  private:
    void apply(const InputEvent& e);
    Vec2 resolve(const Target& t) const;
    // out_dir / `name` with symbolic links resolved; throws InputError (field `where`) when that
    // is outside out_dir or is the session script itself.
    std::filesystem::path session_output(const Session& session, const std::string& name,
                                         const std::string& where) const;
    void present();

    AppOptions options_;
    std::unique_ptr<render::GlContext> gl_;
    void* imgui_ = nullptr;  // ImGuiContext
    std::unique_ptr<render::SceneRenderer> scene_;
    std::unique_ptr<render::ImguiRenderer> ui_;
    std::unique_ptr<Editor> editor_;
    void* window_ = nullptr;    // SDL_Window
    void* renderer_ = nullptr;  // SDL_Renderer
    void* texture_ = nullptr;   // SDL_Texture
    bool sdl_ = false;
    long frames_ = 0;
    std::vector<int> keys_up_;  // keys to release on the next frame
    std::function<void()> on_frame_;
    Vec2 mouse_ = Vec2(-1, -1);
};

// The path of the shipped default shape library and shader directory.
std::filesystem::path default_shapes_dir();

}  // namespace matrvo::ui
