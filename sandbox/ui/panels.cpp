// The editor's ImGui panels. Window positions and sizes are fixed (no imgui.ini) so that sessions
// replay identically.
#include <imgui.h>

#include <cmath>

#include "geometry/angles.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/method.hpp"
#include "matrvo/shape_file.hpp"
#include "ui/editor.hpp"

namespace matrvo::ui {
namespace {

constexpr ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

const char* policy_names[] = {"fixed", "velocity", "fit"};

}  // namespace

void Editor::panel_scenario() {
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(
        ImVec2(static_cast<float>(kLeftPanelWidth), static_cast<float>(camera_.height)),
        ImGuiCond_Always);
    ImGui::Begin("Scenario", nullptr, kPanel);
    note_panel("Scenario");
    const Scenario& s = doc_->scenario();
    ImGui::TextWrapped("%s%s", doc_->file().filename().string().c_str(), doc_->dirty() ? " *" : "");
    if (!s.description.empty()) ImGui::TextDisabled("%s", s.description.c_str());
    if (button("Save")) save();
    ImGui::SameLine();
    ImGui::BeginDisabled(!doc_->can_undo());
    if (button("Undo")) doc_->undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!doc_->can_redo());
    if (button("Redo")) doc_->redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (button("Fit view")) fit_view();
    ImGui::SetNextItemWidth(-70);
    ImGui::InputText("##saveas", save_as_, sizeof(save_as_));
    track("##saveas");
    ImGui::SameLine();
    if (button("Save as")) save(save_as_);

    ImGui::Separator();
    ImGui::Text("Tool");
    int tool = static_cast<int>(tool_);
    ImGui::RadioButton("Select", &tool, 0);
    track("Select");
    ImGui::SameLine();
    ImGui::RadioButton("Add agent", &tool, 1);
    track("Add agent");
    ImGui::SameLine();
    ImGui::RadioButton("Set goal", &tool, 2);
    track("Set goal");
    tool_ = static_cast<Tool>(tool);
    if (!shape_names_.empty()) {
        const char* current = shape_names_[static_cast<std::size_t>(add_shape_)].c_str();
        if (ImGui::BeginCombo("Shape##add", current)) {
            for (std::size_t i = 0; i < shape_names_.size(); ++i) {
                if (ImGui::Selectable(shape_names_[i].c_str(), static_cast<int>(i) == add_shape_))
                    add_shape_ = static_cast<int>(i);
                track(shape_names_[i].c_str());
            }
            ImGui::EndCombo();
        }
        track("Shape##add");
    }

    ImGui::Separator();
    const auto& agents = doc_->prepared().agents;
    ImGui::Text("Agents (%zu)", agents.size());
    ImGui::BeginChild("agents", ImVec2(0, 200), true);
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(agents.size()));
    while (clip.Step())
        for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
            const auto& a = agents[static_cast<std::size_t>(k)];
            char label[96];
            std::snprintf(label, sizeof(label), "%d  %s  (%.1f, %.1f)", k, a.shape.c_str(),
                          a.position.x(), a.position.y());
            if (ImGui::Selectable(label, k == selected_)) selected_ = k;
        }
    ImGui::EndChild();
    agent_properties();

    ImGui::Separator();
    ImGui::Text("Obstacles (%zu)", s.obstacles.size());
    for (std::size_t i = 0; i < s.obstacles.size() && i < 8; ++i)
        ImGui::BulletText("%zu: %zu vertices", i, s.obstacles[i].vertices.size());
    ImGui::Separator();
    ImGui::Text("Layers");
    render::Layers& L = view_.layers;
    ImGui::Checkbox("outlines", &L.outlines);
    ImGui::SameLine();
    ImGui::Checkbox("tuples", &L.tuples);
    ImGui::SameLine();
    ImGui::Checkbox("medial axis", &L.medial_axis);
    ImGui::Checkbox("discs", &L.discs);
    ImGui::SameLine();
    ImGui::Checkbox("ellipses", &L.ellipses);
    ImGui::SameLine();
    ImGui::Checkbox("goals", &L.goals);
    ImGui::Checkbox("velocities", &L.velocities);
    ImGui::SameLine();
    ImGui::Checkbox("trails", &L.trails);
    ImGui::SameLine();
    ImGui::Checkbox("grid", &L.grid);
    ImGui::Separator();
    ImGui::TextWrapped("%s", status_.c_str());
    ImGui::End();
}

