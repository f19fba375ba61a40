#include "steer/lp2d.hpp"

namespace matrvo {
bool linear_program1(std::span<const HalfPlane>, size_t, double, const Vec2&, bool, Vec2&) { return false; }
size_t linear_program2(std::span<const HalfPlane> lines, double, const Vec2& opt, bool, Vec2& result) { result = opt; return lines.size(); }
void linear_program3(std::span<const HalfPlane>, size_t, size_t, double, Vec2&, LpScratch&) {}
Vec2 solve_velocity(std::span<const HalfPlane>, size_t, double, const Vec2& pref, LpScratch& scratch) { scratch.feasible = true; return pref; }
}  // namespace matrvo
