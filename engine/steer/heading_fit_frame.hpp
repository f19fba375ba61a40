#pragma once
// The `fit` heading policy inside a simulation step: the surroundings are the agent's chosen
// neighbours (their world-frame tuples at their current velocities) and the obstacle edges within
// reach, read from the step's ConstraintFrame (previous state only, so the result does not depend
// on agent order or threads).
#include <cstdint>
#include <span>
#include <vector>

#include "shape/width_table.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/heading_fit.hpp"

namespace matrvo {

struct FrameFitScratch {
    std::vector<FitPiece> pieces;
    HeadingFitScratch fit;
};

// New heading of agent a for new velocity v (paper Sec. 6); `rest_heading` is the heading it
// returns to when that fits; `preferred` (the preferred velocity) is the direction of travel
// the clearance is measured along. `neighbour_turn_rate[k]` (rad/s, 0 for a fixed heading) is
// how fast neighbour k may turn during the step; the sweep check allows for it.
double fit_heading(const ConstraintFrame& f, std::uint32_t a,
                   std::span<const std::uint32_t> neighbours,
                   std::span<const double> neighbour_turn_rate, const WidthTable& width,
                   double rest_heading, const Vec2& v, const Vec2& preferred, double max_turn_rate,
                   FrameFitScratch& scratch);

// The `velocity` heading policy's turn by `delta` (already limited by the turn rate), applied
// only as far as the body swept through it stays clear of the same neighbours and obstacle edges
// as above (turn_is_clear); halved up to `halvings` times, then no turn. Returns the new heading.
double checked_turn(const ConstraintFrame& f, std::uint32_t a,
                    std::span<const std::uint32_t> neighbours,
                    std::span<const double> neighbour_turn_rate, double delta, const Vec2& v,
                    FrameFitScratch& scratch, int halvings = 3);

}  // namespace matrvo
