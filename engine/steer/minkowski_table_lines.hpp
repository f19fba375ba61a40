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

// What a's lookups against b share: the table kinds of both agents' first tuples and whether the
// entry is looked up from b (the agent that precedes) and reflected.
struct TablePair {
    int ka0 = 0, kb0 = 0;
    bool flip = false;
};
TablePair table_pair(const ConstraintFrame& f, const MinkowskiTable& table, std::uint32_t a,
                     std::uint32_t b);

// The nearest point of the VO of a's tuple i against b's tuple j (world tuple indices) from the
// table, or from the exact sum when the entry holds the origin; `m` is working memory. Swapping
// a and b (and i and j) negates it bit for bit, as for the exact sums (pair_vos.hpp): both look
// the entry up from the same agent, and the other's is its point reflection.
VoNearest table_tuple_pair_vo(const ConstraintFrame& f, const MinkowskiTable& table,
                              const TablePair& t, std::uint32_t a, std::uint32_t b, std::uint32_t i,
                              std::uint32_t j, TableHull& m);

}  // namespace matrvo
