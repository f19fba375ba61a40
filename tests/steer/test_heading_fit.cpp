// The `fit` heading policy (paper Sec. 6): clearance ahead, turning to fit a gap, refusing or
// shortening a turn that would hit a neighbour, and the conservativeness of the swept check
// against dense sampling of the exact turning tuples.
#include "steer/heading_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/swept_tuple.hpp"
#include "matrvo/simulation.hpp"
#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

// A capsule: circles of radius 0.4 at x = +-1.5 (width 0.8 along its axis, 3.8 broadside).
struct Capsule {
    std::vector<Circle> c0{{Vec2(-1.5, 0), 0.4}};
    std::vector<Circle> c1{{Vec2(1.5, 0), 0.4}};
    WidthTable width{std::vector<Circle>{{Vec2(-1.5, 0), 0.4}, {Vec2(1.5, 0), 0.4}}};
};

FitPiece edge(const Vec2& p, const Vec2& q) {
    return {{p, 0.0}, {q, 0.0}, Vec2::Zero()};
}

// A wall across x = 3 with a door of the given width centred on y = 0.
std::vector<FitPiece> wall_with_door(double door) {
    return {edge(Vec2(3, door / 2), Vec2(3, 10)), edge(Vec2(3, -10), Vec2(3, -door / 2))};
}

// Exact separation of the agent's tuples at heading h (position p) from every piece.
double exact_separation(const Capsule& a, const Vec2& p, double h,
                        const std::vector<FitPiece>& pieces) {
    double m = 1e300;
    const double cs = std::cos(h), sn = std::sin(h);
    for (std::size_t k = 0; k < a.c0.size(); ++k) {
        const std::vector<Circle> t{{p + rotate(a.c0[k].c, cs, sn), a.c0[k].r},
                                    {p + rotate(a.c1[k].c, cs, sn), a.c1[k].r}};
        for (const FitPiece& q : pieces)
            m = std::min(m, hull_separation(t, std::vector<Circle>{q.c0, q.c1}));
    }
    return m;
}

TEST(ClearanceAhead, DoorHallwayAndBlockedLine) {
    std::vector<std::pair<double, double>> buf;
    const auto door = wall_with_door(1.3);
    EXPECT_NEAR(clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 5, door, buf).width, 1.3, 1e-12);
    // The wall is out of the window: nothing ahead.
    EXPECT_TRUE(std::isinf(clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 2.5, door, buf).width));
    // Off-centre but still in front of the door: the same gap.
    EXPECT_NEAR(clearance_ahead(Vec2(0, 0.5), Vec2::UnitX(), -1, 5, door, buf).width, 1.3, 1e-12);
    // Facing the wall beside the door: the nearest gap is the door.
    EXPECT_NEAR(clearance_ahead(Vec2(0, 2), Vec2::UnitX(), -1, 5, door, buf).width, 1.3, 1e-12);
    // A corridor 2 m wide with a disc of radius 0.3 against its left wall 2 m ahead.
    std::vector<FitPiece> hall{edge(Vec2(-20, 1), Vec2(20, 1)),
                               edge(Vec2(-20, -1), Vec2(20, -1)),
                               {{Vec2(2, 0.7), 0.3}, {Vec2(2, 0.7), 0.3}, Vec2(-1, 0), true}};
    const Clearance beside = clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 4, hall, buf);
    EXPECT_NEAR(beside.width, 1.4, 1e-12);
    EXPECT_FALSE(beside.shared);
    EXPECT_NEAR(clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 1.5, hall, buf).width, 2.0, 1e-12);
    // An agent across the line: the two must share the corridor, half each.
    hall[2] = {{Vec2(2, -0.5), 0.3}, {Vec2(2, 0.5), 0.3}, Vec2(-1, 0), true};
    const Clearance shared = clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 4, hall, buf);
    EXPECT_NEAR(shared.width, 1.0, 1e-12);
    EXPECT_TRUE(shared.shared);
    // The same piece as an obstacle: the nearest gap beside it.
    hall[2].agent = false;
    const Clearance fixed = clearance_ahead(Vec2::Zero(), Vec2::UnitX(), -1, 4, hall, buf);
    EXPECT_NEAR(fixed.width, 0.2, 1e-12);
    EXPECT_FALSE(fixed.shared);
}

