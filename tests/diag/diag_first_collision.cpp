// Diagnostic: why does a method collide? Steps a World until the first exact collision, then
// replays the scene up to the tick before it and reports, for the colliding pair: the shapes and
// poses, the exact outline gap, the pair's tuple lines under matrvo-pre and under matrvo (with the
// origin depth of each tuple-pair sum, exact and from the table), and for each of the two agents
// whether its whole program was feasible at the full horizon, after each halving of the
// back-off, and the penetration of the 3D fallback.
//
//     diag_first_collision <scenario.json> [method=matrvo-pre] [skip=0] [tick]
//
// `skip` reports the (skip+1)-th tick that has a new colliding pair instead of the first one.
// With `tick`, reports instead the state before that tick: every agent's program under matrvo
// and matrvo-pre, and with DIAG_PAIRS set also every close pair's lines and sums compared.
// Built as build/bin/diag_first_collision; a tool, not a test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "geometry/minkowski.hpp"
#include "geometry/swept_tuple.hpp"
#include "scenario/scenario.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/lp2d.hpp"
#include "steer/minkowski_table.hpp"
#include "steer/simulation.hpp"
#include "world/exact_contact.hpp"
#include "world/world.hpp"

using namespace matrvo;

namespace {

double outline_gap(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
    double best = std::numeric_limits<double>::infinity();
    for (const Polygon& p : a)
        for (const Polygon& q : b) best = std::min(best, convex_separation(p, q));
    return best;
}

// Largest violation of any line by v (> 0: penetrates).
double penetration(const std::vector<HalfPlane>& lines, const Vec2& v, std::size_t from = 0) {
    double worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = from; i < lines.size(); ++i)
        worst = std::max(worst, -cross(lines[i].direction, v - lines[i].point));
    return worst;
}

// Lines of agent `self` against `other` alone (plus obstacles), from a two-agent copy.
struct PairLines {
    std::vector<HalfPlane> lines;
    std::size_t n_obst = 0;
};

PairLines pair_lines(const Simulation& sim, AgentId self, AgentId other, Method m, double tau,
                     double dt, const std::vector<Polygon>& obstacles) {
    SimParams p = sim.params();
    p.method = m;
    p.tau = tau;
    p.threads = 1;
    Simulation s(p);
    for (const Polygon& o : obstacles) s.add_obstacle(o);
    const AgentId a = s.add_agent(sim.def(self));
    s.set_state(a, sim.position(self), sim.heading(self), sim.velocity(self));
    PairLines out;
    out.n_obst = s.constraints(a, dt).size();
    const AgentId b = s.add_agent(sim.def(other));
    s.set_state(b, sim.position(other), sim.heading(other), sim.velocity(other));
    out.lines = s.constraints(a, dt);
    return out;
}

void print_lines(const char* what, const PairLines& pl) {
    std::printf("      %s: %zu pair lines\n", what, pl.lines.size() - pl.n_obst);
    for (std::size_t i = pl.n_obst; i < pl.lines.size(); ++i) {
        const HalfPlane& h = pl.lines[i];
        const Vec2 n(-h.direction.y(), h.direction.x());  // permitted side
        std::printf("        point (%+.4f, %+.4f) normal (%+.4f, %+.4f) offset %+.4f\n",
                    h.point.x(), h.point.y(), n.x(), n.y(), n.dot(h.point));
    }
}

// The whole program of agent `id` as the simulation solves it: full horizon, then the back-off.
void report_program(Simulation& sim, AgentId id, const Vec2& pref, double dt, std::size_t n_obst) {
    SimParams p = sim.params();
    const double tau0 = p.tau;
    double tau = tau0;
    LpScratch lp;
    for (int h = 0;; ++h) {
        p.tau = tau;
        sim.set_params(p);
        const std::vector<HalfPlane> lines = sim.constraints(id, dt);
        const Vec2 v = solve_velocity(lines, n_obst, sim.def(id).max_speed, pref, lp);
        std::printf("      tau %.3f: %zu lines, %s, v (%+.4f, %+.4f), max penetration %+.5f\n", tau,
                    lines.size(), lp.feasible ? "feasible" : "INFEASIBLE (3D fallback)", v.x(),
                    v.y(), penetration(lines, v, n_obst));
        if (lp.feasible || h >= p.horizon_backoff || !(tau > dt)) break;
        tau = std::max(dt, 0.5 * tau);
    }
    p.tau = tau0;
    sim.set_params(p);
}

