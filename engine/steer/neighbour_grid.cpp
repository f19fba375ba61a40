#include "steer/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

namespace {
// Enough cells to keep a few items per cell, few enough that a sparse scene does not allocate a
// huge empty grid.
constexpr double kItemsPerCell = 1.0;  // measured best of 1, 2, 4 (bench_kernels BM_NeighbourGrid)
constexpr std::size_t kMaxCellsPerItem = 4;
}  // namespace

void NeighbourGrid::build(std::span<const Vec2> centres, std::span<const double> radii,
                          double cell_size) {
    const std::size_t n = centres.size();
    x_.resize(n);
    y_.resize(n);
    r_.resize(n);
    double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
    r_max_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        x_[i] = centres[i].x();
        y_[i] = centres[i].y();
        r_[i] = radii[i];
        if (i == 0) {
            min_x = max_x = x_[i];
            min_y = max_y = y_[i];
        } else {
            min_x = std::min(min_x, x_[i]);
            max_x = std::max(max_x, x_[i]);
            min_y = std::min(min_y, y_[i]);
            max_y = std::max(max_y, y_[i]);
        }
        r_max_ = std::max(r_max_, r_[i]);
    }
    const double w = std::max(max_x - min_x, 1e-6), h = std::max(max_y - min_y, 1e-6);
    if (cell_size <= 0)
        cell_size = n > 0 ? std::sqrt(w * h * kItemsPerCell / static_cast<double>(n)) : 1.0;
    cell_size = std::max(cell_size, 1e-3 * std::max(w, h));
    cell_size = std::max(cell_size, 1e-9);
    // Cap the cell count (a long thin scene would otherwise get many empty cells).
    const double max_cells = static_cast<double>(kMaxCellsPerItem * n + 16);
    while ((std::floor(w / cell_size) + 1) * (std::floor(h / cell_size) + 1) > max_cells)
        cell_size *= 1.5;
    cell_ = cell_size;
    inv_cell_ = 1.0 / cell_size;
    min_x_ = min_x;
    min_y_ = min_y;
    nx_ = static_cast<int>(std::floor(w * inv_cell_)) + 1;
    ny_ = static_cast<int>(std::floor(h * inv_cell_)) + 1;
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

    cell_start_.assign(cells + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int cx = std::clamp(static_cast<int>((x_[i] - min_x_) * inv_cell_), 0, nx_ - 1);
        const int cy = std::clamp(static_cast<int>((y_[i] - min_y_) * inv_cell_), 0, ny_ - 1);
        const std::uint32_t c = static_cast<std::uint32_t>(cy * nx_ + cx);
        cell_of_[i] = c;
        ++cell_start_[c + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
    sorted_id_.resize(n);
    sorted_x_.resize(n);
    sorted_y_.resize(n);
    sorted_r_.resize(n);
    // Fill each cell in input order, using cell_start_[c] as the write cursor of cell c; after
    // the loop every cursor stands at the next cell's start, which the shift below undoes.
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t c = cell_of_[i];
        const std::uint32_t slot = cell_start_[c]++;
        sorted_id_[slot] = static_cast<std::uint32_t>(i);
        sorted_x_[slot] = x_[i];
        sorted_y_[slot] = y_[i];
        sorted_r_[slot] = r_[i];
    }
    // Every start moved to the next cell's start: shift back by one cell.
    for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
    cell_start_[0] = 0;
}

bool NeighbourGrid::less(const Neighbour& a, const Neighbour& b) const {
    if (a.gap != b.gap) return a.gap < b.gap;
    if (x_[a.index] != x_[b.index]) return x_[a.index] < x_[b.index];
    if (y_[a.index] != y_[b.index]) return y_[a.index] < y_[b.index];
    return a.index < b.index;
}

// Keeps out[0..count) sorted and at most out.size() long (insertion: k is small, ~10).
void NeighbourGrid::insert(std::span<Neighbour> out, std::size_t& count, const Neighbour& n) const {
    const std::size_t cap = out.size();
    if (count == cap && !less(n, out[cap - 1])) return;
    std::size_t pos = count < cap ? count++ : cap - 1;
    while (pos > 0 && less(n, out[pos - 1])) {
        out[pos] = out[pos - 1];
        --pos;
    }
    out[pos] = n;
}

std::size_t NeighbourGrid::query(std::uint32_t self, double range, std::span<Neighbour> out) const {
    if (out.empty() || x_.empty()) return 0;
    const double qx = x_[self], qy = y_[self], qr = r_[self];
    const int cx = std::clamp(static_cast<int>((qx - min_x_) * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((qy - min_y_) * inv_cell_), 0, ny_ - 1);
    const int max_ring = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy});
    std::size_t count = 0;
    for (int d = 0; d <= max_ring; ++d) {
        // Every centre in ring d is at least (d - 1) cells away from the query point.
        const double min_gap = (d - 1) * cell_ - qr - r_max_;
        if (d > 0 && min_gap >= range) break;
        if (count == out.size() && min_gap > out[count - 1].gap) break;
        const int y0 = std::max(cy - d, 0), y1 = std::min(cy + d, ny_ - 1);
        for (int y = y0; y <= y1; ++y) {
            const bool edge_row = (y == cy - d || y == cy + d);
            const int step = edge_row ? 1 : 2 * d;  // d > 0 on inner rows
            for (int x = cx - d; x <= cx + d; x += step) {
                if (x < 0 || x >= nx_) continue;
                const std::size_t c = static_cast<std::size_t>(y * nx_ + x);
                // Candidates farther than the current limit are rejected on the squared centre
                // distance, without a square root: gap <= limit <=> d <= limit + qr + r. The slack
                // keeps rounding from rejecting an exact tie, which insert() decides exactly.
                const double limit =
                    count == out.size() ? std::min(range, out[count - 1].gap) : range;
                for (std::uint32_t s = cell_start_[c], e = cell_start_[c + 1]; s < e; ++s) {
                    const double dx = sorted_x_[s] - qx, dy = sorted_y_[s] - qy;
                    const double d2 = dx * dx + dy * dy;
                    const double reach = (limit + qr + sorted_r_[s]) * (1.0 + 1e-12) + 1e-12;
                    if (reach < 0 || d2 > reach * reach) continue;
                    const std::uint32_t id = sorted_id_[s];
                    if (id == self) continue;
                    const double gap = std::sqrt(d2) - qr - sorted_r_[s];
                    if (gap >= range) continue;
                    insert(out, count, Neighbour{gap, id});
                }
            }
        }
    }
    return count;
}

std::size_t NeighbourGrid::query_brute_force(std::uint32_t self, double range,
                                             std::span<Neighbour> out) const {
    if (out.empty()) return 0;
    std::size_t count = 0;
    for (std::uint32_t i = 0; i < x_.size(); ++i) {
        if (i == self) continue;
        const double dx = x_[i] - x_[self], dy = y_[i] - y_[self];
        const double gap = std::sqrt(dx * dx + dy * dy) - r_[self] - r_[i];
        if (gap < range) insert(out, count, Neighbour{gap, i});
    }
    return count;
}

}  // namespace matrvo
