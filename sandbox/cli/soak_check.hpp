#pragma once
// The verdict of `sandbox soak`, as pure functions: memory samples at checkpoints, the resident
// set read from /proc/self/statm, and whether the growth between the first and the last
// checkpoint stays within the bound.
#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

namespace matrvo::cli {

struct MemorySample {
    long step = 0;
    long long rss_bytes = 0;      // resident now (/proc/self/statm)
    long long max_rss_bytes = 0;  // peak resident so far (getrusage ru_maxrss)
};

// The resident set in bytes from the text of /proc/<pid>/statm ("size resident shared text lib
// data dt", in pages); nullopt if the text does not start with two non-negative integers.
inline std::optional<long long> statm_resident_bytes(std::string_view statm, long page_bytes) {
    long long fields[2] = {0, 0};
    const char* p = statm.data();
    const char* end = statm.data() + statm.size();
    for (long long& f : fields) {
        while (p < end && *p == ' ') ++p;
        const auto [next, ec] = std::from_chars(p, end, f);
        if (ec != std::errc() || next == p || f < 0) return std::nullopt;
        p = next;
    }
    if (page_bytes <= 0) return std::nullopt;
    return fields[1] * page_bytes;
}

// Growth between two checkpoints: the larger of the growth of the resident set and of its peak
// (a leak raises both; a transient spike raises the peak).
inline long long memory_growth_bytes(const MemorySample& first, const MemorySample& last) {
    return std::max(last.rss_bytes - first.rss_bytes, last.max_rss_bytes - first.max_rss_bytes);
}

inline bool memory_growth_ok(const MemorySample& first, const MemorySample& last,
                             long long bound_bytes) {
    return memory_growth_bytes(first, last) <= bound_bytes;
}

// The steps at which memory is sampled: `first` (clamped to the run) and the last step, once
// each, in order.
struct Checkpoints {
    long first = 0;
    long last = 0;
};
inline Checkpoints soak_checkpoints(long first, long steps) {
    return Checkpoints{std::clamp(first, 0L, std::max(0L, steps)), std::max(0L, steps)};
}

}  // namespace matrvo::cli
