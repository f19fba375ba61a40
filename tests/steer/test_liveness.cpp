// The liveness layer (steer/liveness.hpp): it never touches the half-planes beyond the
// responsibility weights, it is deterministic for any thread count, it frees a symmetric jam,
// and a parked agent pushed off its goal returns to it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "matrvo/simulation.hpp"
#include "steer/liveness.hpp"
#include "test_simulation_util.hpp"

namespace matrvo {
namespace {

constexpr double kDt = 0.1;

SimParams params_with(Method m, bool live, int threads = 1) {
    SimParams p;
    p.method = m;
    p.threads = threads;
    p.liveness.enabled = live;
    return p;
}

// n agents of one shape evenly on a circle, each heading for the antipodal point.
std::vector<AgentId> add_ring(Simulation& sim, const std::string& shape, int n, double radius) {
    std::vector<AgentId> ids;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        AgentDef d;
        d.shape = test::shape(shape);
        d.position = radius * Vec2(std::cos(a), std::sin(a));
        d.goal = -d.position;
        d.heading = a + std::numbers::pi;
        d.max_speed = 3.0;
        d.pref_speed = 2.5;
        d.goal_radius = 1.0;
        ids.push_back(sim.add_agent(d));
    }
    return ids;
}

std::size_t overlapping_pairs(const Simulation& sim, const std::vector<AgentId>& ids) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < ids.size(); ++i)
        for (std::size_t j = i + 1; j < ids.size(); ++j)
            n += test::outlines_overlap(sim, ids[i], ids[j]) ? 1 : 0;
    return n;
}

struct RingOutcome {
    std::size_t at_goal = 0;
    std::size_t overlap_ticks = 0;
    bool stalled_seen = false;
};

RingOutcome run_ring(Method m, bool live, int steps) {
    Simulation sim(params_with(m, live));
    const auto ids = add_ring(sim, "sedan", 6, 8.0);
    RingOutcome out;
    for (int t = 0; t < steps; ++t) {
        sim.step(kDt);
        out.overlap_ticks += overlapping_pairs(sim, ids);
        for (AgentId id : ids) out.stalled_seen = out.stalled_seen || sim.liveness(id).stalled;
    }
    for (AgentId id : ids) out.at_goal += sim.reached_goal(id) ? 1 : 0;
    return out;
}

// Six sedans on an 8 m ring in perfect symmetry: the plain matrvo freezes in the middle, every
// agent's optimum pinned by its two neighbours. Turning right and the stalled order free it.
TEST(Liveness, SymmetricRingJamsWithoutTheLayerAndCompletesWithIt) {
    const RingOutcome off = run_ring(Method::matrvo, false, 400);
    EXPECT_EQ(off.at_goal, 0u);
    const RingOutcome on = run_ring(Method::matrvo, true, 400);
    EXPECT_TRUE(on.stalled_seen);
    EXPECT_EQ(on.at_goal, 6u);
    EXPECT_EQ(on.overlap_ticks, 0u);
}

// Drives the ring into its jam with the layer on, then compares the constraint lines of the
// same state with the layer off and every responsibility set to the weight the layer used: the
// lines must be identical, bit for bit (the layer changes weights and preferences only).
TEST(Liveness, HalfPlanesAreThoseOfTheEffectiveWeights) {
    SimParams p = params_with(Method::matrvo, true);
    p.liveness.priority_gain = 4.0;  // the weights are opt-in (1 by default)
    p.liveness.park_gain = 20.0;
    p.liveness.retreat_weight = 0.5;
    Simulation sim(p);
    const auto ids = add_ring(sim, "sedan", 6, 8.0);
    bool weighted = false;
    for (int t = 0; t < 400 && !weighted; ++t) {
        sim.step(kDt);
        for (AgentId id : ids) weighted = weighted || sim.liveness(id).weight != 1.0;
    }
    ASSERT_TRUE(weighted) << "the layer never changed a weight";
    std::vector<std::vector<HalfPlane>> on;
    std::vector<double> w;
    for (AgentId id : ids) {
        on.push_back(sim.constraints(id, kDt));
        w.push_back(sim.effective_responsibility(id));
    }
    SimParams off = sim.params();
    off.liveness.enabled = false;
    sim.set_params(off);
    for (std::size_t i = 0; i < ids.size(); ++i) sim.set_responsibility(ids[i], w[i]);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto lines = sim.constraints(ids[i], kDt);
        ASSERT_EQ(lines.size(), on[i].size());
        for (std::size_t k = 0; k < lines.size(); ++k) {
            EXPECT_EQ(lines[k].point, on[i][k].point);
            EXPECT_EQ(lines[k].direction, on[i][k].direction);
        }
    }
}

