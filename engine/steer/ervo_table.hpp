#pragma once
// ERVO baseline: precomputed Minkowski sums of two elliptical agents by relative orientation.
// Each ellipse is replaced by a circumscribed polygon (contains it). For B's relative orientation
// phi = heading_B - heading_A in bin [phi_k, phi_k + bin), the entry is, in A's frame,
//   P(R(phi_c) Q_B) (+) disc(rho_B * 2 sin(bin / 4)) (+) (-P(E_A)),
// Q_B being B's ellipse centred at the origin, phi_c the bin centre and rho_B the largest vertex
// distance of B's polygon: rotating any point y of P(Q_B) by |phi - phi_c| <= bin / 2 moves it by
// at most |y| * 2 sin(bin / 4), so the entry contains the exact sum for every phi in the bin.
// The offset of B's ellipse from its body origin is rotated exactly at lookup time.
#include <numbers>
#include <vector>

#include "geometry/circle_hull.hpp"

namespace matrvo {

struct ErvoTableOptions {
    double bin = std::numbers::pi / 36.0;  // relative-orientation bin width (rad)
    int polygon_vertices = 16;             // vertices of each circumscribed polygon
};

class ErvoTable {
  public:
    ErvoTable() = default;
    // Ellipses in their agents' local frames (as in ShapeModel::ellipse).
    ErvoTable(const Ellipse& a, const Ellipse& b, const ErvoTableOptions& options = {});

    int bins() const { return static_cast<int>(entries_.size()); }
    double bin_width() const { return bin_; }
    int bin_of(double relative_heading) const;
    // Entry of a bin, in A's frame relative to A's body origin, without B's translation.
    const CircleHull& entry(int bin) const { return entries_[bin]; }
    size_t memory_bytes() const { return entries_.size() * sizeof(CircleHull); }

    // M = B (+) (-A) in world coordinates relative to A's position, for agents at the given poses.
    void lookup(const Vec2& pos_a, double heading_a, const Vec2& pos_b, double heading_b,
                CircleHull& out) const;

  private:
    std::vector<CircleHull> entries_;
    Vec2 offset_b_ = Vec2::Zero();  // B's ellipse centre in B's frame
    double bin_ = 0.0;
};

}  // namespace matrvo
