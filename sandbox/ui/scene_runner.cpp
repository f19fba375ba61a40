#include "ui/scene_runner.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <cmath>

#include "world/convex_decomposition.hpp"
#include "world/exact_contact.hpp"
#include "world/proxy_contact.hpp"

namespace matrvo::ui {
namespace {

Representation representation_of(Method m) {
    switch (m) {
        case Method::orca: return Representation::disc;
        case Method::ervo: return Representation::ellipse;
        default: return Representation::ctmat;
    }
}

// Distance from the shape's local origin to its farthest outline vertex.
double bounding_radius(const ShapeModel& s) {
    double r = 0.0;
    for (const Vec2& v : s.outline) r = std::max(r, v.norm());
    for (const Circle& c : s.ctmat.circles) r = std::max(r, c.c.norm() + c.r);
    r = std::max(r, s.disc.c.norm() + s.disc.r);
    r = std::max(r, s.ellipse.c.norm() + s.ellipse.a);
    return r;
}

}  // namespace

SceneRunner::SceneRunner() = default;
SceneRunner::~SceneRunner() = default;

void SceneRunner::reset(const LoadedScenario& ls, int threads) {
    const Scenario& s = ls.scenario;
    SimParams p;
    p.method = s.method;
    p.tau = s.tau;
    p.tau_obstacle = s.tau_obstacle;
    p.neighbour_dist = s.neighbour_dist;
    p.max_neighbours = s.max_neighbours;
    p.threads = std::max(1, threads);
    sim_ = std::make_unique<Simulation>(p);
    tau_ = s.tau;
    dt_ = s.time_step > 0 ? s.time_step : 0.1;
    selected_rep_ = representation_of(s.method);
    ids_.clear();
    shapes_.clear();
    for (const ScenarioAgent& a : ls.agents) {
        AgentDef d;
        d.shape = ls.shapes.at(a.shape);
        d.position = a.position;
        d.heading = a.heading;
        d.goal = a.goal;
        d.goal_radius = a.params.goal_radius;
        d.max_speed = a.params.max_speed;
        d.pref_speed = a.params.pref_speed;
        d.responsibility = a.params.responsibility;
        d.heading_policy = a.params.heading_policy;
        d.max_turn_rate = a.params.max_turn_rate;
        ids_.push_back(sim_->add_agent(d));
        shapes_.push_back(d.shape);
    }
    obstacles_.clear();
    for (const Obstacle& o : s.obstacles) {
        sim_->add_obstacle(o.vertices);
        obstacles_.push_back(o.vertices);
    }
    const std::size_t n = ids_.size();
    shape_cache_.clear();  // the prepared scenario owns new ShapeModels after every edit
    agent_cache_.assign(n, -1);
    for (std::size_t k = 0; k < n; ++k) {
        const ShapeModel* sh = shapes_[k].get();
        int idx = -1;
        for (std::size_t c = 0; c < shape_cache_.size(); ++c)
            if (shape_cache_[c].shape == sh) idx = static_cast<int>(c);
        if (idx < 0) {
            shape_cache_.push_back({sh, convex_decomposition(sh->outline)});
            idx = static_cast<int>(shape_cache_.size()) - 1;
        }
        agent_cache_[k] = idx;
    }
    placed_.resize(n);
    circles_.resize(n);
    pos_.resize(n);
    vel_.resize(n);
    bound_r_.resize(n);
    highlight_.assign(n, render::Highlight::none);
    trails_.assign(n, {});
    collided_pairs_.clear();
    stats_ = RunStats{};
    stats_.agents = static_cast<int>(n);
    total_ms_ = 0.0;
    for (std::size_t k = 0; k < n; ++k) bound_r_[k] = bounding_radius(*shapes_[k]);
    audit();
}

void SceneRunner::step() {
    if (!sim_) return;
    const auto t0 = std::chrono::steady_clock::now();
    sim_->step(dt_);
    const auto t1 = std::chrono::steady_clock::now();
    stats_.last_step_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    total_ms_ += stats_.last_step_ms;
    ++stats_.steps;
    stats_.mean_step_ms = total_ms_ / stats_.steps;
    stats_.time = sim_->time();
    // Trail samples every kTrailEvery steps, the last trail_len_ of them.
    if (stats_.steps % kTrailEvery == 0)
        for (std::size_t k = 0; k < ids_.size(); ++k) {
            auto& t = trails_[k];
            if (static_cast<int>(t.size()) >= trail_len_) t.erase(t.begin());
            t.push_back(sim_->position(ids_[k]));
        }
    audit();
}

void SceneRunner::place(std::size_t k) {
    const AgentId id = ids_[k];
    pos_[k] = sim_->position(id);
    vel_[k] = sim_->velocity(id);
    const double h = sim_->heading(id);
    const auto& pieces = shape_cache_[static_cast<std::size_t>(agent_cache_[k])].pieces;
    place_pieces(pieces, Pose{pos_[k], h}, placed_[k]);
    const auto& local = shapes_[k]->ctmat.circles;
    circles_[k].resize(local.size());
    for (std::size_t i = 0; i < local.size(); ++i) circles_[k][i] = place_circle(local[i], pos_[k], h);
}

void SceneRunner::audit() {
    const std::size_t n = ids_.size();
    stats_.at_goal = 0;
    for (std::size_t k = 0; k < n; ++k) {
        place(k);
        highlight_[k] = render::Highlight::none;
        if (sim_->reached_goal(ids_[k])) ++stats_.at_goal;
    }
    stats_.exact_contacts_now = 0;
    if (!audit_enabled) return;
    // All pairs whose bounding discs can meet within tau (a cheap filter; exact tests follow).
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b) {
            const double reach = bound_r_[a] + bound_r_[b] + (vel_[a] - vel_[b]).norm() * tau_;
            if ((pos_[a] - pos_[b]).squaredNorm() > reach * reach) continue;
            const double ha = sim_->heading(ids_[a]), hb = sim_->heading(ids_[b]);
            const ShapeModel &sa = *shapes_[a], &sb = *shapes_[b];
            const bool exact_now = outlines_overlap(placed_[a], placed_[b]);
            const bool exact_tau =
                exact_now || outlines_collide_within(placed_[a], vel_[a], placed_[b], vel_[b], tau_);
            const Circle da = place_circle(sa.disc, pos_[a], ha), db = place_circle(sb.disc, pos_[b], hb);
            const Ellipse ea = place_ellipse(sa.ellipse, pos_[a], ha);
            const Ellipse eb = place_ellipse(sb.ellipse, pos_[b], hb);
            const PlacedCtmat ca{circles_[a], sa.ctmat.tuples}, cb{circles_[b], sb.ctmat.tuples};
            const std::array<bool, kRepresentations> pred = {
                discs_collide_within(da, vel_[a], db, vel_[b], tau_),
                ellipses_collide_within(ea, vel_[a], eb, vel_[b], tau_),
                ctmats_collide_within(ca, vel_[a], cb, vel_[b], tau_)};
            for (int r = 0; r < kRepresentations; ++r) {
                stats_.predicted[r] += pred[r];
                stats_.false_positives[r] += pred[r] && !exact_tau;
            }
            if (exact_now) {
                ++stats_.exact_contacts_now;
                ++stats_.exact_collision_ticks;
                collided_pairs_.insert({static_cast<int>(a), static_cast<int>(b)});
                highlight_[a] = highlight_[b] = render::Highlight::exact_contact;
                continue;
            }
            bool rep_now = false;
            switch (selected_rep_) {
                case Representation::disc: rep_now = discs_overlap(da, db); break;
                case Representation::ellipse: rep_now = ellipses_overlap(ea, eb); break;
                case Representation::ctmat: rep_now = ctmats_overlap(ca, cb); break;
            }
            if (rep_now) {
                for (std::size_t k : {a, b})
                    if (highlight_[k] == render::Highlight::none)
                        highlight_[k] = render::Highlight::false_positive;
            }
        }
    stats_.exact_collision_pairs = static_cast<int>(collided_pairs_.size());
}

