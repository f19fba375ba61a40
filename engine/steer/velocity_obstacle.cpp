#include "steer/velocity_obstacle.hpp"

namespace matrvo {
VoNearest vo_nearest(const CircleHullView&, const Vec2&, double, double) { return {}; }
HalfPlane half_plane_from(const Vec2& v_a, const VoNearest&, double) { return {v_a, Vec2::UnitX()}; }
double responsibility_share(double w_a, double w_b) { return w_a / (w_a + w_b); }
HalfPlane disc_pair_half_plane(const Circle&, const Circle&, const VoQuery& q) { return {q.v_a, Vec2::UnitX()}; }
HalfPlane tuple_pair_half_plane(const Circle&, const Circle&, const Circle&, const Circle&, const VoQuery& q) { return {q.v_a, Vec2::UnitX()}; }
HalfPlane hull_half_plane(const CircleHullView&, const VoQuery& q) { return {q.v_a, Vec2::UnitX()}; }
HalfPlane obstacle_segment_half_plane(const Circle&, const Circle&, const Vec2&, const Vec2&, const Vec2& v_a, double, double) { return {v_a, Vec2::UnitX()}; }
Circle tuple_bounding_disc(const Circle& c0, const Circle&) { return c0; }
bool can_meet(const Circle&, const Circle&, double, double) { return true; }
}  // namespace matrvo
