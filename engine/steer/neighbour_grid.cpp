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

// One query, with the grid's arrays and geometry copied into it: the scan writes to `out`, and a
// store through a Neighbour could alias the grid's own doubles for the compiler, which would then
// reload every member after each insertion. Its methods are forced inline so that the whole query
// is one function and its state stays in registers (as lambdas called out of line, it lived in
// memory).
struct KnnScan {
    const double* sx;
    const double* sy;
    const double* sr;
    const std::uint32_t* sid;
    const std::uint32_t* cell_start;
    Neighbour* out;
    std::size_t cap;
    Order less;
    std::uint32_t self;
    double qx, qy, qr, range, r_max, margin;
    // The query relative to the grid's box, as build() placed the items, and the block of 3 x 3
    // cells around it.
    double px, py, inv_cell;
    int nx, bx0, bx1, by0, by1;
    std::size_t count = 0;
    // Items with gap > limit cannot enter (a tie can, by the order): range until out is full,
    // then the k-th gap. An item passes the candidate test only if its centre distance is within
    // (limit + qr + r) * (1 + 1e-12) + 1e-12; `reach` is that bound for the largest radius, plus
    // the slack of the cell geometry, so rows, cells and items beyond it are skipped only when
    // none of their items could pass. Updated on insertion only.
    double lq = 0, reach = 0, reach2 = 0;

    [[gnu::always_inline]] void set_limit(double limit) {
        lq = limit + qr;
        reach = (limit + qr + r_max) * (1.0 + 1e-12) + 1e-12 + margin;
        reach2 = reach * reach;
    }

    // Scans cells [x0, x1] of row y, whose items are contiguous in the sorted arrays; false when
    // no further item can enter.
    [[gnu::always_inline]] bool cells(int y, int x0, int x1) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx);
        const std::uint32_t e = cell_start[row + static_cast<std::size_t>(x1) + 1];
        for (std::uint32_t s = cell_start[row + static_cast<std::size_t>(x0)]; s < e; ++s) {
            const double dx = sx[s] - qx, dy = sy[s] - qy;
            const double d2 = dx * dx + dy * dy;
            if (d2 > reach2) continue;  // cheap first cut, before the radius is loaded
            // gap <= limit <=> d <= limit + qr + r, on the squared centre distance, without a
            // square root. The slack keeps rounding from rejecting an exact tie, which insert()
            // decides exactly.
            const double r = sr[s];
            const double reach_s = (lq + r) * (1.0 + 1e-12) + 1e-12;
            if (reach_s < 0 || d2 > reach_s * reach_s) continue;
            const std::uint32_t id = sid[s];
            if (id == self) continue;
            const double gap = std::sqrt(d2) - qr - r;
            if (gap >= range) continue;
            insert(std::span<Neighbour>(out, cap), count, Neighbour{gap, id}, less);
            if (count == cap) {
                set_limit(out[cap - 1].gap);
                if (reach < 0) return false;
            }
        }
        return true;
    }

    // Row y, dy away from the query, over the columns within reach: exactly the cells whose
    // rectangle comes within reach, leaving out the block. False when no further item can enter.
    [[gnu::always_inline]] bool row(int y, double dy) {
        const double hw = std::sqrt(std::max(reach2 - dy * dy, 0.0));
        // Clamped before the conversion, which is undefined outside int's range (range may be
        // huge); 0 and nx - 1 first, so that a NaN range gives the whole row, not a NaN.
        const int x0 = static_cast<int>(std::max(0.0, (px - hw) * inv_cell));
        const int x1 = static_cast<int>(std::min(nx - 1.0, (px + hw) * inv_cell));
        if (y < by0 || y > by1) return cells(y, x0, x1);
        if (x0 < bx0 && !cells(y, x0, bx0 - 1)) return false;
        if (x1 > bx1 && !cells(y, bx1 + 1, x1)) return false;
        return true;
    }
};

}  // namespace

std::size_t NeighbourGrid::query(std::uint32_t self, double range, std::span<Neighbour> out) const {
    if (out.empty() || x_.empty()) return 0;
    const double px = x_[self] - min_x_, py = y_[self] - min_y_;
    const int cx = std::clamp(static_cast<int>(px * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(py * inv_cell_), 0, ny_ - 1);
    KnnScan k{sorted_x_.data(),
              sorted_y_.data(),
              sorted_r_.data(),
              sorted_id_.data(),
              cell_start_.data(),
              out.data(),
              out.size(),
              Order{x_.data(), y_.data()},
              self,
              x_[self],
              y_[self],
              r_[self],
              range,
              r_max_,
              margin_,
              px,
              py,
              inv_cell_,
              nx_,
              std::max(cx - 1, 0),
              std::min(cx + 1, nx_ - 1),
              std::max(cy - 1, 0),
              std::min(cy + 1, ny_ - 1)};
    k.set_limit(range);
    if (k.reach < 0) return 0;  // range below -(qr + r_max): nothing can be that close
    // The 3 x 3 cells around the query first: they hold the nearest items, so that out fills with
    // them and the limit is tight before the outer cells are scanned (fewer insertions that a
    // nearer item evicts later).
    if (!k.cells(cy, k.bx0, k.bx1)) return k.count;
    if (cy + 1 <= k.by1 && !k.cells(cy + 1, k.bx0, k.bx1)) return k.count;
    if (cy - 1 >= k.by0 && !k.cells(cy - 1, k.bx0, k.bx1)) return k.count;
    // Rows outward from the query's, alternately above and below, so that nearer items come first.
    // A side ends at its first row beyond reach: reach only shrinks, and the rows farther out are
    // farther away. The distance of a row is to its near edge, so the query's offset in its cell
    // counts; the outermost rows and columns extend beyond their edges only by rounding, which
    // margin_ covers.
    if (!k.row(cy, 0.0)) return k.count;
    bool up = true, down = true;
    for (int d = 1; up || down; ++d) {
        if (up) {
            const int y = cy + d;
            const double dy = std::max(y * cell_ - py, 0.0);
            if (y >= ny_ || dy > k.reach)
                up = false;
            else if (!k.row(y, dy))
                return k.count;
        }
        if (down) {
            const int y = cy - d;
            const double dy = std::max(py - (y + 1) * cell_, 0.0);
            if (y < 0 || dy > k.reach)
                down = false;
            else if (!k.row(y, dy))
                return k.count;
        }
    }
    return k.count;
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
