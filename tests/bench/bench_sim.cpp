// Google Benchmark of the whole steering step: ring and lattice scenes per method and size,
// plus the neighbour grid alone (build + k-nearest queries) against a nanoflann k-d tree
// (docs/simulation.md explains the choice).
#include <benchmark/benchmark.h>

#include <nanoflann.hpp>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "matrvo/shape_library.hpp"
#include "matrvo/simulation.hpp"
#include "steer/neighbour_grid.hpp"

namespace matrvo {
namespace {

const std::vector<ShapePtr>& mixed_shapes() {
    static const std::vector<ShapePtr> shapes = [] {
        ShapeLibrary lib(std::string(MATRVO_ASSETS_DIR) + "/shapes");
        CtmatOptions opt;
        opt.max_tuples = 3;
        std::vector<ShapePtr> out;
        for (const char* n :
             {"sedan", "bicycle", "pedestrian", "wheelchair", "l_robot", "motorcycle"})
            out.push_back(lib.get(n, opt));
        return out;
    }();
    return shapes;
}

const std::vector<ShapePtr>& one_tuple_bus() {
    static const std::vector<ShapePtr> shapes = [] {
        ShapeLibrary lib(std::string(MATRVO_ASSETS_DIR) + "/shapes");
        CtmatOptions opt;
        opt.max_tuples = 1;
        return std::vector<ShapePtr>{lib.get("bus", opt)};
    }();
    return shapes;
}

// args: method, agents, threads, scene (0 ring, 1 lattice), shapes (0 mixed, 1 one-tuple bus)
void BM_SimulationStep(benchmark::State& state) {
    SimParams p;
    p.method = static_cast<Method>(state.range(0));
    p.threads = static_cast<int>(state.range(2));
    const int n = static_cast<int>(state.range(1));
    const auto& shapes = state.range(4) == 0 ? mixed_shapes() : one_tuple_bus();
    const auto defs = state.range(3) == 0 ? antipodal_ring(shapes, n) : lattice_crossing(shapes, n);
    Simulation sim(p);
    for (const auto& d : defs) sim.add_agent(d);
    sim.step(0.1);
    for (auto _ : state) sim.step(0.1);
    state.SetItemsProcessed(state.iterations() * n);
    state.SetLabel(std::string(method_name(p.method)) + (state.range(3) ? " lattice" : " ring"));
}
BENCHMARK(BM_SimulationStep)
    ->ArgsProduct({{0, 1, 2}, {1000, 10000}, {1}, {0, 1}, {0}})
    ->ArgsProduct({{0, 2}, {1000, 10000}, {1}, {1}, {1}})
    ->ArgsProduct({{0, 2}, {10000}, {2}, {1}, {0}})
    ->Unit(benchmark::kMillisecond);

struct Cloud {
    std::vector<Vec2> pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }
};

std::vector<Vec2> lattice_points(int n) {
    std::vector<Vec2> pts;
    for (const auto& d : lattice_crossing(mixed_shapes(), n)) pts.push_back(d.position);
    return pts;
}

void BM_NeighbourGrid(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const std::vector<Vec2> pts = lattice_points(n);
    const std::vector<double> radii(pts.size(), 2.3);
    NeighbourGrid grid;
    std::vector<Neighbour> out(10);
    for (auto _ : state) {
        grid.build(pts, radii);
        std::size_t total = 0;
        for (std::uint32_t i = 0; i < pts.size(); ++i) total += grid.query(i, 10.0, out);
        benchmark::DoNotOptimize(total);
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_NeighbourGrid)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_NanoflannKdTree(benchmark::State& state) {
    using Tree =
        nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2>;
    const int n = static_cast<int>(state.range(0));
    Cloud cloud{lattice_points(n)};
    std::vector<std::uint32_t> idx(11);
    std::vector<double> d2(11);
    for (auto _ : state) {
        Tree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        std::size_t total = 0;
        for (const Vec2& p : cloud.pts) {
            const double q[2] = {p.x(), p.y()};
            total += tree.knnSearch(q, 11, idx.data(), d2.data());
        }
        benchmark::DoNotOptimize(total);
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_NanoflannKdTree)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace matrvo
