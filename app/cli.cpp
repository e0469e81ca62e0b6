#include "app/cli.h"

#include "app/cli_args.h"

#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"
#include "core/export/dialect.h"
#include "core/export/fanuc_check.h"
#include "core/export/setpoints_csv.h"

#include "core/util/file_io.h"
#include "core/util/huge_pages.h"
#include "core/util/parallel.h"
#include "core/util/tolerances.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>
#include <sys/resource.h>
#include <unistd.h>

namespace sp::app {

namespace {

int exitCodeFor(util::ErrorCode code)
{
    switch (code) {
    case util::ErrorCode::BadInput: return kExitDataError;
    case util::ErrorCode::InputMissing: return kExitNoInput;
    case util::ErrorCode::OutputNotWritable: return kExitCantCreate;
    case util::ErrorCode::InvalidOptions: return kExitUsage;
    case util::ErrorCode::Cancelled: return kExitInternal;
    case util::ErrorCode::Internal: return kExitInternal;
    }
    return kExitInternal;
}

/// The error's located messages, one per line, and its summary when there is not exactly one.
std::string errorText(const util::Error& error)
{
    std::string text;
    for (const auto& d : error.diagnostics)
        text += d.format() + "\n";
    if (error.diagnostics.empty() || error.diagnostics.size() > 1)
        text += "splinepost: " + error.message + "\n";
    return text;
}

int reportError(const util::Error& error)
{
    std::fputs(errorText(error).c_str(), stderr);
    return exitCodeFor(error.code);
}

std::string withThousands(std::size_t n)
{
    std::string s = std::to_string(n);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
        s.insert(static_cast<std::size_t>(i), ",");
    return s;
}

/// A file the run writes, and what it is (for messages).
struct Written {
    const char* what;
    std::string path;
};

/// Refuses, before any work, a file the run writes that is one it reads or one it writes
/// already: nothing is overwritten while it is read, and no output replaces another. Devices,
/// FIFOs and `-` may be named more than once. 0 when none, else the usage exit code.
int refuseCollisions(const CliArgs& args, const std::vector<Written>& written)
{
    std::vector<std::string> read = args.inputs;
    if (!args.machineFile.empty())
        read.push_back(args.machineFile);
    if (!args.toolTableFile.empty())
        read.push_back(args.toolTableFile);
    for (std::size_t k = 0; k < written.size(); ++k) {
        const Written& w = written[k];
        if (w.path.empty() || (w.path != "-" && util::isStreamPath(w.path)))
            continue;
        for (const std::string& in : read)
            if (util::sameFile(w.path, in)) {
                std::fprintf(stderr, "splinepost: the %s %s is the input %s: refusing to overwrite it\n", w.what,
                             w.path.c_str(), in.c_str());
                return kExitUsage;
            }
        for (std::size_t j = 0; j < k; ++j)
            if (!written[j].path.empty() && (w.path == "-" ? written[j].path == "-" : util::sameFile(w.path, written[j].path))) {
                std::fprintf(stderr, "splinepost: the %s %s is the %s %s: each file is written once\n", w.what,
                             w.path.c_str(), written[j].what, written[j].path.c_str());
                return kExitUsage;
            }
    }
    return 0;
}

/// One input through the pipeline to its output and report. Messages are collected, not
/// printed, so that parallel batch runs print each file's lines together.
struct FileJob {
    std::string input, output, report; ///< output and report may be empty
};
struct FileOutcome {
    int exitCode = kExitOk;
    std::string out, err;  ///< stdout and stderr text
    std::string error;     ///< the failure, one line (batch report)
    nlohmann::json report; ///< the run report, when the run succeeded
};

/// A file of the run that could not be written: the run fails with exit 73.
bool cannotWrite(FileOutcome& o, const std::string& why)
{
    o.err += why + "\n";
    o.error = why;
    o.exitCode = kExitCantCreate;
    return false;
}

/// Runs the plan's setpoint stream into the output file as it is computed: a long program's
/// stream is never held whole. The stream's measure comes with it.
bool writeSetpoints(const FileJob& job, pipeline::PipelineResult& result, const pipeline::PipelineOptions& options,
                    FileOutcome& o, pipeline::OutputSummary& summary)
{
    util::AtomicFileWriter file;
    if (auto opened = file.open(job.output, job.input); !opened)
        return cannotWrite(o, opened.error().message);
    const auto t0 = std::chrono::steady_clock::now();
    const auto written = exporting::writeSetpointsCsv(result.plan, options.machine.period,
                                                      [&](std::string_view piece) { return file.write(piece); });
    auto committed = file.commit();
    if (!written.complete || !committed)
        return cannotWrite(o, committed ? job.output + ": error: write failed" : committed.error().message);
    result.setpointCheck = written.stats;
    result.checkSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary.bytes = file.bytes();
    return true;
}

/// Renders the other formats to text, warns about what the format could not hold, and
/// writes the text.
bool writeRendered(const FileJob& job, pipeline::PipelineResult& result, const pipeline::PipelineOptions& options,
                   pipeline::OutputFormat fmt, int precision, FileOutcome& o, pipeline::OutputSummary& summary)
{
    if (pipeline::isGcodeFormat(fmt)) {
        // The plan is summarised already (time, stops); a G-code export needs only the path,
        // so its pieces and arcs (about 70 bytes per input line) go before the text is made.
        result.plan.arcs = {};
        result.plan.pieces = {};
    }
    const pipeline::RenderedOutput rendered = pipeline::renderOutput(result, options, fmt, precision);
    summary.blocks = rendered.blocks;
    summary.zFallbackSplines = rendered.zFallbackSplines;
    summary.knotFallbackSplines = rendered.knotFallbackSplines;
    summary.splinesAsLines = rendered.splinesAsLines;
    summary.blocksBy = rendered.blocksBy;
    if (rendered.splinesAsLines > 0)
        o.err += "splinepost: warning: " + std::to_string(rendered.splinesAsLines) +
                 " splines read from the program are written as G1 blocks within half the "
                 "tolerance (the format has no curve for them)\n";
    if (rendered.zFallbackSplines > 0)
        o.err += "splinepost: warning: " + std::to_string(rendered.zFallbackSplines) +
                 " splines move in Z; LinuxCNC's G5.1 is XY only, so they keep their G1 blocks\n";
    if (auto written = util::writeFileAtomically(job.output, rendered.text, job.input); !written)
        return cannotWrite(o, written.error().message);
    summary.bytes = rendered.text.size();
    return true;
}

/// A duration as a machinist reads it: seconds, or h:mm:ss from an hour on.
std::string duration(double seconds)
{
    char text[64];
    if (seconds < 3600.0) {
        std::snprintf(text, sizeof text, "%.2f s", seconds);
    } else {
        const long whole = static_cast<long>(seconds);
        std::snprintf(text, sizeof text, "%ld:%02ld:%05.2f", whole / 3600, whole / 60 % 60,
                      seconds - static_cast<double>(whole - whole % 60));
    }
    return text;
}

/// What a G-code export is written as, in the dialect's words: "857 G5.1 + 4 G1 + 1 as written".
std::string writtenAs(const pipeline::OutputSummary& summary, pipeline::OutputFormat fmt)
{
    const auto& by = summary.blocksBy;
    std::string out;
    auto part = [&](std::size_t n, const char* what) {
        if (n == 0)
            return;
        out += (out.empty() ? "" : " + ") + withThousands(n) + " " + what;
    };
    part(by.spline, pipeline::isGcodeFormat(fmt) ? exporting::dialect(pipeline::dialectOf(fmt)).curveName : "");
    part(by.arc, "G2/G3");
    part(by.line, "G1");
    part(by.passthrough, "as written");
    return out.empty() ? "no motion" : out;
}

/// The summary lines of a run: the mesh stage (for meshes), then what was written (blocks in
/// and out, against Douglas–Peucker, as which elements, within what deviation) and the plan.
std::string summaryLines(const std::string& input, const pipeline::PipelineResult& result,
                         const CliArgs& args, const pipeline::OutputSummary& summary)
{
    const auto& ps = result.programStats;
    const auto& fs = result.path.stats;
    const std::string name = std::filesystem::path(input).filename().string();
    std::string out;
    char line[1024];
    if (result.meshRun) {
        const auto& m = *result.meshRun;
        std::snprintf(line, sizeof line,
                      "%s: %s triangles (%zu degenerate skipped) -> %s passes, %s tool positions (%s, %.3f s)\n",
                      name.c_str(), withThousands(m.mesh.triangles).c_str(), m.mesh.degenerateSkipped,
                      withThousands(m.passes).c_str(), withThousands(m.points).c_str(), m.cutter.c_str(),
                      m.toolpathSeconds);
        out += line;
    }
    const pipeline::PipelineOptions& options = args.options;
    std::string written;
    double deviation = fs.maxDeviation;
    if (summary.written && pipeline::isGcodeFormat(args.fmt)) {
        // The written program: its blocks, and how far it may be from the program.
        const pipeline::Compression c = pipeline::compression(result, summary.blocks, summary.bytes);
        char ratio[160];
        std::snprintf(ratio, sizeof ratio, " (%.2fx; Douglas-Peucker %.2fx): ", c.blockRatio(),
                      double(c.inputBlocks) / double(std::max<std::size_t>(1, c.douglasPeuckerBlocks)));
        written = withThousands(c.inputBlocks) + " motion blocks -> " + withThousands(c.outputBlocks) + ratio +
                  writtenAs(summary, args.fmt);
        // A bound: the fitted elements' deviation, lines (a polyline may stand for a run) within
        // the tolerance, and the rounding to the written decimals the fit left room for.
        const bool inch = result.program.units == gcode::Units::Inch;
        const double rounding = pipeline::exportAllowance(options.writtenDecimals(inch), inch);
        const auto& by = summary.blocksBy;
        deviation = by.line > 0 ? options.tolerance : by.spline + by.arc > 0 ? fs.maxDeviation + rounding : rounding;
    } else {
        const std::size_t elements = fs.pieces + fs.arcs + fs.lines;
        char ratio[64];
        std::snprintf(ratio, sizeof ratio, " (%.2fx)", elements ? double(ps.g01Segments) / double(elements) : 0.0);
        written = withThousands(ps.g01Segments) + " G01 segments -> " + withThousands(fs.pieces) + " spline spans + " +
                  withThousands(fs.arcs) + " arcs + " + withThousands(fs.lines) + " lines" + ratio;
    }
    std::snprintf(line, sizeof line, "%s: %s; deviation %s%.4f mm (tolerance %g mm); cycle time %s; %.3f s\n",
                  name.c_str(), written.c_str(), summary.written && pipeline::isGcodeFormat(args.fmt) ? "<= " : "",
                  deviation, options.tolerance, duration(pipeline::cycleTime(result)).c_str(),
                  pipeline::runSeconds(result));
    return out + line;
}

FileOutcome processFile(const FileJob& job, const CliArgs& args, const util::ProgressSink* progress,
                        bool clearProgress, bool measureMemory)
{
    FileOutcome o;
    auto result = pipeline::runPipeline(job.input, args.options, progress);
    if (clearProgress)
        std::fprintf(stderr, "\r\033[K");
    if (!result) {
        const util::Error& e = result.error();
        o.err = errorText(e);
        // The batch report's one line: the first located message, and how many more.
        o.error = e.diagnostics.empty() ? e.message : e.diagnostics.front().format();
        if (e.diagnostics.size() > 1)
            o.error += " (and " + std::to_string(e.diagnostics.size() - 1) + " more)";
        o.exitCode = exitCodeFor(result.error().code);
        return o;
    }
    for (const auto& w : result->program.warnings)
        o.err += w.format() + "\n";
    if (result->program.warningCount > result->program.warnings.size())
        o.err += "splinepost: " + std::to_string(result->program.warningCount - result->program.warnings.size()) +
                 " more warnings not shown\n";
    pipeline::OutputSummary summary;
    if (!job.output.empty()) {
        const bool ok = args.fmt == pipeline::OutputFormat::Setpoints
                            ? writeSetpoints(job, *result, args.options, o, summary)
                            : writeRendered(job, *result, args.options, args.fmt, args.precision, o, summary);
        if (!ok)
            return o;
        summary.written = true;
        summary.path = job.output;
        summary.format = pipeline::outputFormatName(args.fmt);
    }
    if (measureMemory) {
        struct rusage usage {};
        if (getrusage(RUSAGE_SELF, &usage) == 0)
            summary.peakRssBytes = static_cast<std::size_t>(usage.ru_maxrss) * 1024; // Linux: kB
        summary.heapHugePages = util::heapHugePagesAsked(std::getenv("GLIBC_TUNABLES")); // as the user started it
    }
    const std::string report = pipeline::makeReport(*result, args.options, &summary);
    o.report = nlohmann::json::parse(report);
    if (!job.report.empty()) {
        if (auto written = util::writeFileAtomically(job.report, report, job.input); !written) {
            cannotWrite(o, written.error().message);
            return o;
        }
    }
    if (!args.quiet)
        o.out += summaryLines(job.input, *result, args, summary);
    return o;
}

/// processFile(), with whatever it throws (memory running out while rendering or writing) as
/// this file's failure, exit 70: in a batch the other files go on.
FileOutcome processFileGuarded(const FileJob& job, const CliArgs& args, const util::ProgressSink* progress,
                               bool clearProgress, bool measureMemory)
{
    try {
        return processFile(job, args, progress, clearProgress, measureMemory);
    } catch (const std::exception& e) {
        FileOutcome o;
        o.error = job.input + ": " + (dynamic_cast<const std::bad_alloc*>(&e) != nullptr
                                          ? std::string("not enough memory for this run")
                                          : std::string("internal error: ") + e.what());
        o.err = "splinepost: " + o.error + "\n";
        o.exitCode = kExitInternal;
        return o;
    }
}

/// --verify: the two-sided distance between two programs' tool paths; 0 within, 1 not.
int runVerify(const CliArgs& args)
{
    if (const int code = refuseCollisions(args, {{"report", args.report}}); code != 0)
        return code;
    const double tol = args.options.tolerance;
    std::vector<gcode::Program> programs;
    for (const std::string& f : args.inputs) {
        // Read as the export was made: with the tool table, a compensated program's path is
        // the compensated one.
        auto p = gcode::readProgramFile(f, args.options.readOptions());
        if (!p)
            return reportError(p.error());
        programs.push_back(std::move(p).value());
    }
    const pipeline::VerifyResult v = pipeline::comparePaths(programs[0], programs[1], tol);
    // An exported program with G06.2 curves: the alarms a Fanuc control would raise on them.
    exporting::FanucCheck alarms;
    if (programs[1].text.find("G06.2") != std::string::npos)
        alarms = exporting::checkFanucProgram(programs[1].text, {});
    const bool ok = v.within(tol) && alarms.findings.empty();
    std::printf("verify: original to exported %s%.5f mm, exported to original %s%.5f mm: %s "
                "the tolerance %g mm\n",
                v.capped && v.aToB >= 8 * tol ? ">=" : "", v.aToB, v.capped && v.bToA >= 8 * tol ? ">=" : "", v.bToA,
                v.distancesWithin(tol) ? "within" : "NOT within", tol);
    // Where the farther direction is farthest: a line of that program, and the point.
    const bool aFarther = v.aToB >= v.bToA;
    const auto& far = aFarther ? v.farthestAtoB : v.farthestBtoA;
    if (v.maxDistance() > 0.0)
        std::printf("verify: farthest at line %u of %s (X%.4f Y%.4f Z%.4f mm)%s\n", far.line,
                    (aFarther ? args.inputs[0] : args.inputs[1]).c_str(), far.point.x(), far.point.y(),
                    far.point.z(), v.capped && v.maxDistance() >= 8 * tol ? ", 8 tolerances or more from the other" : "");
    if (!v.axisProblem.empty())
        std::printf("verify: %s\n", v.axisProblem.c_str());
    for (std::size_t i = 0; i < alarms.findings.size() && i < 10; ++i)
        std::printf("verify: %s:%zu: Fanuc alarm %s: %s\n", args.inputs[1].c_str(), alarms.findings[i].line,
                    alarms.findings[i].alarm.c_str(), alarms.findings[i].what.c_str());
    if (alarms.findings.size() > 10)
        std::printf("verify: %zu more Fanuc alarms\n", alarms.findings.size() - 10);
    if (!args.report.empty()) {
        nlohmann::json j;
        j["verify"] = {{"original", args.inputs[0]}, {"exported", args.inputs[1]},
                       {"tolerance_mm", tol}, {"original_to_exported_mm", v.aToB},
                       {"exported_to_original_mm", v.bToA}, {"capped", v.capped},
                       {"samples", v.samples}, {"axis_problem", v.axisProblem},
                       {"fanuc_curves", alarms.curves}, {"fanuc_alarms", alarms.findings.size()}, {"within", ok}};
        auto w = util::writeFileAtomically(args.report, j.dump(2) + "\n", args.inputs[0]);
        if (!w) {
            std::fprintf(stderr, "%s\n", w.error().message.c_str());
            return kExitCantCreate;
        }
    }
    return ok ? kExitOk : 1;
}

/// One input to its output and report, with progress on a terminal.
int runOne(const CliArgs& args)
{
    const bool tty = isatty(fileno(stderr)) != 0;
    util::ProgressSink progress;
    if (tty && !args.quiet)
        progress = [](std::string_view stage, double f) {
            std::fprintf(stderr, "\r%.*s %3d%%", static_cast<int>(stage.size()), stage.data(),
                         static_cast<int>(f * 100.0 + 0.5));
            std::fflush(stderr);
        };
    if (const int code = refuseCollisions(args, {{"output", args.output}, {"report", args.report}}); code != 0)
        return code;
    const FileJob job{args.inputs.front(), args.output, args.report};
    const FileOutcome outcome = processFileGuarded(job, args, &progress, tty && !args.quiet, true);
    std::fputs(outcome.err.c_str(), stderr);
    // Where the program or the report goes to standard output, the summary goes beside the
    // messages.
    std::fputs(outcome.out.c_str(), args.output == "-" || args.report == "-" ? stderr : stdout);
    return outcome.exitCode;
}

/// The batch's jobs: each input into the folder under its own name (stem-2, -3... when two
/// inputs share a stem).
std::vector<FileJob> batchJobs(const CliArgs& args)
{
    std::vector<FileJob> jobs;
    std::set<std::string> taken;
    const std::string suffix = pipeline::outputSuffix(args.fmt);
    for (const std::string& in : args.inputs) {
        const std::string stem = std::filesystem::path(in).stem().string();
        std::string name = stem + suffix;
        for (int k = 2; taken.count(name) != 0; ++k)
            name = stem + "-" + std::to_string(k) + suffix;
        taken.insert(name);
        jobs.push_back({in, (std::filesystem::path(args.outputDir) / name).string(), std::string()});
    }
    return jobs;
}

/// Runs the jobs on every core; each file's messages are printed together, in input order,
/// as soon as it and those before it are done.
std::vector<FileOutcome> runJobs(const std::vector<FileJob>& jobs, const CliArgs& args)
{
    std::vector<FileOutcome> outcomes(jobs.size());
    std::atomic<std::size_t> next{0};
    std::mutex printMutex;
    std::vector<char> done(jobs.size(), 0);
    std::size_t printed = 0;
    auto work = [&]() {
        for (;;) {
            const std::size_t k = next.fetch_add(1);
            if (k >= jobs.size())
                return;
            FileOutcome outcome = processFileGuarded(jobs[k], args, nullptr, false, false);
            std::lock_guard<std::mutex> lock(printMutex);
            outcomes[k] = std::move(outcome);
            done[k] = 1;
            while (printed < jobs.size() && done[printed]) {
                std::fputs(outcomes[printed].err.c_str(), stderr);
                std::fputs(outcomes[printed].out.c_str(), stdout);
                ++printed;
            }
            std::fflush(stdout);
        }
    };
    util::runOnThreads(util::threadCount(0, jobs.size()), work);
    return outcomes;
}

/// The batch report: every file with its exit code, output, report or error, and a summary.
nlohmann::json batchReport(const std::vector<FileJob>& jobs, const std::vector<FileOutcome>& outcomes,
                           const CliArgs& args, std::size_t failed)
{
    nlohmann::json files = nlohmann::json::array();
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        nlohmann::json entry = {{"input", jobs[k].input}, {"exit_code", outcomes[k].exitCode},
                                {"ok", outcomes[k].exitCode == kExitOk}};
        if (outcomes[k].exitCode == kExitOk)
            entry["output"] = jobs[k].output;
        if (!outcomes[k].report.is_null())
            entry["report"] = outcomes[k].report;
        if (!outcomes[k].error.empty())
            entry["error"] = outcomes[k].error;
        files.push_back(entry);
    }
    nlohmann::json j;
    j["splinepost_version"] = SPLINEPOST_VERSION;
    j["files"] = files;
    j["summary"] = {{"files", jobs.size()}, {"failed", failed}, {"output_dir", args.outputDir},
                    {"format", args.format}};
    return j;
}

/// Every input into the output folder; one failure fails that file only. The exit code is
/// that of the first file that failed.
int runBatch(const CliArgs& args)
{
    std::error_code ec;
    std::filesystem::create_directories(args.outputDir, ec);
    if (!std::filesystem::is_directory(args.outputDir, ec)) {
        std::fprintf(stderr, "splinepost: cannot create the output folder %s\n", args.outputDir.c_str());
        return kExitCantCreate;
    }
    const std::vector<FileJob> jobs = batchJobs(args);
    std::vector<Written> written;
    for (const FileJob& job : jobs)
        written.push_back({"output", job.output});
    written.push_back({"report", args.report});
    if (const int code = refuseCollisions(args, written); code != 0)
        return code;
    const std::vector<FileOutcome> outcomes = runJobs(jobs, args);
    int exitCode = kExitOk;
    std::string failed;
    std::size_t failures = 0;
    for (std::size_t k = 0; k < jobs.size(); ++k)
        if (outcomes[k].exitCode != kExitOk) {
            failed += (failed.empty() ? "" : ", ") + jobs[k].input;
            ++failures;
            if (exitCode == kExitOk)
                exitCode = outcomes[k].exitCode;
        }
    if (!args.report.empty()) {
        auto w = util::writeFileAtomically(args.report, batchReport(jobs, outcomes, args, failures).dump(2) + "\n");
        if (!w) {
            std::fprintf(stderr, "%s\n", w.error().message.c_str());
            return kExitCantCreate;
        }
    }
    if (failures > 0)
        std::fprintf(stderr, "splinepost: %zu of %zu files failed: %s\n", failures, jobs.size(), failed.c_str());
    else if (!args.quiet)
        std::printf("splinepost: %zu files written to %s\n", jobs.size(), args.outputDir.c_str());
    return exitCode;
}

} // namespace

int runCli()
{
    util::removeTemporariesOnSignals();
    CliArgs args;
    if (const int code = parseArguments(args); code >= 0)
        return code;
    switch (args.mode) {
    case CliMode::Help: std::fputs(args.helpText.c_str(), stdout); return kExitOk;
    case CliMode::Version: std::printf("splinepost %s\n", SPLINEPOST_VERSION); return kExitOk;
    case CliMode::Verify: return runVerify(args);
    case CliMode::One: return runOne(args);
    case CliMode::Batch: return runBatch(args);
    }
    return kExitInternal;
}

} // namespace sp::app
