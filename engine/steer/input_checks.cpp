#include "steer/input_checks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace matrvo {

bool finite(const Vec2& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y());
}

void check_agent_def(const AgentDef& d) {
    auto bad = [](const std::string& what) { throw std::invalid_argument("AgentDef: " + what); };
    if (!d.shape) bad("shape is null");
    if (d.shape->ctmat.tuples.empty()) bad("shape '" + d.shape->name + "' has no CTMAT tuples");
    if (!finite(d.position)) bad("position is not finite");
    if (!std::isfinite(d.heading)) bad("heading is not finite");
    if (!finite(d.velocity)) bad("velocity is not finite");
    if (d.goal && !finite(*d.goal)) bad("goal is not finite");
    if (!(d.goal_radius >= 0) || !std::isfinite(d.goal_radius)) bad("goal_radius must be >= 0");
    if (!(d.max_speed > 0) || !std::isfinite(d.max_speed)) bad("max_speed must be > 0");
    if (!(d.pref_speed >= 0) || !std::isfinite(d.pref_speed)) bad("pref_speed must be >= 0");
    if (!(d.brake_decel > 0) || !std::isfinite(d.brake_decel)) bad("brake_decel must be > 0");
    if (!(d.responsibility > 0) || !std::isfinite(d.responsibility))
        bad("responsibility must be > 0");
    if (!(d.max_turn_rate >= 0) || !std::isfinite(d.max_turn_rate))
        bad("max_turn_rate must be >= 0");
}

void check_sim_params(const SimParams& p) {
    auto bad = [](const std::string& what) { throw std::invalid_argument("SimParams: " + what); };
    if (!(p.tau > 0) || !std::isfinite(p.tau)) bad("tau must be > 0");
    if (!(p.tau_obstacle > 0) || !std::isfinite(p.tau_obstacle)) bad("tau_obstacle must be > 0");
    if (!(p.neighbour_dist >= 0) || !std::isfinite(p.neighbour_dist))
        bad("neighbour_dist must be >= 0");
    if (p.max_neighbours < 0) bad("max_neighbours must be >= 0");
    if (p.threads < 1) bad("threads must be >= 1");
    if (!(p.ctmat_margin >= 0) || !std::isfinite(p.ctmat_margin)) bad("ctmat_margin must be >= 0");
    if (!(p.ctmat_margin_time >= 0) || !std::isfinite(p.ctmat_margin_time))
        bad("ctmat_margin_time must be >= 0");
    if (p.horizon_backoff < 0) bad("horizon_backoff must be >= 0");
    check_liveness_params(p.liveness);
}

void check_obstacle(const Polygon& world_polygon) {
    if (world_polygon.size() < 3)
        throw std::invalid_argument("add_obstacle: a polygon needs at least 3 vertices");
    for (const Vec2& v : world_polygon)
        if (!finite(v)) throw std::invalid_argument("add_obstacle: non-finite vertex");
}

}  // namespace matrvo
