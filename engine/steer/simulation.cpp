#include "matrvo/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/held_bytes.hpp"
#include "steer/constraint_lines.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/goal_velocity.hpp"
#include "steer/handle_pool.hpp"
#include "steer/heading_policy.hpp"
#include "steer/input_checks.hpp"
#include "steer/liveness.hpp"
#include "steer/lp2d.hpp"
#include "steer/obstacle_edges.hpp"
#include "steer/shape_kinds.hpp"
#include "steer/thread_pool.hpp"

namespace matrvo {

namespace {

constexpr std::size_t kGrain = 64;  // agents per parallel chunk

// Persistent state of one agent.
struct AgentSlot {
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

// Per-thread working memory.
struct WorkerScratch {
    LineScratch line;
    LpScratch lp;
    HeadingScratch heading;
    // Counters of the current step.
    std::size_t neighbour_count = 0, line_count = 0, shortened = 0, infeasible = 0;
};

}  // namespace

struct Simulation::Impl {
    SimParams params;
    HandlePool<AgentId, AgentSlot> agents{"AgentId"};
    HandlePool<ObstacleId, Polygon> obstacles{"ObstacleId"};
    bool edges_dirty = true;
    std::vector<ObstacleEdge> edges;
    double time = 0.0;
    StepStats stats;
    // Incremented by add/remove: neighbour lists of an older step refer to stale dense indices.
    std::uint64_t epoch = 1, computed_epoch = 0;

    // One kind per distinct (ShapeModel, steering margin), and the tables indexed by kind.
    ShapeKinds kinds;
    KindTables tables;

    StepFrame frame;  // of the last compute_velocities
    PairVos pairs;    // the pair VOs of the last compute_velocities (matrvo, matrvo-pre)

    std::unique_ptr<ThreadPool> pool;
    std::vector<WorkerScratch> scratch;

    LivenessLayer live;  // per slot
    std::vector<LivenessLayer::AgentInput> live_in;

    explicit Impl(const SimParams& p) : params(p) { check_sim_params(p); }

    // SimParams::ctmat_margin and ctmat_margin_time.
    double margin_of(const AgentDef& d) const { return ctmat_steering_margin(params, d.max_speed); }
    std::uint32_t kind_for(const AgentDef& d) { return kinds.kind_for(d.shape, margin_of(d)); }

    // The steering tuples depend on the margins: when those parameters change, every kind is
    // made again (with the tables indexed by kind) and re-assigned.
    void rebuild_kinds() {
        kinds.clear();
        tables.clear();
        for (std::uint32_t i = 0; i < agents.slot_count(); ++i)
            if (agents.live(i)) agents[i].kind = kind_for(agents[i].def);
    }

    void ensure_threads() {
        const auto want = static_cast<std::size_t>(params.threads);
        if (!pool || pool->size() != want) pool = std::make_unique<ThreadPool>(want);
        if (scratch.size() != want) scratch.resize(want);
    }

    // Every edge of the live obstacles, in slot order.
    void collect_edges(std::vector<ObstacleEdge>& out) const {
        out.clear();
        for (std::uint32_t i = 0; i < obstacles.slot_count(); ++i)
            if (obstacles.live(i)) append_edges(obstacles[i], out);
    }

    void rebuild_edges() {
        if (!edges_dirty) return;
        collect_edges(edges);
        edges_dirty = false;
    }

    // The preferred velocity of a slot this step: the override as is, else the goal velocity
    // turned by the liveness layer.
    Vec2 preferred(std::uint32_t slot, double dt) const {
        const AgentSlot& s = agents[slot];
        if (s.pref_override) return *s.pref_override;
        return liveness_preferred(live, params.liveness, slot, goal_velocity(s.def, s.pos, dt));
    }

    double live_weight(std::uint32_t slot) const {
        return liveness_weight(live, params.liveness, slot);
    }

