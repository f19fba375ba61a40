// Liveness metrics on hand-made tracks with answers worked out by hand (docs/liveness.md).
#include <gtest/gtest.h>

#include <functional>

#include "matrvo/liveness_metrics.hpp"
#include "matrvo/route_planner.hpp"

namespace matrvo {
namespace {

constexpr double kDt = 0.1;

// Feeds `ticks` + 1 samples (t = 0 .. ticks * dt); track(i, k) is agent i's position at sample k.
void feed(LivenessTracker& tr, int ticks, const std::function<Vec2(std::size_t, int)>& track) {
    std::vector<Vec2> p(tr.agent_count());
    for (int k = 0; k <= ticks; ++k) {
        for (std::size_t i = 0; i < p.size(); ++i) p[i] = track(i, k);
        tr.observe(p);
    }
}

LivenessAgentSpec spec(const Vec2& goal, double route, double pref, double radius = 0.5) {
    return LivenessAgentSpec{goal, radius, route, pref};
}

// Far from the goal until t = 3 s, at the goal (10, 0) for 1 s, 10 m beyond it for 2 s
// (samples t = 4.0 .. 5.9), back at the goal from t = 6 s to the end at t = 8 s.
Vec2 arrive_leave_return(int k) {
    if (k < 30) return Vec2(0, 0);
    if (k < 40) return Vec2(10, 0);
    if (k < 60) return Vec2(20, 0);
    return Vec2(10, 0);
}

TEST(Liveness, ArrivesAtThreeLeavesForTwoSecondsReturns) {
    // Route 10 m at 2 m/s: free flow 5 s.
    LivenessTracker tr({spec(Vec2(10, 0), 10.0, 2.0)}, kDt);
    feed(tr, 80, [](std::size_t, int k) { return arrive_leave_return(k); });
    const AgentLiveness a = tr.agent(0);
    EXPECT_NEAR(a.arrival_time, 3.0, 1e-12);
    EXPECT_TRUE(a.at_goal);
    EXPECT_NEAR(a.time_away, 2.0, 1e-12);
    EXPECT_NEAR(a.longest_away, 2.0, 1e-12);
    EXPECT_NEAR(a.path_length, 30.0, 1e-12);  // 10 to the goal, 10 out, 10 back
    EXPECT_NEAR(a.path_to_arrival, 10.0, 1e-12);
    EXPECT_NEAR(a.free_flow_time, 5.0, 1e-12);
    EXPECT_NEAR(a.delay_ratio, 0.6, 1e-12);  // 3 / 5
    EXPECT_NEAR(a.path_ratio, 1.0, 1e-12);
    EXPECT_FALSE(a.pushed_off);  // 2 s away < the 10 s window
    EXPECT_FALSE(a.stalled);
    const LivenessSummary s = tr.summary();
    EXPECT_TRUE(s.complete);
    EXPECT_NEAR(s.completion_time, 3.0, 1e-12);
    EXPECT_EQ(s.at_goal, 1u);
    EXPECT_EQ(s.away_at_end, 0u);
    EXPECT_NEAR(s.time, 8.0, 1e-12);
}

TEST(Liveness, AwayLongerThanTheWindowIsPushedOff) {
    LivenessMetricParams p;
    p.stall_window = 1.5;  // the 2 s away from the goal exceed it
    LivenessTracker tr({spec(Vec2(10, 0), 10.0, 2.0)}, kDt, p);
    feed(tr, 80, [](std::size_t, int k) { return arrive_leave_return(k); });
    EXPECT_TRUE(tr.agent(0).pushed_off);
    EXPECT_EQ(tr.summary().pushed_off, 1u);
    // A window of exactly the 2 s away is not exceeded.
    p.stall_window = 2.0;
    LivenessTracker exact({spec(Vec2(10, 0), 10.0, 2.0)}, kDt, p);
    feed(exact, 80, [](std::size_t, int k) { return arrive_leave_return(k); });
    EXPECT_FALSE(exact.agent(0).pushed_off);
}

TEST(Liveness, StillAwayAtTheEndCountsTheOpenStretch) {
    // Arrives at t = 1 s, leaves at t = 2 s and never comes back; the run ends at t = 15 s.
    LivenessTracker tr({spec(Vec2(10, 0), 10.0, 2.0)}, kDt);
    feed(tr, 150, [](std::size_t, int k) {
        return k < 10 ? Vec2(0, 0) : k < 20 ? Vec2(10, 0) : Vec2(30, 0);
    });
    const AgentLiveness a = tr.agent(0);
    EXPECT_NEAR(a.time_away, 13.1, 1e-9);  // samples k = 20 .. 150: 131 of them
    EXPECT_TRUE(a.pushed_off);
    EXPECT_FALSE(a.at_goal);
    // Stationary 20 m from its goal for the last 10 s: stalled as well.
    EXPECT_TRUE(a.stalled);
    const LivenessSummary s = tr.summary();
    EXPECT_EQ(s.away_at_end, 1u);
    EXPECT_EQ(s.at_goal, 0u);
    EXPECT_TRUE(s.complete);  // it did arrive once
}

TEST(Liveness, StallNeedsLessThanTheDistanceOverTheWindow) {
    // Three agents heading for (100, 0) over a 20 s run:
    //   0 drives 5 m in the first 5 s and then stands still      -> moved 0 m in the last 10 s;
    //   1 creeps at 0.09 m/s the whole time                        -> 0.9 m in the last 10 s;
    //   2 creeps at 0.11 m/s                                       -> 1.1 m in the last 10 s.
    std::vector<LivenessAgentSpec> specs(3, spec(Vec2(100, 0), 100.0, 1.0));
    LivenessTracker tr(specs, kDt);
    feed(tr, 200, [](std::size_t i, int k) {
        const double t = k * kDt;
        if (i == 0) return Vec2(std::min(t, 5.0), 0.0);
        return Vec2((i == 1 ? 0.09 : 0.11) * t, 0.0);
    });
    EXPECT_TRUE(tr.agent(0).stalled);
    EXPECT_TRUE(tr.agent(1).stalled);
    EXPECT_FALSE(tr.agent(2).stalled);
    EXPECT_EQ(tr.summary().stalled, 2u);
    EXPECT_FALSE(tr.summary().complete);
    EXPECT_LT(tr.summary().completion_time, 0.0);
    EXPECT_LT(tr.agent(0).delay_ratio, 0.0);  // never arrived: undefined
}

TEST(Liveness, RunShorterThanTheWindowHasNoStalls) {
    LivenessTracker tr({spec(Vec2(100, 0), 100.0, 1.0)}, kDt);
    feed(tr, 50, [](std::size_t, int) { return Vec2(0, 0); });  // 5 s, never moves
    EXPECT_FALSE(tr.agent(0).stalled);
}

TEST(Liveness, PathLengthOfAKnownPolyline) {
    // (0,0) -> (3,0) -> (3,4) -> (0,0): 3 + 4 + 5 = 12 m.
    const Vec2 pts[] = {{0, 0}, {3, 0}, {3, 4}, {0, 0}};
    LivenessTracker tr({spec(Vec2(50, 50), 70.0, 1.0)}, kDt);
    feed(tr, 3, [&](std::size_t, int k) { return pts[k]; });
    EXPECT_NEAR(tr.agent(0).path_length, 12.0, 1e-12);
    EXPECT_LT(tr.agent(0).path_to_arrival, 0.0);
}

TEST(Liveness, DelayRatioMedianAndMaxByHand) {
    // Free flow 1 s each (10 m at 10 m/s); arrivals at 1, 2, 4, 10 s: ratios 1, 2, 4, 10,
    // median (2 + 4) / 2 = 3, max 10. Paths: straight 10 m each, except agent 3 which goes
    // out 5 m sideways and back first (path 20 m): path ratios 1, 1, 1, 2.
    std::vector<LivenessAgentSpec> specs(4, spec(Vec2(10, 0), 10.0, 10.0));
    LivenessTracker tr(specs, kDt);
    const int arrive[] = {10, 20, 40, 100};
    feed(tr, 120, [&](std::size_t i, int k) {
        if (k >= arrive[i]) return Vec2(10, 0);
        if (i == 3 && k >= 50) return Vec2(0, 5);
        return Vec2(0, 0);
    });
    const LivenessSummary s = tr.summary();
    EXPECT_NEAR(s.median_delay_ratio, 3.0, 1e-12);
    EXPECT_NEAR(s.max_delay_ratio, 10.0, 1e-12);
    // Agent 3: 0 -> (0,5) is 5 m, (0,5) -> (10,0) is sqrt(125) m.
    EXPECT_NEAR(tr.agent(3).path_ratio, (5.0 + std::sqrt(125.0)) / 10.0, 1e-12);
    EXPECT_NEAR(s.median_path_ratio, 1.0, 1e-12);
    EXPECT_NEAR(s.max_path_ratio, (5.0 + std::sqrt(125.0)) / 10.0, 1e-12);
    EXPECT_TRUE(s.complete);
    EXPECT_NEAR(s.completion_time, 10.0, 1e-12);
    EXPECT_EQ(s.arrived, 4u);
}

TEST(Liveness, AgentWithoutGoalIsAtGoalAndHasNoRatios) {
    LivenessTracker tr({LivenessAgentSpec{std::nullopt, 0.5, 0.0, 1.0}}, kDt);
    feed(tr, 5, [](std::size_t, int k) { return Vec2(k, 0); });
    const AgentLiveness a = tr.agent(0);
    EXPECT_TRUE(a.at_goal);
    EXPECT_DOUBLE_EQ(a.arrival_time, 0.0);
    EXPECT_LT(a.delay_ratio, 0.0);
    EXPECT_LT(a.path_ratio, 0.0);
    EXPECT_EQ(tr.summary().median_delay_ratio, -1.0);
}

TEST(Liveness, MedianOfOddAndEvenCounts) {
    std::vector<double> odd{5, 1, 3}, even{4, 1, 3, 2}, none;
    EXPECT_DOUBLE_EQ(median_of(odd), 3.0);
    EXPECT_DOUBLE_EQ(median_of(even), 2.5);
    EXPECT_DOUBLE_EQ(median_of(none), -1.0);
    EXPECT_DOUBLE_EQ(max_of(none), -1.0);
}

TEST(Liveness, RouteLengthThroughWaypoints) {
    // Straight legs without a planner: (0,0) -> (3,0) -> (3,4) -> (0,0) = 12 m.
    const std::vector<Vec2> via{{3, 0}, {3, 4}};
    EXPECT_NEAR(free_flow_route_length(nullptr, Vec2(0, 0), via, Vec2(0, 0)), 12.0, 1e-12);
    EXPECT_DOUBLE_EQ(free_flow_route_length(nullptr, Vec2(0, 0), via, std::nullopt), 0.0);
    // A planner with a square far off the legs: the same 12 m.
    const RoutePlanner far({Polygon{{100, 100}, {101, 100}, {101, 101}, {100, 101}}}, 0.5);
    EXPECT_NEAR(free_flow_route_length(&far, Vec2(0, 0), via, Vec2(0, 0)), 12.0, 1e-9);
    // A goal enclosed by a ring of walls has no route.
    const RoutePlanner walls(
        {Polygon{{-5, -5}, {5, -5}, {5, -4}, {-5, -4}}, Polygon{{-5, 4}, {5, 4}, {5, 5}, {-5, 5}},
         Polygon{{-5, -4}, {-4, -4}, {-4, 4}, {-5, 4}}, Polygon{{4, -4}, {5, -4}, {5, 4}, {4, 4}}},
        0.5);
    EXPECT_LT(free_flow_route_length(&walls, Vec2(20, 0), {}, Vec2(0, 0)), 0.0);
}

}  // namespace
}  // namespace matrvo
