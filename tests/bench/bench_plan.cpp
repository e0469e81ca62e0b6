// Planning plus interpolation at T = 1 ms against the machine time they plan, one thread:
//   build/bin/splinepost_bench_plan
// "realtime_factor" is machine time / computing time (the target is at least 1000).
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/interpolation/interpolator.h"
#include "core/pipeline/pipeline.h"
#include "tests/tools/program_generator.h"

#include <benchmark/benchmark.h>

namespace {

void planAndInterpolate(benchmark::State& state, const std::string& text)
{
    auto program = sp::gcode::readProgram(text, {});
    sp::pipeline::PipelineOptions o;
    auto fitted = sp::fitting::fitProgram(*program, o.fitOptions());
    double machineTime = 0.0;
    std::size_t points = 0;
    for (auto _ : state) {
        auto plan = sp::planning::planPath(*program, *fitted, o.planOptions());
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

} // namespace

BENCHMARK(BM_PlanInterpolateVase)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlanInterpolateRaster)->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