void Editor::agent_properties() {
    if (selected_ < 0 || selected_ >= static_cast<int>(doc_->prepared().agents.size())) {
        ImGui::TextDisabled("click an agent to select it");
        return;
    }
    const auto k = static_cast<std::size_t>(selected_);
    const ScenarioAgent a = doc_->prepared().agents[k];
    ImGui::Text("Agent %d: %s", selected_, a.shape.c_str());
    float pos[2] = {static_cast<float>(a.position.x()), static_cast<float>(a.position.y())};
    if (ImGui::InputFloat2("position", pos, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
        doc_->change(
            [&](Scenario& s) { doc_->explicit_agent(s, k).position = Vec2(pos[0], pos[1]); });
    float deg = static_cast<float>(a.heading * 180.0 / kPi);
    const bool moved = ImGui::SliderFloat("heading", &deg, -180.f, 180.f, "%.0f deg");
    if (ImGui::IsItemActivated()) doc_->begin_live();  // one undo step per slider drag
    if (moved)
        doc_->live([&](Scenario& s) { doc_->explicit_agent(s, k).heading = deg * kPi / 180.0; });
    track("heading");
    if (a.goal)
        ImGui::Text("goal (%.2f, %.2f)", a.goal->x(), a.goal->y());
    else
        ImGui::TextDisabled("no goal (Set goal tool, then click)");
    if (button("Rotate +15")) rotate_selected(kPi / 12);
    ImGui::SameLine();
    if (button("Rotate -15")) rotate_selected(-kPi / 12);
    ImGui::SameLine();
    if (button("Delete")) delete_selected();
}

// Every other steering parameter of the scenario (SimParams: docs/scenarios.md), folded away by
// default; each change is one undoable edit, applied when the widget is released.
void Editor::panel_steering_params(const Scenario& s) {
    if (!ImGui::CollapsingHeader("steering parameters")) return;
    track("steering parameters");
    const auto real = [&](const char* label, double value, float lo, float hi, const char* fmt,
                          auto&& set) {
        float v = static_cast<float>(value);
        ImGui::SliderFloat(label, &v, lo, hi, fmt);
        if (ImGui::IsItemDeactivatedAfterEdit())
            doc_->change([&](Scenario& sc) { set(sc.params, static_cast<double>(v)); });
    };
    const SimParams& p = s.params;
    real("tau obstacle (s)", p.tau_obstacle, 0.1f, 10.f, "%.1f",
         [](SimParams& q, double v) { q.tau_obstacle = v; });
    real("ctmat margin (m)", p.ctmat_margin, 0.f, 1.f, "%.2f",
         [](SimParams& q, double v) { q.ctmat_margin = v; });
    real("ctmat margin time (s)", p.ctmat_margin_time, 0.f, 0.5f, "%.3f",
         [](SimParams& q, double v) { q.ctmat_margin_time = v; });
    int backoff = p.horizon_backoff;
    ImGui::SliderInt("horizon back-off", &backoff, 0, 10);
    if (ImGui::IsItemDeactivatedAfterEdit())
        doc_->change([&](Scenario& sc) { sc.params.horizon_backoff = backoff; });
    bool sidestep = p.sidestep;
    if (ImGui::Checkbox("sidestep", &sidestep))
        doc_->change([&](Scenario& sc) { sc.params.sidestep = sidestep; });
    bool live = p.liveness.enabled;
    if (ImGui::Checkbox("liveness layer", &live))
        doc_->change([&](Scenario& sc) { sc.params.liveness.enabled = live; });
    const LivenessParams& l = p.liveness;
    real("stall window (s)", l.window, 0.5f, 10.f, "%.1f",
         [](SimParams& q, double v) { q.liveness.window = v; });
    real("stall distance (m)", l.stall_distance, 0.f, 2.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.stall_distance = v; });
    real("turn rate (rad/s)", l.turn_rate, 0.f, 2.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.turn_rate = v; });
    real("max turn (rad)", l.max_turn, 0.f, 3.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.max_turn = v; });
    real("priority gain", l.priority_gain, 1.f, 10.f, "%.1f",
         [](SimParams& q, double v) { q.liveness.priority_gain = v; });
    real("park gain", l.park_gain, 0.05f, 10.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.park_gain = v; });
    real("retreat weight", l.retreat_weight, 0.05f, 1.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.retreat_weight = v; });
    real("free tolerance", l.free_tolerance, 0.f, 1.f, "%.2f",
         [](SimParams& q, double v) { q.liveness.free_tolerance = v; });
    real("near goal (radii)", l.near_goal, 0.f, 20.f, "%.1f",
         [](SimParams& q, double v) { q.liveness.near_goal = v; });
}

