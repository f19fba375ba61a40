#pragma once
// MATRVO with precomputed tuple-pair sums (`matrvo-pre`, paper Sec. 5): the same one half-plane
// per tuple pair as ctmat_agent_lines (constraints_frame.hpp), but M = B (+) (-A) comes from the
// MinkowskiTable (find the relative-orientation bin, rotate, translate) instead of being merged
// from the world-frame tuples. Table shape ids must equal the frame's kind indices.
#include <cstdint>
#include <vector>

#include "steer/constraints_frame.hpp"
#include "steer/minkowski_table.hpp"

namespace matrvo {

void ctmat_table_agent_lines(const ConstraintFrame& f, const MinkowskiTable& table, std::uint32_t a,
                             std::uint32_t b, std::vector<HalfPlane>& out);

}  // namespace matrvo
