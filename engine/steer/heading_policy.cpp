#include "steer/heading_policy.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"

namespace matrvo {

namespace {

// The turn each neighbour of this step may make itself during the step, in neighbour order.
std::span<const double> neighbour_turn_rates(std::span<const std::uint32_t> neighbours,
                                             std::span<const double> turn_rate, HeadingScratch& w) {
    w.turn_rates.clear();
    for (const std::uint32_t b : neighbours) w.turn_rates.push_back(turn_rate[b]);
    return w.turn_rates;
}

}  // namespace

double policy_turn_rate(const AgentDef& def) {
    return def.heading_policy == HeadingPolicy::fixed ? 0.0 : def.max_turn_rate;
}

double heading_after(const ConstraintFrame& f, std::uint32_t a, const AgentDef& def,
                     const Vec2& pref, std::span<const std::uint32_t> neighbours,
                     std::span<const double> turn_rate, const Vec2& v, HeadingScratch& w) {
    const double heading = f.heading[a];
    if (def.heading_policy == HeadingPolicy::fit) {
        return fit_heading(f, a, neighbours, neighbour_turn_rates(neighbours, turn_rate, w),
                           f.kinds[f.kind[a]].width, def.heading, v, pref, def.max_turn_rate,
                           w.fit);
    }
    if (def.heading_policy != HeadingPolicy::velocity) return heading;
    // Turn toward the velocity only when moving with purpose: near-zero velocities have no
    // meaningful direction.
    if (v.norm() < 0.05 * def.max_speed) return heading;
    const double target = std::atan2(v.y(), v.x());
    const double delta = wrap_pi(target - heading);
    const double max_turn = def.max_turn_rate * f.dt;
    const double turn = std::clamp(delta, -max_turn, max_turn);
    if (turn == 0.0) return heading;
    return checked_turn(f, a, neighbours, neighbour_turn_rates(neighbours, turn_rate, w), turn, v,
                        w.fit);
}

}  // namespace matrvo
