#pragma once
// Progress of a sweep on stderr: on a terminal, a bar with the jobs done and the estimated time
// left (as cli/progress.hpp draws it, plus the estimate); otherwise one line per finished job, so
// that a batch log (Slurm, GNU parallel) shows how far a sweep got.
#include <chrono>
#include <cstddef>
#include <string>

namespace matrvo::cli {

// "1:02:03", "2:03", "7 s"; "?" for a negative or non-finite estimate.
std::string format_duration(double seconds);

class SweepProgress {
  public:
    explicit SweepProgress(std::size_t total);
    ~SweepProgress();  // ends the bar's line if one was drawn
    // Called (from one thread at a time) when the `done`-th job of `total` has finished.
    void finished(std::size_t done, const std::string& what);

  private:
    std::size_t total_;
    bool tty_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace matrvo::cli
