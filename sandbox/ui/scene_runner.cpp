#include "ui/scene_runner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "matrvo/audit.hpp"
#include "matrvo/exact_contact.hpp"
#include "world/proxy_contact.hpp"

namespace matrvo::ui {
namespace {

// The editor's view of the representation a method steers with (matrvo::own_representation;
// the editor lists disc, ellipse and CTMAT in the engine's order).
Representation representation_of(Method m) {
    static_assert(static_cast<int>(matrvo::Representation::disc) == 0 &&
                  static_cast<int>(matrvo::Representation::ellipse) == 1 &&
                  static_cast<int>(matrvo::Representation::ctmat) == 2);
    return static_cast<Representation>(static_cast<int>(matrvo::own_representation(m)));
}

matrvo::Representation engine_representation(int r) {
    switch (r) {
        case 0:
            return matrvo::Representation::disc;
        case 1:
            return matrvo::Representation::ellipse;
        default:
            return matrvo::Representation::ctmat;
    }
}

// Distance from the shape's local origin to the farthest point of its outline or of any proxy,
// so that two agents whose discs of this radius are apart cannot overlap in any representation.
double bounding_radius(const ShapeModel& s) {
    double r = 0.0;
    for (const Vec2& v : s.outline) r = std::max(r, v.norm());
    for (const Circle& c : s.ctmat.circles) r = std::max(r, c.c.norm() + c.r);
    r = std::max(r, s.reach());
    r = std::max(r, s.ellipse.c.norm() + s.ellipse.a);
    return r;
}

}  // namespace

SceneRunner::SceneRunner() = default;
SceneRunner::~SceneRunner() = default;

void SceneRunner::reset(const LoadedScenario& ls, int threads) {
    world_ =
        std::make_unique<World>(ls, WorldOptions{ls.scenario.params.method, std::max(1, threads)});
    auditor_ = std::make_unique<Auditor>();
    selected_rep_ = representation_of(ls.scenario.params.method);
    obstacles_.clear();
    for (const Obstacle& o : ls.scenario.obstacles) obstacles_.push_back(o.vertices);
    const std::size_t n = world_->agent_count();
    bound_r_.resize(n);
    for (std::size_t k = 0; k < n; ++k) bound_r_[k] = bounding_radius(world_->shape(k));
    centres_.resize(n);
    circles_.resize(n);
    highlight_.assign(n, render::Highlight::none);
    trails_.assign(n, {});
    stats_ = RunStats{};
    stats_.agents = static_cast<int>(n);
    copy_stats();
    highlight();
}

void SceneRunner::step() {
    if (!world_) return;
    // The audit asks its question of the state each tick starts from (as `sandbox audit` does).
    if (audit_enabled) auditor_->observe(*world_);
    const double before_ms = world_->stats().total_step_ms;
    world_->step();
    stats_.last_step_ms = world_->stats().total_step_ms - before_ms;
    // Trail samples every kTrailEvery ticks, the last trail_len_ of them.
    if (world_->tick() % kTrailEvery == 0)
        for (std::size_t k = 0; k < world_->agent_count(); ++k) {
            auto& t = trails_[k];
            if (static_cast<int>(t.size()) >= trail_len_) t.erase(t.begin());
            t.push_back(world_->pose(k).position);
        }
    copy_stats();
    highlight();
}

void SceneRunner::copy_stats() {
    const World& w = *world_;
    const matrvo::RunStats& ws = w.stats();
    stats_.steps = w.tick();
    stats_.time = w.time();
    stats_.mean_step_ms = ws.ticks > 0 ? ws.total_step_ms / ws.ticks : 0.0;
    stats_.at_goal = static_cast<int>(w.agents_at_goal());
    stats_.exact_collision_pairs = static_cast<int>(ws.exact_collision_pairs.size());
    stats_.exact_collision_ticks = static_cast<long>(ws.exact_collision_ticks);
    for (int r = 0; r < kRepresentations; ++r) {
        const AuditCounts& c = auditor_->counts(engine_representation(r));
        stats_.predicted[static_cast<std::size_t>(r)] = static_cast<long>(c.predicted);
        stats_.false_positives[static_cast<std::size_t>(r)] = static_cast<long>(c.false_positives);
    }
}

void SceneRunner::highlight() {
    const World& w = *world_;
    const std::size_t n = w.agent_count();
    std::fill(highlight_.begin(), highlight_.end(), render::Highlight::none);
    // Red: the World's exact contacts after the last tick. Before the first tick the World has
    // not counted yet, so the pass below finds them with the same exact test.
    for (const auto& [a, b] : w.colliding_pairs())
        highlight_[static_cast<std::size_t>(a)] = highlight_[static_cast<std::size_t>(b)] =
            render::Highlight::exact_contact;
    stats_.exact_contacts_now = static_cast<int>(w.colliding_pairs().size());
    const bool initial = w.tick() == 0;
    if (!audit_enabled && !initial) return;
    for (std::size_t k = 0; k < n; ++k) centres_[k] = w.pose(k).position;
    broad_.pairs(centres_, bound_r_, 0.0, pairs_);
    if (selected_rep_ == Representation::ctmat)
        for (std::size_t k = 0; k < n; ++k) {
            const Pose p = w.pose(k);
            const auto& local = w.shape(k).ctmat.circles;
            circles_[k].resize(local.size());
            for (std::size_t i = 0; i < local.size(); ++i)
                circles_[k][i] = place_circle(local[i], p.position, p.angle);
        }
    for (const auto& [ia, ib] : pairs_) {
        const auto a = static_cast<std::size_t>(ia), b = static_cast<std::size_t>(ib);
        const Pose pa = w.pose(a), pb = w.pose(b);
        const ShapeModel &sa = w.shape(a), &sb = w.shape(b);
        bool rep_now = false;
        switch (selected_rep_) {
            case Representation::disc:
                rep_now = discs_overlap(place_circle(sa.disc, pa.position, pa.angle),
                                        place_circle(sb.disc, pb.position, pb.angle));
                break;
            case Representation::ellipse:
                rep_now = ellipses_overlap(place_ellipse(sa.ellipse, pa.position, pa.angle),
                                           place_ellipse(sb.ellipse, pb.position, pb.angle));
                break;
            case Representation::ctmat:
                rep_now = ctmats_overlap(PlacedCtmat{circles_[a], sa.ctmat.tuples},
                                         PlacedCtmat{circles_[b], sb.ctmat.tuples});
                break;
        }
        // Every representation contains the outline, so exact contact implies rep_now and only
        // those pairs need the exact test.
        if (!rep_now) continue;
        if (outlines_overlap(w.placed_pieces(a), w.placed_pieces(b))) {
            if (initial) {
                ++stats_.exact_contacts_now;
                highlight_[a] = highlight_[b] = render::Highlight::exact_contact;
            }
            continue;
        }
        if (!audit_enabled) continue;
        for (std::size_t k : {a, b})
            if (highlight_[k] == render::Highlight::none)
                highlight_[k] = render::Highlight::false_positive;
    }
}

int SceneRunner::pick(const Vec2& p) const {
    if (!world_) return -1;
    for (int k = static_cast<int>(world_->agent_count()) - 1; k >= 0; --k) {
        const auto i = static_cast<std::size_t>(k);
        const Pose pose = world_->pose(i);
        const Vec2 local = rotate(p - pose.position, std::cos(pose.angle), -std::sin(pose.angle));
        // Even-odd rule on the exact outline.
        const Polygon& o = world_->shape(i).outline;
        bool in = false;
        for (std::size_t a = 0, b = o.size() - 1; a < o.size(); b = a++)
            if ((o[a].y() > local.y()) != (o[b].y() > local.y()) &&
                local.x() < (o[b].x() - o[a].x()) * (local.y() - o[a].y()) / (o[b].y() - o[a].y()) +
                                o[a].x())
                in = !in;
        if (in) return k;
    }
    return -1;
}

void SceneRunner::fill_view(render::SceneView& v, int selected) const {
    const std::size_t n = agent_count();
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
        const Pose pose = world_->pose(k);
        a.shape = &world_->shape(k);
        a.position = pose.position;
        a.heading = pose.angle;
        a.velocity = world_->velocity(k);
        const auto g = world_->goal(k);
        a.has_goal = g.has_value();
        a.goal = g.value_or(Vec2::Zero());
        a.color = kinds[std::hash<std::string>{}(a.shape->name) % std::size(kinds)];
        a.highlight = highlight_[k];
        a.selected = static_cast<int>(k) == selected;
        // Trails of every agent in small scenes; in large ones only the selected agent's, since
        // each segment is a primitive and llvmpipe's cost is per primitive.
        if (n <= kTrailsForAll || static_cast<int>(k) == selected) {
            v.trail_points.insert(v.trail_points.end(), trails_[k].begin(), trails_[k].end());
            v.trail_points.push_back(pose.position);
        }
        v.trail_offsets.push_back(static_cast<int>(v.trail_points.size()));
    }
}

}  // namespace matrvo::ui
