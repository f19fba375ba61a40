// StepFrame::choose_neighbours with tuple bounds: the neighbours kept are the nearest by the gap
// between the tuples' capsules (StepFrame::tuple_gap), so that a long body keeps the agent at its
// nose even when more agents stand level with its middle, nearer to its one bounding disc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/segment_distance.hpp"
#include "steer/constraints_frame.hpp"
#include "steer/shape_kinds.hpp"
#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

struct Placed {
    Vec2 pos, vel;
    double heading;
    std::uint32_t kind;
};

StepFrame frame_of(const ShapeKinds& kinds, const std::vector<Placed>& agents,
                   std::size_t max_neighbours) {
    StepFrame frame;
    for (std::size_t i = 0; i < agents.size(); ++i) {
        frame.slot.push_back(static_cast<std::uint32_t>(i));
        frame.kind.push_back(agents[i].kind);
    }
    frame.lay_out(kinds.all(), max_neighbours);
    for (std::size_t i = 0; i < agents.size(); ++i) {
        StepFrame::AgentState s;
        s.pos = agents[i].pos;
        s.vel = agents[i].vel;
        s.heading = agents[i].heading;
        s.max_speed = 4.0;
        frame.place(i, kinds[frame.kind[i]], s);
    }
    frame.build_grid();
    return frame;
}

bool has(std::span<const std::uint32_t> list, std::uint32_t x) {
    return std::find(list.begin(), list.end(), x) != list.end();
}

// A bus heading west with a pedestrian 0.3 m ahead of its nose, and ten pedestrians level with
// it, 3.5 m either side of its axis (more than 1.8 m from its sides). By the bus's bounding disc
// (the bus and its margin) the ten are all nearer than the one at the nose, which the disc order
// would drop; by the tuples the one at the nose is the nearest and is kept. The same pedestrian
// 8 m ahead of the nose is farther by both and is not kept.
TEST(NeighbourChoice, ALongBodyKeepsTheAgentAtItsNose) {
    ShapeKinds kinds;
    const std::uint32_t bus = kinds.kind_for(test::shape("bus"), 0.1);
    const std::uint32_t ped = kinds.kind_for(test::shape("pedestrian"), 0.1);
    double half_length = 0.0;
    for (const Vec2& p : test::shape("bus")->outline)
        half_length = std::max(half_length, std::abs(p.x()));
    const double ped_r = test::shape("pedestrian")->disc.r;
    for (const double ahead : {0.3, 8.0}) {
        std::vector<Placed> agents{{Vec2(0, 0), Vec2(-3.5, 0), std::numbers::pi, bus}};
        for (const double x : {-4.0, -2.0, 0.0, 2.0, 4.0})
            for (const double y : {-3.5, 3.5}) agents.push_back({Vec2(x, y), Vec2::Zero(), 0, ped});
        agents.push_back({Vec2(-half_length - ahead - ped_r, 0), Vec2::Zero(), 0, ped});
        const auto last = static_cast<std::uint32_t>(agents.size() - 1);
        StepFrame frame = frame_of(kinds, agents, 10);
        // The premise: by bounding disc the last pedestrian is the farthest of the eleven.
        const Circle& b = frame.bound[0];
        const double gap_last = (frame.bound[last].c - b.c).norm() - b.r - frame.bound[last].r;
        for (std::uint32_t i = 1; i < last; ++i)
            ASSERT_LT((frame.bound[i].c - b.c).norm() - b.r - frame.bound[i].r, gap_last);
        std::vector<Neighbour> scratch;
        frame.choose_neighbours(0, 10.0, scratch);
        ASSERT_EQ(frame.neighbours(0).size(), 10u);
        EXPECT_EQ(has(frame.neighbours(0), last), ahead < 1.0) << ahead << " m ahead";
    }
}

