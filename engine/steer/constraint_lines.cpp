#include "steer/constraint_lines.hpp"

#include "steer/minkowski_table_lines.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

void obstacle_lines(Method method, const ConstraintFrame& f, std::uint32_t a, ConstraintScratch& cs,
                    std::vector<HalfPlane>& out) {
    for (const ObstacleEdge& e : f.edges) {
        if (!can_meet(f.bound[a], e.bound, f.speed_bound[a], f.tau_obstacle)) continue;
        switch (method) {
            case Method::orca:
                disc_obstacle_lines(f, a, e, out);
                break;
            case Method::ervo:
                ellipse_obstacle_lines(f, a, e, cs, out);
                break;
            case Method::matrvo:
            case Method::matrvo_pre:
                ctmat_obstacle_lines(f, a, e, out);
                break;
        }
    }
}

void agent_lines(const LineRules& rules, const ConstraintFrame& f, std::uint32_t a,
                 std::span<const std::uint32_t> neighbours, ConstraintScratch& cs,
                 std::vector<HalfPlane>& out) {
    if (rules.method == Method::orca) {
        disc_agent_lines(f, a, neighbours, rules.reach_tau, out);
        return;
    }
    for (const std::uint32_t b : neighbours) {
        if (!can_meet(f.bound[a], f.bound[b], max_relative_speed(f, a, b), rules.reach_tau))
            continue;
        switch (rules.method) {
            case Method::orca:  // above
                break;
            case Method::ervo:
                ellipse_agent_lines(f, a, b, cs, out);
                break;
            case Method::matrvo:
                ctmat_agent_lines(f, a, b, out);
                break;
            case Method::matrvo_pre:
                ctmat_table_agent_lines(f, *rules.tuples, a, b, out);
                break;
        }
    }
}

std::size_t chosen_step_lines(const LineRules& rules, const ConstraintFrame& f,
                              const StepFrame& frame, std::uint32_t a, LineScratch& w,
                              const PairVos* pairs) {
    w.lines.clear();
    obstacle_lines(rules.method, f, a, w.cs, w.lines);
    const std::size_t n_obst = w.lines.size();
    if (pairs)
        pairs->agent_lines(f, frame, a, w.lines);
    else
        agent_lines(rules, f, a, frame.neighbours(a), w.cs, w.lines);
    return n_obst;
}

}  // namespace matrvo
