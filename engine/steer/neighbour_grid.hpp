#pragma once
// Neighbour search for the steering step: a uniform grid over the agents' bounding discs, rebuilt
// every step by a counting sort (O(N), no allocation once grown), queried for the k nearest
// neighbours row by row outward from the query, each row over the cells still within reach of the
// current k-th gap (docs/simulation.md says why a grid and not a k-d tree). Distances are measured
// between bounding discs, surface to surface ("gap"), so that a long bus sees its neighbours by its
// extent, not by its centre.
//
// Ordering is total and geometric: (gap, centre x, centre y, input index), so the chosen
// neighbours and their order do not depend on the order of the input, except for agents whose
// bounding discs coincide exactly.
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/held_bytes.hpp"
#include "matrvo/types.hpp"

namespace matrvo {

struct Neighbour {
    double gap = 0.0;         // |c_a - c_b| - r_a - r_b (negative when the discs overlap)
    std::uint32_t index = 0;  // index into the arrays given to build()
};

class NeighbourGrid {
  public:
    // centres/radii: bounding discs, one per item. cell_size <= 0 picks one from the density.
    void build(std::span<const Vec2> centres, std::span<const double> radii, double cell_size = 0);

    // Up to out.size() nearest items with gap < range, excluding `self`, nearest first.
    // Returns the number written.
    std::size_t query(std::uint32_t self, double range, std::span<Neighbour> out) const;

    // The same query by exhaustive search (reference for tests).
    std::size_t query_brute_force(std::uint32_t self, double range, std::span<Neighbour> out) const;

    std::size_t size() const { return x_.size(); }
    double cell_size() const { return cell_; }
    // Bytes the grid's arrays hold.
    std::size_t memory_bytes() const {
        return held_bytes(x_, y_, r_, cell_start_, sorted_id_, sorted_x_, sorted_y_, sorted_r_,
                          cell_of_);
    }

  private:
    // Input copies (indexed by input index).
    std::vector<double> x_, y_, r_;
    // Items sorted by cell: CSR layout, with coordinates copied for locality.
    std::vector<std::uint32_t> cell_start_;  // size cells + 1
    std::vector<std::uint32_t> sorted_id_;
    std::vector<double> sorted_x_, sorted_y_, sorted_r_;
    std::vector<std::uint32_t> cell_of_;
    double min_x_ = 0, min_y_ = 0, cell_ = 1, inv_cell_ = 1, r_max_ = 0;
    // Absolute slack on the cell geometry: an item's cell and the query's position relative to
    // the grid are rounded, so a cell may hold a centre a few ulps (of the box size) outside it.
    double margin_ = 0;
    int nx_ = 1, ny_ = 1;
};

}  // namespace matrvo
