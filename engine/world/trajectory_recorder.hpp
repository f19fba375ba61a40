#pragma once
// Writes every agent's pose per tick as CSV:
//     tick,time,agent,shape,x,y,heading,vx,vy
// Numbers use the shortest text that reads back to the same double. The file is written to a
// temporary name beside the target and renamed by finish(), so an interrupted run never leaves a
// truncated trajectory over an older one.
#include <filesystem>
#include <fstream>
#include <string>

#include "world/world.hpp"

namespace matrvo {

class TrajectoryRecorder {
public:
    // Throws InputError if `file` is the same file as `protect` (the scenario being run) or cannot
    // be written.
    TrajectoryRecorder(const std::filesystem::path& file, const std::filesystem::path& protect);
    ~TrajectoryRecorder();  // removes the temporary file unless finish() was called
    TrajectoryRecorder(const TrajectoryRecorder&) = delete;
    TrajectoryRecorder& operator=(const TrajectoryRecorder&) = delete;

    void record(const World& world);
    void finish();

private:
    std::filesystem::path file_, tmp_;
    std::ofstream out_;
    std::string line_;
    bool finished_ = false;
};

}  // namespace matrvo
