#pragma once
// `sandbox run SCENARIO.json --plot FILE.svg|png`: the run seen from above.
// Every agent's trajectory (the path of its origin) in its own colour, its
// exact outline every few seconds and at the end, start dots and goal crosses,
// obstacles in grey, the first tick of every exact collision (outlines
// intersecting, no Box2D skin) as a red cross, and the agents stalled at the
// end (docs/liveness.md) as diamonds. Metres are equal on both axes.
//
// This header needs no cairo, so that the tests can read the constants the
// picture is made with.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "matrvo/world.hpp"

namespace matrvo::cli::plot {

class PlotFile;

inline constexpr int kRunWidth = 1000;
inline constexpr int kRunHeight = 800;
// Trajectories are the only strokes of this width in the picture (one per
// agent), so that an SVG can be checked by counting them.
inline constexpr double kTrajectoryWidth = 1.75;
// Simulated seconds between two drawn outlines of every agent.
inline constexpr double kOutlineEverySeconds = 5.0;

// What the picture needs of a run, gathered tick by tick while the world runs.
class RunTrace {
  public:
    // Room for `max_ticks` ticks of every agent of `world` is reserved here, so
    // that observe() allocates nothing except when a collision starts.
    RunTrace(const World& world, int max_ticks);
    // Call once before the first tick and once after every tick.
    void observe(const World& world);

    struct Collision {
        Vec2 at;  // between the two outlines' closest vertices
        int tick;
        int a, b;
    };
    std::size_t agents() const { return agents_; }
    int ticks() const { return ticks_; }
    // Agent i's origin at every observed tick.
    std::vector<Vec2> trajectory(std::size_t i) const;
    // Poses of every agent at the ticks whose outlines are drawn (snapshot k,
    // agent i).
    std::size_t snapshots() const { return snapshot_ticks_.size(); }
    const Pose& snapshot_pose(std::size_t k, std::size_t i) const {
        return snapshot_poses_[k * agents_ + i];
    }
    const std::vector<Collision>& collisions() const { return collisions_; }

  private:
    std::size_t agents_;
    int ticks_ = 0;
    int outline_every_;
    std::vector<Vec2> positions_;  // [tick * agents_ + i]
    std::vector<int> snapshot_ticks_;
    std::vector<Pose> snapshot_poses_;
    std::vector<Collision> collisions_;
    std::vector<std::pair<int, int>> touching_;  // the pairs in contact at the last tick
};

// The chart of `trace`; `world` is the world it was gathered from, after its
// last tick (goals, obstacles, outlines, liveness).
void write_run_plot(PlotFile& file, const RunTrace& trace, const World& world);

}  // namespace matrvo::cli::plot
