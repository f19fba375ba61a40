// CTMAT construction time per hand shape and per shipped outline (default options, and capped
// at two tuples), plus the proxies.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../shape/test_ctmat_shapes.hpp"
#include "matrvo/ctmat_builder.hpp"
#include "matrvo/shape_file.hpp"
#include "shape/proxies.hpp"

namespace {

using namespace matrvo;

void run_build(benchmark::State& state, Polygon poly, int max_tuples) {
    CtmatOptions o;
    o.max_tuples = max_tuples;
    std::size_t tuples = 0;
    for (auto _ : state) {
        const Ctmat ct = build_ctmat(poly, o);
        tuples = ct.tuples.size();
        benchmark::DoNotOptimize(ct.circles.data());
    }
    state.counters["tuples"] = static_cast<double>(tuples);
}

void run_proxies(benchmark::State& state, Polygon poly) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(min_enclosing_disc(poly));
        benchmark::DoNotOptimize(min_enclosing_ellipse(poly));
    }
}

const bool registered = [] {
    std::vector<std::pair<std::string, Polygon>> shapes = testshapes::hand_shapes();
    const std::filesystem::path dir = std::filesystem::path(MATRVO_ASSETS_DIR) / "shapes";
    if (std::filesystem::is_directory(dir)) {
        std::vector<std::filesystem::path> files;
        for (const auto& e : std::filesystem::directory_iterator(dir))
            if (e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            const ShapeDef def = load_shape_file(f);
            shapes.emplace_back("shipped/" + def.name, def.vertices);
        }
    }
    for (const auto& [name, poly] : shapes) {
        benchmark::RegisterBenchmark(("BM_CtmatBuild/" + name).c_str(), run_build, poly, 0)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_CtmatBuildMax2/" + name).c_str(), run_build, poly, 2)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_Proxies/" + name).c_str(), run_proxies, poly)
            ->Unit(benchmark::kMicrosecond);
    }
    return true;
}();

}  // namespace
