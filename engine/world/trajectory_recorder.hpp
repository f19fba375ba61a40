#pragma once
// Writes every agent's pose per tick as CSV:
//     tick,time,agent,shape,x,y,heading,vx,vy,target_x,target_y,stalled,turn
// target: where the agent steers this tick (the next route node around obstacles, the next
// waypoint or the goal; empty without one); stalled (0 or 1) and turn (rad, clockwise): the
// liveness layer's decision of the last step (docs/liveness_layer.md). The last four tell why an
// agent does not get home: a target that flips between two points, a stall that never ends.
// Numbers use the shortest text that reads back to the same double. The file is written through
// an AtomicFile (geometry/atomic_file.hpp): a uniquely named temporary beside the target, renamed
// by finish(), so an interrupted run (an error, SIGINT, SIGTERM) never leaves a truncated
// trajectory over an older one, nor a temporary behind.
#include <filesystem>
#include <string>

#include "geometry/atomic_file.hpp"
#include "matrvo/world.hpp"

namespace matrvo {

class TrajectoryRecorder {
  public:
    // Throws InputError (field --record) if `file` is the same file as `protect` (the scenario
    // being run), is not a regular file, or cannot be written. Destroyed without finish(), the
    // recorder removes its temporary and leaves any old `file` as it was.
    TrajectoryRecorder(const std::filesystem::path& file, const std::filesystem::path& protect);

    void record(const World& world);
    void finish();

  private:
    AtomicFile out_;
    std::string line_;
};

}  // namespace matrvo
