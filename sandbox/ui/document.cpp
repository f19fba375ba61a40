#include "ui/document.hpp"

namespace matrvo::ui {

Document::Document(std::filesystem::path file, std::filesystem::path shapes_dir)
    : file_(std::move(file)), shapes_dir_(std::move(shapes_dir)) {
    prepared_ = load_scenario(file_, shapes_dir_);
    scenario_ = prepared_.scenario;
}

void Document::apply(Scenario next) {
    // Validate first: a change that does not prepare leaves the document as it was.
    LoadedScenario p = prepare_scenario(next, file_, shapes_dir_);
    scenario_ = std::move(next);
    prepared_ = std::move(p);
    ++revision_;
    dirty_ = true;
}

void Document::change(const std::function<void(Scenario&)>& edit) {
    Scenario next = scenario_;
    edit(next);
    Scenario before = scenario_;
    apply(std::move(next));
    undo_.push_back(std::move(before));
    redo_.clear();
}

void Document::begin_live() {
    undo_.push_back(scenario_);
    redo_.clear();
}

void Document::live(const std::function<void(Scenario&)>& edit) {
    Scenario next = scenario_;
    edit(next);
    apply(std::move(next));
}

void Document::undo() {
    if (undo_.empty()) return;
    Scenario prev = std::move(undo_.back());
    undo_.pop_back();
    redo_.push_back(scenario_);
    apply(std::move(prev));
}

void Document::redo() {
    if (redo_.empty()) return;
    Scenario next = std::move(redo_.back());
    redo_.pop_back();
    undo_.push_back(scenario_);
    apply(std::move(next));
}

void Document::bake(Scenario& s) const {
    if (s.generators.empty()) return;
    // prepared_.agents lists explicit agents first, then generated ones, in order.
    s.agents = prepare_scenario(s, file_, shapes_dir_).agents;
    s.generators.clear();
}

ScenarioAgent& Document::explicit_agent(Scenario& s, std::size_t k) const {
    if (k >= s.agents.size()) bake(s);
    return s.agents.at(k);
}

void Document::save(const std::filesystem::path& file) {
    const std::filesystem::path target = file.empty() ? file_ : file;
    save_scenario(scenario_, target);
    if (target == file_) dirty_ = false;
}

}  // namespace matrvo::ui
