#pragma once
// The steering parameters of a Simulation: one home for their defaults. A scenario holds a
// SimParams (Scenario::params) and a Simulation is built from it; nothing copies them field by
// field. JSON keys: docs/scenarios.md ("method" and "params").
#include "matrvo/liveness_params.hpp"
#include "matrvo/method.hpp"

namespace matrvo {

struct SimParams {
    Method method = Method::matrvo;
    double tau = 3.0;              // s, time horizon against agents
    double tau_obstacle = 1.5;     // s, time horizon against static obstacles
    double neighbour_dist = 10.0;  // m, between bounding discs (surface to surface)
    int max_neighbours = 10;       // nearest first
    int threads = 1;               // worker threads for compute_velocities (>= 1)
    // Reciprocal methods stall when a flat face blocks the preferred direction head-on: the
    // point of the permitted region closest to the preferred velocity is "stop", sideways motion
    // only moves away from it. When an agent's progress falls below a quarter of its preferred
    // speed, it re-solves the same program with the preferred velocity turned 45 degrees away
    // from its nearest neighbour (to its right when exactly aligned). The constraints are
    // unchanged, so collision avoidance is unaffected; set false for the plain behaviour.
    bool sidestep = true;
    // Clearance added to the radius of every CTMAT circle when matrvo and matrvo-pre steer (and
    // when the heading policies measure widths and check turns): ctmat_margin (m) plus
    // ctmat_margin_time (s) times the agent's max_speed, so that faster agents keep more room
    // (0.2 m at 3 m/s, 0.1 m at 1.5 m/s by default). A CTMAT fits its outline to within
    // millimetres, so without a margin the least-penetration fallback of a crowded step turns
    // straight into outline contact; discs and ellipses carry that slack by construction. Audits
    // always judge the bare CTMAT. Both 0 give the paper's plain representation.
    double ctmat_margin = 0.0;
    double ctmat_margin_time = 0.2 / 3.0;
    // When an agent's program is infeasible, re-solve with the horizon halved, up to this many
    // times (never below the time step), before the least-penetration fallback: a velocity that
    // is collision-free over a shorter horizon is preferred to one that penetrates the longer one
    // (Theorem 2 then holds for the shorter horizon). 0 gives ORCA's plain fallback.
    int horizon_backoff = 3;
    // Stall detection, symmetry breaking, priorities and parked agents' weights (liveness.hpp,
    // docs/liveness_layer.md): only preferred velocities and responsibility weights change.
    LivenessParams liveness;
    bool operator==(const SimParams&) const = default;
};

// The clearance the CTMAT steering tuples of an agent with this max speed carry
// (SimParams::ctmat_margin + ctmat_margin_time * max_speed).
double ctmat_steering_margin(const SimParams& params, double max_speed);

}  // namespace matrvo
