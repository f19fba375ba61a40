// The pair VOs computed once per pair (steer/pair_vos.hpp): swapping the agents of a pair negates
// the nearest point and normal bit for bit, and the lines read from the shared store are those
// the builders make agent by agent, bit for bit, with mutual and one-sided neighbour pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/circle_hull.hpp"
#include "steer/constraint_lines.hpp"
#include "steer/pair_vos.hpp"
#include "steer/velocity_obstacle.hpp"
#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

void expect_negated(const VoNearest& ab, const VoNearest& ba, int it) {
    EXPECT_EQ(ab.u.x(), -ba.u.x()) << "pair " << it;
    EXPECT_EQ(ab.u.y(), -ba.u.y()) << "pair " << it;
    EXPECT_EQ(ab.normal.x(), -ba.normal.x()) << "pair " << it;
    EXPECT_EQ(ab.normal.y(), -ba.normal.y()) << "pair " << it;
}

// Random tuples 0-3 m apart (overlapping pairs, the collision case, included), one-circle tuples
// among them, random relative velocities.
TEST(PairVos, SwappingThePairNegatesTheNearestPointBitForBit) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto circle = [&](double cx, double cy) {
        return Circle{Vec2(cx + u(rng), cy + u(rng)), 0.45 + 0.35 * u(rng)};
    };
    int overlapping = 0;
    for (int it = 0; it < 20000; ++it) {
        const double dx = 3.0 * u(rng), dy = 3.0 * u(rng);
        const Circle a0 = circle(0, 0), b0 = circle(dx, dy);
        const Circle a1 = it % 5 == 0 ? a0 : circle(0, 0);
        const Circle b1 = it % 7 == 0 ? b0 : circle(dx, dy);
        TupleHull ha, hb;
        tuple_hull(a0, a1, ha);
        tuple_hull(b0, b1, hb);
        const Vec2 v(2.0 * u(rng), 2.0 * u(rng));
        const VoNearest h = tuple_hull_pair_vo(ha, hb, v, 3.0, 0.1);
        overlapping += h.overlapping ? 1 : 0;
        expect_negated(h, tuple_hull_pair_vo(hb, ha, -v, 3.0, 0.1), it);
        expect_negated(tuple_pair_vo(a0, a1, b0, b1, v, 3.0, 0.1),
                       tuple_pair_vo(b0, b1, a0, a1, -v, 3.0, 0.1), it);
        if (HasFailure()) return;
    }
    EXPECT_GT(overlapping, 1000);  // the collision case is exercised
}

class SharedPairs : public ::testing::TestWithParam<Method> {};

// 240 agents of six shapes (1-3 tuples each; matrvo-pre with its tables) scattered in a 60 m square
// with random velocities and headings, 6 neighbours each, so that some neighbour pairs are mutual
// and some one-sided.
TEST_P(SharedPairs, LinesEqualTheLinesBuiltAgentByAgent) {
    const Method method = GetParam();
    const char* names[] = {"sedan", "pedestrian", "bicycle", "l_robot", "bus", "wheelchair"};
    ShapeKinds kinds;
    std::vector<std::uint32_t> kind_of;
    for (const char* n : names) kind_of.push_back(kinds.kind_for(test::shape(n), 0.1));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    StepFrame frame;
    const std::size_t n = 240;
    for (std::size_t i = 0; i < n; ++i) {
        frame.slot.push_back(static_cast<std::uint32_t>(i));
        frame.kind.push_back(kind_of[i % kind_of.size()]);
    }
    frame.lay_out(kinds.all(), 6);
    for (std::size_t i = 0; i < n; ++i) {
        StepFrame::AgentState s;
        s.pos = Vec2(30.0 * u(rng), 30.0 * u(rng));
        s.vel = Vec2(1.5 * u(rng), 1.5 * u(rng));
        s.heading = std::numbers::pi * u(rng);
        s.max_speed = 2.0;
        s.responsibility = 1.0 + 0.5 * (u(rng) + 1.0);  // uneven shares
        frame.place(i, kinds[frame.kind[i]], s);
    }
    frame.build_grid();
    const ConstraintFrame f = frame.view(kinds.all(), {}, {}, 3.0, 1.5, 0.1);
    KindTables tables;  // matrvo-pre: the Minkowski tables of the six kinds
    tables.ensure(method, kinds.all());
    const LineRules rules{method, 3.0, 10.0, tables.tuples()};
    ASSERT_EQ(rules.tuples != nullptr, method == Method::matrvo_pre);
    LineScratch w;
    for (std::uint32_t a = 0; a < n; ++a)
        frame.choose_neighbours(a, rules.neighbour_dist, w.neighbours);

    PairVos pairs;
    pairs.start(frame);
    for (std::uint32_t a = 0; a < n; ++a) pairs.link(frame, a);
    pairs.lay_out(frame);
    for (std::uint32_t a = 0; a < n; ++a)
        pairs.compute_owned(f, frame, a, rules.reach_tau, rules.tuples);

    std::size_t mutual = 0, one_sided = 0, lines = 0;
    std::vector<HalfPlane> shared, direct;
    for (std::uint32_t a = 0; a < n; ++a) {
        for (const std::uint32_t b : frame.neighbours(a))
            (neighbour_slot(frame, b, a) >= 0 ? mutual : one_sided) += 1;
        shared.clear();
        direct.clear();
        pairs.agent_lines(f, frame, a, shared);
        agent_lines(rules, f, a, frame.neighbours(a), w.cs, direct);
        ASSERT_EQ(shared.size(), direct.size()) << "agent " << a;
        lines += direct.size();
        for (std::size_t k = 0; k < direct.size(); ++k) {
            EXPECT_EQ(shared[k].point.x(), direct[k].point.x()) << "agent " << a << " line " << k;
            EXPECT_EQ(shared[k].point.y(), direct[k].point.y()) << "agent " << a << " line " << k;
            EXPECT_EQ(shared[k].direction.x(), direct[k].direction.x()) << "agent " << a;
            EXPECT_EQ(shared[k].direction.y(), direct[k].direction.y()) << "agent " << a;
        }
        if (HasFailure()) return;
    }
    // Both kinds of pair occur, and agents have several tuple pairs per neighbour.
    EXPECT_GT(mutual, n);
    EXPECT_GT(one_sided, n / 10);
    EXPECT_GT(lines, 2 * (mutual + one_sided));
}

INSTANTIATE_TEST_SUITE_P(Methods, SharedPairs,
                         ::testing::Values(Method::matrvo, Method::matrvo_pre),
                         [](const auto& info) { return test::test_name(method_name(info.param)); });

}  // namespace
}  // namespace matrvo