// While nobody is stalled or parked, the layer changes nothing: same lines as with it off.
TEST(Liveness, FreeAgentsKeepTheirLines) {
    Simulation on(params_with(Method::matrvo, true)), off(params_with(Method::matrvo, false));
    const auto a = add_ring(on, "sedan", 6, 8.0);
    const auto b = add_ring(off, "sedan", 6, 8.0);
    for (int t = 0; t < 10; ++t) {
        on.step(kDt);
        off.step(kDt);
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(on.position(a[i]), off.position(b[i]));
        const auto la = on.constraints(a[i], kDt), lb = off.constraints(b[i], kDt);
        ASSERT_EQ(la.size(), lb.size());
        for (std::size_t k = 0; k < la.size(); ++k) {
            EXPECT_EQ(la[k].point, lb[k].point);
            EXPECT_EQ(la[k].direction, lb[k].direction);
        }
    }
}

// A dense ring of 140 pedestrians (more than one parallel chunk) jams and is freed by the layer;
// one and two threads give the same trajectories bit for bit.
TEST(Liveness, DeterministicForAnyThreadCount) {
    std::vector<std::vector<Vec2>> runs;
    for (int threads : {1, 2}) {
        Simulation sim(params_with(Method::orca, true, threads));
        const auto ids = add_ring(sim, "pedestrian", 140, 14.0);
        bool stalled = false;
        for (int t = 0; t < 250; ++t) {
            sim.step(kDt);
            for (AgentId id : ids) stalled = stalled || sim.liveness(id).stalled;
        }
        EXPECT_TRUE(stalled);
        std::vector<Vec2> p;
        for (AgentId id : ids) p.push_back(sim.position(id));
        runs.push_back(p);
    }
    for (std::size_t i = 0; i < runs[0].size(); ++i) EXPECT_EQ(runs[0][i], runs[1][i]) << i;
}

// A sedan parked on its goal across the path of another, for a parked agent's weight of
// park_gain: the farthest it was pushed from its goal, whether both ended at their goals, and the
// ticks with an overlap.
struct ParkedOutcome {
    double farthest = 0.0;
    bool parked_seen = false, parked_home = false, mover_home = false;
    std::size_t overlaps = 0;
};
ParkedOutcome parked_in_the_path(double park_gain) {
    SimParams p = params_with(Method::matrvo, true);
    p.liveness.park_gain = park_gain;
    Simulation sim(p);
    AgentDef d;
    d.shape = test::shape("sedan");
    d.max_speed = 3.0;
    d.pref_speed = 2.5;
    d.goal_radius = 0.5;
    d.position = Vec2(0, 0);
    d.goal = Vec2(0, 0);
    d.heading = 0.5 * std::numbers::pi;
    const AgentId parked = sim.add_agent(d);
    d.position = Vec2(-15, 0);
    d.goal = Vec2(15, 0);
    d.heading = 0.0;
    const AgentId mover = sim.add_agent(d);
    const std::vector<AgentId> ids{parked, mover};
    ParkedOutcome o;
    for (int t = 0; t < 400; ++t) {
        sim.step(kDt);
        o.parked_seen = o.parked_seen || sim.liveness(parked).parked;
        o.farthest = std::max(o.farthest, sim.position(parked).norm());
        o.overlaps += overlapping_pairs(sim, ids);
    }
    o.parked_home = sim.reached_goal(parked);
    o.mover_home = sim.reached_goal(mover);
    return o;
}