// Per tuple pair: the origin's depth in the exact sum and in the table's (> 0: the collision
// case), and how far the table's sum reaches beyond the exact one.
void report_sums(const ShapeKind& ka, const ShapeKind& kb, const Pose& pa, const Pose& pb) {
    MinkowskiTable table;
    table.add_shape(ka.steer_ctmat);
    table.add_shape(kb.steer_ctmat);
    const double ca = std::cos(pa.angle), sa = std::sin(pa.angle);
    const double cb = std::cos(pb.angle), sb = std::sin(pb.angle);
    const Vec2 rel = pb.position - pa.position;
    for (std::size_t i = 0; i < ka.tuple_c0.size(); ++i) {
        for (std::size_t j = 0; j < kb.tuple_c0.size(); ++j) {
            const auto w = [](const Circle& c, double cs, double sn) {
                return Circle{rotate(c.c, cs, sn), c.r};
            };
            TupleSum m;
            tuple_minkowski_difference(Circle{w(kb.tuple_c0[j], cb, sb).c + rel, kb.tuple_c0[j].r},
                                       Circle{w(kb.tuple_c1[j], cb, sb).c + rel, kb.tuple_c1[j].r},
                                       w(ka.tuple_c0[i], ca, sa), w(ka.tuple_c1[i], ca, sa), m);
            std::vector<Circle> exact(m.view().circle, m.view().circle + m.view().size);
            TableHull t;
            table.lookup(table.kind(0, static_cast<int>(i)), pa.angle,
                         table.kind(1, static_cast<int>(j)), pb.angle, rel, t);
            std::vector<Circle> tab(t.view().circle, t.view().circle + t.view().size);
            double excess = 0.0;
            for (int k = 0; k < 720; ++k) {
                const Vec2 n(std::cos(k * 3.14159265358979 / 360),
                             std::sin(k * 3.14159265358979 / 360));
                excess = std::max(excess, support(tab, n) - support(exact, n));
            }
            std::printf(
                "      tuples %zu x %zu: origin depth exact %+.4f, table %+.4f (%zu circles), "
                "support excess %.4f\n",
                i, j, origin_depth(exact), origin_depth(tab), tab.size(), excess);
        }
    }
}

