#pragma once
// The `fit` heading policy (paper Sec. 6): an agent keeps its heading, but when the clearance
// ahead - the free lateral gap left by neighbours and obstacles in the direction of its new
// velocity - is narrower than its width, it turns by the smallest angle whose width fits (the
// width table of shape/width_table.hpp). A turn is applied only if the body swept through it
// stays clear of every neighbour and obstacle: the tuples are swept over the turn with the
// conservative swept tuple of paper Sec. 5 (geometry/swept_tuple.hpp) and over the step's
// relative displacement; otherwise the turn is halved a few times, and dropped if still unsafe.
//
// Everything is in the world frame. Neighbour tuples and obstacle edges are the same thing here:
// the convex hull of two circles (an edge has radius 0), with the velocity it moves at.
#include <span>
#include <utility>
#include <vector>

#include "matrvo/types.hpp"
#include "shape/width_table.hpp"

namespace matrvo {

struct FitPiece {
    Circle c0, c1;                 // hull(c0, c1), world frame
    Vec2 velocity = Vec2::Zero();  // zero for obstacles
    bool agent = false;            // a neighbour's tuple (it can make room), not an obstacle
    // The piece may itself turn about `pivot` by up to `turn` (rad) either way during the step
    // (a neighbour with a turning heading policy); the sweep check covers every such turn.
    Vec2 pivot = Vec2::Zero();
    double turn = 0.0;
};

struct HeadingFitParams {
    double lookahead_time = 6.0;   // s: the clearance is measured over |v| * this ahead of the body
    double min_lookahead = 1.0;    // m: ... and at least this far
    double margin = 0.05;          // m: the width must fit the clearance with this to spare
    double max_turn_rate = 1.0;    // rad/s
    double sweep_clearance = 0.0;  // m: separation the swept body must keep from every piece
    int halvings = 3;              // a refused turn is retried at 1/2, 1/4, ... of its angle
    double min_speed = 1e-3;       // m/s: slower than this there is no direction of travel
};

struct FitAgent {
    // The agent's tuples in its own frame: tuple k = hull(tuple_c0[k], tuple_c1[k]).
    std::span<const Circle> tuple_c0, tuple_c1;
    const WidthTable* width = nullptr;  // of the same circles
    Vec2 position = Vec2::Zero();
    double heading = 0.0;
    Vec2 velocity = Vec2::Zero();  // the new velocity chosen by the steering method
    // Where the agent wants to go (its preferred velocity). The clearance is measured along it
    // (along the new velocity when it is zero), as far ahead as the faster of the two covers in
    // lookahead_time.
    Vec2 travel = Vec2::Zero();
    // The heading the agent settles back to when it fits (its current heading for "keep
    // heading"; its initial heading to turn back after a gap).
    double rest_heading = 0.0;
};

struct HeadingFitResult {
    double heading = 0.0;    // heading to apply this step
    double target = 0.0;     // heading the agent turns toward
    double clearance = 0.0;  // free gap ahead (m); +infinity when unbounded
    bool shared = false;     // the way is blocked by agents: clearance is half the static gap
    bool reduced = false;    // the sweep check shortened the turn
    bool refused = false;    // the sweep check refused any turn
};

// Reused buffers (no allocation once grown).
struct HeadingFitScratch {
    std::vector<std::pair<double, double>> blocked;
};

HeadingFitResult heading_fit(const FitAgent& agent, std::span<const FitPiece> pieces, double dt,
                             const HeadingFitParams& params, HeadingFitScratch& scratch);

// Width of the free lateral gap around the line through `position` along unit `dir`, left by the
// parts of the pieces whose extent along `dir` (from `position`) meets [s_min, s_max]. When the
// line itself is blocked, the nearest gap. +infinity when the gap is unbounded on a side.
// When only agents block the line and the obstacles leave a gap around it, the agents have to
// pass each other in that gap: the clearance is then half of it, and `shared` is set
// (reciprocity, as in ORCA: each takes half).
struct Clearance {
    double width = 0.0;
    bool shared = false;
};
Clearance clearance_ahead(const Vec2& position, const Vec2& dir, double s_min, double s_max,
                          std::span<const FitPiece> pieces,
                          std::vector<std::pair<double, double>>& blocked);

// True if the agent's tuples, turned about `position` from heading h0 to h1 while moving at
// `velocity` for dt, keep a separation > clearance from every piece moving at its own velocity
// (and turning by up to its `turn`). Conservative: a true answer is a guarantee for the exact
// tuples; |h1 - h0| <= pi, turn <= pi/2.
bool turn_is_clear(std::span<const Circle> tuple_c0, std::span<const Circle> tuple_c1,
                   const Vec2& position, double h0, double h1, const Vec2& velocity, double dt,
                   std::span<const FitPiece> pieces, double clearance);

}  // namespace matrvo