    // Advances the liveness layer from the current state (serial; before the frame is filled).
    void update_liveness(double dt) {
        if (!params.liveness.enabled) return;
        live_in.clear();
        for (std::uint32_t i = 0; i < agents.slot_count(); ++i) {
            if (!agents.live(i)) continue;
            const AgentSlot& s = agents[i];
            LivenessLayer::AgentInput in;
            in.slot = i;
            in.pos = s.pos;
            in.has_goal = s.def.goal.has_value();
            in.goal = in.has_goal ? *s.def.goal : s.pos;
            in.remaining = (in.goal - s.pos).norm();
            in.at_goal = in.has_goal && in.remaining <= s.def.goal_radius;
            in.size = kinds[s.kind].bound.r;
            // s.pref and s.new_vel are still the last step's.
            in.free = s.computed &&
                      (s.new_vel - s.pref).norm() <= params.liveness.free_tolerance * s.pref.norm();
            live_in.push_back(in);
        }
        live.update(params.liveness, live_in, dt);
    }

    StepFrame::AgentState state_of(std::uint32_t slot, double dt) const {
        const AgentSlot& s = agents[slot];
        StepFrame::AgentState st;
        st.pos = s.pos;
        st.vel = s.vel;
        st.heading = s.heading;
        st.max_speed = s.def.max_speed;
        st.responsibility = s.def.responsibility * live_weight(slot);
        st.pref = preferred(slot, dt);
        st.turn_rate = policy_turn_rate(s.def);
        return st;
    }

    // The live agents in slot order (the dense order), moved into the world frame. Reads the
    // simulation only, so that constraints() can fill a private frame; `workers` (the step's own
    // pool, nullptr: this thread alone) places the agents, each writing only its own entries.
    void fill_frame(StepFrame& out, double dt, ThreadPool* workers = nullptr) const {
        out.slot.clear();
        out.kind.clear();
        for (std::uint32_t i = 0; i < agents.slot_count(); ++i)
            if (agents.live(i)) {
                out.slot.push_back(i);
                out.kind.push_back(agents[i].kind);
            }
        out.lay_out(kinds.all(), static_cast<std::size_t>(params.max_neighbours),
                    params.method == Method::matrvo || params.method == Method::matrvo_pre);
        const auto place = [&](std::size_t begin, std::size_t end, std::size_t) {
            for (std::size_t i = begin; i < end; ++i)
                out.place(i, kinds[out.kind[i]], state_of(out.slot[i], dt));
        };
        if (workers)
            workers->parallel_for(out.size(), kGrain, place);
        else
            place(0, out.size(), 0);
        out.build_grid();
    }

    ConstraintFrame view(const StepFrame& fr, const KindTables& t,
                         std::span<const ObstacleEdge> obstacle_edges, double dt) const {
        return fr.view(kinds.all(), t.ervo(), obstacle_edges, params.tau, params.tau_obstacle, dt);
    }

    LineRules rules(const KindTables& t) const {
        return LineRules{params.method, params.tau, params.neighbour_dist, t.tuples()};
    }

    // The new velocity and heading of dense agent a: the program of its lines, then the
    // fallback heuristics (liveness.hpp), then its heading policy.
    void solve_agent(const LineRules& r, const ConstraintFrame& f, std::uint32_t a, bool shared,
                     WorkerScratch& w) {
        std::vector<HalfPlane>& lines = w.line.lines;
        // The neighbours were chosen in a pass before (compute).
        const std::size_t n_obst =
            chosen_step_lines(r, f, frame, a, w.line, shared ? &pairs : nullptr);
        const std::span<const std::uint32_t> near = frame.neighbours(a);
        const double vmax = frame.max_speed[a];
        const Vec2& pref = frame.pref[a];
        Vec2 want = pref;  // the preference of the last solve (the back-off may slow it)
        Vec2 v = solve_velocity(lines, n_obst, vmax, pref, w.lp);
        if (!w.lp.feasible && params.horizon_backoff > 0) {
            ++w.shortened;
            ConstraintFrame g = f;  // the obstacle horizon and lines are kept
            v = solve_with_shorter_horizons(params.horizon_backoff, f.tau, f.dt, v, lines, n_obst,
                                            vmax, want, w.lp, [&](double tau) {
                                                g.tau = tau;
                                                lines.resize(n_obst);
                                                agent_lines(r, g, a, near, w.line.cs, lines);
                                            });
        }
        if (params.sidestep)
            v = sidestep(lines, n_obst, vmax, want, v, frame.bound[a].c,
                         near.empty() ? nullptr : &frame.bound[near[0]].c, w.lp);
        frame.new_vel[a] = v;
        frame.new_heading[a] = heading_after(f, a, agents[frame.slot[a]].def, pref, near,
                                             frame.turn_rate, v, w.heading);
        w.neighbour_count += near.size();
        w.line_count += lines.size();
        w.infeasible += w.lp.feasible ? 0 : 1;
    }

