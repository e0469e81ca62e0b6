// Planning plus interpolation at T = 1 ms against the machine time they plan, one thread:
//   build/bin/splinepost_bench_plan
// "realtime_factor" is machine time / computing time (the target is at least 1000). The stages
// alone: BM_Plan (fitted pieces planned per second), BM_SetpointStream (setpoints computed per
// second) and BM_SetpointsCsv (setpoints written as CSV per second, to memory).
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/export/setpoints_csv.h"
#include "core/interpolation/interpolator.h"
#include "core/pipeline/pipeline.h"
#include "tests/tools/program_generator.h"

#include <benchmark/benchmark.h>

namespace {

void planAndInterpolate(benchmark::State& state, const std::string& text)
{
    auto program = sp::gcode::readProgram(text, {});
    sp::pipeline::PipelineOptions o;
    auto fitted = sp::fitting::fitProgram(*program, o.machine, o.fitOptions());
    double machineTime = 0.0;
    std::size_t points = 0;
    for (auto _ : state) {
        auto plan = sp::planning::planPath(*fitted, o.machine, o.planOptions());
        const auto stats = sp::interpolation::interpolate(*plan, o.machine.period,
                                                          [](const sp::interpolation::Setpoint&) {});
        machineTime = plan->time;
        points = stats.points;
        benchmark::DoNotOptimize(points);
    }
    state.counters["machine_s"] = machineTime;
    state.counters["setpoints"] = static_cast<double>(points);
    state.counters["realtime_factor"] = benchmark::Counter(machineTime, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PlanInterpolateVase(benchmark::State& state)
{
    static const std::string text = sp::testgen::makeVaseProgram();
    planAndInterpolate(state, text);
}

void BM_PlanInterpolateRaster(benchmark::State& state)
{
    static const std::string text = sp::testgen::makeRasterProgram(100000);
    planAndInterpolate(state, text);
}

// The 100,000-segment raster (sp::testgen::makeRasterProgram), read and fitted once.
struct FittedRaster {
    sp::pipeline::PipelineOptions options;
    sp::gcode::Program program;
    sp::fitting::FittedPath path;
    FittedRaster()
    {
        program = std::move(sp::gcode::readProgram(sp::testgen::makeRasterProgram(100000), {})).value();
        path = std::move(sp::fitting::fitProgram(program, options.machine, options.fitOptions())).value();
    }
};
const FittedRaster& raster()
{
    static const FittedRaster r;
    return r;
}

void BM_Plan(benchmark::State& state)
{
    const FittedRaster& r = raster();
    std::size_t pieces = 0;
    for (auto _ : state) {
        auto plan = sp::planning::planPath(r.path, r.options.machine, r.options.planOptions());
        pieces = plan->pieces.size();
        benchmark::DoNotOptimize(pieces);
    }
    state.counters["pieces"] = static_cast<double>(pieces);
    state.counters["pieces/s"] =
        benchmark::Counter(static_cast<double>(pieces), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SetpointStream(benchmark::State& state)
{
    const FittedRaster& r = raster();
    const auto plan = sp::planning::planPath(r.path, r.options.machine, r.options.planOptions());
    std::size_t points = 0;
    for (auto _ : state) {
        sp::interpolation::SetpointStream stream(*plan, r.options.machine.period);
        sp::interpolation::Setpoint s;
        points = 0;
        while (stream.next(s))
            ++points;
        benchmark::DoNotOptimize(s);
    }
    state.counters["setpoints/s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SetpointsCsv(benchmark::State& state)
{
    const FittedRaster& r = raster();
    const auto plan = sp::planning::planPath(r.path, r.options.machine, r.options.planOptions());
    std::size_t points = 0, bytes = 0;
    for (auto _ : state) {
        bytes = 0;
        const auto written = sp::exporting::writeSetpointsCsv(*plan, r.options.machine.period, [&](std::string_view piece) {
            bytes += piece.size();
            return true;
        });
        points = written.stats.points;
    }
    state.counters["setpoints/s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["MB/s"] = benchmark::Counter(static_cast<double>(bytes) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK(BM_Plan)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SetpointStream)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SetpointsCsv)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlanInterpolateVase)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlanInterpolateRaster)->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
