// Kernels of paper Sec. 5-6: a tuple-pair Minkowski sum computed exactly (rotate both tuples,
// merge four circles) versus looked up in the precomputed table (find bin, rotate, translate),
// each with and without the VO half-plane on top; table construction; the width-table query and
// one `fit` heading decision.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/minkowski.hpp"
#include "steer/heading_fit.hpp"
#include "steer/minkowski_table.hpp"
#include "steer/velocity_obstacle.hpp"

namespace matrvo {
namespace {

// A car-like shape with `tuples` tuples along its axis.
Ctmat car(int tuples) {
    Ctmat m;
    for (int i = 0; i <= tuples; ++i) {
        const double x = -1.6 + 3.2 * i / tuples;
        m.circles.push_back({Vec2(x, 0.0), 0.9 - 0.05 * (i % 2)});
    }
    for (int i = 0; i < tuples; ++i) m.tuples.push_back({i, i + 1});
    return m;
}

struct Pose {
    Vec2 p;
    double h, cs, sn;
};

std::vector<Pose> random_poses(int n) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-6, 6), uh(-std::numbers::pi, std::numbers::pi);
    std::vector<Pose> out;
    for (int i = 0; i < n; ++i) {
        const double h = uh(rng);
        out.push_back({Vec2(u(rng), u(rng)), h, std::cos(h), std::sin(h)});
    }
    return out;
}

void BM_TupleSumExact(benchmark::State& state) {
    const Ctmat m = car(1);
    const auto poses = random_poses(1024);
    TupleSum out;
    std::size_t i = 0;
    for (auto _ : state) {
        const Pose& a = poses[i & 1023];
        const Pose& b = poses[(i + 1) & 1023];
        ++i;
        // What the exact method needs per pair when tuples are not yet in the world frame.
        const Circle a0{rotate(m.circles[0].c, a.cs, a.sn), m.circles[0].r};
        const Circle a1{rotate(m.circles[1].c, a.cs, a.sn), m.circles[1].r};
        const Circle b0{rotate(m.circles[0].c, b.cs, b.sn) + (b.p - a.p), m.circles[0].r};
        const Circle b1{rotate(m.circles[1].c, b.cs, b.sn) + (b.p - a.p), m.circles[1].r};
        tuple_minkowski_difference(b0, b1, a0, a1, out);
        benchmark::DoNotOptimize(out);
    }
}
BENCHMARK(BM_TupleSumExact);

void BM_TupleSumTable(benchmark::State& state) {
    MinkowskiTable table;
    table.add_shape(car(1));
    const auto poses = random_poses(1024);
    TableHull out;
    std::size_t i = 0;
    for (auto _ : state) {
        const Pose& a = poses[i & 1023];
        const Pose& b = poses[(i + 1) & 1023];
        ++i;
        table.lookup(0, a.h, a.cs, a.sn, 0, b.h, b.cs, b.sn, b.p - a.p, out);
        benchmark::DoNotOptimize(out);
    }
}
BENCHMARK(BM_TupleSumTable);

void BM_TuplePairHalfPlaneExact(benchmark::State& state) {
    const Ctmat m = car(1);
    const auto poses = random_poses(1024);
    // World-frame tuples once per agent, as the simulation does.
    std::vector<Circle> w0, w1;
    for (const Pose& p : poses) {
        w0.push_back({rotate(m.circles[0].c, p.cs, p.sn) + p.p, m.circles[0].r});
        w1.push_back({rotate(m.circles[1].c, p.cs, p.sn) + p.p, m.circles[1].r});
    }
    VoQuery q;
    q.v_a = Vec2(1.0, 0.2);
    q.v_b = Vec2(-0.8, 0.1);
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t a = i & 1023, b = (i + 1) & 1023;
        ++i;
        benchmark::DoNotOptimize(tuple_pair_half_plane(w0[a], w1[a], w0[b], w1[b], q));
    }
}
BENCHMARK(BM_TuplePairHalfPlaneExact);

void BM_TuplePairHalfPlaneTable(benchmark::State& state) {
    MinkowskiTable table;
    table.add_shape(car(1));
    const auto poses = random_poses(1024);
    VoQuery q;
    q.v_a = Vec2(1.0, 0.2);
    q.v_b = Vec2(-0.8, 0.1);
    TableHull m;
    std::size_t i = 0;
    for (auto _ : state) {
        const Pose& a = poses[i & 1023];
        const Pose& b = poses[(i + 1) & 1023];
        ++i;
        table.lookup(0, a.h, a.cs, a.sn, 0, b.h, b.cs, b.sn, b.p - a.p, m);
        benchmark::DoNotOptimize(hull_half_plane(m.view(), q));
    }
}
BENCHMARK(BM_TuplePairHalfPlaneTable);

void BM_TableBuild(benchmark::State& state) {
    const Ctmat m = car(static_cast<int>(state.range(0)));
    std::size_t bytes = 0;
    for (auto _ : state) {
        MinkowskiTable table;
        table.add_shape(m);
        bytes = table.memory_bytes();
        benchmark::DoNotOptimize(table);
    }
    state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_TableBuild)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_WidthFitRotation(benchmark::State& state) {
    const Ctmat m = car(3);
    const WidthTable w(m);
    std::size_t i = 0;
    for (auto _ : state) {
        const double psi = 0.001 * static_cast<double>(i++ % 6283);
        benchmark::DoNotOptimize(w.fit_rotation(psi, 2.0));
    }
}
BENCHMARK(BM_WidthFitRotation);

// One heading decision of a broadside car before a door with ten neighbour tuples around it.
void BM_HeadingFit(benchmark::State& state) {
    const Ctmat m = car(1);
    const WidthTable w(m);
    const std::vector<Circle> c0{m.circles[0]}, c1{m.circles[1]};
    std::vector<FitPiece> pieces{{{Vec2(3, 1.2), 0}, {Vec2(3, 10), 0}, Vec2::Zero()},
                                 {{Vec2(3, -10), 0}, {Vec2(3, -1.2), 0}, Vec2::Zero()}};
    for (int k = 0; k < 10; ++k) {
        const double a = 0.6 * k;
        const Vec2 c(6 * std::cos(a), 6 * std::sin(a));
        pieces.push_back({{c, 0.4}, {c + Vec2(1, 0), 0.4}, Vec2(-0.5, 0)});
    }
    FitAgent agent;
    agent.tuple_c0 = c0;
    agent.tuple_c1 = c1;
    agent.width = &w;
    agent.heading = agent.rest_heading = std::numbers::pi / 2;
    agent.velocity = Vec2(1.5, 0);
    HeadingFitScratch scratch;
    const HeadingFitParams params;
    for (auto _ : state) benchmark::DoNotOptimize(heading_fit(agent, pieces, 0.1, params, scratch));
}
BENCHMARK(BM_HeadingFit);

}  // namespace
}  // namespace matrvo
