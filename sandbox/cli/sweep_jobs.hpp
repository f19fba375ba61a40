#pragma once
// The jobs of a sweep (docs/sweeps.md): every combination of scenario, seed, parameter values and
// method is one job, numbered in a fixed order so that the same spec gives the same numbering on
// every machine. Pure functions, header-only so that the tests can check them directly.
//
// Order (the last axis varies fastest): scenario, seed, the parameters (keys in alphabetical
// order, each key's values in the order listed), method. Methods vary fastest so that the jobs
// that share one prepared scene (same scenario, seed and parameters) are neighbours.
#include <charconv>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "matrvo/input_error.hpp"

namespace matrvo::cli {

// The length of each axis of a sweep.
struct SweepAxes {
    std::size_t scenarios = 0;
    std::size_t seeds = 1;
    std::vector<std::size_t> params;  // one entry per parameter key, in key order
    std::size_t methods = 0;
};

// Which value of each axis one job takes.
struct JobCoords {
    std::size_t scenario = 0, seed = 0, method = 0;
    std::vector<std::size_t> params;
    bool operator==(const JobCoords&) const = default;
};

// More jobs than this is a spec error, not a long wait: it also keeps every product below
// overflow.
inline constexpr std::size_t kMaxSweepJobs = 10'000'000;

// The number of jobs, or 0 when an axis is empty; kMaxSweepJobs + 1 when past the limit.
inline std::size_t job_count(const SweepAxes& a) {
    std::vector<std::size_t> lengths{a.scenarios, a.seeds, a.methods};
    lengths.insert(lengths.end(), a.params.begin(), a.params.end());
    std::size_t n = 1;
    for (std::size_t len : lengths) {
        if (len == 0) return 0;
        if (n > kMaxSweepJobs / len) return kMaxSweepJobs + 1;
        n *= len;
    }
    return n;
}

// The combination of job `index` (0 <= index < job_count): a mixed-radix number whose digits
// are the axes, method the least significant.
inline JobCoords job_coords(const SweepAxes& a, std::size_t index) {
    JobCoords c;
    c.method = index % a.methods;
    index /= a.methods;
    c.params.resize(a.params.size());
    for (std::size_t k = a.params.size(); k-- > 0;) {
        c.params[k] = index % a.params[k];
        index /= a.params[k];
    }
    c.seed = index % a.seeds;
    c.scenario = index / a.seeds;
    return c;
}

// --shard I/N: the I-th of N slices (1-based), holding the jobs whose index % N == I - 1.
struct Shard {
    std::size_t index = 1, count = 1;
    bool holds(std::size_t job) const { return job % count == index - 1; }
};

// Parses "I/N" with 1 <= I <= N <= 1e6. Throws InputError naming --shard.
inline Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    const auto number = [&](std::size_t from, std::size_t to, std::size_t& out) {
        const char* b = text.data() + from;
        const char* e = text.data() + to;
        const auto [p, ec] = std::from_chars(b, e, out);
        return b != e && ec == std::errc() && p == e;
    };
    Shard s;
    if (slash == std::string::npos || !number(0, slash, s.index) ||
        !number(slash + 1, text.size(), s.count))
        throw InputError("", "--shard", "expected I/N (e.g. 2/8), not '" + text + "'");
    if (s.count < 1 || s.count > 1'000'000)
        throw InputError("", "--shard",
                         "N = " + std::to_string(s.count) + " is out of range (1..1000000)");
    if (s.index < 1 || s.index > s.count)
        throw InputError("", "--shard",
                         "I = " + std::to_string(s.index) + " is out of range (1.." +
                             std::to_string(s.count) + ")");
    return s;
}

// DIR/jobs/<name>: the index, zero-padded to six digits so that a listing sorts in job order.
inline std::string job_file_name(std::size_t index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%06zu.json", index);
    return buf;
}

// One CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
inline std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string q = "\"";
    for (char c : text) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

}  // namespace matrvo::cli
