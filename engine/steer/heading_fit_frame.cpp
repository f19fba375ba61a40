#include "steer/heading_fit_frame.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace matrvo {

namespace {

// Everything that can matter this step: neighbours' tuples and the edges within `reach` of the
// agent's bounding disc.
void gather_pieces(const ConstraintFrame& f, std::uint32_t a,
                   std::span<const std::uint32_t> neighbours,
                   std::span<const double> neighbour_turn_rate, double reach,
                   std::vector<FitPiece>& pieces) {
    pieces.clear();
    for (std::size_t n = 0; n < neighbours.size(); ++n) {
        const std::uint32_t b = neighbours[n];
        const double turn = n < neighbour_turn_rate.size()
                                ? std::min(neighbour_turn_rate[n] * f.dt, 0.5 * kPi)
                                : 0.0;
        for (std::uint32_t t = f.tuple_begin[b]; t < f.tuple_begin[b + 1]; ++t)
            pieces.push_back({f.t0[t], f.t1[t], f.vel[b], true, f.pos[b], turn});
    }
    for (const ObstacleEdge& e : f.edges)
        if ((e.bound.c - f.bound[a].c).norm() - e.bound.r <= reach)
            pieces.push_back({{e.p, 0.0}, {e.q, 0.0}, Vec2::Zero()});
}

}  // namespace

double fit_heading(const ConstraintFrame& f, std::uint32_t a,
                   std::span<const std::uint32_t> neighbours,
                   std::span<const double> neighbour_turn_rate, const WidthTable& width,
                   double rest_heading, const Vec2& v, const Vec2& preferred, double max_turn_rate,
                   FrameFitScratch& scratch) {
    HeadingFitParams params;
    params.max_turn_rate = max_turn_rate;
    const ShapeKind& k = f.kinds[f.kind[a]];
    const double speed = std::max(v.norm(), preferred.norm());
    const double reach = f.bound[a].r + params.margin +
                         std::max(params.min_lookahead, speed * params.lookahead_time);
    std::vector<FitPiece>& pieces = scratch.pieces;
    gather_pieces(f, a, neighbours, neighbour_turn_rate, reach, pieces);

    FitAgent agent;
    agent.tuple_c0 = k.tuple_c0;
    agent.tuple_c1 = k.tuple_c1;
    agent.width = &width;
    agent.position = f.pos[a];
    agent.heading = f.heading[a];
    agent.velocity = v;
    agent.travel = preferred;
    // The rest heading as the equivalent angle nearest to the current heading.
    agent.rest_heading = f.heading[a] + wrap_pi(rest_heading - f.heading[a]);
    const HeadingFitResult r = heading_fit(agent, pieces, f.dt, params, scratch.fit);
    return wrap_pi(r.heading);
}

double checked_turn(const ConstraintFrame& f, std::uint32_t a,
                    std::span<const std::uint32_t> neighbours,
                    std::span<const double> neighbour_turn_rate, double delta, const Vec2& v,
                    FrameFitScratch& scratch, int halvings) {
    if (delta == 0.0) return f.heading[a];
    const ShapeKind& k = f.kinds[f.kind[a]];
    // Whatever the body can reach during the step: its bound plus both agents' travel in one
    // step, and a metre to spare for neighbours whose bounds are larger than their tuples.
    const double reach = f.bound[a].r + (v.norm() + f.speed_bound[a]) * f.dt + 1.0;
    gather_pieces(f, a, neighbours, neighbour_turn_rate, reach, scratch.pieces);
    for (int i = 0; i <= halvings; ++i, delta *= 0.5)
        if (turn_is_clear(k.tuple_c0, k.tuple_c1, f.pos[a], f.heading[a], f.heading[a] + delta, v,
                          f.dt, scratch.pieces, 0.0))
            return wrap_pi(f.heading[a] + delta);
    return f.heading[a];
}

}  // namespace matrvo
