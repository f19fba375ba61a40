#include "cli/sweep_progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace matrvo::cli {

std::string format_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) return "?";
    const long s = std::lround(seconds);
    char buf[48];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%ld s", s);
    else if (s < 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    return buf;
}

SweepProgress::SweepProgress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}

SweepProgress::~SweepProgress() {
    if (drawn_) std::fputc('\n', stderr);
}

void SweepProgress::finished(std::size_t done, const std::string& what) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // The jobs left take as long as the ones done so far, on average: rough for a sweep whose
    // scenarios differ in size, since the order runs all jobs of one scenario together.
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(total_ - done);
    const std::string eta_text =
        done == total_ ? "done in " + format_duration(elapsed) : "eta " + format_duration(eta);
    if (!tty_) {
        std::fprintf(stderr, "sweep %zu/%zu %s (%s)\n", done, total_, what.c_str(),
                     eta_text.c_str());
        return;
    }
    constexpr std::size_t kWidth = 40;
    std::string bar(done * kWidth / total_, '#');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\rsweep [%s] %zu/%zu %-20s", bar.c_str(), done, total_, eta_text.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace matrvo::cli
