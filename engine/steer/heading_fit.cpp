#include "steer/heading_fit.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/swept_tuple.hpp"

namespace matrvo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Width above the minimum accepted as "slimmest" (m), so the target is an interval, not a point.
constexpr double kSlimSlack = 0.02;

// Restricts [t0, t1] to where a + t (b - a) <= c.
void clip_below(double a, double b, double c, double& t0, double& t1) {
    if (a <= c && b <= c) return;
    if (a > c && b > c) {
        t0 = 1.0;
        t1 = 0.0;
        return;
    }
    const double t = (c - a) / (b - a);
    if (a > c)
        t0 = std::max(t0, t);
    else
        t1 = std::min(t1, t);
}

// A disc containing a piece turned about its pivot by up to pi/2 either way, with the swept
// circles' growth (at most 0.3 of the pivot distance for pieces of pi/2).
Circle turning_bound(const FitPiece& p) {
    const double r0 = 1.3 * (p.c0.c - p.pivot).norm() + p.c0.r;
    const double r1 = 1.3 * (p.c1.c - p.pivot).norm() + p.c1.r;
    return {p.pivot, std::max(r0, r1)};
}

// Extent of the agent's tuples (heading h) along unit d, from its position.
double reach(std::span<const Circle> c0, std::span<const Circle> c1, double h, const Vec2& d) {
    const Vec2 local = rotate(d, std::cos(h), -std::sin(h));  // d in the body frame
    double m = -kInf;
    for (std::size_t k = 0; k < c0.size(); ++k)
        m = std::max({m, c0[k].c.dot(local) + c0[k].r, c1[k].c.dot(local) + c1[k].r});
    return m;
}

}  // namespace

namespace {

// The lateral extents of the pieces (or of the obstacles only) inside the window.
void collect_blocked(const Vec2& position, const Vec2& dir, double s_min, double s_max,
                     std::span<const FitPiece> pieces, bool obstacles_only,
                     std::vector<std::pair<double, double>>& blocked) {
    blocked.clear();
    const Vec2 lat = perp(dir);
    for (const FitPiece& p : pieces) {
        if (obstacles_only && p.agent) continue;
        // hull(c0, c1) is the union of the discs with centre and radius interpolated linearly
        // (t in [0, 1]); keep the discs whose extent along dir meets [s_min, s_max].
        const Vec2 x0 = p.c0.c - position, x1 = p.c1.c - position;
        const double s0 = dir.dot(x0), s1 = dir.dot(x1);
        double t0 = 0.0, t1 = 1.0;
        clip_below(s0 - p.c0.r, s1 - p.c1.r, s_max, t0, t1);
        clip_below(-(s0 + p.c0.r), -(s1 + p.c1.r), -s_min, t0, t1);
        if (t0 > t1) continue;
        const double l0 = lat.dot(x0), l1 = lat.dot(x1);
        auto at = [&](double t, double sign) {
            return l0 + t * (l1 - l0) + sign * (p.c0.r + t * (p.c1.r - p.c0.r));
        };
        blocked.emplace_back(std::min(at(t0, -1), at(t1, -1)), std::max(at(t0, 1), at(t1, 1)));
    }
}

struct Gap {
    double width = kInf;
    double dist = 0.0;  // from lateral 0 to the gap (0: the gap contains the line)
};

// The free gap between merged blocked intervals nearest to lateral 0 (the wider on a tie).
Gap nearest_gap(std::vector<std::pair<double, double>>& blocked) {
    if (blocked.empty()) return {};
    std::sort(blocked.begin(), blocked.end());
    Gap best{0.0, kInf};
    auto gap = [&](double lo, double hi) {
        const double dist = 0.0 < lo ? lo : (0.0 > hi ? -hi : 0.0);
        const double w = hi - lo;
        if (dist < best.dist || (dist == best.dist && w > best.width)) best = {w, dist};
    };
    double hi = blocked[0].second;
    gap(-kInf, blocked[0].first);
    for (std::size_t i = 1; i < blocked.size(); ++i) {
        if (blocked[i].first > hi) gap(hi, blocked[i].first);
        hi = std::max(hi, blocked[i].second);
    }
    gap(hi, kInf);
    return best;
}

}  // namespace

Clearance clearance_ahead(const Vec2& position, const Vec2& dir, double s_min, double s_max,
                          std::span<const FitPiece> pieces,
                          std::vector<std::pair<double, double>>& blocked) {
    collect_blocked(position, dir, s_min, s_max, pieces, false, blocked);
    const Gap all = nearest_gap(blocked);
    if (all.dist == 0.0) return {all.width, false};
    collect_blocked(position, dir, s_min, s_max, pieces, true, blocked);
    const Gap fixed = nearest_gap(blocked);
    if (fixed.dist == 0.0 && std::isfinite(fixed.width)) return {0.5 * fixed.width, true};
    return {all.width, false};
}

