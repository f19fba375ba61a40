#include "steer/constraints_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/held_bytes.hpp"
#include "geometry/segment_distance.hpp"

#include "steer/velocity_obstacle.hpp"

namespace matrvo {

void StepFrame::lay_out(std::span<const ShapeKind> kinds, std::size_t neighbours_per_agent,
                        bool tuple_proxies) {
    const std::size_t n = size();
    pos.resize(n);
    vel.resize(n);
    pref.resize(n);
    heading.resize(n);
    cs.resize(n);
    sn.resize(n);
    max_speed.resize(n);
    speed_bound.resize(n);
    responsibility.resize(n);
    turn_rate.resize(n);
    bound.resize(n);
    bound_c.resize(n);
    bound_r.resize(n);
    new_vel.resize(n);
    new_heading.resize(n);
    tuple_begin.resize(n + 1);
    std::uint32_t tuples = 0;
    for (std::size_t i = 0; i < n; ++i) {
        tuple_begin[i] = tuples;
        tuples += static_cast<std::uint32_t>(kinds[kind[i]].tuple_c0.size());
    }
    tuple_begin[n] = tuples;
    t0.resize(tuples);
    t1.resize(tuples);
    tbound.resize(tuple_proxies ? tuples : 0);
    thull.resize(tuple_proxies ? tuples : 0);
    max_neighbours = neighbours_per_agent;
    neigh.resize(n * max_neighbours);
    neigh_count.assign(n, 0);
}

std::size_t StepFrame::memory_bytes() const {
    return held_bytes(slot, kind, pos, vel, pref, heading, cs, sn, max_speed, speed_bound,
                      responsibility, turn_rate, bound, bound_c, bound_r, tuple_begin, t0, t1,
                      tbound, thull, neigh, neigh_count, new_vel, new_heading) +
           grid.memory_bytes();
}

void StepFrame::place(std::size_t i, const ShapeKind& k, const AgentState& s) {
    const double c = std::cos(s.heading), si = std::sin(s.heading);
    pos[i] = s.pos;
    vel[i] = s.vel;
    heading[i] = s.heading;
    cs[i] = c;
    sn[i] = si;
    max_speed[i] = s.max_speed;
    speed_bound[i] = std::max(s.max_speed, s.vel.norm());
    responsibility[i] = s.responsibility;
    pref[i] = s.pref;
    turn_rate[i] = s.turn_rate;
    const Vec2 bc = rotate(k.bound.c, c, si) + s.pos;
    bound[i] = Circle{bc, k.bound.r};
    bound_c[i] = bc;
    bound_r[i] = k.bound.r;
    // The tuples' circles for every method (the heading policies check them); their bounds and
    // hulls only where lay_out made room (the tuple methods).
    const bool proxies = !thull.empty();
    for (std::size_t t = 0, b = tuple_begin[i]; t < k.tuple_c0.size(); ++t, ++b) {
        t0[b] = Circle{rotate(k.tuple_c0[t].c, c, si) + s.pos, k.tuple_c0[t].r};
        t1[b] = Circle{rotate(k.tuple_c1[t].c, c, si) + s.pos, k.tuple_c1[t].r};
        if (!proxies) continue;
        tbound[b] = Circle{rotate(k.tuple_bound[t].c, c, si) + s.pos, k.tuple_bound[t].r};
        thull[b] = k.tuple_hull[t];
        thull[b].transform(c, si, s.pos);
    }
}

void StepFrame::build_grid() {
    grid.build(bound_c, bound_r);
}

void StepFrame::choose_neighbours(std::uint32_t a, double range, std::vector<Neighbour>& out) {
    if (thull.empty()) {  // no tuple bounds: the nearest by bounding disc
        out.resize(max_neighbours);
        const std::size_t found = grid.query(a, range, out);
        neigh_count[a] = static_cast<std::uint32_t>(found);
        for (std::size_t j = 0; j < found; ++j) neigh[a * max_neighbours + j] = out[j].index;
        return;
    }
    // Twice as many candidates by bounding disc, then the nearest by tuple_gap: beside a long
    // body every agent level with its middle is nearer by the one bounding disc than an agent
    // touching its corner, which must not be left out.
    out.resize(2 * max_neighbours);
    const std::size_t found = grid.query(a, range, out);
    for (std::size_t j = 0; j < found; ++j) out[j].gap = tuple_gap(a, out[j].index);
    // Insertion sort (stable: ties keep the disc order; no buffer, unlike std::stable_sort).
    for (std::size_t j = 1; j < found; ++j)
        for (std::size_t k = j; k > 0 && out[k].gap < out[k - 1].gap; --k)
            std::swap(out[k], out[k - 1]);
    const std::size_t kept = std::min(found, max_neighbours);
    neigh_count[a] = static_cast<std::uint32_t>(kept);
    for (std::size_t j = 0; j < kept; ++j) neigh[a * max_neighbours + j] = out[j].index;
}

double StepFrame::tuple_gap(std::uint32_t a, std::uint32_t b) const {
    // Each tuple lies in the capsule round the segment between its circles' centres with the
    // larger radius: the gap between capsules bounds the tuples' gap from below. (Skipping the
    // pairs whose grown bounding discs are no nearer than the least gap so far gave the same
    // gaps and no measurable gain: docs/performance.md.)
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = tuple_begin[a]; i < tuple_begin[a + 1]; ++i)
        for (std::size_t j = tuple_begin[b]; j < tuple_begin[b + 1]; ++j)
            gap = std::min(gap, segment_segment_distance(t0[i].c, t1[i].c, t0[j].c, t1[j].c) -
                                    std::max(t0[i].r, t1[i].r) - std::max(t0[j].r, t1[j].r));
    return gap;
}

ConstraintFrame StepFrame::view(std::span<const ShapeKind> kinds,
                                std::span<const std::unique_ptr<ErvoTable>> ervo,
                                std::span<const ObstacleEdge> edges, double tau,
                                double tau_obstacle, double dt) const {
    ConstraintFrame f;
    f.pos = pos;
    f.vel = vel;
    f.heading = heading;
    f.cs = cs;
    f.sn = sn;
    f.max_speed = max_speed;
    f.speed_bound = speed_bound;
    f.responsibility = responsibility;
    f.bound = bound;
    f.kind = kind;
    f.tuple_begin = tuple_begin;
    f.t0 = t0;
    f.t1 = t1;
    f.tbound = tbound;
    f.thull = thull;
    f.neigh = neigh;
    f.neigh_count = neigh_count;
    f.max_neighbours = max_neighbours;
    f.kinds = kinds;
    f.ervo = ervo;
    f.edges = edges;
    f.tau = tau;
    f.tau_obstacle = tau_obstacle;
    f.dt = dt;
    return f;
}

}  // namespace matrvo
