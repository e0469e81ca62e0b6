// Throughput of reading and fitting a generated 1,000,000-segment program, and of reading a
// program with loops and calls, one thread.
//   build/bin/splinepost_bench
// prints lines/s (reader), points/s (fitter) and the peak memory of a read+fit run, measured
// in a child process so the benchmark's own buffers do not count.
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "tests/tools/program_generator.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

constexpr std::size_t kSegments = 1000000;

const std::string& programText()
{
    static const std::string text = sp::testgen::makeRasterProgram(kSegments);
    return text;
}

void BM_Read(benchmark::State& state)
{
    const std::string& text = programText();
    std::size_t lines = 0;
    for (auto _ : state) {
        // The reader takes the file's text by value (readProgramFile moves it in); copying it
        // here is the benchmark's cost, not the reader's.
        state.PauseTiming();
        std::string copy = text;
        state.ResumeTiming();
        auto p = sp::gcode::readProgram(std::move(copy), {});
        if (!p.ok())
            state.SkipWithError("read failed");
        lines = p->blocks.size();
        benchmark::DoNotOptimize(p->motions.data());
    }
    state.counters["lines/s"] =
        benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["MB/s"] = benchmark::Counter(static_cast<double>(text.size()) / 1e6,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

// A program with O-word control flow: a while loop of 100,000 passes, each calling a subroutine
// twice and evaluating parameters (1.4 million executed blocks, statements included).
void BM_ReadLoops(benchmark::State& state)
{
    const std::string text = sp::testgen::makeLoopProgram(100000);
    std::size_t executed = 0, motions = 0;
    for (auto _ : state) {
        auto p = sp::gcode::readProgram(text, {});
        if (!p.ok()) {
            state.SkipWithError("read failed");
            break;
        }
        executed = p->blocks.size();
        motions = p->motions.size();
        benchmark::DoNotOptimize(p->motions.data());
    }
    state.counters["executed blocks/s"] =
        benchmark::Counter(static_cast<double>(executed), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["moves/s"] =
        benchmark::Counter(static_cast<double>(motions), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Fit(benchmark::State& state)
{
    auto p = sp::gcode::readProgram(programText(), {});
    sp::fitting::FitOptions o;
    o.douglasPeuckerBaseline = false; // the baseline is for reports, not part of fitting
    std::size_t points = 0, elements = 0;
    for (auto _ : state) {
        auto f = sp::fitting::fitProgram(*p, sp::machine::MachineProfile{}, o);
        points = f->stats.points;
        elements = f->stats.pieces + f->stats.lines;
        benchmark::DoNotOptimize(f->segments.data());
    }
    state.counters["points/s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["elements"] = static_cast<double>(elements);
}

// Fitting a 2D engraving of 200,000 segments with arcs (argument 1) and splines only (0).
void BM_FitEngraving(benchmark::State& state)
{
    static const std::string text = sp::testgen::makeEngravingProgram(200000);
    auto p = sp::gcode::readProgram(text, {});
    sp::fitting::FitOptions o;
    o.douglasPeuckerBaseline = false;
    o.arcs = state.range(0) != 0;
    std::size_t points = 0, elements = 0;
    for (auto _ : state) {
        auto f = sp::fitting::fitProgram(*p, sp::machine::MachineProfile{}, o);
        points = f->stats.points;
        elements = f->stats.pieces + f->stats.lines + f->stats.arcs;
        benchmark::DoNotOptimize(f->segments.data());
    }
    state.counters["points/s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["elements"] = static_cast<double>(elements);
}

// Peak resident memory of one read + fit of the program file, in a fresh child process.
void BM_PeakMemory(benchmark::State& state)
{
    char path[] = "/tmp/splinepost_bench_XXXXXX";
    const int fd = mkstemp(path);
    const std::string& text = programText();
    if (fd < 0 || write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
        state.SkipWithError("cannot write temporary program");
        return;
    }
    close(fd);
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    double peakBytes = 0;
    for (auto _ : state) {
        const pid_t pid = fork();
        if (pid == 0) {
            auto p = sp::gcode::readProgramFile(path);
            sp::fitting::FitOptions o;
            o.douglasPeuckerBaseline = false;
            auto f = sp::fitting::fitProgram(*p, sp::machine::MachineProfile{}, o);
            _exit(f.ok() ? 0 : 1);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        rusage ru{};
        getrusage(RUSAGE_CHILDREN, &ru);
        peakBytes = static_cast<double>(ru.ru_maxrss) * 1024.0;
    }
    unlink(path);
    state.counters["peak_MB"] = peakBytes / 1e6;
    state.counters["bytes/line"] = peakBytes / static_cast<double>(lines);
}

} // namespace

BENCHMARK(BM_Read)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadLoops)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fit)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_FitEngraving)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PeakMemory)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
