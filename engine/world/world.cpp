#include "matrvo/world.hpp"
#include "geometry/angles.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include "geometry/convex_decomposition.hpp"

namespace matrvo {

struct World::Box2D {
    b2World world{b2Vec2(0.0f, 0.0f)};
};

namespace {

// Route nodes sit this much further out than the shape's reach from obstacle corners (m).
constexpr double kRouteMargin = 0.3;

constexpr double kDefaultDensity = 100.0;  // kg/m^2 when a shape gives no mass

void add_fixtures(b2Body* body, const std::vector<Polygon>& pieces, double density) {
    for (const Polygon& piece : pieces) {
        // b2PolygonShape::Set welds vertices closer than 2.5 mm and replaces a degenerate result
        // by a 2 x 2 m box: skip slivers (they stay in the exact pieces used for counting).
        if (piece_signed_area(piece) < 1e-5) continue;
        b2Vec2 v[b2_maxPolygonVertices];
        const int n = static_cast<int>(std::min<std::size_t>(piece.size(), b2_maxPolygonVertices));
        for (int k = 0; k < n; ++k)
            v[k].Set(static_cast<float>(piece[k].x()), static_cast<float>(piece[k].y()));
        b2PolygonShape shape;
        shape.Set(v, n);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.density = static_cast<float>(density);
        fd.friction = 0.2f;
        fd.restitution = 0.0f;
        body->CreateFixture(&fd);
    }
}

void hash_bytes(std::uint64_t& h, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
}

AgentDef make_def(const ScenarioAgent& a, std::shared_ptr<const ShapeModel> shape) {
    AgentDef d;
    d.shape = std::move(shape);
    d.position = a.position;
    d.heading = a.heading;
    d.goal = a.via.empty() ? a.goal : std::optional<Vec2>(a.via.front());
    static_cast<AgentParams&>(d) = a.params;
    return d;
}

}  // namespace

World::World(const LoadedScenario& sc, const WorldOptions& options)
    : scenario_(sc.scenario), options_(options), b2_(std::make_unique<Box2D>()) {
    // The scenario's parameters as they are; the world's options choose the method and threads,
    // and the scenario's seed seeds the liveness layer.
    SimParams p = scenario_.params;
    p.method = options.method;
    p.liveness.seed = scenario_.seed;
    p.threads = std::max(1, options.threads);
    sim_ = std::make_unique<Simulation>(p);

    std::map<std::string, std::shared_ptr<const std::vector<Polygon>>> pieces;
    for (const auto& [name, model] : sc.shapes)
        pieces[name] =
            std::make_shared<const std::vector<Polygon>>(convex_decomposition(model->outline));

    for (const ScenarioAgent& a : sc.agents) {
        Agent ag;
        ag.shape = sc.shapes.at(a.shape);
        ag.local = pieces.at(a.shape);
        ag.goal = a.goal;
        ag.via = a.via;
        ag.goal_radius = a.params.goal_radius;
        ag.id = sim_->add_agent(make_def(a, ag.shape));
        b2BodyDef bd;
        bd.type = b2_dynamicBody;
        bd.position.Set(static_cast<float>(a.position.x()), static_cast<float>(a.position.y()));
        bd.angle = static_cast<float>(a.heading);
        bd.linearDamping = 0.0f;
        bd.angularDamping = 0.0f;
        b2Body* body = b2_->world.CreateBody(&bd);
        const double density = ag.shape->mass > 0.0 && ag.shape->area > 0.0
                                   ? ag.shape->mass / ag.shape->area
                                   : kDefaultDensity;
        add_fixtures(body, *ag.local, density);
        ag.body = body;
        reach_.push_back(ag.shape->reach());
        agents_.push_back(std::move(ag));
    }
    for (const Obstacle& o : scenario_.obstacles) {
        sim_->add_obstacle(o.vertices);
        b2BodyDef bd;  // static
        b2Body* body = b2_->world.CreateBody(&bd);
        obstacle_pieces_.push_back(convex_decomposition(o.vertices));
        add_fixtures(body, obstacle_pieces_.back(), 0.0);
        Vec2 lo = o.vertices[0], hi = o.vertices[0];
        for (const Vec2& v : o.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        obstacle_centre_.push_back(0.5 * (lo + hi));
        obstacle_reach_.push_back(0.5 * (hi - lo).norm());
    }
    // One route planner per shape, its nodes a little more than the shape's reach outside the
    // obstacle corners (only when there are obstacles to route around).
    if (!scenario_.obstacles.empty()) {
        std::vector<Polygon> polys;
        for (const Obstacle& o : scenario_.obstacles) polys.push_back(o.vertices);
        for (Agent& a : agents_) {
            auto it = planners_.find(a.shape.get());
            if (it == planners_.end())
                it = planners_
                         .emplace(a.shape.get(),
                                  RoutePlanner(polys, a.shape->reach() + kRouteMargin))
                         .first;
            a.planner = &it->second;
        }
    }
    std::vector<LivenessAgentSpec> specs;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        const ScenarioAgent& a = sc.agents[i];
        specs.push_back({a.goal, a.params.goal_radius,
                         free_flow_route_length(agents_[i].planner, a.position, a.via, a.goal),
                         a.params.pref_speed});
    }
    live_ = LivenessTracker(std::move(specs), scenario_.time_step);
    placed_.resize(agents_.size());
    centres_.resize(agents_.size());
    stats_.arrival_time.assign(agents_.size(), -1.0);
    refresh_poses();
    update_arrivals();
    update_steering_goals();
}

World::~World() = default;

double World::time() const {
    return stats_.ticks * scenario_.time_step;
}

Pose World::pose(std::size_t i) const {
    const auto* body = static_cast<const b2Body*>(agents_[i].body);
    const b2Vec2 p = body->GetPosition();
    return Pose{Vec2(p.x, p.y), body->GetAngle()};
}

// The velocity of the agent's origin (its position), which is what the steering reasons about.
// Box2D's linear velocity is the centre of mass's; over the last step (centre += v_c dt,
// angle += w dt) the origin moved by v_c dt minus the centre's swing about it, so its velocity
// over that step is v_c - swing / dt: the commanded velocity when nothing touched the body.
Vec2 World::velocity(std::size_t i) const {
    const auto* body = static_cast<const b2Body*>(agents_[i].body);
    const b2Vec2 vc = body->GetLinearVelocity();
    const b2Vec2 lc = body->GetLocalCenter();
    const double dt = scenario_.time_step;
    const double angle = body->GetAngle(), before = angle - body->GetAngularVelocity() * dt;
    return Vec2(vc.x, vc.y) - swing(Vec2(lc.x, lc.y), before, angle) / dt;
}

bool World::at_goal(std::size_t i) const {
    if (!agents_[i].goal) return true;
    return (pose(i).position - *agents_[i].goal).norm() <= agents_[i].goal_radius;
}

std::size_t World::agents_at_goal() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < agents_.size(); ++i) n += at_goal(i) ? 1 : 0;
    return n;
}

