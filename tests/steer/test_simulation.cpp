// Simulation API: handles, validation, goals and preferred velocities, compute/integrate split.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

using test::shape;

AgentDef pedestrian_at(const Vec2& p, std::optional<Vec2> goal = std::nullopt) {
    AgentDef d;
    d.shape = shape("pedestrian");
    d.position = p;
    d.goal = goal;
    return d;
}

TEST(SimulationHandles, StaleIdAfterRemoveIsRejected) {
    Simulation sim;
    const AgentId a = sim.add_agent(pedestrian_at(Vec2(0, 0)));
    const AgentId b = sim.add_agent(pedestrian_at(Vec2(5, 0)));
    EXPECT_TRUE(sim.valid(a));
    EXPECT_FALSE(a.is_null());
    sim.remove_agent(a);
    EXPECT_FALSE(sim.valid(a));
    EXPECT_THROW(sim.position(a), std::invalid_argument);
    EXPECT_THROW(sim.remove_agent(a), std::invalid_argument);
    EXPECT_THROW(sim.set_state(a, Vec2(0, 0), 0, Vec2(0, 0)), std::invalid_argument);
    // The slot is reused with a new generation: the old id stays stale.
    const AgentId c = sim.add_agent(pedestrian_at(Vec2(9, 0)));
    EXPECT_EQ(c.index, a.index);
    EXPECT_NE(c.generation, a.generation);
    EXPECT_FALSE(sim.valid(a));
    EXPECT_TRUE(sim.valid(c));
    EXPECT_EQ(sim.position(c), Vec2(9, 0));
    EXPECT_EQ(sim.agent_count(), 2u);
    EXPECT_EQ(sim.agents(), (std::vector<AgentId>{c, b}));
    EXPECT_THROW(sim.position(AgentId{}), std::invalid_argument);
    EXPECT_THROW(sim.position(AgentId{99, 1}), std::invalid_argument);
}

TEST(SimulationHandles, ObstacleIds) {
    Simulation sim;
    const ObstacleId o = sim.add_obstacle({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)});
    EXPECT_TRUE(sim.valid(o));
    EXPECT_EQ(sim.obstacle(o).size(), 3u);
    sim.remove_obstacle(o);
    EXPECT_FALSE(sim.valid(o));
    EXPECT_THROW(sim.obstacle(o), std::invalid_argument);
    EXPECT_THROW(sim.add_obstacle({Vec2(0, 0), Vec2(1, 0)}), std::invalid_argument);
    EXPECT_THROW(sim.add_obstacle({Vec2(0, 0), Vec2(NAN, 0), Vec2(1, 1)}), std::invalid_argument);
}

TEST(SimulationValidation, BadDefinitionsAndParamsThrow) {
    Simulation sim;
    AgentDef d = pedestrian_at(Vec2(0, 0));
    d.shape.reset();
    EXPECT_THROW(sim.add_agent(d), std::invalid_argument);
    d = pedestrian_at(Vec2(NAN, 0));
    EXPECT_THROW(sim.add_agent(d), std::invalid_argument);
    d = pedestrian_at(Vec2(0, 0));
    d.max_speed = 0;
    EXPECT_THROW(sim.add_agent(d), std::invalid_argument);
    d = pedestrian_at(Vec2(0, 0));
    d.responsibility = 0;
    EXPECT_THROW(sim.add_agent(d), std::invalid_argument);
    SimParams p;
    p.threads = 0;
    EXPECT_THROW(sim.set_params(p), std::invalid_argument);
    p = SimParams{};
    p.tau = -1;
    EXPECT_THROW(Simulation{p}, std::invalid_argument);
    EXPECT_THROW(sim.step(0.0), std::invalid_argument);
    EXPECT_EQ(sim.agent_count(), 0u);
}

