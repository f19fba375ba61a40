#include "geometry/minkowski.hpp"

namespace matrvo {
bool minkowski_difference(const CircleHullView&, const CircleHullView&, CircleHull& out) { out.clear(); return false; }
void tuple_minkowski_difference(const Circle&, const Circle&, const Circle&, const Circle&, TupleSum& out) { out.clear(); }
}  // namespace matrvo