TEST(HeadingFit, TurnsBroadsideAgentToFitADoor) {
    const Capsule cap;
    const auto door = wall_with_door(1.3);
    FitAgent a;
    a.tuple_c0 = cap.c0;
    a.tuple_c1 = cap.c1;
    a.width = &cap.width;
    a.position = Vec2(1, 0);  // the turned tip reaches x = 2.9, 0.1 short of the wall
    a.heading = a.rest_heading =
        std::numbers::pi / 2;  // broadside to +x travel: width 3.8 > 1.3 > 0.8
    a.velocity = Vec2(1, 0);
    HeadingFitParams params;
    HeadingFitScratch scratch;
    HeadingFitResult r;
    for (int step = 0; step < 40; ++step) {
        r = heading_fit(a, door, 0.1, params, scratch);
        EXPECT_LE(std::abs(r.heading - a.heading), params.max_turn_rate * 0.1 + 1e-12);
        EXPECT_FALSE(r.refused);
        a.heading = r.heading;
    }
    EXPECT_NEAR(r.clearance, 1.3, 1e-12);
    // Smallest turn with 0.8 + 3 |sin(psi)| <= 1.3 - margin.
    const double want = std::numbers::pi / 2 - std::asin((1.3 - params.margin - 0.8) / 3.0);
    EXPECT_NEAR(std::abs(r.target - std::numbers::pi / 2), want, 1e-9);
    EXPECT_NEAR(a.heading, r.target, 1e-12);
    EXPECT_LE(cap.width.width(0.0 - a.heading), 1.3 - params.margin + 1e-9);
}

TEST(HeadingFit, KeepsHeadingWhenItFitsAndWhenNothingFits) {
    const Capsule cap;
    FitAgent a;
    a.tuple_c0 = cap.c0;
    a.tuple_c1 = cap.c1;
    a.width = &cap.width;
    a.heading = a.rest_heading = 0.3;
    a.velocity = Vec2(1, 0);
    HeadingFitScratch s;
    const auto wide = wall_with_door(2.5);  // width at 0.3 rad: 0.8 + 3 sin 0.3 = 1.69
    EXPECT_EQ(heading_fit(a, wide, 0.1, {}, s).heading, 0.3);
    const auto narrow = wall_with_door(0.7);  // below the minimum width 0.8
    const auto r = heading_fit(a, narrow, 0.1, {}, s);
    EXPECT_EQ(r.heading, 0.3);
    EXPECT_EQ(r.target, 0.3);
    a.velocity = Vec2::Zero();  // no direction of travel
    EXPECT_EQ(heading_fit(a, narrow, 0.1, {}, s).heading, 0.3);
}

TEST(HeadingFit, ReturnsToRestHeadingOnceItFits) {
    const Capsule cap;
    FitAgent a;
    a.tuple_c0 = cap.c0;
    a.tuple_c1 = cap.c1;
    a.width = &cap.width;
    a.heading = 0.2;
    a.rest_heading = std::numbers::pi / 2;
    a.velocity = Vec2(1, 0);
    HeadingFitScratch s;
    const auto r = heading_fit(a, std::vector<FitPiece>{}, 0.1, {}, s);
    EXPECT_EQ(r.target, std::numbers::pi / 2);
    EXPECT_NEAR(r.heading, 0.3, 1e-12);
}