TEST(SimulationGoals, PreferredVelocityPointsAtGoalAndBrakes) {
    Simulation sim;
    AgentDef d = pedestrian_at(Vec2(0, 0), Vec2(10, 0));
    d.pref_speed = 1.5;
    d.brake_decel = 1.0;
    const AgentId a = sim.add_agent(d);
    sim.compute_velocities(0.1);
    EXPECT_NEAR(sim.preferred_velocity(a).x(), 1.5, 1e-12);
    EXPECT_NEAR(sim.preferred_velocity(a).y(), 0.0, 1e-12);
    // Alone, the new velocity is the preferred one.
    EXPECT_NEAR((sim.new_velocity(a) - sim.preferred_velocity(a)).norm(), 0.0, 1e-9);
    // 0.5 m before the goal: braking at 1 m/s^2 allows sqrt(2 * 1 * 0.5) = 1 m/s.
    sim.set_state(a, Vec2(9.5, 0), 0, Vec2(1.5, 0));
    sim.compute_velocities(0.1);
    EXPECT_NEAR(sim.preferred_velocity(a).x(), 1.0, 1e-12);
    // The last step never overshoots: 0.05 m away at dt 0.1 s -> 0.5 m/s.
    sim.set_state(a, Vec2(9.95, 0), 0, Vec2(0.3, 0));
    sim.compute_velocities(0.1);
    EXPECT_NEAR(sim.preferred_velocity(a).x(), std::min(0.5, std::sqrt(0.1)), 1e-12);
    EXPECT_TRUE(sim.reached_goal(a));  // within goal_radius 0.5
    sim.set_preferred_velocity(a, Vec2(0, -1));
    sim.compute_velocities(0.1);
    EXPECT_EQ(sim.preferred_velocity(a), Vec2(0, -1));
}

TEST(SimulationGoals, LoneAgentReachesGoalAndStops) {
    Simulation sim;
    const AgentId a = sim.add_agent(pedestrian_at(Vec2(0, 0), Vec2(3, 4)));
    for (int i = 0; i < 200; ++i) sim.step(0.1);
    EXPECT_TRUE(sim.reached_goal(a));
    EXPECT_LT((sim.position(a) - Vec2(3, 4)).norm(), 1e-6);
    EXPECT_LT(sim.velocity(a).norm(), 1e-6);
    EXPECT_NEAR(sim.time(), 20.0, 1e-9);
}

TEST(SimulationStepping, ComputeDoesNotMoveIntegrateDoes) {
    Simulation sim;
    const AgentId a = sim.add_agent(pedestrian_at(Vec2(0, 0), Vec2(10, 0)));
    sim.compute_velocities(0.1);
    EXPECT_EQ(sim.position(a), Vec2(0, 0));
    const Vec2 v = sim.new_velocity(a);
    sim.integrate(0.1);
    EXPECT_EQ(sim.position(a), v * 0.1);
    EXPECT_EQ(sim.velocity(a), v);
}

TEST(SimulationHeading, VelocityPolicyTurnsAtMostMaxTurnRate) {
    Simulation sim;
    AgentDef d;
    d.shape = shape("sedan");
    d.goal = Vec2(0, 50);  // straight left of the car
    d.heading_policy = HeadingPolicy::velocity;
    d.max_turn_rate = 0.5;
    const AgentId a = sim.add_agent(d);
    sim.step(0.1);
    EXPECT_NEAR(sim.heading(a), 0.05, 1e-12);
    for (int i = 0; i < 100; ++i) sim.step(0.1);
    EXPECT_NEAR(sim.heading(a), std::numbers::pi / 2, 1e-9);
    // Fixed policy: the heading never changes.
    d.heading_policy = HeadingPolicy::fixed;
    d.position = Vec2(100, 0);
    d.goal = Vec2(100, 50);
    const AgentId b = sim.add_agent(d);
    for (int i = 0; i < 10; ++i) sim.step(0.1);
    EXPECT_EQ(sim.heading(b), 0.0);
}