// The other passes and both end at their goals without an overlap, for a parked agent that takes
// less (0.25), as much (1, the default) or more (4) than its share.
TEST(Liveness, ParkedAgentInThePathEndsAtItsGoal) {
    EXPECT_EQ(LivenessParams{}.park_gain, 1.0);
    for (double gain : {0.25, 1.0, 4.0}) {
        const ParkedOutcome o = parked_in_the_path(gain);
        EXPECT_TRUE(o.parked_seen) << gain;
        EXPECT_TRUE(o.parked_home) << gain;
        EXPECT_TRUE(o.mover_home) << gain;
        EXPECT_EQ(o.overlaps, 0u) << gain;
        EXPECT_GT(o.farthest, 0.0) << gain;  // it was in the way
    }
}

// While parked, an agent's responsibility is its own times park_gain, also below 1; once it
// leaves its goal radius the factor is gone.
TEST(Liveness, ParkedWeightIsTheParkGain) {
    for (double gain : {0.25, 3.0}) {
        SimParams p = params_with(Method::orca, true);
        p.liveness.park_gain = gain;
        Simulation sim(p);
        AgentDef d;
        d.shape = test::shape("sedan");
        d.responsibility = 0.5;
        d.goal_radius = 0.5;
        d.position = Vec2(0, 0);
        d.goal = Vec2(0, 0);
        const AgentId a = sim.add_agent(d);
        d.position = Vec2(30, 0);
        d.goal = Vec2(60, 0);
        const AgentId b = sim.add_agent(d);
        sim.step(kDt);
        EXPECT_TRUE(sim.liveness(a).parked);
        EXPECT_EQ(sim.liveness(a).weight, gain);
        EXPECT_EQ(sim.effective_responsibility(a), 0.5 * gain);
        EXPECT_FALSE(sim.liveness(b).parked);
        EXPECT_EQ(sim.effective_responsibility(b), 0.5);
    }
}

TEST(Liveness, AgentFactorIsAFixedFunctionOfSeedAndSlot) {
    // Within its range, equal for equal inputs, different for different slots or seeds.
    for (std::uint32_t s = 0; s < 100; ++s) {
        const double f = liveness_agent_factor(7, s);
        EXPECT_GE(f, 0.75);
        EXPECT_LT(f, 1.25);
        EXPECT_EQ(f, liveness_agent_factor(7, s));
    }
    EXPECT_NE(liveness_agent_factor(7, 3), liveness_agent_factor(7, 4));
    EXPECT_NE(liveness_agent_factor(7, 3), liveness_agent_factor(8, 3));
}

TEST(Liveness, TurnRightIsClockwise) {
    const Vec2 v = turn_right(Vec2(1, 0), 0.5 * std::numbers::pi);
    EXPECT_NEAR(v.x(), 0.0, 1e-15);
    EXPECT_NEAR(v.y(), -1.0, 1e-15);
}

// The layer alone: an agent that stands still 10 m from its goal is stalled once the window is
// full (3 s of samples), and its turn grows with the time stalled; the same agent marked free
// (the last step gave it its preferred velocity) is never stalled and never turned.
TEST(Liveness, StalledOnlyWhenHeldBack) {
    LivenessParams p;
    p.enabled = true;
    for (bool free : {false, true}) {
        LivenessLayer layer;
        layer.reset_slot(0);
        LivenessLayer::AgentInput in;
        in.slot = 0;
        in.pos = Vec2(0, 0);
        in.has_goal = true;
        in.goal = Vec2(10, 0);
        in.remaining = 10.0;
        in.free = free;
        bool stalled = false;
        for (int t = 0; t < 50; ++t) {  // 5 s
            layer.update(p, std::span(&in, 1), kDt);
            stalled = stalled || layer.status(0).stalled;
        }
        EXPECT_EQ(stalled, !free);
        if (free) {
            EXPECT_EQ(layer.status(0).turn, 0.0);
        } else {
            // Samples are taken every 5 ticks (the first tick past the 3/7 s period), so the
            // 8th lands on tick 35: stalled on ticks 35..49, 1.5 s, times the agent's factor.
            EXPECT_NEAR(layer.status(0).stall_time, 1.5, 1e-9);
            EXPECT_NEAR(layer.status(0).turn, p.turn_rate * 1.5 * liveness_agent_factor(p.seed, 0),
                        1e-9);
        }
    }
}

