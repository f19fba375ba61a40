#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace matrvo::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() {
    if (drawn_) std::fputc('\n', stderr);
}

void Progress::update(int done, int total) {
    if (!tty_ || total <= 0) return;
    const int permille = static_cast<int>(1000LL * done / total);
    if (permille == last_permille_) return;  // redraw at most 1000 times
    last_permille_ = permille;
    constexpr int kWidth = 40;
    const int filled = permille * kWidth / 1000;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\r%s [%s] %d/%d", label_.c_str(), bar.c_str(), done, total);
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace matrvo::cli