// The velocity policy checks its turn like `fit`: a bus 0.2 m beside another may not swing its
// 12 m body into it, while the same bus alone turns by the full rate.
TEST(SimulationHeading, VelocityPolicyTurnIsSweepChecked) {
    for (const bool neighbour : {false, true}) {
        Simulation sim;
        AgentDef d;
        d.shape = shape("bus");
        d.goal = Vec2(-40, 0.0);  // behind: the body wants to swing round
        d.heading_policy = HeadingPolicy::velocity;
        d.max_turn_rate = 1.0;
        const AgentId a = sim.add_agent(d);
        AgentId b{};
        if (neighbour) {
            AgentDef e = d;
            e.heading_policy = HeadingPolicy::fixed;
            e.goal.reset();
            // Parallel, 0.2 m between the bodies, on the side the turn swings the rear into.
            e.position = Vec2(0, -(2.55 + 0.2));  // the bus is 2.55 m wide
            b = sim.add_agent(e);
        }
        const double h0 = sim.heading(a);
        for (int i = 0; i < 5; ++i) {
            sim.step(0.1);
            if (neighbour) {
                ASSERT_FALSE(test::outlines_overlap(sim, a, b)) << "step " << i;
            }
        }
        const double turned = std::abs(std::remainder(sim.heading(a) - h0, 2 * std::numbers::pi));
        if (neighbour) {
            EXPECT_LT(turned, 0.5 - 1e-9);  // held back by the check
        } else {
            EXPECT_NEAR(turned, 0.5, 1e-9);  // 5 steps at 1 rad/s
        }
    }
}

TEST(SimulationNeighbours, NearestFirstAndCapped) {
    SimParams p;
    p.max_neighbours = 2;
    p.neighbour_dist = 5.0;
    Simulation sim(p);
    const AgentId a = sim.add_agent(pedestrian_at(Vec2(0, 0)));
    const AgentId b = sim.add_agent(pedestrian_at(Vec2(3, 0)));
    const AgentId c = sim.add_agent(pedestrian_at(Vec2(0, 2)));
    sim.add_agent(pedestrian_at(Vec2(-4, 0)));
    sim.add_agent(pedestrian_at(Vec2(50, 0)));
    sim.compute_velocities(0.1);
    EXPECT_EQ(sim.neighbours(a), (std::vector<AgentId>{c, b}));
    EXPECT_EQ(sim.stats().agents, 5u);
}

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// Largest lateral deviation from the start line of each of two pedestrians passing head-on.
std::pair<double, double> lateral_deviation(double w_a, double w_b) {
    SimParams p;
    p.method = Method::orca;
    p.sidestep = false;
    Simulation sim(p);
    AgentDef a = pedestrian_at(Vec2(-6, 0.1), Vec2(6, 0.1));
    AgentDef b = pedestrian_at(Vec2(6, -0.1), Vec2(-6, -0.1));
    a.responsibility = w_a;
    b.responsibility = w_b;
    const AgentId ia = sim.add_agent(a), ib = sim.add_agent(b);
    double da = 0, db = 0;
    for (int i = 0; i < 200; ++i) {
        sim.step(0.05);
        da = std::max(da, std::abs(sim.position(ia).y() - 0.1));
        db = std::max(db, std::abs(sim.position(ib).y() + 0.1));
    }
    EXPECT_TRUE(sim.reached_goal(ia));
    EXPECT_TRUE(sim.reached_goal(ib));
    return {da, db};
}

TEST(SimulationResponsibility, TheLighterWeightYieldsLess) {
    const auto [eq_a, eq_b] = lateral_deviation(0.5, 0.5);
    EXPECT_NEAR(eq_a, eq_b, 1e-9);  // equal weights: the mirror-symmetric ORCA split
    const auto [a, b] = lateral_deviation(0.1, 0.9);
    EXPECT_GT(b, 2.0 * a) << "a " << a << " b " << b;
    EXPECT_GT(a + b, 0.2);  // they did have to avoid each other
}

class ObstacleAvoidance : public ::testing::TestWithParam<Method> {};