bool turn_is_clear(std::span<const Circle> tuple_c0, std::span<const Circle> tuple_c1,
                   const Vec2& position, double h0, double h1, const Vec2& velocity, double dt,
                   std::span<const FitPiece> pieces, double clearance) {
    const double lo = std::min(h0, h1), hi = std::max(h0, h1);
    std::array<Circle, 2 * 4> swept;
    std::array<SupportArc, 2 * kMaxEnvelopeCircles> env_s, env_p;
    std::array<Circle, 12> moved;
    for (std::size_t k = 0; k < tuple_c0.size(); ++k) {
        // Local circles placed at the position and turned about it over [lo, hi].
        const Circle a{position + tuple_c0[k].c, tuple_c0[k].r};
        const Circle b{position + tuple_c1[k].c, tuple_c1[k].r};
        const int n = swept_tuple(a, b, position, lo, hi, 1, swept);
        const std::span<const Circle> sw(swept.data(), static_cast<std::size_t>(n));
        double bound = 0.0;
        for (const Circle& c : sw) bound = std::max(bound, (c.c - position).norm() + c.r);
        const int ns = support_envelope(sw, env_s);
        const std::span<const SupportArc> es(env_s.data(), static_cast<std::size_t>(ns));
        for (const FitPiece& p : pieces) {
            // In coordinates moving with the agent's position the piece drifts by -rel.
            const Vec2 rel = (velocity - p.velocity) * dt;
            // Quick rejection with a disc around the piece (around its pivot if it may turn).
            Circle pb{0.5 * (p.c0.c + p.c1.c),
                      0.5 * (p.c0.c - p.c1.c).norm() + std::max(p.c0.r, p.c1.r)};
            if (p.turn > 0.0) pb = turning_bound(p);
            if ((pb.c - position).norm() - bound - pb.r - rel.norm() > clearance) continue;
            // The piece's own possible turn, then its drift; h_{S (+) -P}(n) = h_S(n) + h_P(-n):
            // the envelope of the reflected piece.
            int nm = p.turn > 0.0 ? swept_tuple(p.c0, p.c1, p.pivot, -p.turn, p.turn, 1, moved)
                                  : (moved[0] = p.c0, moved[1] = p.c1, 2);
            for (int i = 0; i < nm; ++i) {
                const Circle c = moved[static_cast<std::size_t>(i)];
                moved[static_cast<std::size_t>(i)] = {-c.c, c.r};
                moved[static_cast<std::size_t>(nm + i)] = {rel - c.c, c.r};
            }
            nm *= 2;
            const int np = support_envelope(
                std::span<const Circle>(moved.data(), static_cast<std::size_t>(nm)), env_p);
            const double sep = -min_support_sum(
                es, std::span<const SupportArc>(env_p.data(), static_cast<std::size_t>(np)));
            if (sep <= clearance) return false;
        }
    }
    return true;
}

HeadingFitResult heading_fit(const FitAgent& agent, std::span<const FitPiece> pieces, double dt,
                             const HeadingFitParams& params, HeadingFitScratch& scratch) {
    HeadingFitResult res;
    res.heading = res.target = agent.heading;
    res.clearance = kInf;
    // The clearance is measured along where the agent wants to go: the new velocity's sidesteps
    // would tilt the window, and a corridor seen 17 degrees off its axis over 8 m looks 2.5 m
    // narrower than it is. Without a preferred velocity, along the new velocity.
    const double vn = agent.velocity.norm();
    const Vec2 travel_v = agent.travel.norm() >= params.min_speed ? agent.travel : agent.velocity;
    const double speed = std::max(agent.travel.norm(), vn);
    if (travel_v.norm() < params.min_speed || agent.width == nullptr || agent.width->empty() ||
        agent.tuple_c0.empty())
        return res;
    const Vec2 dir = travel_v.normalized();
    const double travel = std::atan2(dir.y(), dir.x());

    // The window along the travel direction: from the back of the body to its front plus the
    // look-ahead distance, so that pieces beside the body count as well as those ahead.
    const double back = reach(agent.tuple_c0, agent.tuple_c1, agent.heading, -dir);
    const double front = reach(agent.tuple_c0, agent.tuple_c1, agent.heading, dir);
    const double ahead = std::max(params.min_lookahead, speed * params.lookahead_time);
    const Clearance c =
        clearance_ahead(agent.position, dir, -back, front + ahead, pieces, scratch.blocked);
    res.clearance = c.width;
    res.shared = c.shared;
    const WidthTable& w = *agent.width;
    double room = c.width - params.margin;
    // Agents that must pass each other in a gap turn to (nearly) their slimmest, leaving the
    // rest of the gap for passing, rather than to the least turn that fills their half.
    if (c.shared && room >= w.min_width()) room = std::min(room, w.min_width() + kSlimSlack);

    // Rest heading if it fits; else keep the current heading if it fits; else the smallest
    // turn from the current heading whose width fits; if nothing fits, keep the heading.
    if (w.width(travel - agent.rest_heading) <= room) {
        res.target = agent.rest_heading;
    } else if (w.width(travel - agent.heading) > room) {
        if (const auto d = w.fit_rotation(travel - agent.heading, room))
            res.target = agent.heading + *d;
    }
    const double limit = params.max_turn_rate * dt;
    double delta = std::clamp(wrap_pi(res.target - agent.heading), -limit, limit);
    if (delta == 0.0) return res;
    for (int k = 0; k <= params.halvings; ++k, delta *= 0.5) {
        if (turn_is_clear(agent.tuple_c0, agent.tuple_c1, agent.position, agent.heading,
                          agent.heading + delta, agent.velocity, dt, pieces,
                          params.sweep_clearance)) {
            res.heading = agent.heading + delta;
            res.reduced = k > 0;
            return res;
        }
    }
    res.refused = true;
    return res;
}

}  // namespace matrvo
