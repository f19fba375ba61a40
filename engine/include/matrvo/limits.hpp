#pragma once
// Limits on user input: the one home of every bound that separates a plausible shape, scenario or
// command-line value from a unit mistake, garbage, or a request that would take hours or
// gigabytes. Loaders and option parsers refuse values past them with an InputError naming the
// field (or option) and the limit; docs/scenarios.md and README.md list them.
//
// The numbers follow from what the engine does with the value:
// - Box2D keeps positions and angles in single precision (24-bit mantissa): at 1e5 m a float
//   still resolves 8 mm, below Box2D's 2 cm contact skin; at 1e6 m it would be 6 cm.
// - Costs that grow faster than linearly are bounded where they grow: the start-overlap check
//   and the box generator are near-linear in the agents, the neighbour buffers hold
//   agents x max_neighbours indices, the route planner's all-pairs shortest paths are cubic in the
//   obstacle corners, and every back-off halving re-solves a linear program.
#include <cstddef>
#include <cstdint>

namespace matrvo::limits {

// ---- files ---------------------------------------------------------------------------------
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;  // any JSON input file

// ---- agent outlines (shape files, local frame) ---------------------------------------------
inline constexpr std::size_t kMaxShapeVertices = 10000;  // vertices of one shape outline
inline constexpr double kMaxShapeCoordinate = 1e4;       // m, |x| and |y| in the local frame
inline constexpr double kMinShapeDiameter = 0.01;        // m
inline constexpr double kMaxShapeDiameter = 100.0;       // m
inline constexpr double kMaxShapeMass = 1e7;             // kg
inline constexpr double kMaxShapeDensity = 1e5;          // kg/m^2
// Consecutive vertices closer than this are one point typed twice (m).
inline constexpr double kDuplicateVertexDistance = 1e-6;

// ---- scenarios (world frame) ----------------------------------------------------------------
// |x| and |y| of every position: agents, goals, waypoints, obstacle vertices, generator fields
// and every generated agent; also the largest length (radius, spacing, offset, goal radius).
inline constexpr double kMaxCoordinate = 1e5;      // m
inline constexpr double kMaxHeading = 1e3;         // rad, |heading| (any angle fits in [-pi, pi])
inline constexpr double kMaxSpeed = 100.0;         // m/s, max_speed and pref_speed
inline constexpr double kMaxTurnRate = 100.0;      // rad/s
inline constexpr double kMaxBrakeDecel = 100.0;    // m/s^2, brake_decel
inline constexpr double kMaxResponsibility = 1.0;  // share of the avoidance an agent takes
inline constexpr double kMaxHorizon = 1000.0;      // s, tau, tau_obstacle, ctmat_margin_time
inline constexpr double kMaxMargin = 100.0;        // m, ctmat_margin
inline constexpr double kMinTimeStep = 1e-4;       // s
inline constexpr double kMaxTimeStep = 1.0;        // s
inline constexpr int kMaxSteps = 10'000'000;       // ticks of one run (max_steps, --steps, or
                                                   // duration / time_step)
inline constexpr int kMaxAgents = 50'000;          // per scenario or bench run, all generators
inline constexpr int kMaxObstacles = 32;
// All obstacles of a scenario together: the route planner's visibility graph costs about n^2.6
// (a 256-gon: 10 s to load, a 1000-gon: 6 minutes; 128 vertices: about 2 s).
inline constexpr int kMaxObstacleVertices = 128;
inline constexpr int kMaxNeighbours = 256;           // params.max_neighbours
inline constexpr double kMaxNeighbourDist = 1000.0;  // m, params.neighbour_dist
inline constexpr int kMaxHorizonBackoff = 20;        // halvings of the horizon
inline constexpr int kMaxTuples = 1000;              // CTMAT tuple cap (max_tuples, --tuples)

// ---- command line ---------------------------------------------------------------------------
inline constexpr int kMaxThreads = 256;   // steering threads (--threads)
inline constexpr int kMaxRepeat = 10000;  // frames of `shot --repeat`
// Boundary samples of one outline for `ctmat --spacing S` (perimeter / S): the CTMAT build grows
// faster than linearly in them (2900 samples of the bus: 9 s).
inline constexpr int kMaxBoundarySamples = 2000;

}  // namespace matrvo::limits
