#include "matrvo/liveness_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "matrvo/route_planner.hpp"

namespace matrvo {

LivenessTracker::LivenessTracker(std::vector<LivenessAgentSpec> agents, double dt,
                                 LivenessMetricParams params)
    : specs_(std::move(agents)), state_(specs_.size()), dt_(dt), params_(params) {
    window_ticks_ = std::max(1L, std::lround(params_.stall_window / dt_));
    history_.assign(specs_.size() * static_cast<std::size_t>(window_ticks_ + 1), Vec2::Zero());
}

void LivenessTracker::observe(std::span<const Vec2> positions) {
    const std::size_t len = static_cast<std::size_t>(window_ticks_ + 1);
    const std::size_t slot = static_cast<std::size_t>(samples_) % len;
    const double t = samples_ * dt_;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const Vec2& p = positions[i];
        State& s = state_[i];
        const LivenessAgentSpec& spec = specs_[i];
        if (samples_ > 0) {
            const std::size_t prev_slot = (slot + len - 1) % len;
            s.path_length += (p - history_[i * len + prev_slot]).norm();
        }
        history_[i * len + slot] = p;
        s.inside = !spec.goal || (p - *spec.goal).norm() <= spec.goal_radius;
        if (s.arrival_time < 0.0) {
            if (s.inside) {
                s.arrival_time = t;
                s.path_to_arrival = s.path_length;
            }
        } else if (s.inside) {
            s.stretch_ticks = 0;
        } else {
            ++s.away_ticks;
            ++s.stretch_ticks;
            s.longest_ticks = std::max(s.longest_ticks, s.stretch_ticks);
        }
    }
    ++samples_;
}

AgentLiveness LivenessTracker::agent(std::size_t i) const {
    const State& s = state_[i];
    const LivenessAgentSpec& spec = specs_[i];
    AgentLiveness a;
    a.arrival_time = s.arrival_time;
    a.at_goal = samples_ > 0 && s.inside;
    a.time_away = static_cast<double>(s.away_ticks) * dt_;
    a.longest_away = static_cast<double>(s.longest_ticks) * dt_;
    a.path_length = s.path_length;
    a.path_to_arrival = s.path_to_arrival;
    if (spec.goal && spec.route_length >= 0.0 && spec.pref_speed > 0.0)
        a.free_flow_time = spec.route_length / spec.pref_speed;
    if (a.arrival_time >= 0.0 && a.free_flow_time > 0.0)
        a.delay_ratio = a.arrival_time / a.free_flow_time;
    if (a.path_to_arrival >= 0.0 && spec.goal && spec.route_length > 0.0)
        a.path_ratio = a.path_to_arrival / spec.route_length;
    a.pushed_off = s.longest_ticks > window_ticks_;
    // Stalled: judged only once the run is a full window long.
    if (!a.at_goal && samples_ > window_ticks_) {
        const std::size_t len = static_cast<std::size_t>(window_ticks_ + 1);
        const std::size_t last = static_cast<std::size_t>(samples_ - 1) % len;
        const std::size_t earlier = static_cast<std::size_t>(samples_) % len;  // last - window
        a.stalled = (history_[i * len + last] - history_[i * len + earlier]).norm() <
                    params_.stall_distance;
    }
    return a;
}

LivenessSummary LivenessTracker::summary() const {
    LivenessSummary r;
    r.agents = specs_.size();
    r.time = time();
    std::vector<double> delay, path;
    double last_arrival = 0.0;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const AgentLiveness a = agent(i);
        if (a.arrival_time >= 0.0) {
            ++r.arrived;
            last_arrival = std::max(last_arrival, a.arrival_time);
            if (!a.at_goal) ++r.away_at_end;
        }
        r.at_goal += a.at_goal ? 1 : 0;
        r.stalled += a.stalled ? 1 : 0;
        r.pushed_off += a.pushed_off ? 1 : 0;
        if (a.delay_ratio >= 0.0) delay.push_back(a.delay_ratio);
        if (a.path_ratio >= 0.0) path.push_back(a.path_ratio);
    }
    r.complete = samples_ > 0 && r.arrived == r.agents;
    r.completion_time = r.complete ? last_arrival : -1.0;
    r.max_delay_ratio = max_of(delay);
    r.median_delay_ratio = median_of(delay);
    r.max_path_ratio = max_of(path);
    r.median_path_ratio = median_of(path);
    return r;
}

double free_flow_route_length(const RoutePlanner* planner, const Vec2& start,
                              std::span<const Vec2> via, const std::optional<Vec2>& goal) {
    if (!goal) return 0.0;
    double total = 0.0;
    Vec2 from = start;
    auto leg = [&](const Vec2& to) {
        const double l = planner ? planner->route_length(from, to) : (to - from).norm();
        from = to;
        if (l < 0.0 || total < 0.0) {
            total = -1.0;
            return;
        }
        total += l;
    };
    for (const Vec2& w : via) leg(w);
    leg(*goal);
    return total;
}

double median_of(std::vector<double>& values) {
    if (values.empty()) return -1.0;
    const std::size_t n = values.size(), mid = n / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid),
                     values.end());
    const double upper = values[mid];
    if (n % 2 == 1) return upper;
    const double lower =
        *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

double max_of(const std::vector<double>& values) {
    return values.empty() ? -1.0 : *std::max_element(values.begin(), values.end());
}

}  // namespace matrvo
