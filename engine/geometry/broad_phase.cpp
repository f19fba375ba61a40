#include "matrvo/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace matrvo {

void BroadPhase::pairs(const std::vector<Vec2>& centres, const std::vector<double>& radii,
                       double margin, std::vector<std::pair<int, int>>& out) {
    out.clear();
    const int n = static_cast<int>(centres.size());
    order_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
    auto lo = [&](int i) { return centres[i].x() - radii[i]; };
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return lo(a) < lo(b) || (lo(a) == lo(b) && a < b); });
    for (int s = 0; s < n; ++s) {
        const int i = order_[s];
        // The sweep only stops the scan; the squared-distance test below decides. Both sides of
        // the stop test are rounded sums (x - r_j against x + r_i + margin), which can differ by a
        // few ulps from the exact comparison and lose a pair that touches exactly along x: stop
        // a little later, never earlier.
        const double reach_x = centres[i].x() + radii[i] + margin;
        const double hi = reach_x + 8.0 * std::numeric_limits<double>::epsilon() *
                                        (std::abs(centres[i].x()) + radii[i] + margin + 1.0);
        for (int t = s + 1; t < n; ++t) {
            const int j = order_[t];
            if (lo(j) > hi) break;
            const double reach = radii[i] + radii[j] + margin;
            if ((centres[i] - centres[j]).squaredNorm() <= reach * reach)
                out.emplace_back(std::min(i, j), std::max(i, j));
        }
    }
    std::sort(out.begin(), out.end());
}

}  // namespace matrvo
