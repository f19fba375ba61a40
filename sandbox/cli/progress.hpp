#pragma once
// A progress bar on stderr, drawn only when stderr is a terminal (pipes and logs stay clean).
#include <string>

namespace matrvo::cli {

class Progress {
  public:
    explicit Progress(std::string label);
    ~Progress();  // ends the line if anything was drawn
    void update(int done, int total);

  private:
    std::string label_;
    bool tty_ = false;
    bool drawn_ = false;
    int last_permille_ = -1;
};

}  // namespace matrvo::cli