Vec2 SceneRunner::position(std::size_t k) const { return sim_->position(ids_[k]); }
double SceneRunner::heading(std::size_t k) const { return sim_->heading(ids_[k]); }
const ShapeModel& SceneRunner::shape(std::size_t k) const { return *shapes_[k]; }

int SceneRunner::pick(const Vec2& w) const {
    for (int k = static_cast<int>(ids_.size()) - 1; k >= 0; --k) {
        const auto i = static_cast<std::size_t>(k);
        const Vec2 local = rotate(w - pos_[i], std::cos(sim_->heading(ids_[i])),
                                  -std::sin(sim_->heading(ids_[i])));
        // Even-odd rule on the exact outline.
        const Polygon& o = shapes_[i]->outline;
        bool in = false;
        for (std::size_t p = 0, q = o.size() - 1; p < o.size(); q = p++)
            if ((o[p].y() > local.y()) != (o[q].y() > local.y()) &&
                local.x() < (o[q].x() - o[p].x()) * (local.y() - o[p].y()) / (o[q].y() - o[p].y()) + o[p].x())
                in = !in;
        if (in) return k;
    }
    return -1;
}

void SceneRunner::fill_view(render::SceneView& v, int selected) const {
    const std::size_t n = ids_.size();
    v.agents.resize(n);
    v.obstacles = obstacles_;
    v.trail_points.clear();
    v.trail_offsets.assign(1, 0);
    // A fixed, recognisable colour per shape kind.
    static constexpr render::Rgba kinds[] = {
        render::rgba(70, 130, 200), render::rgba(90, 170, 110), render::rgba(170, 110, 190),
        render::rgba(200, 170, 70), render::rgba(80, 175, 185), render::rgba(190, 120, 90)};
    for (std::size_t k = 0; k < n; ++k) {
        render::AgentView& a = v.agents[k];
        a.shape = shapes_[k].get();
        a.position = pos_[k];
        a.heading = sim_->heading(ids_[k]);
        a.velocity = vel_[k];
        const auto g = sim_->goal(ids_[k]);
        a.has_goal = g.has_value();
        a.goal = g.value_or(Vec2::Zero());
        a.color = kinds[std::hash<std::string>{}(shapes_[k]->name) % std::size(kinds)];
        a.highlight = highlight_[k];
        a.selected = static_cast<int>(k) == selected;
        // Trails of every agent in small scenes; in large ones only the selected agent's, since
        // each segment is a primitive and llvmpipe's cost is per primitive.
        if (n <= kTrailsForAll || static_cast<int>(k) == selected) {
            v.trail_points.insert(v.trail_points.end(), trails_[k].begin(), trails_[k].end());
            v.trail_points.push_back(pos_[k]);
        }
        v.trail_offsets.push_back(static_cast<int>(v.trail_points.size()));
    }
}

}  // namespace matrvo::ui
