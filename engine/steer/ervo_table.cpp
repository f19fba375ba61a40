#include "steer/ervo_table.hpp"

namespace matrvo {
ErvoTable::ErvoTable(const Ellipse&, const Ellipse&, const ErvoTableOptions& options) : bin_(options.bin) {}
int ErvoTable::bin_of(double) const { return 0; }
void ErvoTable::lookup(const Vec2&, double, const Vec2&, double, CircleHull& out) const { out.clear(); }
}  // namespace matrvo