TEST_P(ObstacleAvoidance, ExactOutlineNeverEntersConvexOrNonConvexObstacles) {
    SimParams p;
    p.method = GetParam();
    Simulation sim(p);
    // A wall across the straight path and a non-convex L beside the route.
    const Polygon wall{Vec2(4, -3), Vec2(5, -3), Vec2(5, 1.5), Vec2(4, 1.5)};
    const Polygon ell{Vec2(9, 1), Vec2(13, 1), Vec2(13, 2), Vec2(10, 2), Vec2(10, 5), Vec2(9, 5)};
    sim.add_obstacle(wall);
    sim.add_obstacle(ell);
    std::vector<AgentId> ids;
    const char* names[] = {"pedestrian", "l_robot", "wheelchair"};
    for (int i = 0; i < 3; ++i) {
        AgentDef d;
        d.shape = test::shape(names[i]);
        d.position = Vec2(-2, -1.0 + 1.6 * i);
        d.goal = Vec2(16, -1.0 + 1.6 * i);
        ids.push_back(sim.add_agent(d));
    }
    for (int s = 0; s < 1500; ++s) {
        sim.step(0.05);
        for (const AgentId id : ids) {
            const Polygon o = test::world_outline(sim, id);
            ASSERT_FALSE(polygons_intersect(o, wall)) << "step " << s;
            ASSERT_FALSE(polygons_intersect(o, ell)) << "step " << s;
        }
        for (std::size_t i = 0; i < ids.size(); ++i)
            for (std::size_t j = i + 1; j < ids.size(); ++j)
                ASSERT_FALSE(test::outlines_overlap(sim, ids[i], ids[j])) << "step " << s;
    }
    // The lanes at y = -1 (2 m above the wall's lower end: a side step clears it) and y = 2.2
    // (above the wall's top at 1.5) arrive. The lane at y = 0.6 meets the wall's flat face
    // head-on, the local minimum of every reciprocal method (no route planner here), and is not
    // required to.
    EXPECT_TRUE(sim.reached_goal(ids[0])) << "lane y = -1";
    EXPECT_TRUE(sim.reached_goal(ids[2])) << "lane y = 2.2";
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ObstacleAvoidance, ::testing::ValuesIn(all_methods()),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo

namespace matrvo {
namespace {

// The physics-world loop (set_state -> compute_velocities -> read new velocity -> integrate
// outside) must give exactly what step() gives when the outside integrator is the same.
TEST(SimulationStepping, ExternalIntegrationMatchesStep) {
    auto fill = [](Simulation& sim) {
        std::vector<AgentId> ids;
        const char* names[] = {"sedan", "pedestrian", "bicycle", "l_robot"};
        for (int i = 0; i < 12; ++i) {
            AgentDef d;
            d.shape = test::shape(names[i % 4]);
            const double a = 2 * std::numbers::pi * i / 12;
            d.position = Vec2(15 * std::cos(a), 15 * std::sin(a));
            d.goal = -d.position;
            d.heading = a + std::numbers::pi;
            d.heading_policy = HeadingPolicy::velocity;
            ids.push_back(sim.add_agent(d));
        }
        return ids;
    };
    Simulation a, b;
    const auto ia = fill(a), ib = fill(b);
    for (int s = 0; s < 100; ++s) {
        a.step(0.1);
        b.compute_velocities(0.1);
        for (const AgentId id : ib)
            b.set_state(id, b.position(id) + b.new_velocity(id) * 0.1, b.new_heading(id),
                        b.new_velocity(id));
    }
    for (std::size_t i = 0; i < ia.size(); ++i) {
        EXPECT_EQ(a.position(ia[i]), b.position(ib[i]));
        EXPECT_EQ(a.heading(ia[i]), b.heading(ib[i]));
    }
    EXPECT_GT((a.position(ia[0]) - Vec2(15, 0)).norm(), 5.0);
}

}  // namespace
}  // namespace matrvo
