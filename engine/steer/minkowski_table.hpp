#pragma once
// Precomputed Minkowski sums of tuple pairs by relative orientation (paper Sec. 5).
//
// A tuple kind is (shape, tuple index). For kinds A and B and relative orientation
// phi = heading_B - heading_A in bin [k theta_E, (k + 1) theta_E), the entry is, in A's frame,
//     E_k = S_k(B - p_B) (+) (-A),
// where p_B is the centre of B's larger circle (the pivot of paper Fig. 9) and S_k(.) the swept
// tuple over the bin (geometry/swept_tuple.hpp), which contains R(phi)(B - p_B) for every phi in
// the bin. At run time the exact sum is
//     M = R(h_A) R(phi) (B - p_B) (+) R(h_A)(-A) + R(h_B) p_B + (x_B - x_A),
// so M is inside R(h_A) E_k + R(h_B) p_B + (x_B - x_A): look up the bin, rotate by h_A, translate.
// The pivot's own rotation is applied exactly, which is why only the smaller circle is swept.
//
// Entries are stored as circle hulls in the format of geometry/circle_hull.hpp (circles in
// counter-clockwise order of their outward normals plus the segment normals), so the VO code uses
// them without rebuilding a hull. Tables are built for every pair of registered shapes when a
// shape is added (at scene load), shared by all agents of a shape, and read-only afterwards, so
// concurrent lookups are safe.
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "matrvo/shape_model.hpp"

namespace matrvo {

struct MinkowskiTableOptions {
    double bin = std::numbers::pi / 36.0;  // theta_E, relative-orientation bin width (rad)
    int sweep_segments = 1;                // pieces of the swept arc per bin (1 or 2)
};

// Largest number of boundary circles of one entry (for sweep_segments <= 2).
inline constexpr int kTableHullCapacity = 16;
using TableHull = CircleHullN<kTableHullCapacity>;

class MinkowskiTable {
  public:
    explicit MinkowskiTable(const MinkowskiTableOptions& options = {});

    // Registers a shape's tuples and builds its entries against every registered shape, in both
    // orders (including itself). Returns the shape id (0, 1, ...).
    int add_shape(const Ctmat& ctmat);

    int shape_count() const { return static_cast<int>(shape_first_kind_.size()); }
    int kind_count() const { return static_cast<int>(kinds_.size()); }
    // Global kind id of tuple `tuple` of shape `shape`.
    int kind(int shape, int tuple) const {
        return shape_first_kind_[static_cast<size_t>(shape)] + tuple;
    }
    int bins() const { return bins_; }
    double bin_width() const { return bin_; }
    int bin_of(double relative_heading) const;

    std::size_t entry_count() const { return offset_.size() - 1; }
    std::size_t memory_bytes() const;
    // The entries whose agent A is a tuple of `shape` (their circles, normals and offsets): over
    // every shape these sum to memory_bytes() less the kind and pair indexes.
    std::size_t memory_bytes_of_shape(int shape) const;

    // Entry of (ka, kb, bin): circles of E_k in A's frame, without B's pivot translation.
    std::span<const Circle> entry_circles(int ka, int kb, int bin) const;

    // M = B (+) (-A) for agents at the given poses, in world coordinates relative to A's
    // position (x_B - x_A is `rel_pos`); cs/sn are cos/sin of the headings.
    template <int N>
    void lookup(int ka, double heading_a, double cs_a, double sn_a, int kb, double heading_b,
                double cs_b, double sn_b, const Vec2& rel_pos, CircleHullN<N>& out) const {
        static_assert(N >= kTableHullCapacity);
        const std::uint32_t e = entry_index(ka, kb, bin_of(heading_b - heading_a));
        const Vec2 t = rotate(kinds_[static_cast<size_t>(kb)].pivot, cs_b, sn_b) + rel_pos;
        out.clear();
        for (std::uint32_t i = offset_[e]; i < offset_[e + 1]; ++i)
            out.push({rotate(circle_[i].c, cs_a, sn_a) + t, circle_[i].r},
                     rotate(normal_[i], cs_a, sn_a));
    }
    template <int N>
    void lookup(int ka, double heading_a, int kb, double heading_b, const Vec2& rel_pos,
                CircleHullN<N>& out) const {
        lookup(ka, heading_a, std::cos(heading_a), std::sin(heading_a), kb, heading_b,
               std::cos(heading_b), std::sin(heading_b), rel_pos, out);
    }

  private:
    struct Kind {
        int shape = 0;
        Circle a0, a1;              // the tuple as agent A (its own frame)
        Circle b0, b1;              // the tuple as agent B, relative to its pivot
        Vec2 pivot = Vec2::Zero();  // centre of the larger circle, own frame
    };
    std::uint32_t entry_index(int ka, int kb, int bin) const {
        return pair_[static_cast<size_t>(ka) * kinds_.size() + static_cast<size_t>(kb)] +
               static_cast<std::uint32_t>(bin);
    }
    void build_pair(int ka, int kb);

    double bin_ = 0.0;
    int bins_ = 0;
    int segments_ = 1;
    std::vector<Kind> kinds_;
    std::vector<int> shape_first_kind_;
    std::vector<std::uint32_t> pair_;       // first entry of (ka, kb) at ka * kinds + kb
    std::vector<std::uint32_t> offset_{0};  // entry e: boundary circles [offset_[e], offset_[e+1])
    std::vector<Circle> circle_;
    std::vector<Vec2> normal_;
};

}  // namespace matrvo
