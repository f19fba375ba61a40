#include "matrvo/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <map>
#include <string>

#include "steer/constraints_frame.hpp"
#include "steer/ervo_table.hpp"
#include "steer/heading_fit_frame.hpp"
#include "steer/liveness.hpp"
#include "steer/lp2d.hpp"
#include "steer/minkowski_table.hpp"
#include "steer/minkowski_table_lines.hpp"
#include "steer/neighbour_grid.hpp"
#include "steer/thread_pool.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {

namespace {

constexpr int kEllipseVertices = 16;  // same as ErvoTableOptions::polygon_vertices
constexpr std::size_t kGrain = 64;    // agents per parallel chunk

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

double wrap_angle(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a;
}

void check_def(const AgentDef& d) {
    auto bad = [](const std::string& what) {
        throw std::invalid_argument("AgentDef: " + what);
    };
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

void check_params(const SimParams& p) {
    auto bad = [](const std::string& what) {
        throw std::invalid_argument("SimParams: " + what);
    };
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

// Persistent state of one agent slot.
struct AgentSlot {
    std::uint32_t generation = 1;
    bool alive = false;
    AgentDef def;
    std::uint32_t kind = 0;
    Vec2 pos = Vec2::Zero(), vel = Vec2::Zero();
    double heading = 0.0;
    Vec2 new_vel = Vec2::Zero();
    double new_heading = 0.0;
    Vec2 pref = Vec2::Zero();
    std::optional<Vec2> pref_override;
    std::uint32_t dense = 0;  // index in the last compute_velocities (valid if computed)
    bool computed = false;
};

struct ObstacleSlot {
    std::uint32_t generation = 1;
    bool alive = false;
    Polygon polygon;
};

// Per-thread working memory.
struct WorkerScratch {
    std::vector<Neighbour> neighbours;
    std::vector<HalfPlane> lines;
    LpScratch lp;
    ConstraintScratch cs;
    FrameFitScratch fit;
    std::vector<std::uint32_t> fit_neighbours;
    std::vector<double> fit_turn_rates;
    // Counters of the current step.
    std::size_t neighbour_count = 0, line_count = 0, shortened = 0, infeasible = 0;
};

}  // namespace

struct Simulation::Impl {
    SimParams params;
    std::vector<AgentSlot> slots;
    std::vector<std::uint32_t> free_slots;
    std::size_t alive = 0;
    std::vector<ObstacleSlot> obstacles;
    std::vector<std::uint32_t> free_obstacles;
    bool edges_dirty = true;
    std::vector<ObstacleEdge> edges;
    double time = 0.0;
    StepStats stats;
    // Incremented by add/remove: neighbour lists of an older step refer to stale dense indices.
    std::uint64_t epoch = 1, computed_epoch = 0;

    // Shape kinds, one per distinct (ShapeModel pointer, steering margin).
    std::vector<ShapeKind> kinds;
    std::map<std::pair<const ShapeModel*, double>, std::uint32_t> kind_of;
    std::vector<std::unique_ptr<ErvoTable>> ervo;  // kinds^2 when built
    std::size_t ervo_kinds = 0;
    // matrvo-pre; shape ids = kind indices. Shared so that constraints() can read it from a copy.
    std::shared_ptr<MinkowskiTable> tuple_table;
    std::size_t tuple_table_kinds = 0;

    // Dense per-step arrays (index = dense agent index).
    std::vector<std::uint32_t> dense_slot;
    std::vector<Vec2> d_pos, d_vel, d_pref, d_new_vel;
    std::vector<double> d_heading, d_cs, d_sn, d_max_speed, d_speed_bound, d_resp, d_new_heading,
        d_bound_r;
    std::vector<Vec2> d_bound_c;
    std::vector<Circle> d_bound;
    std::vector<std::uint32_t> d_kind, d_tuple_begin;
    std::vector<Circle> t0, t1, tbound;
    std::vector<TupleHull> thull;  // tangent normals rotated once per agent, not per pair
    std::vector<std::uint32_t> d_neigh;       // max_neighbours per agent
    std::vector<std::uint32_t> d_neigh_count;
    NeighbourGrid grid;

    std::unique_ptr<ThreadPool> pool;
    std::vector<WorkerScratch> scratch;

    LivenessLayer live;  // per slot
    std::vector<LivenessLayer::AgentInput> live_in;

    explicit Impl(const SimParams& p) : params(p) { check_params(p); }

    AgentSlot& agent(AgentId id) {
        if (id.index == 0 || id.index > slots.size() || !slots[id.index - 1].alive ||
            slots[id.index - 1].generation != id.generation)
            throw std::invalid_argument("invalid or stale AgentId {" + std::to_string(id.index) +
                                        ", " + std::to_string(id.generation) + "}");
        return slots[id.index - 1];
    }
    ObstacleSlot& obstacle(ObstacleId id) {
        if (id.index == 0 || id.index > obstacles.size() || !obstacles[id.index - 1].alive ||
            obstacles[id.index - 1].generation != id.generation)
            throw std::invalid_argument("invalid or stale ObstacleId {" +
                                        std::to_string(id.index) + ", " +
                                        std::to_string(id.generation) + "}");
        return obstacles[id.index - 1];
    }
    AgentId id_of(std::uint32_t slot) const {
        return AgentId{slot + 1, slots[slot].generation};
    }

    // SimParams::ctmat_margin and ctmat_margin_time.
    double margin_of(const AgentDef& d) const { return ctmat_steering_margin(params, d.max_speed); }

    std::uint32_t kind_for(const AgentDef& d) {
        const double margin = margin_of(d);
        const auto key = std::make_pair(d.shape.get(), margin);
        auto it = kind_of.find(key);
        if (it != kind_of.end()) return it->second;
        const auto k = static_cast<std::uint32_t>(kinds.size());
        kinds.push_back(make_shape_kind(d.shape, kEllipseVertices, margin));
        kind_of.emplace(key, k);
        return k;
    }

    // The steering tuples depend on the margins: when those parameters change, every kind is
    // made again (with the ERVO and matrvo-pre tables indexed by kind) and re-assigned.
    void rebuild_kinds() {
        kinds.clear();
        kind_of.clear();
        ervo.clear();
        ervo_kinds = 0;
        tuple_table.reset();
        tuple_table_kinds = 0;
        for (AgentSlot& s : slots)
            if (s.alive) s.kind = kind_for(s.def);
    }

    void ensure_threads() {
        const auto want = static_cast<std::size_t>(params.threads);
        if (!pool || pool->size() != want) pool = std::make_unique<ThreadPool>(want);
        if (scratch.size() != want) scratch.resize(want);
    }

    void ensure_ervo_tables() {
        if (params.method != Method::ervo || ervo_kinds == kinds.size()) return;
        const std::size_t n = kinds.size();
        std::vector<std::unique_ptr<ErvoTable>> t(n * n);
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b) {
                if (a < ervo_kinds && b < ervo_kinds)
                    t[a * n + b] = std::move(ervo[a * ervo_kinds + b]);
                else
                    t[a * n + b] = std::make_unique<ErvoTable>(kinds[a].model->ellipse,
                                                               kinds[b].model->ellipse);
            }
        ervo = std::move(t);
        ervo_kinds = n;
    }

    // matrvo-pre: register every new shape kind (in kind order, so table ids equal kind ids).
    void ensure_tuple_table() {
        if (params.method != Method::matrvo_pre) return;
        if (!tuple_table) tuple_table = std::make_shared<MinkowskiTable>();
        for (; tuple_table_kinds < kinds.size(); ++tuple_table_kinds)
            tuple_table->add_shape(kinds[tuple_table_kinds].steer_ctmat);
    }

    void rebuild_edges() {
        if (!edges_dirty) return;
        edges.clear();
        for (const ObstacleSlot& o : obstacles) {
            if (!o.alive) continue;
            const std::size_t n = o.polygon.size();
            for (std::size_t k = 0; k < n; ++k) {
                const Vec2& p = o.polygon[k];
                const Vec2& q = o.polygon[(k + 1) % n];
                edges.push_back(ObstacleEdge{p, q, Circle{0.5 * (p + q), 0.5 * (q - p).norm()}});
            }
        }
        edges_dirty = false;
    }

    Vec2 preferred(const AgentSlot& s, double dt) const {
        if (s.pref_override) return *s.pref_override;
        if (!s.def.goal) return Vec2::Zero();
        const Vec2 d = *s.def.goal - s.pos;
        const double dist = d.norm();
        if (dist <= 1e-12) return Vec2::Zero();
        // Cruise at pref_speed, brake so as to stop at the goal, never overshoot in one step.
        double speed = std::min(s.def.pref_speed, std::sqrt(2.0 * s.def.brake_decel * dist));
        if (dt > 0) speed = std::min(speed, dist / dt);
        return d * (speed / dist);
    }

    // The liveness layer's factor on the responsibility weight of a slot (1 when off).
    double live_weight(std::uint32_t slot) const {
        return params.liveness.enabled ? live.status(slot).weight : 1.0;
    }
    // The built-in preferred velocity turned by the liveness layer (an override is kept as is).
    Vec2 live_preferred(std::uint32_t slot, const Vec2& pref) const {
        if (!params.liveness.enabled || slots[slot].pref_override) return pref;
        const double turn = live.status(slot).turn;
        return turn > 0.0 ? turn_right(pref, turn) : pref;
    }

    // Advances the liveness layer from the current state (serial; before prepare).
    void update_liveness(double dt) {
        if (!params.liveness.enabled) return;
        live_in.clear();
        for (std::uint32_t i = 0; i < slots.size(); ++i) {
            const AgentSlot& s = slots[i];
            if (!s.alive) continue;
            LivenessLayer::AgentInput in;
            in.slot = i;
            in.pos = s.pos;
            in.has_goal = s.def.goal.has_value();
            in.goal = in.has_goal ? *s.def.goal : s.pos;
            in.remaining = (in.goal - s.pos).norm();
            in.at_goal = in.has_goal && in.remaining <= s.def.goal_radius;
            in.size = kinds[s.kind].bound.r;
            // s.pref and s.new_vel are still the last step's.
            in.free = s.computed && (s.new_vel - s.pref).norm() <=
                                        params.liveness.free_tolerance * s.pref.norm();
            live_in.push_back(in);
        }
        live.update(params.liveness, live_in, dt);
    }

    // Copies the live agents into the dense arrays and moves every representation into the world
    // frame. Dense order is slot order.
    void prepare(double dt) {
        dense_slot.clear();
        for (std::uint32_t s = 0; s < slots.size(); ++s)
            if (slots[s].alive) dense_slot.push_back(s);
        const std::size_t n = dense_slot.size();
        d_pos.resize(n);
        d_vel.resize(n);
        d_pref.resize(n);
        d_new_vel.resize(n);
        d_heading.resize(n);
        d_cs.resize(n);
        d_sn.resize(n);
        d_max_speed.resize(n);
        d_speed_bound.resize(n);
        d_resp.resize(n);
        d_new_heading.resize(n);
        d_bound.resize(n);
        d_bound_c.resize(n);
        d_bound_r.resize(n);
        d_kind.resize(n);
        d_tuple_begin.resize(n + 1);
        std::uint32_t tuples = 0;
        for (std::size_t i = 0; i < n; ++i) {
            AgentSlot& s = slots[dense_slot[i]];
            s.dense = static_cast<std::uint32_t>(i);
            d_tuple_begin[i] = tuples;
            tuples += static_cast<std::uint32_t>(kinds[s.kind].tuple_c0.size());
        }
        d_tuple_begin[n] = tuples;
        t0.resize(tuples);
        t1.resize(tuples);
        tbound.resize(tuples);
        thull.resize(tuples);
        for (std::size_t i = 0; i < n; ++i) {
            AgentSlot& s = slots[dense_slot[i]];
            const ShapeKind& k = kinds[s.kind];
            const double cs = std::cos(s.heading), sn = std::sin(s.heading);
            d_pos[i] = s.pos;
            d_vel[i] = s.vel;
            d_heading[i] = s.heading;
            d_cs[i] = cs;
            d_sn[i] = sn;
            d_max_speed[i] = s.def.max_speed;
            d_speed_bound[i] = std::max(s.def.max_speed, s.vel.norm());
            d_resp[i] = s.def.responsibility * live_weight(dense_slot[i]);
            d_kind[i] = s.kind;
            s.pref = live_preferred(dense_slot[i], preferred(s, dt));
            d_pref[i] = s.pref;
            const Vec2 bc = rotate(k.bound.c, cs, sn) + s.pos;
            d_bound[i] = Circle{bc, k.bound.r};
            d_bound_c[i] = bc;
            d_bound_r[i] = k.bound.r;
            // The tuples are only needed by matrvo; moving them is cheap, so do it for all
            // methods and keep one code path.
            for (std::size_t t = 0, b = d_tuple_begin[i]; t < k.tuple_c0.size(); ++t, ++b) {
                t0[b] = Circle{rotate(k.tuple_c0[t].c, cs, sn) + s.pos, k.tuple_c0[t].r};
                t1[b] = Circle{rotate(k.tuple_c1[t].c, cs, sn) + s.pos, k.tuple_c1[t].r};
                tbound[b] = Circle{rotate(k.tuple_bound[t].c, cs, sn) + s.pos, k.tuple_bound[t].r};
                thull[b] = k.tuple_hull[t];
                thull[b].transform(cs, sn, s.pos);
            }
        }
        const auto k = static_cast<std::size_t>(params.max_neighbours);
        d_neigh.resize(n * k);
        d_neigh_count.assign(n, 0);
        grid.build(d_bound_c, d_bound_r);
    }

    ConstraintFrame frame(double dt) const {
        ConstraintFrame f;
        f.pos = d_pos;
        f.vel = d_vel;
        f.heading = d_heading;
        f.cs = d_cs;
        f.sn = d_sn;
        f.max_speed = d_max_speed;
        f.speed_bound = d_speed_bound;
        f.responsibility = d_resp;
        f.bound = d_bound;
        f.kind = d_kind;
        f.tuple_begin = d_tuple_begin;
        f.t0 = t0;
        f.t1 = t1;
        f.tbound = tbound;
        f.thull = thull;
        f.kinds = kinds;
        f.ervo = ervo;
        f.edges = edges;
        f.tau = params.tau;
        f.tau_obstacle = params.tau_obstacle;
        f.dt = dt;
        return f;
    }

    // Obstacle lines first (hard in the LP fallback), then agent lines nearest neighbour first.
    // Returns the number of obstacle lines.
    std::size_t build_lines(const ConstraintFrame& f, std::uint32_t a, WorkerScratch& w) {
        w.lines.clear();
        const double vmax_a = d_speed_bound[a];
        for (const ObstacleEdge& e : edges) {
            if (!can_meet(d_bound[a], e.bound, vmax_a, params.tau_obstacle)) continue;
            switch (params.method) {
                case Method::orca: disc_obstacle_lines(f, a, e, w.lines); break;
                case Method::ervo: ellipse_obstacle_lines(f, a, e, w.cs, w.lines); break;
                case Method::matrvo:
                case Method::matrvo_pre: ctmat_obstacle_lines(f, a, e, w.lines); break;
            }
        }
        const std::size_t n_obst = w.lines.size();
        const std::size_t k = static_cast<std::size_t>(params.max_neighbours);
        w.neighbours.resize(k);
        const std::size_t found = grid.query(a, params.neighbour_dist, w.neighbours);
        d_neigh_count[a] = static_cast<std::uint32_t>(found);
        for (std::size_t j = 0; j < found; ++j) d_neigh[a * k + j] = w.neighbours[j].index;
        add_agent_lines(f, a, w);
        return n_obst;
    }

    // The agent lines of a's neighbours of this step (w.neighbours, from build_lines) at the
    // frame's horizon, appended to w.lines. The horizon back-off calls it again after cutting
    // w.lines back to the obstacle lines, which do not depend on the agents' horizon.
    void add_agent_lines(const ConstraintFrame& f, std::uint32_t a, WorkerScratch& w) {
        for (std::size_t j = 0; j < d_neigh_count[a]; ++j) {
            const std::uint32_t b = w.neighbours[j].index;
            if (!can_meet(d_bound[a], d_bound[b], max_relative_speed(f, a, b), params.tau))
                continue;
            switch (params.method) {
                case Method::orca: disc_agent_lines(f, a, b, w.lines); break;
                case Method::ervo: ellipse_agent_lines(f, a, b, w.cs, w.lines); break;
                case Method::matrvo: ctmat_agent_lines(f, a, b, w.lines); break;
                case Method::matrvo_pre:
                    ctmat_table_agent_lines(f, *tuple_table, a, b, w.lines);
                    break;
            }
        }
    }

    double heading_after(const ConstraintFrame& f, std::uint32_t a, const Vec2& v, double dt,
                         WorkerScratch& w) const {
        const AgentSlot& s = slots[dense_slot[a]];
        if (s.def.heading_policy == HeadingPolicy::fit) return fit_heading_of(f, a, v, w);
        if (s.def.heading_policy != HeadingPolicy::velocity) return s.heading;
        // Turn toward the velocity only when moving with purpose: near-zero velocities have no
        // meaningful direction.
        if (v.norm() < 0.05 * s.def.max_speed) return s.heading;
        const double target = std::atan2(v.y(), v.x());
        const double delta = wrap_angle(target - s.heading);
        const double max_turn = s.def.max_turn_rate * dt;
        const double turn = std::clamp(delta, -max_turn, max_turn);
        if (turn == 0.0) return s.heading;
        collect_fit_neighbours(a, w);
        return checked_turn(f, a, w.fit_neighbours, w.fit_turn_rates, turn, v, w.fit);
    }

    // The neighbours of this step, each with the turn it may make itself during the step.
    void collect_fit_neighbours(std::uint32_t a, WorkerScratch& w) const {
        const auto k = static_cast<std::size_t>(params.max_neighbours);
        w.fit_neighbours.clear();
        w.fit_turn_rates.clear();
        for (std::uint32_t j = 0; j < d_neigh_count[a]; ++j) {
            const std::uint32_t b = d_neigh[a * k + j];
            const AgentDef& db = slots[dense_slot[b]].def;
            w.fit_neighbours.push_back(b);
            w.fit_turn_rates.push_back(db.heading_policy == HeadingPolicy::fixed ? 0.0
                                                                                 : db.max_turn_rate);
        }
    }

    // Paper Sec. 6 (heading_fit_frame.hpp), with the initial heading as the rest heading.
    double fit_heading_of(const ConstraintFrame& f, std::uint32_t a, const Vec2& v,
                          WorkerScratch& w) const {
        const AgentSlot& s = slots[dense_slot[a]];
        collect_fit_neighbours(a, w);
        return fit_heading(f, a, w.fit_neighbours, w.fit_turn_rates, kinds[s.kind].width,
                           s.def.heading, v, d_pref[a], s.def.max_turn_rate, w.fit);
    }

    void compute(double dt) {
        ensure_threads();
        ensure_ervo_tables();
        ensure_tuple_table();
        rebuild_edges();
        update_liveness(dt);
        prepare(dt);
        const ConstraintFrame f = frame(dt);
        const std::size_t n = dense_slot.size();
        // Per-worker counters, summed after the join (no shared writes in the loop).
        for (WorkerScratch& w : scratch)
            w.neighbour_count = w.line_count = w.shortened = w.infeasible = 0;
        pool->parallel_for(n, kGrain, [&](std::size_t begin, std::size_t end, std::size_t wi) {
            WorkerScratch& w = scratch[wi];
            for (std::size_t i = begin; i < end; ++i) {
                const auto a = static_cast<std::uint32_t>(i);
                const std::size_t n_obst = build_lines(f, a, w);
                Vec2 v = solve_velocity(w.lines, n_obst, d_max_speed[a], d_pref[a], w.lp);
                if (!w.lp.feasible && params.horizon_backoff > 0) {
                    ++w.shortened;
                    ConstraintFrame g = f;  // the obstacle horizon and lines are kept
                    v = solve_with_shorter_horizons(
                        params.horizon_backoff, f.tau, dt, v, w.lines, n_obst, d_max_speed[a],
                        d_pref[a], w.lp, [&](double tau) {
                            g.tau = tau;
                            w.lines.resize(n_obst);
                            add_agent_lines(g, a, w);
                        });
                }
                if (params.sidestep)
                    v = sidestep(w.lines, n_obst, d_max_speed[a], d_pref[a], v, d_bound[a].c,
                                 d_neigh_count[a] > 0 ? &d_bound[w.neighbours[0].index].c
                                                      : nullptr,
                                 w.lp);
                d_new_vel[a] = v;
                d_new_heading[a] = heading_after(f, a, v, dt, w);
                w.neighbour_count += d_neigh_count[a];
                w.line_count += w.lines.size();
                w.infeasible += w.lp.feasible ? 0 : 1;
            }
        });
        stats = StepStats{};
        stats.agents = n;
        for (const WorkerScratch& w : scratch) {
            stats.neighbour_pairs += w.neighbour_count;
            stats.half_planes += w.line_count;
            stats.infeasible += w.infeasible;
            stats.shortened += w.shortened;
        }
        computed_epoch = epoch;
        for (std::size_t i = 0; i < n; ++i) {
            AgentSlot& s = slots[dense_slot[i]];
            s.new_vel = d_new_vel[i];
            s.new_heading = d_new_heading[i];
            s.computed = true;
        }
    }
};

double ctmat_steering_margin(const SimParams& params, double max_speed) {
    return params.ctmat_margin + params.ctmat_margin_time * max_speed;
}

Simulation::Simulation(const SimParams& params) : impl_(std::make_unique<Impl>(params)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const SimParams& Simulation::params() const { return impl_->params; }
void Simulation::set_params(const SimParams& params) {
    check_params(params);
    Impl& m = *impl_;
    const bool margin_changed = params.ctmat_margin != m.params.ctmat_margin ||
                                params.ctmat_margin_time != m.params.ctmat_margin_time;
    m.params = params;
    if (margin_changed) m.rebuild_kinds();
}

AgentId Simulation::add_agent(const AgentDef& def) {
    check_def(def);
    Impl& m = *impl_;
    std::uint32_t slot;
    if (!m.free_slots.empty()) {
        slot = m.free_slots.back();
        m.free_slots.pop_back();
    } else {
        slot = static_cast<std::uint32_t>(m.slots.size());
        m.slots.emplace_back();
    }
    AgentSlot& s = m.slots[slot];
    s.alive = true;
    s.def = def;
    s.kind = m.kind_for(def);
    s.pos = def.position;
    s.vel = def.velocity;
    s.heading = def.heading;
    s.new_vel = def.velocity;
    s.new_heading = def.heading;
    s.pref = Vec2::Zero();
    s.pref_override.reset();
    s.computed = false;
    m.live.reset_slot(slot);
    ++m.alive;
    ++m.epoch;
    return m.id_of(slot);
}

void Simulation::remove_agent(AgentId id) {
    AgentSlot& s = impl_->agent(id);
    s.alive = false;
    s.computed = false;
    s.def.shape.reset();
    ++s.generation;  // every outstanding id of this slot becomes stale
    impl_->free_slots.push_back(id.index - 1);
    --impl_->alive;
    ++impl_->epoch;
}

bool Simulation::valid(AgentId id) const {
    const auto& sl = impl_->slots;
    return id.index != 0 && id.index <= sl.size() && sl[id.index - 1].alive &&
           sl[id.index - 1].generation == id.generation;
}

std::size_t Simulation::agent_count() const { return impl_->alive; }

std::vector<AgentId> Simulation::agents() const {
    std::vector<AgentId> out;
    out.reserve(impl_->alive);
    for (std::uint32_t s = 0; s < impl_->slots.size(); ++s)
        if (impl_->slots[s].alive) out.push_back(impl_->id_of(s));
    return out;
}

const AgentDef& Simulation::def(AgentId id) const { return impl_->agent(id).def; }
double Simulation::steering_margin(AgentId id) const {
    return impl_->kinds[impl_->agent(id).kind].margin;
}

const ShapeModel& Simulation::shape(AgentId id) const { return *impl_->agent(id).def.shape; }
Vec2 Simulation::position(AgentId id) const { return impl_->agent(id).pos; }
double Simulation::heading(AgentId id) const { return impl_->agent(id).heading; }
Vec2 Simulation::velocity(AgentId id) const { return impl_->agent(id).vel; }
Vec2 Simulation::new_velocity(AgentId id) const { return impl_->agent(id).new_vel; }
double Simulation::new_heading(AgentId id) const { return impl_->agent(id).new_heading; }
Vec2 Simulation::preferred_velocity(AgentId id) const { return impl_->agent(id).pref; }

std::vector<AgentId> Simulation::neighbours(AgentId id) const {
    const AgentSlot& s = impl_->agent(id);
    std::vector<AgentId> out;
    const Impl& m = *impl_;
    if (!s.computed || m.computed_epoch != m.epoch) return out;
    const auto k = static_cast<std::size_t>(m.params.max_neighbours);
    if (s.dense >= m.d_neigh_count.size()) return out;
    const std::uint32_t count = m.d_neigh_count[s.dense];
    for (std::uint32_t j = 0; j < count && j < k; ++j)
        out.push_back(m.id_of(m.dense_slot[m.d_neigh[s.dense * k + j]]));
    return out;
}

void Simulation::set_state(AgentId id, const Vec2& position, double heading,
                           const Vec2& velocity) {
    AgentSlot& s = impl_->agent(id);
    if (!finite(position) || !std::isfinite(heading) || !finite(velocity))
        throw std::invalid_argument("set_state: non-finite value");
    s.pos = position;
    s.heading = heading;
    s.vel = velocity;
}

void Simulation::set_goal(AgentId id, std::optional<Vec2> goal) {
    if (goal && !finite(*goal)) throw std::invalid_argument("set_goal: non-finite goal");
    impl_->agent(id).def.goal = goal;
}

std::optional<Vec2> Simulation::goal(AgentId id) const { return impl_->agent(id).def.goal; }

bool Simulation::reached_goal(AgentId id) const {
    const AgentSlot& s = impl_->agent(id);
    if (!s.def.goal) return true;
    return (*s.def.goal - s.pos).norm() <= s.def.goal_radius;
}

void Simulation::set_preferred_velocity(AgentId id, std::optional<Vec2> v) {
    if (v && !finite(*v)) throw std::invalid_argument("set_preferred_velocity: non-finite value");
    impl_->agent(id).pref_override = v;
}

void Simulation::set_responsibility(AgentId id, double w) {
    if (!(w > 0) || !std::isfinite(w))
        throw std::invalid_argument("set_responsibility: weight must be > 0");
    impl_->agent(id).def.responsibility = w;
}

void Simulation::set_max_speed(AgentId id, double max_speed) {
    if (!(max_speed > 0) || !std::isfinite(max_speed))
        throw std::invalid_argument("set_max_speed: must be > 0");
    Impl& m = *impl_;
    AgentSlot& s = m.agent(id);
    s.def.max_speed = max_speed;
    s.kind = m.kind_for(s.def);  // the steering margin may depend on the speed
}

LivenessStatus Simulation::liveness(AgentId id) const {
    impl_->agent(id);
    return impl_->live.status(id.index - 1);
}

double Simulation::effective_responsibility(AgentId id) const {
    const AgentSlot& s = impl_->agent(id);
    return s.def.responsibility * impl_->live_weight(id.index - 1);
}

ObstacleId Simulation::add_obstacle(const Polygon& world_polygon) {
    if (world_polygon.size() < 3)
        throw std::invalid_argument("add_obstacle: a polygon needs at least 3 vertices");
    for (const Vec2& v : world_polygon)
        if (!finite(v)) throw std::invalid_argument("add_obstacle: non-finite vertex");
    Impl& m = *impl_;
    std::uint32_t slot;
    if (!m.free_obstacles.empty()) {
        slot = m.free_obstacles.back();
        m.free_obstacles.pop_back();
    } else {
        slot = static_cast<std::uint32_t>(m.obstacles.size());
        m.obstacles.emplace_back();
    }
    ObstacleSlot& o = m.obstacles[slot];
    o.alive = true;
    o.polygon = world_polygon;
    m.edges_dirty = true;
    return ObstacleId{slot + 1, o.generation};
}

void Simulation::remove_obstacle(ObstacleId id) {
    ObstacleSlot& o = impl_->obstacle(id);
    o.alive = false;
    o.polygon.clear();
    ++o.generation;
    impl_->free_obstacles.push_back(id.index - 1);
    impl_->edges_dirty = true;
}

bool Simulation::valid(ObstacleId id) const {
    const auto& ob = impl_->obstacles;
    return id.index != 0 && id.index <= ob.size() && ob[id.index - 1].alive &&
           ob[id.index - 1].generation == id.generation;
}

const Polygon& Simulation::obstacle(ObstacleId id) const { return impl_->obstacle(id).polygon; }

void Simulation::step(double dt) {
    compute_velocities(dt);
    integrate(dt);
}

void Simulation::compute_velocities(double dt) {
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be > 0");
    impl_->compute(dt);
}

void Simulation::integrate(double dt) {
    if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be >= 0");
    for (AgentSlot& s : impl_->slots) {
        if (!s.alive) continue;
        s.pos += s.new_vel * dt;
        s.vel = s.new_vel;
        s.heading = s.new_heading;
    }
    impl_->time += dt;
}

double Simulation::time() const { return impl_->time; }

std::size_t Simulation::table_memory_bytes() const {
    std::size_t bytes = 0;
    for (const auto& t : impl_->ervo)
        if (t) bytes += t->memory_bytes();
    if (impl_->tuple_table) bytes += impl_->tuple_table->memory_bytes();
    return bytes;
}
const StepStats& Simulation::stats() const { return impl_->stats; }

std::vector<HalfPlane> Simulation::constraints(AgentId id, double dt) const {
    // Everything is computed in a private copy of the agents, shapes and obstacles: the last
    // step's neighbours, preferred velocities and per-step arrays stay as they were, and
    // concurrent calls write nothing shared. Tables that are complete are read, not copied.
    const Impl& live = *impl_;
    impl_->agent(id);  // validates the id before any work (reads only)
    Impl m(live.params);
    m.slots = live.slots;
    m.kinds = live.kinds;
    m.obstacles = live.obstacles;
    m.live = live.live;  // the liveness layer's weights and turns of the last step
    m.rebuild_edges();
    const bool ervo_ready = live.ervo_kinds == live.kinds.size();
    if (!ervo_ready) m.ensure_ervo_tables();
    if (live.tuple_table_kinds == live.kinds.size()) {
        m.tuple_table = live.tuple_table;
        m.tuple_table_kinds = live.tuple_table_kinds;
    }
    m.ensure_tuple_table();  // a private table when the shared one lacks a kind
    m.prepare(dt);
    ConstraintFrame f = m.frame(dt);
    if (ervo_ready) f.ervo = live.ervo;
    WorkerScratch w;
    m.build_lines(f, m.agent(id).dense, w);
    return w.lines;
}

}  // namespace matrvo
