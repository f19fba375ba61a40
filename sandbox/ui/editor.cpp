#include "ui/editor.hpp"
#include "geometry/angles.hpp"

#include <SDL.h>
#include <imgui.h>

#include <cmath>

#include "matrvo/generators.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo::ui {

Editor::Editor(std::unique_ptr<Document> doc, int width, int height, int threads)
    : doc_(std::move(doc)), library_(doc_->shapes_dir()), threads_(std::max(1, threads)) {
    try {
        shape_names_ = library_.names();
    } catch (const std::exception&) {
        shape_names_.clear();
    }
    camera_.width = width;
    camera_.height = height;
    const std::string f = doc_->file().string();
    std::snprintf(save_as_, sizeof(save_as_), "%s", f.c_str());
    sync_runner();
    fit_view();
}

void Editor::resize(int width, int height) {
    camera_.width = width;
    camera_.height = height;
}

void Editor::sync_runner() {
    if (runner_revision_ == doc_->revision()) return;
    runner_.reset(doc_->prepared(), threads_);
    runner_revision_ = doc_->revision();
    if (selected_ >= static_cast<int>(runner_.agent_count())) selected_ = -1;
}

void Editor::fit_view() {
    const LoadedScenario& p = doc_->prepared();
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    auto grow = [&](const Vec2& v, double r) {
        lo = lo.cwiseMin(v - Vec2(r, r));
        hi = hi.cwiseMax(v + Vec2(r, r));
    };
    for (const ScenarioAgent& a : p.agents) {
        const auto it = p.shapes.find(a.shape);
        const double r = it != p.shapes.end() ? it->second->reach() : 1.0;
        grow(a.position, r);
        if (a.goal) grow(*a.goal, r);
    }
    for (const Obstacle& o : p.scenario.obstacles)
        for (const Vec2& v : o.vertices) grow(v, 0.0);
    if (lo.x() > hi.x()) {
        lo = Vec2(-10, -10);
        hi = Vec2(10, 10);
    }
    // Fit into the strip between the panels, then shift so that the strip's centre shows the box.
    const double left = show_panels_ ? kLeftPanelWidth : 0.0;
    const double right = show_panels_ ? kRightPanelWidth : 0.0;
    const double strip = std::max(100.0, camera_.width - left - right);
    const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-3, 1e-3));
    camera_.px_per_m = 0.9 * std::min(strip / ext.x(), camera_.height / ext.y());
    const double strip_centre_px = left + 0.5 * strip;
    camera_.centre =
        0.5 * (lo + hi) - Vec2((strip_centre_px - 0.5 * camera_.width) / camera_.px_per_m, 0.0);
}

const Rect* Editor::widget(const std::string& label) const {
    const auto it = widgets_.find(label);
    return it == widgets_.end() ? nullptr : &it->second;
}

void Editor::track(const char* label) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const Rect r{a.x, a.y, b.x, b.y};
    std::string full = label;
    widgets_next_[full] = r;
    // Sessions may use the visible part of "Label##id".
    if (const auto pos = full.find("##"); pos != std::string::npos && pos > 0)
        widgets_next_.emplace(full.substr(0, pos), r);
}

bool Editor::button(const char* label) {
    const bool pressed = ImGui::Button(label);
    track(label);
    return pressed;
}

void Editor::note_panel(const char* title) {
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    panels_next_[title] = Rect{p.x, p.y, p.x + s.x, p.y + s.y};
}

bool Editor::save(const std::string& path) {
    try {
        doc_->save(path);
        status_ = "saved " + (path.empty() ? doc_->file().string() : path);
        return true;
    } catch (const InputError& e) {
        status_ = std::string("save failed: ") + e.what();
        ++save_failures_;
        return false;
    }
}

void Editor::step_once() {
    sync_runner();
    runner_.step();
}

void Editor::add_agent_at(const Vec2& world) {
    if (shape_names_.empty()) {
        status_ = "no shapes in " + library_.directory().string();
        return;
    }
    const std::string& shape =
        shape_names_[static_cast<std::size_t>(add_shape_) % shape_names_.size()];
    try {
        doc_->change([&](Scenario& s) {
            ScenarioAgent a;
            a.shape = shape;
            a.position = world;
            a.params = s.agent_defaults;
            s.agents.push_back(a);
        });
        // Explicit agents come first in the prepared list: the new one is the last explicit.
        selected_ = static_cast<int>(doc_->scenario().agents.size()) - 1;
        status_ = "added " + shape;
    } catch (const InputError& e) {
        status_ = std::string("cannot add: ") + e.what();
    }
}

void Editor::rotate_selected(double radians) {
    if (selected_ < 0) return;
    const auto k = static_cast<std::size_t>(selected_);
    doc_->change([&](Scenario& s) { doc_->explicit_agent(s, k).heading += radians; });
}

