// Steering kernels: one half-plane per representation pair and the velocity LP.
// Run: build/bin/bench_kernels --benchmark_filter='HalfPlane|Lp'
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/minkowski.hpp"
#include "steer/ervo_table.hpp"
#include "steer/lp2d.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

constexpr int kCases = 256;  // distinct inputs cycled through, so branches are not memorised

struct PairCase {
    Circle a0, a1, b0, b1;
    Vec2 va, vb;
    double ha, hb;
};

std::vector<PairCase> pair_cases() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), d(3, 8),
        vel(-1.5, 1.5), r(0.4, 0.9);
    std::vector<PairCase> cs;
    for (int i = 0; i < kCases; ++i) {
        PairCase c;
        c.ha = ang(rng);
        c.hb = ang(rng);
        const double bearing = ang(rng), dist = d(rng);
        const Vec2 pb = dist * Vec2(std::cos(bearing), std::sin(bearing));
        const Vec2 ax(std::cos(c.ha), std::sin(c.ha)), bx(std::cos(c.hb), std::sin(c.hb));
        c.a0 = {-1.2 * ax, r(rng)};  // a car-like tuple: two circles 2.4 m apart
        c.a1 = {1.2 * ax, r(rng)};
        c.b0 = {pb - 1.0 * bx, r(rng)};
        c.b1 = {pb + 1.0 * bx, r(rng)};
        c.va = Vec2(vel(rng), vel(rng));
        c.vb = Vec2(vel(rng), vel(rng));
        cs.push_back(c);
    }
    return cs;
}

void BM_DiscPairHalfPlane(benchmark::State& state) {
    const auto cs = pair_cases();
    size_t i = 0;
    for (auto _ : state) {
        const PairCase& c = cs[i++ % cs.size()];
        const Circle a{0.5 * (c.a0.c + c.a1.c), 2.0}, b{0.5 * (c.b0.c + c.b1.c), 1.8};
        benchmark::DoNotOptimize(disc_pair_half_plane(a, b, {c.va, c.vb, 5.0, 0.1, 0.5}));
    }
}
BENCHMARK(BM_DiscPairHalfPlane);

void BM_TuplePairHalfPlane(benchmark::State& state) {
    const auto cs = pair_cases();
    size_t i = 0;
    for (auto _ : state) {
        const PairCase& c = cs[i++ % cs.size()];
        benchmark::DoNotOptimize(
            tuple_pair_half_plane(c.a0, c.a1, c.b0, c.b1, {c.va, c.vb, 5.0, 0.1, 0.5}));
    }
}
BENCHMARK(BM_TuplePairHalfPlane);

void BM_TupleMinkowskiOnly(benchmark::State& state) {
    const auto cs = pair_cases();
    size_t i = 0;
    TupleSum m;
    for (auto _ : state) {
        const PairCase& c = cs[i++ % cs.size()];
        tuple_minkowski_difference(c.b0, c.b1, c.a0, c.a1, m);
        benchmark::DoNotOptimize(m);
    }
}
BENCHMARK(BM_TupleMinkowskiOnly);

// As the simulation runs it: tuple hulls moved into the world frame once per agent per step
// (outside the timing), the pair kernel is the 2 x 2 sum and the VO.
struct HullCase {
    TupleHull a, b;
    Vec2 va, vb;
};

std::vector<HullCase> hull_cases() {
    std::vector<HullCase> hs;
    for (const PairCase& c : pair_cases()) {
        HullCase h;
        tuple_hull(c.a0, c.a1, h.a);
        tuple_hull(c.b0, c.b1, h.b);
        h.va = c.va;
        h.vb = c.vb;
        hs.push_back(h);
    }
    return hs;
}

void BM_TupleHullPairHalfPlane(benchmark::State& state) {
    const auto hs = hull_cases();
    size_t i = 0;
    for (auto _ : state) {
        const HullCase& h = hs[i++ % hs.size()];
        benchmark::DoNotOptimize(tuple_hull_pair_half_plane(h.a, h.b, {h.va, h.vb, 5.0, 0.1, 0.5}));
    }
}
BENCHMARK(BM_TupleHullPairHalfPlane);

void BM_TupleHullDifferenceOnly(benchmark::State& state) {
    const auto hs = hull_cases();
    size_t i = 0;
    TupleSum m;
    for (auto _ : state) {
        const HullCase& h = hs[i++ % hs.size()];
        tuple_hull_difference(h.b, h.a, m);
        benchmark::DoNotOptimize(m);
    }
}
BENCHMARK(BM_TupleHullDifferenceOnly);

void BM_EllipsePairHalfPlane(benchmark::State& state) {
    const auto cs = pair_cases();
    // A sedan-like and a van-like ellipse; the table is built once, outside the timing.
    const ErvoTable table(Ellipse{Vec2(0.1, 0), 2.6, 1.1, 0}, Ellipse{Vec2(0, 0), 3.0, 1.3, 0});
    CircleHull m;
    size_t i = 0;
    for (auto _ : state) {
        const PairCase& c = cs[i++ % cs.size()];
        table.lookup(Vec2::Zero(), c.ha, 0.5 * (c.b0.c + c.b1.c), c.hb, m);
        benchmark::DoNotOptimize(hull_half_plane(m.view(), {c.va, c.vb, 5.0, 0.1, 0.5}));
    }
}
BENCHMARK(BM_EllipsePairHalfPlane);

// Lines as a crowd produces them: each a VO half-plane of a disc neighbour around the agent.
void BM_Lp(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi), d(2.0, 10.0),
        vel(-1.3, 1.3);
    std::vector<std::vector<HalfPlane>> sets(64);
    for (auto& lines : sets) {
        const Vec2 va(vel(rng), vel(rng));
        for (int k = 0; k < n; ++k) {
            const double b = ang(rng);
            const Circle other{d(rng) * Vec2(std::cos(b), std::sin(b)), 0.5};
            lines.push_back(disc_pair_half_plane({Vec2::Zero(), 0.5}, other,
                                                 {va, Vec2(vel(rng), vel(rng)), 5.0, 0.1, 0.5}));
        }
    }
    LpScratch scratch;
    scratch.reserve(static_cast<size_t>(n));
    size_t i = 0, infeasible = 0, runs = 0;
    for (auto _ : state) {
        const auto& lines = sets[i++ % sets.size()];
        benchmark::DoNotOptimize(solve_velocity(lines, 0, 1.5, Vec2(1.3, 0.2), scratch));
        infeasible += !scratch.feasible;
        ++runs;
    }
    state.counters["infeasible_share"] = runs ? static_cast<double>(infeasible) / runs : 0.0;
}
BENCHMARK(BM_Lp)->Arg(10)->Arg(40)->Arg(100);

}  // namespace
}  // namespace matrvo