// Two broadside agents meeting in a 5 m corridor (the hallway): the way is shared, so each
// turns to (nearly) its slimmest, and the sweep keeps it clear of the walls and the other.
TEST(HeadingFit, AgentsMeetingInACorridorTurnToTheirSlimmest) {
    const Capsule cap;
    std::vector<FitPiece> pieces{
        edge(Vec2(-30, 2.5), Vec2(30, 2.5)),
        edge(Vec2(-30, -2.5), Vec2(30, -2.5)),
        {{Vec2(3.8, -1.5), 0.4}, {Vec2(3.8, 1.5), 0.4}, Vec2(-1, 0), true}};
    FitAgent a;
    a.tuple_c0 = cap.c0;
    a.tuple_c1 = cap.c1;
    a.width = &cap.width;
    a.heading = a.rest_heading = std::numbers::pi / 2;  // broadside: 3.8 m fits the empty corridor
    a.velocity = Vec2::Zero();                          // stopped by the other agent ...
    a.travel = Vec2(1.2, 0);                            // ... but it wants to go this way
    HeadingFitScratch s;
    HeadingFitResult r;
    for (int step = 0; step < 40; ++step) {
        r = heading_fit(a, pieces, 0.1, {}, s);
        a.heading = r.heading;
    }
    EXPECT_TRUE(r.shared);
    EXPECT_NEAR(r.clearance, 2.5, 1e-12);
    EXPECT_LE(cap.width.width(0.0 - a.heading), cap.width.min_width() + 0.02 + 1e-9);
    // Once the other has gone, the agent turns back to its rest heading.
    pieces.pop_back();
    for (int step = 0; step < 40; ++step) a.heading = heading_fit(a, pieces, 0.1, {}, s).heading;
    EXPECT_NEAR(a.heading, std::numbers::pi / 2, 1e-12);
}

// Neighbours in all four diagonal quadrants: any turn of the broadside capsule hits one.
TEST(HeadingFit, TurnTowardANeighbourIsReducedOrRefusedAndStaysClear) {
    const Capsule cap;
    std::vector<FitPiece> pieces = wall_with_door(1.3);
    for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
            pieces.push_back(
                {{Vec2(1.0 * sx, 1.0 * sy), 0.3}, {Vec2(1.0 * sx, 1.0 * sy), 0.3}, Vec2::Zero()});
    FitAgent a;
    a.tuple_c0 = cap.c0;
    a.tuple_c1 = cap.c1;
    a.width = &cap.width;
    a.heading = a.rest_heading = std::numbers::pi / 2;
    a.velocity = Vec2(0.01, 0);
    ASSERT_GT(exact_separation(cap, a.position, a.heading, pieces), 0.0);
    HeadingFitParams params;
    params.max_turn_rate = 4.0;  // wants 0.4 rad per 0.1 s step
    HeadingFitScratch s;
    bool limited = false;
    for (int step = 0; step < 30; ++step) {
        const auto r = heading_fit(a, pieces, 0.1, params, s);
        limited = limited || r.reduced || r.refused;
        // Every heading passed through is clear (dense sampling of the exact tuples).
        for (int i = 0; i <= 200; ++i) {
            const double h = a.heading + (r.heading - a.heading) * i / 200;
            ASSERT_GT(exact_separation(cap, a.position, h, pieces), 0.0) << "step " << step;
        }
        a.heading = r.heading;
    }
    EXPECT_TRUE(limited);
    // It never got to the fitting heading: the neighbours are in the way.
    EXPECT_GT(cap.width.width(0.0 - a.heading), 1.3 - params.margin);
    // Without the neighbours the same agent turns all the way.
    const auto free = heading_fit(a, wall_with_door(1.3), 0.1, params, s);
    EXPECT_FALSE(free.refused);
    EXPECT_FALSE(free.reduced);
}