void Editor::delete_selected() {
    if (selected_ < 0) return;
    const auto k = static_cast<std::size_t>(selected_);
    doc_->change([&](Scenario& s) {
        doc_->explicit_agent(s, k);  // bakes generators if needed
        s.agents.erase(s.agents.begin() + static_cast<std::ptrdiff_t>(k));
    });
    selected_ = -1;
    status_ = "deleted agent " + std::to_string(k);
}

void Editor::shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    auto pressed = [](SDL_Scancode k) { return ImGui::IsKeyPressed(static_cast<int>(k), false); };
    if (io.KeyCtrl && pressed(SDL_SCANCODE_Z)) {
        if (io.KeyShift)
            doc_->redo();
        else
            doc_->undo();
    } else if (io.KeyCtrl && pressed(SDL_SCANCODE_Y)) {
        doc_->redo();
    } else if (io.KeyCtrl && pressed(SDL_SCANCODE_S)) {
        save();
    } else if (!io.KeyCtrl) {
        if (pressed(SDL_SCANCODE_SPACE)) playing_ = !playing_;
        if (pressed(SDL_SCANCODE_PERIOD)) step_once();
        if (pressed(SDL_SCANCODE_DELETE) || pressed(SDL_SCANCODE_BACKSPACE)) delete_selected();
        if (pressed(SDL_SCANCODE_Q)) rotate_selected(kPi / 12);
        if (pressed(SDL_SCANCODE_E)) rotate_selected(-kPi / 12);
        if (pressed(SDL_SCANCODE_R)) runner_revision_ = -1;  // reset the run
        if (pressed(SDL_SCANCODE_F)) fit_view();
        if (pressed(SDL_SCANCODE_1)) tool_ = Tool::select;
        if (pressed(SDL_SCANCODE_2)) tool_ = Tool::add;
        if (pressed(SDL_SCANCODE_3)) tool_ = Tool::goal;
    }
}

void Editor::scene_input() {
    const ImGuiIO& io = ImGui::GetIO();
    // Same pixel as ImGui's (floored) mouse position: use the precise one.
    const Vec2 mouse =
        (std::floor(pointer_.x()) == io.MousePos.x && std::floor(pointer_.y()) == io.MousePos.y)
            ? pointer_
            : Vec2(io.MousePos.x, io.MousePos.y);
    const bool over_ui = io.WantCaptureMouse;
    if (!over_ui && io.MouseWheel != 0.0f) camera_.zoom_at(mouse, std::pow(1.15, io.MouseWheel));
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
        ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
        if (!over_ui) camera_.pan_pixels(Vec2(io.MouseDelta.x, io.MouseDelta.y));

    const Vec2 world = camera_.to_world(mouse);
    if (!over_ui && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        switch (tool_) {
            case Tool::add:
                add_agent_at(world);
                break;
            case Tool::goal:
                if (selected_ >= 0) {
                    const auto k = static_cast<std::size_t>(selected_);
                    doc_->change([&](Scenario& s) { doc_->explicit_agent(s, k).goal = world; });
                    status_ = "goal set";
                } else {
                    status_ = "select an agent first";
                }
                break;
            case Tool::select: {
                sync_runner();
                selected_ = runner_.pick(world);
                if (selected_ >= 0) {
                    // Drags move the agent's initial position (the run restarts from t = 0).
                    const auto& a = doc_->prepared().agents[static_cast<std::size_t>(selected_)];
                    drag_offset_ = world - a.position;
                    dragging_ = true;
                    doc_->begin_live();
                }
                break;
            }
        }
    }
    if (dragging_) {
        // Move first, then end: a live release often arrives in the same frame as the last
        // motion (one poll), and the agent must end where the button was released.
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const auto k = static_cast<std::size_t>(selected_);
            const Vec2 p = world - drag_offset_;
            doc_->live([&](Scenario& s) { doc_->explicit_agent(s, k).position = p; });
        }
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = false;
    } else if (!over_ui && tool_ == Tool::select && selected_ < 0 &&
               ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        camera_.pan_pixels(Vec2(io.MouseDelta.x, io.MouseDelta.y));
    }
}

void Editor::frame() {
    widgets_next_.clear();
    panels_next_.clear();
    if (show_panels_) {
        panel_scenario();
        panel_run();
        panel_shape_view();
    }
    shortcuts();
    scene_input();
    sync_runner();
    if (playing_)
        for (int i = 0; i < speed_; ++i) runner_.step();
    widgets_.swap(widgets_next_);
    panels_.swap(panels_next_);
}

const render::SceneView& Editor::view() {
    sync_runner();
    runner_.fill_view(view_, selected_);
    return view_;
}

}  // namespace matrvo::ui
