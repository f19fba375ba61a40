// Simulation::constraints() is const: it leaves the last step's neighbours, preferred and new
// velocities as they were, gives the same lines however often and in whatever order it is called,
// and concurrent calls from several threads give the same lines as sequential ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

// Twelve mixed agents on a 14 m ring heading for the antipodes, plus a square obstacle at the
// centre: after a few steps every agent has neighbours, agent lines and obstacle lines.
void fill(Simulation& sim, std::vector<AgentId>& ids) {
    const char* names[] = {"sedan", "pedestrian", "bicycle", "l_robot", "bus", "wheelchair"};
    sim.add_obstacle({Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)});
    for (int i = 0; i < 12; ++i) {
        AgentDef d;
        d.shape = test::shape(names[i % 6]);
        const double a = 2 * std::numbers::pi * i / 12;
        d.position = Vec2(14 * std::cos(a), 14 * std::sin(a));
        d.goal = -d.position;
        d.heading = a + std::numbers::pi;
        ids.push_back(sim.add_agent(d));
    }
}

struct Snapshot {
    std::vector<std::vector<AgentId>> neighbours;
    std::vector<Vec2> pref, new_vel;
    std::vector<double> new_heading;
};

Snapshot snapshot(const Simulation& sim, const std::vector<AgentId>& ids) {
    Snapshot s;
    for (const AgentId id : ids) {
        s.neighbours.push_back(sim.neighbours(id));
        s.pref.push_back(sim.preferred_velocity(id));
        s.new_vel.push_back(sim.new_velocity(id));
        s.new_heading.push_back(sim.new_heading(id));
    }
    return s;
}

// Bit-identical lines (the same computation on the same state).
void expect_same_lines(const std::vector<HalfPlane>& a, const std::vector<HalfPlane>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].point.x(), b[k].point.x()) << "line " << k;
        EXPECT_EQ(a[k].point.y(), b[k].point.y()) << "line " << k;
        EXPECT_EQ(a[k].direction.x(), b[k].direction.x()) << "line " << k;
        EXPECT_EQ(a[k].direction.y(), b[k].direction.y()) << "line " << k;
    }
}

class ConstConstraints : public ::testing::TestWithParam<Method> {};

TEST_P(ConstConstraints, LeaveTheLastStepUntouched) {
    SimParams p;
    p.method = GetParam();
    Simulation sim(p);
    std::vector<AgentId> ids;
    fill(sim, ids);
    for (int s = 0; s < 40; ++s) sim.step(0.1);
    sim.compute_velocities(0.1);
    const Snapshot before = snapshot(sim, ids);
    std::size_t with_neighbours = 0;
    for (const auto& n : before.neighbours) with_neighbours += n.empty() ? 0 : 1;
    ASSERT_GE(with_neighbours, ids.size() - 1);  // the scene does exercise neighbour lists

    // A different dt changes the preferred velocities near the goal and the collision lines: a
    // call that wrote its own per-step state into the simulation would show.
    std::vector<std::vector<HalfPlane>> first;
    for (const AgentId id : ids) first.push_back(sim.constraints(id, 0.37));
    const Snapshot after = snapshot(sim, ids);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(after.neighbours[i], before.neighbours[i]) << "agent " << i;
        EXPECT_EQ(after.pref[i], before.pref[i]) << "agent " << i;
        EXPECT_EQ(after.new_vel[i], before.new_vel[i]) << "agent " << i;
        EXPECT_EQ(after.new_heading[i], before.new_heading[i]) << "agent " << i;
    }
    // The same lines in reverse order of calls, and the next step as if nothing had been asked.
    for (std::size_t i = ids.size(); i-- > 0;)
        expect_same_lines(sim.constraints(ids[i], 0.37), first[i]);
    std::size_t lines = 0;
    for (const auto& l : first) lines += l.size();
    EXPECT_GT(lines, ids.size());
}

// The next step is the same whether or not constraints() was called in between.
TEST_P(ConstConstraints, DoNotChangeTheTrajectory) {
    SimParams p;
    p.method = GetParam();
    Simulation plain(p), asked(p);
    std::vector<AgentId> ids, ids2;
    fill(plain, ids);
    fill(asked, ids2);
    // Asked after each step (from the second step on the tables are complete and shared).
    for (int s = 0; s < 30; ++s) {
        plain.step(0.1);
        asked.step(0.1);
        for (const AgentId id : ids2) (void)asked.constraints(id, 0.05);
    }
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(plain.position(ids[i]), asked.position(ids2[i])) << "agent " << i;
        EXPECT_EQ(plain.heading(ids[i]), asked.heading(ids2[i])) << "agent " << i;
    }
}

TEST_P(ConstConstraints, ConcurrentCallsGiveTheSequentialLines) {
    SimParams p;
    p.method = GetParam();
    Simulation sim(p);
    std::vector<AgentId> ids;
    fill(sim, ids);
    for (int s = 0; s < 40; ++s) sim.step(0.1);
    std::vector<std::vector<HalfPlane>> sequential;
    for (const AgentId id : ids) sequential.push_back(sim.constraints(id, 0.1));

    constexpr int kThreads = 4, kRounds = 5;
    std::vector<std::vector<std::vector<HalfPlane>>> got(
        kThreads, std::vector<std::vector<HalfPlane>>(ids.size()));
    {
        const Simulation& shared = sim;
        std::vector<std::jthread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] {
                // Each thread walks the agents from a different start, several rounds.
                for (int r = 0; r < kRounds; ++r)
                    for (std::size_t k = 0; k < ids.size(); ++k) {
                        const std::size_t i = (k + 3 * static_cast<std::size_t>(t)) % ids.size();
                        got[t][i] = shared.constraints(ids[i], 0.1);
                    }
            });
    }
    for (int t = 0; t < kThreads; ++t)
        for (std::size_t i = 0; i < ids.size(); ++i) {
            SCOPED_TRACE("thread " + std::to_string(t) + " agent " + std::to_string(i));
            expect_same_lines(got[t][i], sequential[i]);
        }
}

// Before the first step of a method its tables are not built: constraints() builds what it needs
// privately and gives the lines the step will use, without building the simulation's tables.
TEST(ConstConstraints, BeforeTheFirstStepOfATableMethod) {
    for (Method m : {Method::ervo, Method::matrvo_pre}) {
        SCOPED_TRACE(std::string(method_name(m)));
        SimParams p;
        p.method = Method::matrvo;
        Simulation sim(p);
        std::vector<AgentId> ids;
        fill(sim, ids);
        for (int s = 0; s < 40; ++s) sim.step(0.1);
        p.method = m;
        sim.set_params(p);
        EXPECT_EQ(sim.table_memory_bytes(), 0u);
        const auto early = sim.constraints(ids[0], 0.1);
        EXPECT_EQ(sim.table_memory_bytes(), 0u);
        sim.compute_velocities(0.1);  // builds the tables; the state is unchanged
        EXPECT_GT(sim.table_memory_bytes(), 0u);
        expect_same_lines(sim.constraints(ids[0], 0.1), early);
    }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ConstConstraints, ::testing::ValuesIn(all_methods()),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo
