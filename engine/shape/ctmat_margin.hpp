#pragma once
// A clearance around a CTMAT: every circle's radius grown by the same margin. Because the hull of
// two circles with radii grown by m is the hull of the originals plus a disc of radius m, the
// union of the grown tuples is exactly the union of the original tuples dilated by m, so it
// contains every point within m of the outline.
#include "matrvo/shape_model.hpp"

namespace matrvo {

// margin >= 0 (metres); throws std::invalid_argument otherwise (NaN included).
Ctmat inflated(const Ctmat& ctmat, double margin);

}  // namespace matrvo