// turn_is_clear against dense sampling of the exact tuples over the turn and the motion, on
// random scenes: "clear" must always be true; and with a comfortable margin it must say clear.
TEST(TurnIsClear, ConservativeAndNotOverlyPessimistic) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1), ur(0.1, 0.6), ud(-0.4, 0.4), up(-5, 5);
    int clear = 0, blocked = 0, margin_cases = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::vector<Circle> c0, c1;
        const int tuples = 1 + trial % 3;
        for (int k = 0; k < tuples; ++k) {
            c0.push_back({Vec2(2 * u(rng), 0.5 * u(rng)), ur(rng)});
            c1.push_back({Vec2(2 * u(rng), 0.5 * u(rng)), ur(rng)});
        }
        const Vec2 pos(up(rng) * 0.1, up(rng) * 0.1);
        const double h0 = up(rng), dh = ud(rng);
        const Vec2 v(u(rng), u(rng));
        const double dt = 0.1;
        std::vector<FitPiece> pieces;
        for (int k = 0; k < 3; ++k) {
            const Vec2 p(up(rng) * 0.8, up(rng) * 0.8);
            const Vec2 q = p + Vec2(u(rng), u(rng)) * 2;
            // Every other trial the pieces may turn (about a nearby pivot) by up to 0.3 rad.
            const double turn = trial % 2 ? 0.3 * std::abs(u(rng)) : 0.0;
            pieces.push_back({{p, ur(rng) * (k % 2)},
                              {q, ur(rng) * (k % 2)},
                              Vec2(u(rng), u(rng)),
                              true,
                              p + Vec2(u(rng), u(rng)),
                              turn});
        }
        const bool ok = turn_is_clear(c0, c1, pos, h0, h0 + dh, v, dt, pieces, 0.0);
        // Dense sampling of the simultaneous turn and motion.
        double sampled = 1e300, start = 1e300;
        for (int i = 0; i <= 60; ++i) {
            const double t = i / 60.0;
            const double h = h0 + dh * t;
            for (std::size_t k = 0; k < c0.size(); ++k) {
                const std::vector<Circle> tup{
                    {pos + v * dt * t + rotate(c0[k].c, std::cos(h), std::sin(h)), c0[k].r},
                    {pos + v * dt * t + rotate(c1[k].c, std::cos(h), std::sin(h)), c1[k].r}};
                for (const FitPiece& p : pieces) {
                    // The piece turned by any angle up to its turn (five samples of it).
                    for (int j = -2; j <= 2; ++j) {
                        const double th = p.turn * j / 2;
                        auto turned = [&](const Circle& c) {
                            return Circle{p.pivot +
                                              rotate(c.c - p.pivot, std::cos(th), std::sin(th)) +
                                              p.velocity * dt * t,
                                          c.r};
                        };
                        const std::vector<Circle> q{turned(p.c0), turned(p.c1)};
                        const double s = hull_separation(tup, q);
                        sampled = std::min(sampled, s);
                        if (i == 0 && j == 0) start = std::min(start, s);
                    }
                }
            }
        }
        if (ok) {
            ++clear;
            EXPECT_GT(sampled, 0.0) << "trial " << trial;
        } else {
            ++blocked;
        }
        // Every point of the swept set is within rho |dh| + |v - v_p| dt of the start pose.
        double rho = 0.0;
        for (std::size_t k = 0; k < c0.size(); ++k)
            rho = std::max({rho, c0[k].c.norm(), c1[k].c.norm()});
        double drift = 0.0;
        for (const FitPiece& p : pieces) {
            // A turning piece moves by up to 1.3 x (pivot distance) x turn (with the sweep's
            // growth), counted as drift.
            const double swing =
                1.3 * std::max((p.c0.c - p.pivot).norm(), (p.c1.c - p.pivot).norm()) * p.turn;
            drift = std::max(drift, (v - p.velocity).norm() * dt + swing);
        }
        if (start > rho * std::abs(dh) + drift + 1e-9) {
            ++margin_cases;
            EXPECT_TRUE(ok) << "trial " << trial;
        }
    }
    EXPECT_GT(clear, 50);
    EXPECT_GT(blocked, 50);
    EXPECT_GT(margin_cases, 30);
}

}  // namespace
}  // namespace matrvo