// No wind-up: after 20 s held back the stall time is the time the turn took to reach max_turn,
// so once free the turn is gone after that same time, not after another 20 s. The agent circles
// its goal at 10 m (a pinwheel: moving, no progress), so it is stalled but never pinned.
TEST(Liveness, TheTurnFadesAsFastAsItCame) {
    LivenessParams p;
    LivenessLayer layer;
    layer.reset_slot(0);
    LivenessLayer::AgentInput in;
    in.has_goal = true;
    in.goal = Vec2(10, 0);
    in.remaining = 10.0;
    for (int t = 0; t < 200; ++t) {
        const double a = std::numbers::pi + 0.05 * t * kDt;  // 0.5 m/s round the goal
        in.pos = in.goal + 10.0 * Vec2(std::cos(a), std::sin(a));
        layer.update(p, std::span(&in, 1), kDt);
        ASSERT_LE(layer.status(0).turn, p.max_turn);  // never reversed: not pinned
    }
    const double rate = p.turn_rate * liveness_agent_factor(p.seed, 0);
    EXPECT_NEAR(layer.status(0).stall_time, p.max_turn / rate, 1e-9);
    EXPECT_NEAR(layer.status(0).turn, p.max_turn, 1e-9);
    in.free = true;
    const int ticks = static_cast<int>(std::ceil(p.max_turn / rate / kDt));
    for (int t = 0; t < ticks; ++t) layer.update(p, std::span(&in, 1), kDt);
    EXPECT_EQ(layer.status(0).turn, 0.0);
}

// A held-back agent with a 0.5 m body standing at the origin, `remaining` m from its goal.
LivenessLayer::AgentInput standing_before_goal(double remaining) {
    LivenessLayer::AgentInput in;
    in.has_goal = true;
    in.goal = Vec2(remaining, 0);
    in.remaining = remaining;
    in.size = 0.5;
    return in;
}

