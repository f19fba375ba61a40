#pragma once
// The per-step, read-only snapshot of every agent that the constraint builders work on: poses,
// velocities and each representation already moved into the world frame (once per agent per
// step, not once per pair), and the StepFrame that owns those arrays. Indices are dense agent
// indices of the current step.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "matrvo/half_plane.hpp"
#include "steer/neighbour_grid.hpp"
#include "steer/obstacle_edges.hpp"
#include "steer/shape_kinds.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

struct ConstraintFrame {
    // Per agent (dense index).
    std::span<const Vec2> pos;
    std::span<const Vec2> vel;
    std::span<const double> heading;
    std::span<const double> cs, sn;  // cos / sin of heading
    std::span<const double> max_speed;
    std::span<const double> speed_bound;  // max(max_speed, |vel|): bound over the horizon
    std::span<const double> responsibility;
    std::span<const Circle> bound;               // world-frame ShapeKind::bound
    std::span<const std::uint32_t> kind;         // index into kinds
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
    // The neighbours every agent chose this step: agent i's at neigh[i * max_neighbours], count
    // neigh_count[i] (empty: not chosen, every pair counts as mutual).
    std::span<const std::uint32_t> neigh, neigh_count;
    std::size_t max_neighbours = 0;
    double tau = 3.0, tau_obstacle = 1.5, dt = 0.1;
};

// The slot of agent a in the neighbour list `near`, or -1: the one search behind keeps() and
// PairVos's partner lookup. Inline: it runs once per neighbour pair.
inline int slot_in(std::span<const std::uint32_t> near, std::uint32_t a) {
    for (std::size_t k = 0; k < near.size(); ++k)
        if (near[k] == a) return static_cast<int>(k);
    return -1;
}

// Whether b keeps a among the neighbours it chose this step (true when the frame has none).
inline bool keeps(const ConstraintFrame& f, std::uint32_t b, std::uint32_t a) {
    return f.neigh_count.empty() ||
           slot_in({f.neigh.data() + b * f.max_neighbours, f.neigh_count[b]}, a) >= 0;
}

// a's share of avoiding b, given whether b keeps a among its neighbours: the responsibility
// split when it does; all of it when it does not, since b then builds no line against a and does
// not take its part.
inline double pair_share(bool partner_keeps, double w_a, double w_b) {
    return partner_keeps ? responsibility_share(w_a, w_b) : 1.0;
}
inline double pair_share(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    return pair_share(keeps(f, b, a), f.responsibility[a], f.responsibility[b]);
}

// The owned per-step data behind a ConstraintFrame: the live agents in dense order (the caller's
// slot order) with every representation moved into the world frame, the neighbours each agent
// chose and the answers of the step. The arrays grow to the scene's size once and are reused, so
// a step allocates nothing once the scene has stopped growing.
struct StepFrame {
    // What the caller brings of one agent to a step.
    struct AgentState {
        Vec2 pos = Vec2::Zero(), vel = Vec2::Zero();
        double heading = 0.0, max_speed = 1.0, responsibility = 1.0;
        Vec2 pref = Vec2::Zero();  // the preferred velocity of this step
        double turn_rate = 0.0;    // how fast it may turn during the step (0: fixed heading)
    };

    // Filled by the caller (dense order) before lay_out.
    std::vector<std::uint32_t> slot;  // the caller's slot of each dense agent
    std::vector<std::uint32_t> kind;  // index into the kinds

    // Per agent (dense index); see ConstraintFrame.
    std::vector<Vec2> pos, vel, pref;
    std::vector<double> heading, cs, sn, max_speed, speed_bound, responsibility, turn_rate;
    std::vector<Circle> bound;
    std::vector<Vec2> bound_c;  // bound split for the neighbour grid
    std::vector<double> bound_r;
    std::vector<std::uint32_t> tuple_begin;
    std::vector<Circle> t0, t1, tbound;
    std::vector<TupleHull> thull;  // tangent normals rotated once per agent, not per pair
    // The neighbours chosen this step: up to max_neighbours per agent, nearest first.
    std::size_t max_neighbours = 0;
    std::vector<std::uint32_t> neigh, neigh_count;
    NeighbourGrid grid;
    // The answers of the step.
    std::vector<Vec2> new_vel;
    std::vector<double> new_heading;