void Editor::panel_run() {
    const float w = static_cast<float>(kRightPanelWidth);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(camera_.width) - w, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, 0.62f * static_cast<float>(camera_.height)),
                             ImGuiCond_Always);
    ImGui::Begin("Run", nullptr, kPanel);
    note_panel("Run");
    ImGui::PushItemWidth(-135);
    const Scenario& s = doc_->scenario();

    // Method and parameters: each change is an undoable edit of the scenario.
    int method = static_cast<int>(s.params.method);
    const auto methods = all_methods();
    if (ImGui::BeginCombo("method", std::string(method_name(s.params.method)).c_str())) {
        for (Method m : methods) {
            if (ImGui::Selectable(std::string(method_name(m)).c_str(),
                                  static_cast<int>(m) == method))
                doc_->change([&](Scenario& sc) { sc.params.method = m; });
            track(std::string(method_name(m)).c_str());
        }
        ImGui::EndCombo();
    }
    track("method");
    float tau = static_cast<float>(s.params.tau), nd = static_cast<float>(s.params.neighbour_dist);
    int maxn = s.params.max_neighbours;
    ImGui::SliderFloat("tau (s)", &tau, 0.5f, 10.f, "%.1f");
    if (ImGui::IsItemDeactivatedAfterEdit())
        doc_->change([&](Scenario& sc) { sc.params.tau = tau; });
    ImGui::SliderFloat("neighbour dist (m)", &nd, 1.f, 50.f, "%.0f");
    if (ImGui::IsItemDeactivatedAfterEdit())
        doc_->change([&](Scenario& sc) { sc.params.neighbour_dist = nd; });
    ImGui::SliderInt("max neighbours", &maxn, 1, 50);
    if (ImGui::IsItemDeactivatedAfterEdit())
        doc_->change([&](Scenario& sc) { sc.params.max_neighbours = maxn; });
    int policy = static_cast<int>(s.agent_defaults.heading_policy);
    if (ImGui::Combo("heading policy", &policy, policy_names, 3))
        doc_->change([&](Scenario& sc) {
            sc.agent_defaults.heading_policy = static_cast<HeadingPolicy>(policy);
            for (auto& a : sc.agents) a.params.heading_policy = sc.agent_defaults.heading_policy;
        });
    if (ImGui::SliderInt("threads", &threads_, 1, 8)) runner_revision_ = -1;
    panel_steering_params(s);

    ImGui::Separator();
    if (button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
    track("Play/Pause");
    ImGui::SameLine();
    if (button("Step")) step_once();
    ImGui::SameLine();
    if (button("Reset")) {
        playing_ = false;
        runner_revision_ = -1;
    }
    ImGui::SliderInt("speed (steps/frame)", &speed_, 1, 20);

    ImGui::Separator();
    const RunStats& st = runner_.stats();
    ImGui::Text("t = %.1f s   step %d", st.time, st.steps);
    ImGui::Text("step ms: %.2f (mean %.2f)", st.last_step_ms, st.mean_step_ms);
    ImGui::Text("agents at goal: %d / %d", st.at_goal, st.agents);
    ImGui::Text("exact contacts now: %d", st.exact_contacts_now);
    ImGui::Text("exact collisions: %d pairs, %ld pair-ticks", st.exact_collision_pairs,
                st.exact_collision_ticks);
    if (const World* w = runner_.world()) {  // liveness, docs/liveness.md
        const LivenessSummary lv = w->liveness().summary();
        ImGui::Text("arrived: %zu / %zu   stalled: %zu   pushed off: %zu", lv.arrived, lv.agents,
                    lv.stalled, lv.pushed_off);
        if (lv.median_delay_ratio >= 0.0)
            ImGui::Text("delay ratio: median %.2f, max %.2f", lv.median_delay_ratio,
                        lv.max_delay_ratio);
        else
            ImGui::TextUnformatted("delay ratio: -");
    }
    ImGui::Checkbox("audit every tick", &runner_.audit_enabled);
    if (ImGui::BeginTable("fp", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
        ImGui::TableSetupColumn("repr.");
        ImGui::TableSetupColumn("predicted");
        ImGui::TableSetupColumn("false pos.");
        ImGui::TableSetupColumn("FP ratio");
        ImGui::TableHeadersRow();
        const char* names[] = {"disc", "ellipse", "CTMAT"};
        for (int r = 0; r < kRepresentations; ++r) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(names[r]);
            ImGui::TableNextColumn();
            ImGui::Text("%ld", st.predicted[r]);
            ImGui::TableNextColumn();
            ImGui::Text("%ld", st.false_positives[r]);
            ImGui::TableNextColumn();
            ImGui::Text("%.1f %%", 100.0 * st.fp_ratio(static_cast<Representation>(r)));
        }
        ImGui::EndTable();
    }
    ImGui::PopItemWidth();

    ImGui::End();
}