// Pinned: an agent that stands still 10 m from its goal, held back, reaches the full turn, keeps
// it for a window (3 s), then backs away (a turn of pi: the preference reversed) for another
// window, then takes the full turn again. Within near_goal x size of its goal it never reverses.
TEST(Liveness, PinnedAtTheFullTurnItBacksAway) {
    LivenessParams p;
    std::vector<Vec2> prefs;  // the layer's preference for (1, 0), far run
    auto run = [&](double remaining, std::vector<double>& turns) {
        LivenessLayer layer;
        layer.reset_slot(0);
        const LivenessLayer::AgentInput in = standing_before_goal(remaining);
        for (int t = 0; t < 400; ++t) {
            layer.update(p, std::span(&in, 1), kDt);
            turns.push_back(layer.status(0).turn);
            prefs.push_back(liveness_preferred(layer, p, 0, Vec2(1.0, 0.0)));
        }
    };
    std::vector<double> far;
    run(10.0, far);
    std::size_t cap = 0;
    while (cap < far.size() && far[cap] < p.max_turn - 1e-9) ++cap;
    ASSERT_LT(cap + 70, far.size());
    EXPECT_NEAR(far[cap + 25], p.max_turn, 1e-9);  // 2.5 s at the full turn
    EXPECT_EQ(far[cap + 35], std::numbers::pi);    // 3.5 s: backing away
    EXPECT_NEAR((prefs[cap + 35] - Vec2(-1.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(far[cap + 55], std::numbers::pi);    // 5.5 s: still
    EXPECT_NEAR(far[cap + 65], p.max_turn, 1e-9);  // 6.5 s: the full turn again
    std::vector<double> near;
    run(1.0, near);  // near_goal 4 x size 0.5 = 2 m: scaled, never reversed
    for (const double t : near) EXPECT_LE(t, p.max_turn);
}

// Pushed off its goal: the same standing agent 1 m from its goal (inside near_goal x size = 2 m)
// backs away once pinned if it has stood at that goal before, the reversal scaled like the turn
// (pi x 1 m / 2 m: its preference for (1, 0) becomes (0, -1)); if it stood at another goal, or
// never arrived, it does not (its turn stays below the full turn, scaled).
TEST(Liveness, PushedOffItsGoalItBacksAwayBesideIt) {
    LivenessParams p;
    auto run = [&](const Vec2& was_at, double& largest, Vec2& pref_at_largest) {
        LivenessLayer layer;
        layer.reset_slot(0);
        LivenessLayer::AgentInput in = standing_before_goal(1.0);
        LivenessLayer::AgentInput parked = in;
        parked.goal = was_at;
        parked.pos = was_at;
        parked.remaining = 0.0;
        parked.at_goal = true;
        for (int t = 0; t < 10; ++t) layer.update(p, std::span(&parked, 1), kDt);
        largest = 0.0;
        for (int t = 0; t < 400; ++t) {
            layer.update(p, std::span(&in, 1), kDt);
            if (layer.status(0).turn > largest) {
                largest = layer.status(0).turn;
                pref_at_largest = liveness_preferred(layer, p, 0, Vec2(1.0, 0.0));
            }
        }
    };
    double turn = 0.0;
    Vec2 pref = Vec2::Zero();
    run(Vec2(1.0, 0.0), turn, pref);  // it stood at this goal
    EXPECT_NEAR(turn, 0.5 * std::numbers::pi, 1e-12);
    EXPECT_NEAR((pref - Vec2(0.0, -1.0)).norm(), 0.0, 1e-12);
    run(Vec2(5.0, 0.0), turn, pref);  // at another goal: as if it had never arrived
    EXPECT_NEAR(turn, 0.5 * p.max_turn, 1e-9);
}

// Within near_goal x size of the goal the turn is scaled by distance / (near_goal x size):
// 1 m from the goal with a 0.5 m body and near_goal 4, half the turn it would have far away.
TEST(Liveness, TheTurnShrinksBesideTheGoal) {
    LivenessParams p;
    auto turn_at = [&](double remaining) {
        LivenessLayer layer;
        layer.reset_slot(0);
        const LivenessLayer::AgentInput in = standing_before_goal(remaining);
        for (int t = 0; t < 60; ++t) layer.update(p, std::span(&in, 1), kDt);
        return layer.status(0).turn;
    };
    const double far = turn_at(10.0);
    EXPECT_GT(far, 0.0);
    EXPECT_NEAR(turn_at(1.0), 0.5 * far, 1e-12);
    EXPECT_EQ(turn_at(2.0), far);  // at near_goal x size exactly, the full turn
}

// Pushed back: an agent held back and carried away from its goal at 0.2 m/s loses 0.7 m over the
// window (the oldest of the 8 samples, taken every 5 ticks, is 3.5 s old), more than
// stall_distance (0.3 m), so it is retreating and takes retreat_weight as its weight; it is also
// stalled (it made no progress). Drifting back at 0.05 m/s (0.175 m lost) it is stalled only,
// weight 1; carried away while free (its own preference), neither. Once the window shows the loss,
// the weight holds until the drift stops.
TEST(Liveness, PushedBackItTakesTheSmallerShare) {
    LivenessParams p;
    EXPECT_EQ(p.retreat_weight, 1.0);  // opt-in
    p.retreat_weight = 0.5;
    struct Case {
        double speed;
        bool free, retreating, stalled;
    };
    for (const Case c : {Case{0.2, false, true, true}, Case{0.05, false, false, true},
                         Case{0.2, true, false, false}}) {
        LivenessLayer layer;
        layer.reset_slot(0);
        LivenessLayer::AgentInput in;
        in.has_goal = true;
        in.goal = Vec2(10, 0);
        in.free = c.free;
        bool retreating_early = false;
        for (int t = 0; t < 60; ++t) {
            in.pos = Vec2(-c.speed * kDt * t, 0);
            in.remaining = (in.goal - in.pos).norm();
            layer.update(p, std::span(&in, 1), kDt);
            if (t < 35) retreating_early = retreating_early || layer.status(0).retreating;
        }
        const LivenessStatus& st = layer.status(0);
        EXPECT_FALSE(retreating_early);  // the window is not full before the 8th sample
        EXPECT_EQ(st.retreating, c.retreating) << c.speed << " free " << c.free;
        EXPECT_EQ(st.stalled, c.stalled) << c.speed << " free " << c.free;
        EXPECT_EQ(st.weight, c.retreating ? p.retreat_weight : 1.0);
    }
    // With retreat_weight 1 (the default) the pushed-back agent keeps its weight.
    p.retreat_weight = 1.0;
    LivenessLayer layer;
    layer.reset_slot(0);
    LivenessLayer::AgentInput in;
    in.has_goal = true;
    in.goal = Vec2(10, 0);
    for (int t = 0; t < 60; ++t) {
        in.pos = Vec2(-0.02 * t, 0);
        in.remaining = (in.goal - in.pos).norm();
        layer.update(p, std::span(&in, 1), kDt);
    }
    EXPECT_TRUE(layer.status(0).retreating);
    EXPECT_EQ(layer.status(0).weight, 1.0);
}

// The horizon back-off (solve_with_shorter_horizons): the preference is kept at the first halving
// and shrinks with the horizon after it, pref * min(1, 2 tau' / tau). Lines that contradict
// (v.x >= 1 and v.x <= -1) above a horizon and vanish at or below it: the answer is the scaled
// preference where the program first becomes feasible, computed by hand.
TEST(Liveness, AShorterHorizonSlowsThePreference) {
    const double tau = 3.0, dt = 0.1;
    const Vec2 pref0(2.0, 0.0);
    struct Case {
        double free_below;  // the lines vanish for horizons <= this
        double scale;       // min(1, 2 tau' / tau) at the first feasible tau'
    };
    for (const Case c : {Case{1.5, 1.0}, Case{0.75, 0.5}, Case{0.375, 0.25}}) {
        const auto rebuild = [&](double t, std::vector<HalfPlane>& lines) {
            lines.clear();
            if (t > c.free_below + 1e-12) {
                lines.push_back({Vec2(1, 0), Vec2(0, -1)});  // v.x >= 1
                lines.push_back({Vec2(-1, 0), Vec2(0, 1)});  // v.x <= -1
            }
        };
        std::vector<HalfPlane> lines;
        rebuild(tau, lines);
        LpScratch lp;
        Vec2 pref = pref0;
        Vec2 v = solve_velocity(lines, 0, 3.0, pref, lp);
        ASSERT_FALSE(lp.feasible);
        v = solve_with_shorter_horizons(3, tau, dt, v, lines, 0, 3.0, pref, lp,
                                        [&](double t) { rebuild(t, lines); });
        EXPECT_TRUE(lp.feasible) << "free below " << c.free_below;
        EXPECT_NEAR(v.x(), c.scale * pref0.x(), 1e-12) << "free below " << c.free_below;
        EXPECT_NEAR(v.y(), 0.0, 1e-12);
        EXPECT_EQ(pref, c.scale * pref0);  // the caller's sidestep works from the same preference
    }
}

TEST(Liveness, InvalidParametersThrow) {
    SimParams p;
    p.liveness.window = 0.0;
    EXPECT_THROW(Simulation{p}, std::invalid_argument);
    p = SimParams{};
    p.liveness.priority_gain = 0.5;
    EXPECT_THROW(Simulation{p}, std::invalid_argument);
    for (double g : {0.0, -1.0, std::nan("")}) {
        p = SimParams{};
        p.liveness.park_gain = g;
        EXPECT_THROW(Simulation{p}, std::invalid_argument) << g;
    }
    p = SimParams{};
    p.liveness.free_tolerance = 1.5;
    EXPECT_THROW(Simulation{p}, std::invalid_argument);
    p = SimParams{};
    p.liveness.near_goal = -1.0;
    EXPECT_THROW(Simulation{p}, std::invalid_argument);
    for (double w : {0.0, -0.5, 1.5, std::nan("")}) {
        p = SimParams{};
        p.liveness.retreat_weight = w;
        EXPECT_THROW(Simulation{p}, std::invalid_argument) << w;
    }
}

}  // namespace
}  // namespace matrvo
