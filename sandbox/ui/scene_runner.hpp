#pragma once
// The editor's live simulation: a Simulation (engine/steer) built from the edited scenario, stepped
// on demand, with a per-tick audit of the current state that drives the highlights and statistics:
// exact contact of the real outlines (red), and pairs that the selected method's representation
// reports as overlapping while the exact outlines do not (its false positives, orange).
// All per-tick buffers are members, reused across ticks.
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "render/scene_view.hpp"
#include "scenario/scenario.hpp"
#include "steer/simulation.hpp"

namespace matrvo::ui {

enum class Representation { disc = 0, ellipse = 1, ctmat = 2 };
inline constexpr int kRepresentations = 3;

struct RunStats {
    int steps = 0;
    double time = 0.0;
    double last_step_ms = 0.0;
    double mean_step_ms = 0.0;
    int at_goal = 0;
    int agents = 0;
    int exact_contacts_now = 0;      // pairs in exact contact this tick
    int exact_collision_pairs = 0;   // distinct pairs ever in exact contact
    long exact_collision_ticks = 0;  // pair-ticks in exact contact
    // "do these two collide within tau at the current velocities?" asked of each representation
    // and of the exact outlines, over pairs whose bounding discs can meet within tau.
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

    // Rebuilds the simulation at t = 0 from a prepared scenario. Threads >= 1.
    void reset(const LoadedScenario& scenario, int threads);
    void step();  // one scenario time step, then the audit
    bool audit_enabled = true;

    const RunStats& stats() const { return stats_; }
    std::size_t agent_count() const { return ids_.size(); }
    Vec2 position(std::size_t k) const;
    double heading(std::size_t k) const;
    const ShapeModel& shape(std::size_t k) const;
    // Index of the agent whose exact outline contains the world point, or -1 (topmost = last).
    int pick(const Vec2& world) const;

    // Snapshot for the renderer. `selected` is an agent index or -1.
    void fill_view(render::SceneView& view, int selected) const;

private:
    void audit();
    void place(std::size_t k);

    std::unique_ptr<Simulation> sim_;
    std::vector<AgentId> ids_;
    std::vector<std::shared_ptr<const ShapeModel>> shapes_;
    std::vector<Polygon> obstacles_;
    Representation selected_rep_ = Representation::ctmat;
    double tau_ = 3.0;
    double dt_ = 0.1;
    RunStats stats_;
    double total_ms_ = 0.0;

    // Per-shape convex pieces (local frame); per-agent placed pieces and circles (world frame).
    struct ShapeCache { const ShapeModel* shape; std::vector<Polygon> pieces; };
    std::vector<ShapeCache> shape_cache_;
    std::vector<int> agent_cache_;  // agent -> shape_cache_ index
    std::vector<std::vector<Polygon>> placed_;
    std::vector<std::vector<Circle>> circles_;
    std::vector<Vec2> pos_, vel_;
    std::vector<double> bound_r_;  // world bounding-disc radius about the origin of each agent
    std::vector<render::Highlight> highlight_;
    std::set<std::pair<int, int>> collided_pairs_;
    std::vector<std::vector<Vec2>> trails_;
    int trail_len_ = 24;
    static constexpr int kTrailEvery = 4;
    static constexpr std::size_t kTrailsForAll = 300;
};

}  // namespace matrvo::ui
