#include "steer/goal_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

Vec2 goal_velocity(const AgentDef& def, const Vec2& pos, double dt) {
    if (!def.goal) return Vec2::Zero();
    const Vec2 d = *def.goal - pos;
    const double dist = d.norm();
    if (dist <= 1e-12) return Vec2::Zero();
    double speed = std::min(def.pref_speed, std::sqrt(2.0 * def.brake_decel * dist));
    if (dt > 0) speed = std::min(speed, dist / dt);
    return d * (speed / dist);
}

}  // namespace matrvo