// Every agent pair within reach before tick `tick`: how far the pair's matrvo-pre lines are from
// the matrvo lines (the most restrictive difference of the offsets along the exact normal).
int compare_at(const LoadedScenario& sc, Method method, int tick) {
    World w(sc, WorldOptions{method, 1});
    while (w.tick() < tick - 1) w.step();
    Simulation& sim = w.simulation();
    const double dt = w.time_step();
    std::vector<Polygon> obstacles;
    for (const Obstacle& o : sc.scenario.obstacles) obstacles.push_back(o.vertices);
    const bool pairs = std::getenv("DIAG_PAIRS") != nullptr;
    for (std::size_t i = 0; i < w.agent_count(); ++i) {
        for (const Method m : {Method::matrvo, Method::matrvo_pre}) {
            SimParams p = sim.params();
            p.method = m;
            sim.set_params(p);
            std::printf("agent %zu under %s:\n", i, std::string(method_name(m)).c_str());
            report_program(sim, w.agent_id(i), sim.preferred_velocity(w.agent_id(i)), dt, 0);
        }
        for (std::size_t j = 0; j < w.agent_count() && pairs; ++j) {
            if (i == j) continue;
            if ((w.pose(i).position - w.pose(j).position).norm() > w.reach(i) + w.reach(j) + 3.0)
                continue;
            const PairLines pre = pair_lines(sim, w.agent_id(i), w.agent_id(j), Method::matrvo_pre,
                                             sim.params().tau, dt, obstacles);
            const PairLines ex = pair_lines(sim, w.agent_id(i), w.agent_id(j), Method::matrvo,
                                            sim.params().tau, dt, obstacles);
            double worst = 0.0, worst_angle = 0.0;
            for (std::size_t k = pre.n_obst; k < std::min(pre.lines.size(), ex.lines.size()); ++k) {
                const Vec2 np(-pre.lines[k].direction.y(), pre.lines[k].direction.x());
                const Vec2 ne(-ex.lines[k].direction.y(), ex.lines[k].direction.x());
                worst = std::max(worst, np.dot(pre.lines[k].point) - ne.dot(ex.lines[k].point));
                worst_angle = std::max(worst_angle, std::acos(std::clamp(np.dot(ne), -1.0, 1.0)));
            }
            std::printf(
                "%3zu %3zu gap %+.3f rel heading %+7.2f deg: %zu/%zu lines, offset excess "
                "%+.4f, angle %.2f deg\n",
                i, j, outline_gap(w.placed_pieces(i), w.placed_pieces(j)),
                (w.pose(j).angle - w.pose(i).angle) * 180.0 / 3.14159265358979,
                pre.lines.size() - pre.n_obst, ex.lines.size() - ex.n_obst, worst,
                worst_angle * 180.0 / 3.14159265358979);
            const ShapeKind ka = make_shape_kind(std::make_shared<ShapeModel>(w.shape(i)), 16,
                                                 sim.steering_margin(w.agent_id(i)));
            const ShapeKind kb = make_shape_kind(std::make_shared<ShapeModel>(w.shape(j)), 16,
                                                 sim.steering_margin(w.agent_id(j)));
            report_sums(ka, kb, w.pose(i), w.pose(j));
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s scenario.json [method] [skip]\n", argv[0]);
        return 2;
    }
    const std::filesystem::path file = argv[1];
    const Method method = argc > 2 ? parse_method(argv[2]).value() : Method::matrvo_pre;
    const int skip = argc > 3 ? std::atoi(argv[3]) : 0;
    const LoadedScenario sc =
        load_scenario(file, std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes");
    const int steps = sc.scenario.steps();
    if (argc > 4) return compare_at(sc, method, std::atoi(argv[4]));

    // Pass 1: the tick of the first (or skip+1-th) new colliding pair.
    int target = -1;
    std::pair<int, int> pair{-1, -1};
    {
        World w(sc, WorldOptions{method, 1});
        std::set<std::pair<int, int>> seen;
        int found = 0;
        for (int t = 0; t < steps && w.agents_at_goal() < w.agent_count(); ++t) {
            w.step();
            for (const auto& pr : w.colliding_pairs()) {
                if (seen.insert(pr).second) {
                    if (found++ == skip) {
                        target = w.tick();
                        pair = pr;
                    }
                }
            }
            if (target >= 0) break;
        }
        std::printf("%s, %s: %zu colliding pairs, %zu pair-ticks over %d ticks\n",
                    file.filename().c_str(), std::string(method_name(method)).c_str(),
                    w.stats().exact_collision_pairs.size(), w.stats().exact_collision_ticks,
                    w.tick());
        if (target < 0) {
            std::printf("no (further) collision\n");
            return 0;
        }
    }
    std::printf("first new collision at tick %d (t = %.1f s): agents %d (%s) and %d (%s)\n", target,
                target * sc.scenario.time_step, pair.first, sc.agents[pair.first].shape.c_str(),
                pair.second, sc.agents[pair.second].shape.c_str());

    // Pass 2: replay; report the ticks leading up to the collision.
    World w(sc, WorldOptions{method, 1});
    const double dt = w.time_step();
    std::vector<Polygon> obstacles;
    for (const Obstacle& o : sc.scenario.obstacles) obstacles.push_back(o.vertices);
    const auto i = static_cast<std::size_t>(pair.first), j = static_cast<std::size_t>(pair.second);
    Simulation& sim = w.simulation();
    const AgentId ia = w.agent_id(i), ib = w.agent_id(j);
    const ShapeKind ka =
        make_shape_kind(std::make_shared<ShapeModel>(w.shape(i)), 16, sim.steering_margin(ia));
    const ShapeKind kb =
        make_shape_kind(std::make_shared<ShapeModel>(w.shape(j)), 16, sim.steering_margin(ib));
    const int first_report = std::max(1, target - 3);
    while (w.tick() < first_report - 1) w.step();
    for (int t = first_report; t <= target; ++t) {
        // State before tick t: the poses the steering of tick t reads.
        const Pose pa = w.pose(i), pb = w.pose(j);
        std::printf("\n  tick %d: gap of the outlines before the step %+.4f m\n", t,
                    outline_gap(w.placed_pieces(i), w.placed_pieces(j)));
        std::printf("    %zu: pos (%+.4f, %+.4f) heading %+.4f vel (%+.4f, %+.4f)\n", i,
                    pa.position.x(), pa.position.y(), pa.angle, w.velocity(i).x(),
                    w.velocity(i).y());
        std::printf("    %zu: pos (%+.4f, %+.4f) heading %+.4f vel (%+.4f, %+.4f)\n", j,
                    pb.position.x(), pb.position.y(), pb.angle, w.velocity(j).x(),
                    w.velocity(j).y());
        std::printf("    tuple-pair sums in %zu's view:\n", i);
        report_sums(ka, kb, pa, pb);
        for (const auto& [self, other, name] : {std::tuple{ia, ib, i}, std::tuple{ib, ia, j}}) {
            std::printf("    agent %zu against the other alone (full horizon %.2f):\n", name,
                        sim.params().tau);
            print_lines("matrvo-pre", pair_lines(sim, self, other, Method::matrvo_pre,
                                                 sim.params().tau, dt, obstacles));
            print_lines("matrvo    ", pair_lines(sim, self, other, Method::matrvo, sim.params().tau,
                                                 dt, obstacles));
        }
        // The whole programs need the preferred velocities of this tick: step, read them, and
        // evaluate the programs on the state before the step (which the simulation still holds
        // between compute_velocities and integrate only inside World::step, so re-set it).
        const Vec2 va = w.velocity(i), vb = w.velocity(j);
        std::vector<std::tuple<Vec2, double, Vec2>> before;
        for (std::size_t k = 0; k < w.agent_count(); ++k)
            before.emplace_back(w.pose(k).position, w.pose(k).angle, w.velocity(k));
        w.step();
        const Vec2 pref_a = sim.preferred_velocity(ia), pref_b = sim.preferred_velocity(ib);
        const Vec2 new_a = sim.new_velocity(ia), new_b = sim.new_velocity(ib);
        std::vector<std::tuple<Vec2, double, Vec2>> after;
        for (std::size_t k = 0; k < w.agent_count(); ++k) {
            after.emplace_back(w.pose(k).position, w.pose(k).angle, w.velocity(k));
            const auto& [p, h, v] = before[k];
            sim.set_state(w.agent_id(k), p, h, v);
        }
        for (const auto& [id, name, pref, nv] :
             {std::tuple{ia, i, pref_a, new_a}, std::tuple{ib, j, pref_b, new_b}}) {
            const std::size_t n_obst =
                pair_lines(sim, id, id == ia ? ib : ia, method, sim.params().tau, dt, obstacles)
                    .n_obst;
            std::printf(
                "    agent %zu whole program (%s), pref (%+.4f, %+.4f), steering gave "
                "(%+.4f, %+.4f):\n",
                name, std::string(method_name(method)).c_str(), pref.x(), pref.y(), nv.x(), nv.y());
            report_program(sim, id, pref, dt, n_obst);
        }
        for (std::size_t k = 0; k < w.agent_count(); ++k) {
            const auto& [p, h, v] = after[k];
            sim.set_state(w.agent_id(k), p, h, v);
        }
        std::printf(
            "    body velocities after the step: %zu (%+.4f, %+.4f) [was (%+.4f, %+.4f)], "
            "%zu (%+.4f, %+.4f) [was (%+.4f, %+.4f)]\n",
            i, w.velocity(i).x(), w.velocity(i).y(), va.x(), va.y(), j, w.velocity(j).x(),
            w.velocity(j).y(), vb.x(), vb.y());
        std::printf("    gap after the step %+.4f m; step stats: shortened %zu, infeasible %zu\n",
                    outline_gap(w.placed_pieces(i), w.placed_pieces(j)), sim.stats().shortened,
                    sim.stats().infeasible);
    }
    return 0;
}
