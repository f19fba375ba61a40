#pragma once
// The editor's live run: the Box2D World (engine/world) built from the edited scenario, the same
// path as `sandbox run`, stepped on demand. Box2D owns the rigid bodies; the statistics come from
// the World's exact contact counts and from the engine's Auditor (the physics-validated audit of
// `sandbox audit`), and the highlights from the engine's exact and proxy contact tests:
// exact contact of the real outlines (red), and pairs that the selected method's representation
// reports as overlapping while the exact outlines do not (its false positives, orange).
// All per-tick buffers are members, reused across ticks.
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "matrvo/audit.hpp"
#include "matrvo/broad_phase.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/world.hpp"
#include "render/scene_view.hpp"

namespace matrvo::ui {

enum class Representation { disc = 0, ellipse = 1, ctmat = 2 };
inline constexpr int kRepresentations = 3;

struct RunStats {
    int steps = 0;
    double time = 0.0;
    double last_step_ms = 0.0;  // the World's steering + physics time of the last tick
    double mean_step_ms = 0.0;
    int at_goal = 0;
    int agents = 0;
    int exact_contacts_now = 0;      // pairs in exact contact this tick
    int exact_collision_pairs = 0;   // distinct pairs ever in exact contact (World's count)
    long exact_collision_ticks = 0;  // pair-ticks in exact contact (World's count)
    // The engine's audit (docs/audit.md): "do these two collide within tau at the current
    // velocities?" asked of each representation and of the exact outlines, over pairs within
    // neighbour range, before every tick.
    std::array<long, kRepresentations> predicted{};
    std::array<long, kRepresentations> false_positives{};
    double fp_ratio(Representation r) const {
        const long p = predicted[static_cast<int>(r)];
        return p > 0 ? static_cast<double>(false_positives[static_cast<int>(r)]) / p : 0.0;
    }
};

class SceneRunner {
  public:
    SceneRunner();
    ~SceneRunner();

    // Rebuilds the world at t = 0 from a prepared scenario, with the scenario's method. Threads
    // >= 1.
    void reset(const LoadedScenario& scenario, int threads);
    void step();  // audit of the current state (if enabled), one World tick, highlights
    bool audit_enabled = true;

    const RunStats& stats() const { return stats_; }
    std::size_t agent_count() const { return world_ ? world_->agent_count() : 0; }
    Vec2 position(std::size_t k) const { return world_->pose(k).position; }
    double heading(std::size_t k) const { return world_->pose(k).angle; }
    const ShapeModel& shape(std::size_t k) const { return world_->shape(k); }
    // The World being run (null before the first reset).
    const World* world() const { return world_.get(); }
    // Index of the agent whose exact outline contains the world point, or -1 (topmost = last).
    int pick(const Vec2& world) const;

    // Snapshot for the renderer. `selected` is an agent index or -1.
    void fill_view(render::SceneView& view, int selected) const;

  private:
    void highlight();
    void copy_stats();

    std::unique_ptr<World> world_;
    std::unique_ptr<Auditor> auditor_;
    std::vector<Polygon> obstacles_;
    Representation selected_rep_ = Representation::ctmat;
    RunStats stats_;

    // Highlight pass: bounding discs, placed proxies, candidate pairs (reused buffers).
    std::vector<double> bound_r_;  // bounding-disc radius of every proxy about the agent origin
    std::vector<Vec2> centres_;
    std::vector<std::vector<Circle>> circles_;
    std::vector<std::pair<int, int>> pairs_;
    BroadPhase broad_;
    std::vector<render::Highlight> highlight_;
    std::vector<std::vector<Vec2>> trails_;
    int trail_len_ = 24;
    static constexpr int kTrailEvery = 4;
    static constexpr std::size_t kTrailsForAll = 300;
};

}  // namespace matrvo::ui
