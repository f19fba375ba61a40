#include "steer/liveness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace matrvo {

void check_liveness_params(const LivenessParams& p) {
    auto need = [](bool ok, const std::string& what) {
        if (!ok) throw std::invalid_argument("SimParams: liveness." + what);
    };
    need(std::isfinite(p.window) && p.window > 0, "window must be > 0");
    need(std::isfinite(p.stall_distance) && p.stall_distance >= 0, "stall_distance must be >= 0");
    need(std::isfinite(p.turn_rate) && p.turn_rate >= 0, "turn_rate must be >= 0");
    need(std::isfinite(p.max_turn) && p.max_turn >= 0 && p.max_turn <= 3.0,
         "max_turn must be in [0, 3] rad");
    need(std::isfinite(p.priority_gain) && p.priority_gain >= 1, "priority_gain must be >= 1");
    need(std::isfinite(p.park_gain) && p.park_gain > 0, "park_gain must be > 0");
    need(std::isfinite(p.retreat_weight) && p.retreat_weight > 0 && p.retreat_weight <= 1,
         "retreat_weight must be in (0, 1]");
    need(std::isfinite(p.free_tolerance) && p.free_tolerance >= 0 && p.free_tolerance <= 1,
         "free_tolerance must be in [0, 1]");
    need(std::isfinite(p.near_goal) && p.near_goal >= 0 && p.near_goal <= 100,
         "near_goal must be in [0, 100]");
}

double liveness_agent_factor(std::uint64_t seed, std::uint32_t slot) {
    // splitmix64 of (seed, slot): a fixed function, no generator state.
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(slot) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
    return 0.75 + 0.5 * u;
}

double liveness_weight(const LivenessLayer& layer, const LivenessParams& p, std::uint32_t slot) {
    return p.enabled ? layer.status(slot).weight : 1.0;
}

Vec2 liveness_preferred(const LivenessLayer& layer, const LivenessParams& p, std::uint32_t slot,
                        const Vec2& pref) {
    if (!p.enabled) return pref;
    const double turn = layer.status(slot).turn;
    return turn > 0.0 ? turn_right(pref, turn) : pref;
}

Vec2 turn_right(const Vec2& v, double angle) {
    const double cs = std::cos(angle), sn = std::sin(angle);
    return Vec2(cs * v.x() + sn * v.y(), -sn * v.x() + cs * v.y());
}

void LivenessLayer::reset_slot(std::uint32_t slot) {
    if (slot >= memory_.size()) {
        memory_.resize(slot + 1);
        key_.resize(slot + 1, 0.0);
        order_.reserve(memory_.size());
    }
    memory_[slot] = Memory{};
}

void LivenessLayer::update(const LivenessParams& p, std::span<const AgentInput> agents, double dt) {
    const double period = p.window / (kSamples - 1);
    order_.clear();
    for (const AgentInput& in : agents) {
        if (in.slot >= memory_.size()) reset_slot(in.slot);  // not reached via Simulation
        Memory& m = memory_[in.slot];
        LivenessStatus& st = m.status;
        // The oldest sample is about `window` old once the buffer is full.
        m.since_sample += dt;
        if (m.count == 0 || m.since_sample >= period - 1e-9) {
            m.samples[static_cast<std::size_t>(m.next)] = in.pos;
            m.next = (m.next + 1) % kSamples;
            m.count = std::min(m.count + 1, kSamples);
            m.since_sample = 0.0;
        }
        const Vec2& oldest = m.samples[static_cast<std::size_t>(m.count == kSamples ? m.next : 0)];
        st.parked = !in.has_goal || in.at_goal;
        // Progress measured against the current goal, so that a new waypoint is no jump.
        const double progress = (in.goal - oldest).norm() - in.remaining;
        const bool held = !st.parked && !in.free && m.count == kSamples;
        st.stalled = held && progress < p.stall_distance;
        // Pushed back: it lost ground to its goal over the window while held back.
        st.retreating = held && progress < -p.stall_distance;
        st.stall_time = st.stalled ? st.stall_time + dt : std::max(0.0, st.stall_time - dt);
        if (st.parked) st.stall_time = 0.0;
        // No wind-up: the stall time stops growing once the turn is at max_turn, so that the
        // help fades out as fast as it came once the agent gets going.
        const double rate = p.turn_rate * liveness_agent_factor(p.seed, in.slot);
        if (rate > 0.0) st.stall_time = std::min(st.stall_time, p.max_turn / rate);
        st.turn = std::min(p.max_turn, rate * st.stall_time);
        const double near = p.near_goal * in.size;
        // Pinned at the full turn (moved less than stall_distance over the window, so the turn
        // finds no way round: a body hooked on a corner) for a window: the preference is
        // reversed, to back away, for at most another window; then the full turn again.
        const bool pinned = (in.pos - oldest).norm() < p.stall_distance;
        if (!st.stalled || (m.stuck <= p.window && !pinned))
            m.stuck = 0.0;
        else if (st.turn >= p.max_turn - 1e-9 || m.stuck > 0.0)  // the cap, to rounding
            m.stuck += dt;
        // Beside its goal an agent that has never reached it does not back away (it would leave
        // the goal it is closing in on); one that has been at this goal and was pushed off does,
        // with the reversal scaled down like the turn.
        if (in.at_goal) m.arrived_at = in.goal;
        const bool returning = m.arrived_at && *m.arrived_at == in.goal;
        if (m.stuck > p.window && (in.remaining >= near || returning)) st.turn = std::numbers::pi;
        if (m.stuck > 2.0 * p.window) m.stuck = 0.0;
        if (in.remaining < near) st.turn *= in.remaining / near;
        st.weight = st.parked ? p.park_gain : st.retreating ? p.retreat_weight : 1.0;
        if (st.stall_time > 0.0) {
            order_.push_back(in.slot);
            key_[in.slot] = in.remaining;
        }
    }
    // Priorities among the stalled: nearest its goal first (ties by slot); the last takes
    // priority_gain times its weight, the ones between are spread evenly (a factor on top of
    // the retreat weight).
    std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
        return key_[a] != key_[b] ? key_[a] < key_[b] : a < b;
    });
    const std::size_t s = order_.size();
    for (std::size_t r = 0; r < s && s > 1; ++r)
        memory_[order_[r]].status.weight *=
            1.0 + (p.priority_gain - 1.0) * static_cast<double>(r) / static_cast<double>(s - 1);
}

Vec2 sidestep(std::span<const HalfPlane> lines, std::size_t n_obst, double max_speed,
              const Vec2& pref, const Vec2& v, const Vec2& self_centre, const Vec2* nearest_centre,
              LpScratch& lp) {
    const double speed = pref.norm();
    if (!lp.feasible || speed < 1e-9 || !nearest_centre) return v;
    if (v.dot(pref) >= 0.25 * speed * speed) return v;
    const Vec2 dir = pref / speed;
    const Vec2 away = self_centre - *nearest_centre;
    Vec2 side = perp(dir);                  // left of the preferred direction
    if (side.dot(away) <= 0) side = -side;  // away from the neighbour; right when aligned
    const Vec2 v2 = solve_velocity(lines, n_obst, max_speed, pref + speed * side, lp);
    if (!lp.feasible) {
        lp.feasible = true;  // keep the first, feasible answer
        return v;
    }
    return v2;
}

}  // namespace matrvo