// The outline of agent i of `agents` in the world.
Polygon placed_outline(const ShapeKinds& kinds, const Placed& p) {
    const Polygon& local = kinds[p.kind].model->outline;
    const double c = std::cos(p.heading), s = std::sin(p.heading);
    Polygon out;
    for (const Vec2& q : local)
        out.push_back(p.pos + Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
    return out;
}

// Random crowds of mixed shapes: tuple_gap is the least gap over the tuples' capsules (sampled
// brute force) and never exceeds the gap between the outlines; the kept neighbours are, by brute
// force over the candidates (the 2k nearest by bounding disc within range), the k with the least
// tuple_gap.
TEST(NeighbourChoice, KeptNeighboursAreTheLeastTupleGapsByBruteForce) {
    ShapeKinds kinds;
    std::vector<std::uint32_t> kind_of;
    for (const char* n : {"sedan", "pedestrian", "bus", "l_robot", "bicycle"})
        kind_of.push_back(kinds.kind_for(test::shape(n), 0.1));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Placed> agents;
    for (int i = 0; i < 120; ++i)
        agents.push_back({Vec2(20 * u(rng), 20 * u(rng)), Vec2(2 * u(rng), 2 * u(rng)),
                          std::numbers::pi * u(rng), kind_of[i % kind_of.size()]});
    const std::size_t k = 6;
    const double range = 10.0;
    StepFrame frame = frame_of(kinds, agents, k);
    std::vector<Neighbour> scratch;
    std::size_t reordered = 0;  // agents whose kept set differs from the k nearest by disc
    constexpr int kSamples = 60;
    for (std::uint32_t a = 0; a < agents.size(); ++a) {
        // Candidates: the 2k nearest by bounding-disc gap within range (ties by index).
        std::vector<std::pair<double, std::uint32_t>> by_disc;
        for (std::uint32_t b = 0; b < agents.size(); ++b) {
            if (b == a) continue;
            const double g =
                (frame.bound[b].c - frame.bound[a].c).norm() - frame.bound[a].r - frame.bound[b].r;
            if (g < range) by_disc.push_back({g, b});
        }
        std::sort(by_disc.begin(), by_disc.end());
        by_disc.resize(std::min(by_disc.size(), 2 * k));
        const Polygon pa = placed_outline(kinds, agents[a]);
        std::vector<double> gaps;
        for (const auto& [g, b] : by_disc) {
            double sampled = std::numeric_limits<double>::infinity(), step = 0.0;
            for (std::size_t i = frame.tuple_begin[a]; i < frame.tuple_begin[a + 1]; ++i)
                for (std::size_t j = frame.tuple_begin[b]; j < frame.tuple_begin[b + 1]; ++j) {
                    const Circle &a0 = frame.t0[i], &a1 = frame.t1[i];
                    const Circle &b0 = frame.t0[j], &b1 = frame.t1[j];
                    const double r = std::max(a0.r, a1.r) + std::max(b0.r, b1.r);
                    step = std::max(step, ((a1.c - a0.c).norm() + (b1.c - b0.c).norm()) / kSamples);
                    for (int s = 0; s <= kSamples; ++s)
                        for (int t = 0; t <= kSamples; ++t) {
                            const Vec2 p = a0.c + (a1.c - a0.c) * (double(s) / kSamples);
                            const Vec2 q = b0.c + (b1.c - b0.c) * (double(t) / kSamples);
                            sampled = std::min(sampled, (q - p).norm() - r);
                        }
                }
            const double gap = frame.tuple_gap(a, b);
            EXPECT_LE(gap, sampled + 1e-12);
            EXPECT_GE(gap, sampled - step - 1e-12);
            // The outlines lie in the tuples, the tuples in their capsules.
            const Polygon pb = placed_outline(kinds, agents[b]);
            double outline_gap = std::numeric_limits<double>::infinity();
            for (std::size_t e = 0; e < pa.size(); ++e)
                for (std::size_t f = 0; f < pb.size(); ++f)
                    outline_gap = std::min(
                        outline_gap, segment_segment_distance(pa[e], pa[(e + 1) % pa.size()], pb[f],
                                                              pb[(f + 1) % pb.size()]));
            EXPECT_LE(gap, outline_gap + 1e-9) << a << " " << b;
            gaps.push_back(gap);
        }
        frame.choose_neighbours(a, range, scratch);
        const auto kept = frame.neighbours(a);
        ASSERT_EQ(kept.size(), std::min(k, by_disc.size()));
        // Every kept one has a gap no larger than every candidate left out.
        double worst_kept = -std::numeric_limits<double>::infinity();
        for (const std::uint32_t b : kept) {
            const auto it = std::find_if(by_disc.begin(), by_disc.end(),
                                         [&](const auto& p) { return p.second == b; });
            ASSERT_NE(it, by_disc.end()) << "agent " << a << " kept " << b << ", not a candidate";
            worst_kept = std::max(worst_kept, gaps[static_cast<std::size_t>(it - by_disc.begin())]);
        }
        bool differs = false;
        for (std::size_t c = 0; c < by_disc.size(); ++c) {
            const bool is_kept = has(kept, by_disc[c].second);
            if (!is_kept) {
                EXPECT_GE(gaps[c], worst_kept);
            }
            differs = differs || (is_kept != (c < k));
        }
        reordered += differs ? 1 : 0;
    }
    EXPECT_GT(reordered, 0u);  // the ranking matters in this crowd: not the disc order throughout
}

}  // namespace
}  // namespace matrvo
