#pragma once
// Width of an agent across its direction of travel (paper Sec. 6, Fig. 10): the distance between
// the two tangent lines of the convex hull of its medial circles that are parallel to the travel
// direction. With the lines touching circles i and j the width is the paper's
//     w = r_i + r_j + d(c_i, c_j) cos(beta),
// so w is a piecewise sinusoid of the travel direction, with one piece per pair (i, j) of
// circles extreme on the two sides. The table stores those pieces exactly (no sampling) and
// answers "the smallest body rotation whose width fits a clearance" in closed form.
//
// Angles are in the body frame: travel angle psi = (world direction of travel) - heading. Rotating
// the body by delta (counter-clockwise) turns psi into psi - delta.
#include <optional>
#include <span>
#include <vector>

#include "geometry/held_bytes.hpp"
#include "matrvo/shape_model.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

// w(psi) = base + a cos(psi) + b sin(psi) for psi from `begin` up to the next piece's begin.
struct WidthPiece {
    double begin = 0.0;  // in [0, 2pi)
    double base = 0.0;   // r_i + r_j
    double a = 0.0, b = 0.0;
};

class WidthTable {
  public:
    WidthTable() = default;
    // Circles in the body frame (at most 32).
    explicit WidthTable(std::span<const Circle> circles);
    // The circles used by the CTMAT's tuples.
    explicit WidthTable(const Ctmat& ctmat);

    bool empty() const { return pieces_.empty(); }
    // Width across travel angle psi (body frame, rad).
    double width(double psi) const;
    double min_width() const { return min_; }
    double max_width() const { return max_; }
    std::span<const WidthPiece> pieces() const { return pieces_; }
    std::size_t memory_bytes() const { return held_bytes(pieces_); }

    // The rotation delta in (-pi/2, pi/2] of smallest magnitude such that
    // width(psi - delta) <= clearance; 0 when the current width fits; nullopt when no rotation
    // fits (clearance < min_width()).
    std::optional<double> fit_rotation(double psi, double clearance) const;

  private:
    std::vector<WidthPiece> pieces_;
    double min_ = 0.0, max_ = 0.0;
};

}  // namespace matrvo