void World::refresh_poses() {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        const Pose p = pose(i);
        place_pieces(*agents_[i].local, p, placed_[i]);
        centres_[i] = p.position;
    }
}

void World::step() {
    const double dt = scenario_.time_step;
    const auto t0 = std::chrono::steady_clock::now();
    // 1. Poses and velocities from the bodies into the steering state.
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        const Pose p = pose(i);
        sim_->set_state(agents_[i].id, p.position, p.angle, velocity(i));
    }
    // 2. Steering: every new velocity from the same previous state.
    sim_->compute_velocities(dt);
    // 3. Velocities (and the turn that reaches the new heading in one step) onto the bodies.
    //    The steering's velocity is the origin's; Box2D moves the centre of mass and turns the
    //    body about it. So the centre gets v plus the displacement that turning about the origin
    //    gives it over the step, and the origin ends at origin + v dt exactly as Box2D
    //    integrates (centre += v_c dt, angle += w dt), whatever the origin's offset.
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        auto* body = static_cast<b2Body*>(agents_[i].body);
        const Vec2 v = sim_->new_velocity(agents_[i].id);
        const double angle = body->GetAngle();
        const double turn = wrap_pi(sim_->new_heading(agents_[i].id) - angle);
        const b2Vec2 lc = body->GetLocalCenter();
        const Vec2 vc = v + swing(Vec2(lc.x, lc.y), angle, angle + turn) / dt;
        body->SetLinearVelocity(b2Vec2(static_cast<float>(vc.x()), static_cast<float>(vc.y())));
        body->SetAngularVelocity(static_cast<float>(turn / dt));
    }
    // 4. Physics resolves real contacts.
    b2_->world.Step(static_cast<float>(dt), 8, 3);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    stats_.total_step_ms += ms;
    stats_.max_step_ms = std::max(stats_.max_step_ms, ms);
    ++stats_.ticks;
    // 5. New poses back into the steering state (reached_goal etc. see the physics result).
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        const Pose p = pose(i);
        sim_->set_state(agents_[i].id, p.position, p.angle, velocity(i));
        hash_bytes(hash_, &p.position.x(), sizeof(double));
        hash_bytes(hash_, &p.position.y(), sizeof(double));
        hash_bytes(hash_, &p.angle, sizeof(double));
    }
    refresh_poses();
    count_contacts();
    update_arrivals();
    update_steering_goals();
}

