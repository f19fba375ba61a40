#pragma once
// The scenario editor: ImGui panels (scenario, method and parameters, run controls, statistics,
// shape view), mouse tools in the scene (select/drag, add agent, set goal, pan, zoom), keyboard
// shortcuts, undo/redo and saving. It reads input only from ImGui's io, so live input, scripted
// sessions and recordings all drive it the same way.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "matrvo/shape_library.hpp"
#include "render/camera.hpp"
#include "render/scene_view.hpp"
#include "ui/document.hpp"
#include "ui/scene_runner.hpp"

namespace matrvo::ui {

struct Rect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    Vec2 centre() const { return Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1)); }
    bool contains(const Vec2& p) const {
        return p.x() >= x0 && p.x() < x1 && p.y() >= y0 && p.y() < y1;
    }
};

enum class Tool { select, add, goal };

class Editor {
  public:
    Editor(std::unique_ptr<Document> doc, int width, int height, int threads = 1);

    // One UI frame, between ImGui::NewFrame and ImGui::Render: panels, then scene input, then
    // the simulation advances if playing.
    void frame();
    void set_show_panels(bool show) { show_panels_ = show; }
    // The pointer position at full precision (ImGui floors io.MousePos to whole pixels; scripted
    // clicks at scene coordinates land exactly where they were asked to).
    void set_pointer(const Vec2& screen) { pointer_ = screen; }
    void resize(int width, int height);

    // The scene as the renderer should draw it now.
    const render::SceneView& view();
    render::Layers& layers() { return view_.layers; }
    const render::Camera& camera() const { return camera_; }
    render::Camera& camera() { return camera_; }
    // Frames every agent, goal and obstacle in the part of the screen not covered by panels.
    void fit_view();

    Document& document() { return *doc_; }
    SceneRunner& runner() { return runner_; }
    // Saves (empty path: the scenario's own file). Returns false, sets status() to the reason
    // and counts the failure (save_failures()) when it fails.
    bool save(const std::string& path = {});
    // Failed saves so far, whatever asked for them (the Save button, Ctrl+S, a session step).
    int save_failures() const { return save_failures_; }
    void step_once();
    void set_playing(bool p) { playing_ = p; }
    bool playing() const { return playing_; }
    const std::string& status() const { return status_; }
    int selected() const { return selected_; }

    // Screen rectangle of a labelled widget in the last frame ("Save", "Add agent", ...).
    const Rect* widget(const std::string& label) const;
    // Screen rectangles of the panels drawn in the last frame, by window title.
    const std::map<std::string, Rect>& panels() const { return panels_; }

  private:
    void sync_runner();
    void scene_input();
    void shortcuts();
    void panel_scenario();
    void panel_run();
    void panel_steering_params(const Scenario& s);
    void panel_shape_view();
    void agent_properties();
    bool button(const char* label);
    void track(const char* label);
    void note_panel(const char* title);
    void add_agent_at(const Vec2& world);
    void rotate_selected(double radians);
    void delete_selected();

    std::unique_ptr<Document> doc_;
    ShapeLibrary library_;
    std::vector<std::string> shape_names_;
    SceneRunner runner_;
    render::Camera camera_;
    render::SceneView view_;
    int threads_ = 1;
    int runner_revision_ = -1;

    Tool tool_ = Tool::select;
    int add_shape_ = 0;
    int selected_ = -1;
    bool dragging_ = false;
    Vec2 pointer_ = Vec2(-1, -1);
    Vec2 drag_offset_ = Vec2::Zero();
    bool playing_ = false;
    int speed_ = 1;  // simulation steps per frame
    bool show_panels_ = true;
    std::string status_;
    int save_failures_ = 0;
    char save_as_[512] = {};

    // Shape view.
    int view_shape_ = 0;
    float view_phi_ = 1.0f;
    int view_max_tuples_ = 0;

    std::map<std::string, Rect> widgets_, widgets_next_;
    std::map<std::string, Rect> panels_, panels_next_;
};

// Panel geometry shared by the editor and its tests.
inline constexpr double kLeftPanelWidth = 300.0;
inline constexpr double kRightPanelWidth = 320.0;

}  // namespace matrvo::ui
