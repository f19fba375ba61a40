// Two agents head-on, crossing and overtaking, for every method and several shape pairs
// (including the non-convex L-robot, forklift and car with open doors): both reach their goals,
// and their EXACT outlines never touch at any step (checked with the exact polygon predicate,
// not with the proxies the methods steer with).
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <tuple>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

enum class Encounter { head_on, crossing, overtaking };

const char* encounter_name(Encounter e) {
    switch (e) {
        case Encounter::head_on:
            return "head_on";
        case Encounter::crossing:
            return "crossing";
        case Encounter::overtaking:
            return "overtaking";
    }
    return "?";
}

using PairParam = std::tuple<Method, std::pair<const char*, const char*>, Encounter>;

class TwoAgents : public ::testing::TestWithParam<PairParam> {};

TEST_P(TwoAgents, ReachGoalsWithoutExactOverlap) {
    const auto [method, names, encounter] = GetParam();
    SimParams p;
    p.method = method;
    p.tau = 3.0;
    p.neighbour_dist = 15.0;
    Simulation sim(p);
    AgentDef a, b;
    a.shape = test::shape(names.first);
    b.shape = test::shape(names.second);
    const double extent = a.shape->disc.r + b.shape->disc.r;
    const double s = extent + 8.0;
    for (AgentDef* d : {&a, &b}) {
        d->max_speed = 2.0;
        d->pref_speed = 1.5;
        d->goal_radius = 0.3;
    }
    switch (encounter) {
        case Encounter::head_on:
            // Lanes 1 m apart: an exactly collinear, exactly symmetric start is the known
            // reciprocal deadlock of every ORCA-style method (nothing breaks the symmetry).
            a.position = Vec2(-s, 0.5);
            a.goal = Vec2(s, 0.5);
            b.position = Vec2(s, -0.5);
            b.heading = std::numbers::pi;
            b.goal = Vec2(-s, -0.5);
            break;
        case Encounter::crossing:
            a.position = Vec2(-s, 0);
            a.goal = Vec2(s, 0);
            b.position = Vec2(0, -s - 1.0);  // not mirror-symmetric (see head_on)
            b.heading = std::numbers::pi / 2;
            b.goal = Vec2(0, s);
            break;
        case Encounter::overtaking:
            // a starts behind b, lanes 1.5 m apart (vehicles wider than that overlap laterally),
            // three times as fast.
            a.position = Vec2(-s, 0);
            a.goal = Vec2(s + 3 * extent + 10, 0);
            a.pref_speed = 1.8;
            b.position = Vec2(-s + extent + 2.0, 1.5);
            b.goal = Vec2(s, 1.5);
            b.pref_speed = 0.6;
            b.max_speed = 1.0;
            break;
    }
    const AgentId ia = sim.add_agent(a), ib = sim.add_agent(b);
    ASSERT_FALSE(test::outlines_overlap(sim, ia, ib));
    const double dt = 0.05;
    int step = 0;
    for (; step < 4000; ++step) {
        sim.step(dt);
        ASSERT_FALSE(test::outlines_overlap(sim, ia, ib))
            << "exact outlines overlap at step " << step << " t=" << sim.time();
        if (sim.reached_goal(ia) && sim.reached_goal(ib) && sim.velocity(ia).norm() < 0.05 &&
            sim.velocity(ib).norm() < 0.05)
            break;
    }
    EXPECT_TRUE(sim.reached_goal(ia)) << "a at " << sim.position(ia).transpose();
    EXPECT_TRUE(sim.reached_goal(ib)) << "b at " << sim.position(ib).transpose();
}

const std::pair<const char*, const char*> kPairs[] = {
    {"sedan", "sedan"},
    {"bus", "bicycle"},
    {"pedestrian", "bus"},
    {"l_robot", "forklift"},
    {"car_open_doors", "pedestrian"},
};

INSTANTIATE_TEST_SUITE_P(AllMethods, TwoAgents,
                         ::testing::Combine(::testing::ValuesIn(all_methods()),
                                            ::testing::ValuesIn(kPairs),
                                            ::testing::Values(Encounter::head_on,
                                                              Encounter::crossing,
                                                              Encounter::overtaking)),
                         [](const ::testing::TestParamInfo<PairParam>& info) {
                             const Method m = std::get<0>(info.param);
                             const auto names = std::get<1>(info.param);
                             return test::test_name(method_name(m)) + "_" + names.first + "_" +
                                    names.second + "_" + encounter_name(std::get<2>(info.param));
                         });

}  // namespace
}  // namespace matrvo
