#pragma once
// The per-step, read-only snapshot of every agent that the constraint builders work on: poses,
// velocities and each representation already moved into the world frame (once per agent per
// step, not once per pair). Indices are dense agent indices of the current step.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "matrvo/shape_model.hpp"
#include "shape/width_table.hpp"
#include "matrvo/half_plane.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

class ErvoTable;

// What the engine derives once from a ShapeModel, shared by all agents of that shape.
struct ShapeKind {
    std::shared_ptr<const ShapeModel> model;
    double margin = 0.0;  // SimParams::ctmat_margin the steering tuples were built with
    // The model's CTMAT with every radius grown by margin: what matrvo, matrvo-pre and the fit
    // heading policy steer with. (The model's own CTMAT is the one audits judge.)
    Ctmat steer_ctmat;
    // A disc containing the outline and every proxy (disc, ellipse polygon, tuples), centred on
    // the minimum enclosing disc: the extent used for neighbour distances and skip tests, the
    // same for every method so that all methods see the same neighbours.
    Circle bound;
    std::vector<Circle> tuple_c0, tuple_c1;  // CTMAT tuples as circle pairs (i == j: twice)
    std::vector<Circle> tuple_bound;         // disc containing each tuple
    std::vector<TupleHull> tuple_hull;       // each tuple with its tangent normals (shape frame)
    Polygon ellipse_polygon;                 // circumscribed polygon of the ellipse (obstacles)
    WidthTable width;                        // width of the tuples' hull by direction (fit)
};

ShapeKind make_shape_kind(std::shared_ptr<const ShapeModel> model, int ellipse_vertices,
                          double ctmat_margin);

// An obstacle edge p -> q (a segment, radius 0) with its bounding disc.
struct ObstacleEdge {
    Vec2 p, q;
    Circle bound;
};

struct ConstraintFrame {
    // Per agent (dense index).
    std::span<const Vec2> pos;
    std::span<const Vec2> vel;
    std::span<const double> heading;
    std::span<const double> cs, sn;          // cos / sin of heading
    std::span<const double> max_speed;
    std::span<const double> speed_bound;     // max(max_speed, |vel|): bound over the horizon
    std::span<const double> responsibility;
    std::span<const Circle> bound;           // world-frame ShapeKind::bound
    std::span<const std::uint32_t> kind;     // index into kinds
    std::span<const std::uint32_t> tuple_begin;  // world tuples of agent i: [begin[i], begin[i+1])
    // World-frame tuples (all agents, concatenated).
    std::span<const Circle> t0, t1, tbound;
    // The same tuples as hulls with world-frame tangent normals (may be empty: then the
    // builders fall back to t0, t1).
    std::span<const TupleHull> thull;
    std::span<const ShapeKind> kinds;
    // ERVO: table for kinds (ka, kb) at ervo[ka * kinds.size() + kb].
    std::span<const std::unique_ptr<ErvoTable>> ervo;
    std::span<const ObstacleEdge> edges;
    double tau = 3.0, tau_obstacle = 1.5, dt = 0.1;
};

// Per-thread scratch reused between agents and steps.
struct ConstraintScratch {
    CircleHull hull;      // ERVO lookups
    CircleHull agent_hull;  // ERVO: the agent's ellipse polygon for obstacle edges
    CircleHull sum;
};

// Upper bound of the relative speed of a and b over the horizon (new velocities are bounded by
// the max speeds; the current ones may exceed them after set_state).
double max_relative_speed(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b);

// The velocity-obstacle query of agent a against neighbour b: current velocities, the agents'
// horizon, the time step for the collision case, and a's share of the avoidance effort.
VoQuery agent_vo_query(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b);

// Agent lines of a against neighbour b, appended to `out`, one builder per representation.
void disc_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                      std::vector<HalfPlane>& out);
void ellipse_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                         ConstraintScratch& s, std::vector<HalfPlane>& out);
void ctmat_agent_lines(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b,
                       std::vector<HalfPlane>& out);

// Obstacle lines of a against one edge (full responsibility, horizon tau_obstacle).
void disc_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                         std::vector<HalfPlane>& out);
void ellipse_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                            ConstraintScratch& s, std::vector<HalfPlane>& out);
void ctmat_obstacle_lines(const ConstraintFrame& f, std::uint32_t a, const ObstacleEdge& e,
                          std::vector<HalfPlane>& out);

}  // namespace matrvo
