#include "steer/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

namespace {
// Enough cells to keep a few items per cell, few enough that a sparse scene does not allocate a
// huge empty grid. One item per cell: measured best overall of 0.5, 1, 2 and 4 for the row-by-row
// query (bench_kernels BM_NeighbourGrid and a lattice of mixed radii; 2 and 4 win only on a random
// crowd).
constexpr double kItemsPerCell = 1.0;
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
    // Cell assignment and the row/column bounds of query() are computed relative to the box, each
    // with a rounding error of a few ulps of w + h + cell; 1e-12 of it covers that many times.
    margin_ = 1e-12 * (w + h + cell_size);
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

namespace {

// The order of the neighbours (header): gap, centre x, centre y, input index.
struct Order {
    const double* x;
    const double* y;
    bool operator()(const Neighbour& a, const Neighbour& b) const {
        if (a.gap != b.gap) return a.gap < b.gap;
        if (x[a.index] != x[b.index]) return x[a.index] < x[b.index];
        if (y[a.index] != y[b.index]) return y[a.index] < y[b.index];
        return a.index < b.index;
    }
};

// Keeps out[0..count) sorted and at most out.size() long (insertion: k is small, ~10). A
// file-local function, so that it is inlined (the library is built position independent, where a
// member function with external linkage stays an out-of-line call).
inline void insert(std::span<Neighbour> out, std::size_t& count, const Neighbour& n, Order less) {
    const std::size_t cap = out.size();
    if (count == cap && !less(n, out[cap - 1])) return;
    std::size_t pos = count < cap ? count++ : cap - 1;
    while (pos > 0 && less(n, out[pos - 1])) {
        out[pos] = out[pos - 1];
        --pos;
    }
    out[pos] = n;
}

}  // namespace

std::size_t NeighbourGrid::query(std::uint32_t self, double range, std::span<Neighbour> out) const {
    if (out.empty() || x_.empty()) return 0;
    const std::size_t cap = out.size();
    const Order less{x_.data(), y_.data()};
    const double qx = x_[self], qy = y_[self], qr = r_[self];
    // The query relative to the box, as build() placed the items.
    const double px = qx - min_x_, py = qy - min_y_;
    const int cx = std::clamp(static_cast<int>(px * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(py * inv_cell_), 0, ny_ - 1);
    std::size_t count = 0;
    // Items with gap > limit cannot enter (a tie can, by the order): range until out is full, then
    // the k-th gap. An item passes the candidate test below only if its centre distance is within
    // (limit + qr + r) * (1 + 1e-12) + 1e-12; `reach` is that bound for the largest radius, plus
    // the slack of the cell geometry, so rows, cells and items beyond it are skipped only when
    // none of their items could pass. Both are updated on insertion only.
    double limit = range;
    double lq = limit + qr;
    const auto reach_of = [&](double lim) {
        return (lim + qr + r_max_) * (1.0 + 1e-12) + 1e-12 + margin_;
    };
    double reach = reach_of(limit);
    double reach2 = reach * reach;
    if (reach < 0) return 0;  // range below -(qr + r_max): nothing can be that close
    // Scans the items of cells [x0, x1] of row y, which are contiguous in the sorted arrays (one
    // loop per row, not per cell); false when no further item can enter.
    const auto scan_cells = [&](int y, int x0, int x1) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_);
        for (std::uint32_t s = cell_start_[row + x0], e = cell_start_[row + x1 + 1]; s < e; ++s) {
            const double dx = sorted_x_[s] - qx, dy = sorted_y_[s] - qy;
            const double d2 = dx * dx + dy * dy;
            if (d2 > reach2) continue;  // cheap first cut, before the radius is loaded
            // gap <= limit <=> d <= limit + qr + r, on the squared centre distance, without a
            // square root. The slack keeps rounding from rejecting an exact tie, which insert()
            // decides exactly.
            const double r = sorted_r_[s];
            const double reach_s = (lq + r) * (1.0 + 1e-12) + 1e-12;
            if (reach_s < 0 || d2 > reach_s * reach_s) continue;
            const std::uint32_t id = sorted_id_[s];
            if (id == self) continue;
            const double gap = std::sqrt(d2) - qr - r;
            if (gap >= range) continue;
            insert(out, count, Neighbour{gap, id}, less);
            // Unconditional rather than only when the k-th gap moved: a select, no branch.
            limit = count == cap ? out[cap - 1].gap : range;
            lq = limit + qr;
            reach = reach_of(limit);
            if (reach < 0) return false;
            reach2 = reach * reach;
        }
        return true;
    };
    // The 3 x 3 cells around the query first: they hold the nearest items, so that out fills with
    // them and the limit is tight before the outer cells are scanned (fewer insertions that a
    // nearer item evicts later).
    const int bx0 = std::max(cx - 1, 0), bx1 = std::min(cx + 1, nx_ - 1);
    const int by0 = std::max(cy - 1, 0), by1 = std::min(cy + 1, ny_ - 1);
    if (!scan_cells(cy, bx0, bx1)) return count;
    if (cy + 1 <= by1 && !scan_cells(cy + 1, bx0, bx1)) return count;
    if (cy - 1 >= by0 && !scan_cells(cy - 1, bx0, bx1)) return count;
    // Then row y, dy away from the query, over the columns within reach: exactly the cells whose
    // rectangle comes within reach, leaving out the block above.
    const auto scan_row = [&](int y, double dy) {
        const double hw = std::sqrt(std::max(reach2 - dy * dy, 0.0));
        // Clamped before the conversion, which is undefined outside int's range (range may be
        // huge); 0 and nx - 1 first, so that a NaN range gives the whole row, not a NaN.
        const int x0 = static_cast<int>(std::max(0.0, (px - hw) * inv_cell_));
        const int x1 = static_cast<int>(std::min(nx_ - 1.0, (px + hw) * inv_cell_));
        if (y < by0 || y > by1) return scan_cells(y, x0, x1);
        if (x0 < bx0 && !scan_cells(y, x0, bx0 - 1)) return false;
        if (x1 > bx1 && !scan_cells(y, bx1 + 1, x1)) return false;
        return true;
    };
    // Rows outward from the query's, alternately above and below, so that nearer items come first.
    // A side ends at its first row beyond reach: reach only shrinks, and the rows farther out are
    // farther away. The distance of a row is to its near edge, so the query's offset in its cell
    // counts; the outermost rows and columns extend beyond their edges only by rounding, which
    // margin_ covers.
    if (!scan_row(cy, 0.0)) return count;
    bool up = true, down = true;
    for (int d = 1; up || down; ++d) {
        if (up) {
            const int y = cy + d;
            const double dy = std::max(y * cell_ - py, 0.0);
            if (y >= ny_ || dy > reach)
                up = false;
            else if (!scan_row(y, dy))
                return count;
        }
        if (down) {
            const int y = cy - d;
            const double dy = std::max(py - (y + 1) * cell_, 0.0);
            if (y < 0 || dy > reach)
                down = false;
            else if (!scan_row(y, dy))
                return count;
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
        if (gap < range) insert(out, count, Neighbour{gap, i}, Order{x_.data(), y_.data()});
    }
    return count;
}

}  // namespace matrvo
