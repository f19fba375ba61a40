#pragma once
// The scenario being edited: the data (a Scenario), its prepared form (shapes resolved, generators
// expanded), undo/redo, and saving. Every change goes through change()/commit() so that it can be
// undone; the prepared form and a revision counter follow each change.
#include <filesystem>
#include <functional>
#include <vector>

#include "matrvo/scenario.hpp"

namespace matrvo::ui {

class Document {
  public:
    // Loads and validates `file` (InputError on failure). `shapes_dir` is the fallback library.
    Document(std::filesystem::path file, std::filesystem::path shapes_dir);

    const Scenario& scenario() const { return scenario_; }
    const LoadedScenario& prepared() const { return prepared_; }
    const std::filesystem::path& file() const { return file_; }
    const std::filesystem::path& shapes_dir() const { return shapes_dir_; }
    int revision() const { return revision_; }
    bool dirty() const { return dirty_; }

    // Applies `edit` as one undoable change. If the result does not validate, the change is
    // rolled back and the InputError rethrown.
    void change(const std::function<void(Scenario&)>& edit);
    // Live changes (drags): begin_live() records the undo point once, live() applies without
    // recording another.
    void begin_live();
    void live(const std::function<void(Scenario&)>& edit);

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    void undo();
    void redo();

    // Turns generated agents into explicit ones, so that agent k of prepared().agents is
    // scenario().agents[k]. Part of the change that needs it (call inside change/live).
    void bake(Scenario& s) const;
    // Index k of prepared().agents as an explicit agent of `s` (baking generators if needed).
    ScenarioAgent& explicit_agent(Scenario& s, std::size_t k) const;

    // Writes through a temporary file and a rename (never truncating the existing file).
    // Empty path: the document's own file. Throws InputError.
    void save(const std::filesystem::path& file = {});

  private:
    void apply(Scenario next);

    std::filesystem::path file_, shapes_dir_;
    Scenario scenario_;
    LoadedScenario prepared_;
    std::vector<Scenario> undo_, redo_;
    int revision_ = 0;
    bool dirty_ = false;
};

}  // namespace matrvo::ui