void Editor::panel_shape_view() {
    const float w = static_cast<float>(kRightPanelWidth);
    const float top = 0.62f * static_cast<float>(camera_.height);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(camera_.width) - w, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, static_cast<float>(camera_.height) - top), ImGuiCond_Always);
    ImGui::Begin("Shape view", nullptr, kPanel);
    note_panel("Shape view");
    if (shape_names_.empty()) {
        ImGui::TextDisabled("no shape library");
        ImGui::End();
        return;
    }
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo("##viewshape",
                          shape_names_[static_cast<std::size_t>(view_shape_)].c_str())) {
        for (std::size_t i = 0; i < shape_names_.size(); ++i)
            if (ImGui::Selectable(shape_names_[i].c_str(), static_cast<int>(i) == view_shape_))
                view_shape_ = static_cast<int>(i);
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::SliderFloat("phi", &view_phi_, 0.5f, 2.0f, "%.2f");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(60);
    ImGui::SliderInt("max", &view_max_tuples_, 0, 12);

    std::shared_ptr<const ShapeModel> model;
    try {
        CtmatOptions opt = library_.default_options();
        opt.phi = view_phi_;
        opt.max_tuples = view_max_tuples_;
        model = library_.get(shape_names_[static_cast<std::size_t>(view_shape_)], opt);
    } catch (const std::exception& e) {
        ImGui::TextWrapped("%s", e.what());
        ImGui::End();
        return;
    }
    ImGui::Text("%zu circles, %zu tuples", model->ctmat.circles.size(), model->ctmat.tuples.size());

    // Canvas: the outline (white), each tuple as the hull of its two circles (green), the medial
    // axis (yellow). Support points of the hull over 64 directions trace its boundary.
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p1(p0.x + avail.x, p0.y + std::max(40.f, avail.y));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, p1, IM_COL32(18, 20, 24, 255));
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Circle& c : model->ctmat.circles) {
        lo = lo.cwiseMin(c.c - Vec2(c.r, c.r));
        hi = hi.cwiseMax(c.c + Vec2(c.r, c.r));
    }
    for (const Vec2& v : model->outline) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-6, 1e-6));
    const double scale = 0.9 * std::min((p1.x - p0.x) / ext.x(), (p1.y - p0.y) / ext.y());
    const Vec2 mid = 0.5 * (lo + hi);
    const auto map = [&](const Vec2& v) {
        return ImVec2(static_cast<float>(0.5 * (p0.x + p1.x) + (v.x() - mid.x()) * scale),
                      static_cast<float>(0.5 * (p0.y + p1.y) - (v.y() - mid.y()) * scale));
    };
    dl->PushClipRect(p0, p1, true);
    for (const TupleIndex& t : model->ctmat.tuples) {
        const Circle& a = model->ctmat.circles[static_cast<std::size_t>(t.i)];
        const Circle& b = model->ctmat.circles[static_cast<std::size_t>(t.j)];
        ImVec2 pts[64];
        for (int k = 0; k < 64; ++k) {
            const Vec2 d(std::cos(k * kPi / 32), std::sin(k * kPi / 32));
            const Circle& c = a.c.dot(d) + a.r >= b.c.dot(d) + b.r ? a : b;
            pts[k] = map(c.c + c.r * d);
        }
        dl->AddConvexPolyFilled(pts, 64, IM_COL32(120, 220, 140, 50));
        dl->AddPolyline(pts, 64, IM_COL32(120, 220, 140, 220), ImDrawFlags_Closed, 1.0f);
        if (t.i != t.j) dl->AddLine(map(a.c), map(b.c), IM_COL32(240, 240, 120, 230), 1.5f);
    }
    std::vector<ImVec2> outline;
    for (const Vec2& v : model->outline) outline.push_back(map(v));
    dl->AddPolyline(outline.data(), static_cast<int>(outline.size()), IM_COL32(255, 255, 255, 255),
                    ImDrawFlags_Closed, 1.5f);
    dl->PopClipRect();
    ImGui::Dummy(ImVec2(p1.x - p0.x, p1.y - p0.y));
    ImGui::End();
}

}  // namespace matrvo::ui