// ---- the fit policy inside the simulation: the hallway (paper Sec. 7) ----
namespace matrvo {
namespace {

// Two sedans standing across a 5 m hallway must pass each other. Broadside (4.5 m) they cannot;
// turned along the hallway (1.8 m) they can. With `fit` both reach their goals and their CTMAT
// tuples (which contain the outlines) never overlap each other or the walls; with `fixed`
// they never get past each other (one may push the other back to its start). Returns the number
// of agents at their goals; `passed`: they swapped sides.
int hallway(HeadingPolicy policy, Method method, double& min_separation, bool& passed) {
    SimParams p;
    p.method = method;
    Simulation sim(p);
    sim.add_obstacle({{-25, 2.5}, {25, 2.5}, {25, 6}, {-25, 6}});
    sim.add_obstacle({{-25, -6}, {25, -6}, {25, -2.5}, {-25, -2.5}});
    AgentDef d;
    d.shape = test::shape("sedan");
    d.max_speed = 1.5;
    d.pref_speed = 1.2;
    d.goal_radius = 1.0;
    d.max_turn_rate = 0.8;
    d.heading_policy = policy;
    d.heading = std::numbers::pi / 2;
    d.position = Vec2(-12, 0);
    d.goal = Vec2(12, 0);
    const AgentId a = sim.add_agent(d);
    d.position = Vec2(12, 0);
    d.goal = Vec2(-12, 0);
    const AgentId b = sim.add_agent(d);
    const std::vector<FitPiece> walls{edge(Vec2(-25, 2.5), Vec2(25, 2.5)),
                                      edge(Vec2(-25, -2.5), Vec2(25, -2.5))};
    auto tuples = [&](AgentId id) {
        std::vector<std::vector<Circle>> out;
        const ShapeModel& m = sim.shape(id);
        const double h = sim.heading(id);
        for (const TupleIndex& t : m.ctmat.tuples) {
            std::vector<Circle> c;
            for (int i : {t.i, t.j})
                c.push_back({sim.position(id) + rotate(m.ctmat.circles[static_cast<size_t>(i)].c,
                                                       std::cos(h), std::sin(h)),
                             m.ctmat.circles[static_cast<size_t>(i)].r});
            out.push_back(c);
        }
        return out;
    };
    min_separation = 1e300;
    for (int step = 0; step < 600; ++step) {
        sim.step(0.1);
        const auto ta = tuples(a), tb = tuples(b);
        for (const auto& x : ta)
            for (const auto& y : tb)
                min_separation = std::min(min_separation, hull_separation(x, y));
        for (const auto* t : {&ta, &tb})
            for (const auto& x : *t)
                for (const FitPiece& w : walls)
                    min_separation = std::min(min_separation,
                                              hull_separation(x, std::vector<Circle>{w.c0, w.c1}));
        if (sim.reached_goal(a) && sim.reached_goal(b)) break;
    }
    passed = sim.position(a).x() > sim.position(b).x();
    return int(sim.reached_goal(a)) + int(sim.reached_goal(b));
}

TEST(FitPolicy, HallwaySedansPassOnlyWhenTheyTurn) {
    for (Method m : {Method::matrvo, Method::matrvo_pre}) {
        double sep = 0.0;
        bool passed = false;
        EXPECT_EQ(hallway(HeadingPolicy::fit, m, sep, passed), 2) << method_name(m);
        EXPECT_TRUE(passed) << method_name(m);
        EXPECT_GT(sep, 0.0) << method_name(m);
        EXPECT_LT(hallway(HeadingPolicy::fixed, m, sep, passed), 2) << method_name(m);
        EXPECT_FALSE(passed) << method_name(m);
        EXPECT_GT(sep, -1e-9) << method_name(m);
    }
}

}  // namespace
}  // namespace matrvo