void World::update_steering_goals() {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        Agent& a = agents_[i];
        const Vec2 pos = pose(i).position;
        if (a.next_via < a.via.size() && (pos - a.via[a.next_via]).norm() <= scenario_.via_radius)
            ++a.next_via;
        std::optional<Vec2> target =
            a.next_via < a.via.size() ? std::optional<Vec2>(a.via[a.next_via]) : a.goal;
        if (target && a.planner)
            target = follow_route(*a.planner, a.route, pos, *target,
                                  a.planner->next(pos, *target, route_scratch_), reach_[i]);
        sim_->set_goal(a.id, target);
    }
}

void World::count_contacts() {
    broad_.pairs(centres_, reach_, 0.0, near_);
    colliding_.clear();
    for (const auto& [i, j] : near_)
        if (outlines_overlap(placed_[static_cast<std::size_t>(i)],
                             placed_[static_cast<std::size_t>(j)]))
            colliding_.emplace_back(i, j);
    stats_.exact_collision_ticks += colliding_.size();
    for (const auto& pr : colliding_) {
        auto [it, first] = stats_.exact_collision_pairs.try_emplace(pr);
        if (first) it->second.first_tick = stats_.ticks;
        ++it->second.ticks;
    }
    for (std::size_t i = 0; i < agents_.size(); ++i)
        for (std::size_t k = 0; k < obstacle_pieces_.size(); ++k) {
            if ((centres_[i] - obstacle_centre_[k]).norm() > reach_[i] + obstacle_reach_[k])
                continue;
            if (outlines_overlap(placed_[i], obstacle_pieces_[k]))
                ++stats_.obstacle_collision_ticks;
        }
    // Box2D's own notion of touching (within the skin), reported for comparison only.
    std::size_t touching = 0;
    for (b2Contact* c = b2_->world.GetContactList(); c; c = c->GetNext())
        if (c->IsTouching() && c->GetFixtureA()->GetBody()->GetType() == b2_dynamicBody &&
            c->GetFixtureB()->GetBody()->GetType() == b2_dynamicBody)
            ++touching;
    stats_.skin_contact_ticks += touching;
}

void World::update_arrivals() {
    live_.observe(centres_);  // centres_ are the body origins, the points at_goal() measures
    bool all = true;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        if (stats_.arrival_time[i] < 0.0 && at_goal(i)) stats_.arrival_time[i] = time();
        all = all && stats_.arrival_time[i] >= 0.0;
    }
    if (all && stats_.completion_time < 0.0) stats_.completion_time = time();
}

}  // namespace matrvo
