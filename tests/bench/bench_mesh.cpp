// Drop-cutter throughput on a generated 100,000-triangle relief:
//   build/bin/splinepost_bench_mesh
// BM_DropQueries: one thread, "positions_per_s" single drop-cutter queries at random points.
// BM_RasterToolpath: the whole raster (both cores), "positions_per_s" counts every query the
// adaptive sampling makes; "points" is what the program keeps.
#include "core/mesh/drop_cutter.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/raster.h"
#include "tests/tools/mesh_generator.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

const sp::mesh::TriangleMesh& relief()
{
    // 224 × 224 cells × 2 = 100,352 triangles over 100 × 100 mm, waves up to ±6 mm.
    static const sp::mesh::TriangleMesh m = sp::mesh::makeMesh(sp::testgen::heightField(
        [](double x, double y) {
            return 3.0 * std::sin(0.21 * x) * std::cos(0.17 * y) + 2.0 * std::sin(0.05 * x * y / 10.0) +
                   std::cos(0.9 * x + 0.3 * y);
        },
        0, 100, 0, 100, 224, 224));
    return m;
}

void BM_DropQueries(benchmark::State& state)
{
    const sp::mesh::DropCutter dc(relief(), sp::mesh::Cutter{sp::mesh::CutterShape::Ball, 3.0});
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    std::size_t n = 0;
    for (auto _ : state) {
        for (int i = 0; i < 10000; ++i)
            benchmark::DoNotOptimize(dc.drop(u(rng), u(rng), -100.0).z);
        n += 10000;
    }
    state.counters["triangles"] = static_cast<double>(relief().triangles.size());
    state.counters["positions_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}

void BM_RasterToolpath(benchmark::State& state)
{
    sp::mesh::RasterOptions o;
    o.cutter = {sp::mesh::CutterShape::Ball, 3.0};
    o.stepOver = 0.5;
    std::size_t queries = 0, points = 0;
    for (auto _ : state) {
        auto tp = sp::mesh::rasterToolpath(relief(), o);
        queries += tp->queries;
        points = tp->points;
    }
    state.counters["points"] = static_cast<double>(points);
    state.counters["positions_per_s"] = benchmark::Counter(static_cast<double>(queries), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_DropQueries)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RasterToolpath)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

BENCHMARK_MAIN();