    std::size_t size() const { return slot.size(); }
    // Bytes held by the arrays (capacities) and the grid.
    std::size_t memory_bytes() const;
    // Sizes every array for the agents of `slot` and `kind` (each agent's world tuples laid out
    // by its kind) and forgets the neighbours of the last step. Without `tuple_proxies` (the
    // methods that do not steer by the tuples: orca, ervo) tbound and thull stay empty and
    // place() moves only the tuples' circles (the heading policies use them).
    void lay_out(std::span<const ShapeKind> kinds, std::size_t neighbours_per_agent,
                 bool tuple_proxies = true);
    // Agent i of kind k in the world frame.
    void place(std::size_t i, const ShapeKind& k, const AgentState& s);
    // The neighbour grid over the placed agents' bounds; after every place.
    void build_grid();
    // Up to max_neighbours agents near a (bounding-disc gap < range), kept as a's neighbours of
    // this step: the nearest by bounding disc; with tuple bounds (lay_out's tuple_proxies) the
    // nearest by tuple_gap among twice as many nearest by bounding disc. `out` is working memory,
    // left holding the candidates with their gaps. Writes only a's entries, so workers may choose
    // for different agents at once.
    void choose_neighbours(std::uint32_t a, double range, std::vector<Neighbour>& out);
    // The least gap between a tuple of a and one of b, each taken as the capsule round its two
    // centres with its larger radius (m; a lower bound of the tuples' gap; negative: overlap).
    double tuple_gap(std::uint32_t a, std::uint32_t b) const;
    std::span<const std::uint32_t> neighbours(std::uint32_t a) const {
        return {neigh.data() + a * max_neighbours, neigh_count[a]};
    }
    // The read-only view the constraint builders take.
    ConstraintFrame view(std::span<const ShapeKind> kinds,
                         std::span<const std::unique_ptr<ErvoTable>> ervo,
                         std::span<const ObstacleEdge> edges, double tau, double tau_obstacle,
                         double dt) const;
};

// Per-thread scratch reused between agents and steps.
struct ConstraintScratch {
    CircleHull hull;        // ERVO lookups
    CircleHull agent_hull;  // ERVO: the agent's ellipse polygon for obstacle edges
    CircleHull sum;
};

// Upper bound of the relative speed of a and b over the horizon (new velocities are bounded by
// the max speeds; the current ones may exceed them after set_state).
inline double max_relative_speed(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    return f.speed_bound[a] + f.speed_bound[b];
}

// The nearest point of the exact VO of world tuple i (of A) against world tuple j (of B) at the
// frame's horizon, relative velocity v = v_A - v_B: from the tuple hulls when the frame has them,
// else from the circle pairs. Inline: it runs once per tuple pair.
inline VoNearest exact_tuple_pair_vo(const ConstraintFrame& f, std::uint32_t i, std::uint32_t j,
                                     const Vec2& v) {
    return f.thull.empty() ? tuple_pair_vo(f.t0[i], f.t1[i], f.t0[j], f.t1[j], v, f.tau, f.dt)
                           : tuple_hull_pair_vo(f.thull[i], f.thull[j], v, f.tau, f.dt);
}

// The velocity-obstacle query of agent a against neighbour b: current velocities, the agents'
// horizon, the time step for the collision case, and a's share of the avoidance effort
// (pair_share). Inline, as max_relative_speed: both run once per neighbour pair.
inline VoQuery agent_vo_query(const ConstraintFrame& f, std::uint32_t a, std::uint32_t b) {
    return VoQuery{f.vel[a], f.vel[b], f.tau, f.dt, pair_share(f, a, b)};
}

// Agent lines of a against neighbour b, appended to `out`, one builder per representation.
// ORCA's takes all of a's neighbours at once, with agent_lines()'s skip test (reach_tau).
void disc_agent_lines(const ConstraintFrame& f, std::uint32_t a,
                      std::span<const std::uint32_t> neighbours, double reach_tau,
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
