#include "steer/minkowski_table.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "geometry/held_bytes.hpp"
#include "geometry/swept_tuple.hpp"

namespace matrvo {

namespace {

// Each bin is swept slightly wider than itself so that a relative heading rounded into the bin
// from just outside is still covered (1e-9 rad moves a point 10 m away by 10 nm).
constexpr double kBinSlack = 1e-9;

}  // namespace

MinkowskiTable::MinkowskiTable(const MinkowskiTableOptions& options)
    : bin_(options.bin), segments_(options.sweep_segments) {
    if (!(bin_ > 0.0) || bin_ > kTwoPi)
        throw std::invalid_argument("MinkowskiTable: bin width must be in (0, 2pi]");
    if (segments_ < 1 || segments_ > 2)
        throw std::invalid_argument("MinkowskiTable: sweep_segments must be 1 or 2");
    bins_ = static_cast<int>(std::ceil(kTwoPi / bin_ - 1e-9));
}

int MinkowskiTable::bin_of(double rel) const {
    return angle_bin(rel, bin_, bins_);
}

std::size_t MinkowskiTable::memory_bytes() const {
    return held_bytes(offset_, circle_, normal_, pair_, kinds_);
}

std::size_t MinkowskiTable::memory_bytes_of_shape(int shape) const {
    const std::size_t n = kinds_.size();
    const auto bins = static_cast<std::uint32_t>(bins_);
    std::size_t bytes = 0;
    for (std::size_t ka = 0; ka < n; ++ka) {
        if (kinds_[ka].shape != shape) continue;
        for (std::size_t kb = 0; kb < n; ++kb) {
            const std::uint32_t e = pair_[ka * n + kb];
            const std::size_t circles = offset_[e + bins] - offset_[e];
            bytes += circles * (sizeof(Circle) + sizeof(Vec2)) + bins * sizeof(std::uint32_t);
        }
    }
    return bytes;
}

std::span<const Circle> MinkowskiTable::entry_circles(int ka, int kb, int bin) const {
    const std::uint32_t e = entry_index(ka, kb, bin);
    return {circle_.data() + offset_[e], offset_[e + 1] - offset_[e]};
}

int MinkowskiTable::add_shape(const Ctmat& ctmat) {
    if (ctmat.tuples.empty()) throw std::invalid_argument("MinkowskiTable: shape without tuples");
    const int shape = shape_count();
    const int old_kinds = kind_count();
    shape_first_kind_.push_back(old_kinds);
    for (const TupleIndex& t : ctmat.tuples) {
        const auto n = static_cast<int>(ctmat.circles.size());
        if (t.i < 0 || t.j < 0 || t.i >= n || t.j >= n)
            throw std::invalid_argument("MinkowskiTable: tuple index out of range");
        Kind k;
        k.shape = shape;
        k.a0 = ctmat.circles[static_cast<size_t>(t.i)];
        k.a1 = ctmat.circles[static_cast<size_t>(t.j)];
        k.pivot = k.a0.r >= k.a1.r ? k.a0.c : k.a1.c;
        k.b0 = {k.a0.c - k.pivot, k.a0.r};
        k.b1 = {k.a1.c - k.pivot, k.a1.r};
        kinds_.push_back(k);
    }
    // Re-index the pair table for the new kind count, then build the new pairs.
    const auto nk = static_cast<std::size_t>(kind_count());
    std::vector<std::uint32_t> pairs(nk * nk, 0);
    for (std::size_t a = 0; a < static_cast<std::size_t>(old_kinds); ++a)
        for (std::size_t b = 0; b < static_cast<std::size_t>(old_kinds); ++b)
            pairs[a * nk + b] = pair_[a * static_cast<std::size_t>(old_kinds) + b];
    pair_ = std::move(pairs);
    for (int a = 0; a < kind_count(); ++a)
        for (int b = 0; b < kind_count(); ++b)
            if (a >= old_kinds || b >= old_kinds) build_pair(a, b);
    // Tables are read-only from here on: keep only what they use.
    offset_.shrink_to_fit();
    circle_.shrink_to_fit();
    normal_.shrink_to_fit();
    return shape;
}

void MinkowskiTable::build_pair(int ka, int kb) {
    const Kind& A = kinds_[static_cast<size_t>(ka)];
    const Kind& B = kinds_[static_cast<size_t>(kb)];
    pair_[static_cast<size_t>(ka) * kinds_.size() + static_cast<size_t>(kb)] =
        static_cast<std::uint32_t>(offset_.size() - 1);

    std::array<Circle, 8> swept;
    std::array<Circle, 16> sum;
    std::array<SupportArc, 2 * kMaxEnvelopeCircles> env;
    const bool a_single = A.a0.c == A.a1.c && A.a0.r == A.a1.r;
    for (int k = 0; k < bins_; ++k) {
        const double lo = k * bin_ - kBinSlack;
        const double hi = std::min((k + 1) * bin_, kTwoPi) + kBinSlack;
        const int ns = swept_tuple(B.b0, B.b1, Vec2::Zero(), lo, hi, segments_, swept);
        int n = 0;
        for (int s = 0; s < ns; ++s) {
            sum[static_cast<size_t>(n++)] = {swept[static_cast<size_t>(s)].c - A.a0.c,
                                             swept[static_cast<size_t>(s)].r + A.a0.r};
            if (!a_single)
                sum[static_cast<size_t>(n++)] = {swept[static_cast<size_t>(s)].c - A.a1.c,
                                                 swept[static_cast<size_t>(s)].r + A.a1.r};
        }
        const int na =
            support_envelope(std::span<const Circle>(sum.data(), static_cast<size_t>(n)), env);
        if (na > kTableHullCapacity)
            throw std::logic_error("MinkowskiTable: entry exceeds the hull capacity");
        // Circle k owns the normals from env[k].begin to env[k+1].begin: the segment leaving
        // it has the outward normal at env[k+1].begin.
        for (int i = 0; i < na; ++i) {
            const double next = env[static_cast<size_t>((i + 1) % na)].begin;
            circle_.push_back(env[static_cast<size_t>(i)].circle);
            normal_.push_back(na == 1 ? Vec2::UnitX() : Vec2(std::cos(next), std::sin(next)));
        }
        offset_.push_back(static_cast<std::uint32_t>(circle_.size()));
    }
}

}  // namespace matrvo