    void compute(double dt) {
        ensure_threads();
        tables.ensure(params.method, kinds.all());
        rebuild_edges();
        update_liveness(dt);
        fill_frame(frame, dt, pool.get());
        const std::size_t n = frame.size();
        for (std::size_t i = 0; i < n; ++i) {
            AgentSlot& s = agents[frame.slot[i]];
            s.dense = static_cast<std::uint32_t>(i);
            s.pref = frame.pref[i];
        }
        const ConstraintFrame f = view(frame, tables, edges, dt);
        const LineRules r = rules(tables);
        // Per-worker counters, summed after the join (no shared writes in the loop).
        for (WorkerScratch& w : scratch)
            w.neighbour_count = w.line_count = w.shortened = w.infeasible = 0;
        // The neighbours first, all of them, so that each pair's share can ask whether the other
        // agent keeps it (pair_share); matrvo, matrvo-pre: then every pair's VO once for both
        // agents (pair_vos.hpp); then each agent's program. Each pass writes only its own agents'
        // entries.
        pool->parallel_for(n, kGrain, [&](std::size_t begin, std::size_t end, std::size_t wi) {
            WorkerScratch& w = scratch[wi];
            for (std::size_t i = begin; i < end; ++i)
                frame.choose_neighbours(static_cast<std::uint32_t>(i), r.neighbour_dist,
                                        w.line.neighbours);
        });
        const bool shared = PairVos::shares(r.method);
        if (shared) {
            pairs.start(frame);
            pool->parallel_for(n, kGrain, [&](std::size_t begin, std::size_t end, std::size_t) {
                for (std::size_t i = begin; i < end; ++i)
                    pairs.link(frame, static_cast<std::uint32_t>(i));
            });
            pairs.lay_out(frame);
            pool->parallel_for(n, kGrain, [&](std::size_t begin, std::size_t end, std::size_t) {
                for (std::size_t i = begin; i < end; ++i)
                    pairs.compute_owned(f, frame, static_cast<std::uint32_t>(i), r.reach_tau,
                                        r.method == Method::matrvo_pre ? r.tuples : nullptr);
            });
        }
        pool->parallel_for(n, kGrain, [&](std::size_t begin, std::size_t end, std::size_t wi) {
            WorkerScratch& w = scratch[wi];
            for (std::size_t i = begin; i < end; ++i)
                solve_agent(r, f, static_cast<std::uint32_t>(i), shared, w);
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
            AgentSlot& s = agents[frame.slot[i]];
            s.new_vel = frame.new_vel[i];
            s.new_heading = frame.new_heading[i];
            s.computed = true;
        }
    }

    // The lines agent `id` would receive now, from a private frame, private scratch and, where
    // the shared ones are not complete, private tables and edges: nothing shared is written.
    std::vector<HalfPlane> constraints(AgentId id, double dt) const {
        agents.at(id);  // validates the id before any work
        StepFrame own_frame;
        fill_frame(own_frame, dt);
        KindTables own_tables;
        const KindTables* t = &tables;
        if (!tables.ready(params.method, kinds.size())) {
            own_tables.ensure(params.method, kinds.all());
            t = &own_tables;
        }
        std::vector<ObstacleEdge> own_edges;
        std::span<const ObstacleEdge> e = edges;
        if (edges_dirty) {
            collect_edges(own_edges);
            e = own_edges;
        }
        const ConstraintFrame f = view(own_frame, *t, e, dt);
        // Dense order is slot order.
        const auto it =
            std::lower_bound(own_frame.slot.begin(), own_frame.slot.end(), agents.slot_of(id));
        LineScratch w;
        const LineRules r = rules(*t);
        for (std::uint32_t i = 0; i < own_frame.size(); ++i)
            own_frame.choose_neighbours(i, r.neighbour_dist, w.neighbours);
        chosen_step_lines(r, f, own_frame, static_cast<std::uint32_t>(it - own_frame.slot.begin()),
                          w, nullptr);
        return w.lines;
    }
};

double ctmat_steering_margin(const SimParams& params, double max_speed) {
    return params.ctmat_margin + params.ctmat_margin_time * max_speed;
}

Simulation::Simulation(const SimParams& params) : impl_(std::make_unique<Impl>(params)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const SimParams& Simulation::params() const {
    return impl_->params;
}
void Simulation::set_params(const SimParams& params) {
    check_sim_params(params);
    Impl& m = *impl_;
    const bool margin_changed = params.ctmat_margin != m.params.ctmat_margin ||
                                params.ctmat_margin_time != m.params.ctmat_margin_time;
    m.params = params;
    if (margin_changed) m.rebuild_kinds();
}

AgentId Simulation::add_agent(const AgentDef& def) {
    check_agent_def(def);
    Impl& m = *impl_;
    const std::uint32_t kind = m.kind_for(def);
    const AgentId id = m.agents.add();
    AgentSlot& s = m.agents.at(id);
    s.def = def;
    s.kind = kind;
    s.pos = def.position;
    s.vel = def.velocity;
    s.heading = def.heading;
    s.new_vel = def.velocity;
    s.new_heading = def.heading;
    m.live.reset_slot(m.agents.slot_of(id));
    ++m.epoch;
    return id;
}

void Simulation::remove_agent(AgentId id) {
    impl_->agents.remove(id);
    ++impl_->epoch;
}

bool Simulation::valid(AgentId id) const {
    return impl_->agents.valid(id);
}

std::size_t Simulation::agent_count() const {
    return impl_->agents.live_count();
}

std::vector<AgentId> Simulation::agents() const {
    const auto& pool = impl_->agents;
    std::vector<AgentId> out;
    out.reserve(pool.live_count());
    for (std::uint32_t s = 0; s < pool.slot_count(); ++s)
        if (pool.live(s)) out.push_back(pool.id_of(s));
    return out;
}

const AgentDef& Simulation::def(AgentId id) const {
    return impl_->agents.at(id).def;
}
double Simulation::steering_margin(AgentId id) const {
    return impl_->kinds[impl_->agents.at(id).kind].margin;
}

const ShapeModel& Simulation::shape(AgentId id) const {
    return *impl_->agents.at(id).def.shape;
}
Vec2 Simulation::position(AgentId id) const {
    return impl_->agents.at(id).pos;
}
double Simulation::heading(AgentId id) const {
    return impl_->agents.at(id).heading;
}
Vec2 Simulation::velocity(AgentId id) const {
    return impl_->agents.at(id).vel;
}
Vec2 Simulation::new_velocity(AgentId id) const {
    return impl_->agents.at(id).new_vel;
}
double Simulation::new_heading(AgentId id) const {
    return impl_->agents.at(id).new_heading;
}
Vec2 Simulation::preferred_velocity(AgentId id) const {
    return impl_->agents.at(id).pref;
}

std::vector<AgentId> Simulation::neighbours(AgentId id) const {
    const Impl& m = *impl_;
    const AgentSlot& s = m.agents.at(id);
    std::vector<AgentId> out;
    if (!s.computed || m.computed_epoch != m.epoch) return out;
    if (s.dense >= m.frame.neigh_count.size()) return out;
    for (const std::uint32_t b : m.frame.neighbours(s.dense))
        out.push_back(m.agents.id_of(m.frame.slot[b]));
    return out;
}

void Simulation::set_state(AgentId id, const Vec2& position, double heading, const Vec2& velocity) {
    AgentSlot& s = impl_->agents.at(id);
    if (!finite(position) || !std::isfinite(heading) || !finite(velocity))
        throw std::invalid_argument("set_state: non-finite value");
    s.pos = position;
    s.heading = heading;
    s.vel = velocity;
}

void Simulation::set_goal(AgentId id, std::optional<Vec2> goal) {
    if (goal && !finite(*goal)) throw std::invalid_argument("set_goal: non-finite goal");
    impl_->agents.at(id).def.goal = goal;
}

std::optional<Vec2> Simulation::goal(AgentId id) const {
    return impl_->agents.at(id).def.goal;
}

bool Simulation::reached_goal(AgentId id) const {
    const AgentSlot& s = impl_->agents.at(id);
    if (!s.def.goal) return true;
    return (*s.def.goal - s.pos).norm() <= s.def.goal_radius;
}

void Simulation::set_preferred_velocity(AgentId id, std::optional<Vec2> v) {
    if (v && !finite(*v)) throw std::invalid_argument("set_preferred_velocity: non-finite value");
    impl_->agents.at(id).pref_override = v;
}

void Simulation::set_responsibility(AgentId id, double w) {
    if (!(w > 0) || !std::isfinite(w))
        throw std::invalid_argument("set_responsibility: weight must be > 0");
    impl_->agents.at(id).def.responsibility = w;
}

void Simulation::set_max_speed(AgentId id, double max_speed) {
    if (!(max_speed > 0) || !std::isfinite(max_speed))
        throw std::invalid_argument("set_max_speed: must be > 0");
    Impl& m = *impl_;
    AgentSlot& s = m.agents.at(id);
    s.def.max_speed = max_speed;
    s.kind = m.kind_for(s.def);  // the steering margin may depend on the speed
}

LivenessStatus Simulation::liveness(AgentId id) const {
    impl_->agents.at(id);
    return impl_->live.status(impl_->agents.slot_of(id));
}

double Simulation::effective_responsibility(AgentId id) const {
    const AgentSlot& s = impl_->agents.at(id);
    return s.def.responsibility * impl_->live_weight(impl_->agents.slot_of(id));
}

ObstacleId Simulation::add_obstacle(const Polygon& world_polygon) {
    check_obstacle(world_polygon);
    Impl& m = *impl_;
    const ObstacleId id = m.obstacles.add();
    m.obstacles.at(id) = world_polygon;
    m.edges_dirty = true;
    return id;
}

void Simulation::remove_obstacle(ObstacleId id) {
    impl_->obstacles.remove(id);
    impl_->edges_dirty = true;
}

bool Simulation::valid(ObstacleId id) const {
    return impl_->obstacles.valid(id);
}

const Polygon& Simulation::obstacle(ObstacleId id) const {
    return impl_->obstacles.at(id);
}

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
    auto& pool = impl_->agents;
    for (std::uint32_t i = 0; i < pool.slot_count(); ++i) {
        if (!pool.live(i)) continue;
        AgentSlot& s = pool[i];
        s.pos += s.new_vel * dt;
        s.vel = s.new_vel;
        s.heading = s.new_heading;
    }
    impl_->time += dt;
}

double Simulation::time() const {
    return impl_->time;
}

std::size_t Simulation::table_memory_bytes() const {
    return impl_->tables.memory_bytes();
}
const StepStats& Simulation::stats() const {
    return impl_->stats;
}

MemoryUse Simulation::memory_use() const {
    const Impl& m = *impl_;
    MemoryUse u;
    u.agent_bytes = m.agents.slot_count() * sizeof(AgentSlot) + m.frame.memory_bytes() +
                    m.pairs.memory_bytes() + m.live.memory_bytes() + held_bytes(m.live_in);
    for (const WorkerScratch& w : m.scratch)
        u.agent_bytes +=
            held_bytes(w.line.neighbours, w.line.lines, w.lp.projected, w.heading.turn_rates);
    u.table_bytes = m.tables.memory_bytes();
    u.kinds.resize(m.kinds.size());
    for (std::uint32_t k = 0; k < m.kinds.size(); ++k) {
        u.kinds[k].shape = m.kinds[k].model->name;
        u.kinds[k].margin = m.kinds[k].margin;
        u.kinds[k].table_bytes = m.tables.memory_bytes_of_kind(k);
    }
    for (std::uint32_t i = 0; i < m.agents.slot_count(); ++i)
        if (m.agents.live(i)) ++u.kinds[m.agents[i].kind].agents;
    return u;
}

std::vector<HalfPlane> Simulation::constraints(AgentId id, double dt) const {
    const Impl& m = *impl_;  // const all the way down: see Impl::constraints
    return m.constraints(id, dt);
}

}  // namespace matrvo
