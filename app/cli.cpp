#include "app/cli.h"

#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"
#include "core/export/setpoints_csv.h"

#include "core/util/file_io.h"
#include "core/util/parallel.h"
#include "core/util/tolerances.h"

#include <nlohmann/json.hpp>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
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

int usageError(const std::string& message)
{
    std::fprintf(stderr, "splinepost: %s\nTry 'splinepost --help' for more information.\n",
                 message.c_str());
    return kExitUsage;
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

bool parseNumber(const QString& text, double& out)
{
    bool ok = false;
    out = text.toDouble(&ok);
    return ok && std::isfinite(out);
}

std::string withThousands(std::size_t n)
{
    std::string s = std::to_string(n);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
        s.insert(static_cast<std::size_t>(i), ",");
    return s;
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

FileOutcome processFile(const FileJob& job, const pipeline::PipelineOptions& options, pipeline::OutputFormat fmt,
                        int precision, bool quiet, const util::ProgressSink* progress, bool clearProgress,
                        bool measureMemory)
{
    FileOutcome o;
    auto result = pipeline::runPipeline(job.input, options, progress);
    if (clearProgress)
        std::fprintf(stderr, "\r\033[K");
    if (!result) {
        o.err = errorText(result.error());
        o.error = result.error().message;
        o.exitCode = exitCodeFor(result.error().code);
        return o;
    }
    for (const auto& w : result->program.warnings)
        o.err += w.format() + "\n";
    if (result->program.warningCount > result->program.warnings.size())
        o.err += "splinepost: " + std::to_string(result->program.warningCount - result->program.warnings.size()) +
                 " more warnings not shown\n";
    auto write = [&](const std::string& path, const std::string& text) {
        auto written = util::writeFileAtomically(path, text, job.input);
        if (!written) {
            o.err += written.error().message + "\n";
            o.error = written.error().message;
            o.exitCode = kExitCantCreate;
        }
        return written.ok();
    };
    pipeline::OutputSummary outSummary;
    if (!job.output.empty() && fmt == pipeline::OutputFormat::Setpoints) {
        // Streamed to the file as it is computed: a long program's stream is never held whole.
        util::AtomicFileWriter file;
        auto opened = file.open(job.output, job.input);
        if (!opened) {
            o.err += opened.error().message + "\n";
            o.error = opened.error().message;
            o.exitCode = kExitCantCreate;
            return o;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto written = exporting::writeSetpointsCsv(result->plan, options.machine.period,
                                                          [&](std::string_view piece) { return file.write(piece); });
        auto committed = file.commit();
        if (!written.complete || !committed) {
            const std::string why = committed ? job.output + ": error: write failed" : committed.error().message;
            o.err += why + "\n";
            o.error = why;
            o.exitCode = kExitCantCreate;
            return o;
        }
        // The stream was run: its measure comes with it.
        result->setpointCheck = written.stats;
        result->checkSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        outSummary.written = true;
        outSummary.path = job.output;
        outSummary.format = pipeline::outputFormatName(fmt);
        outSummary.bytes = file.bytes();
    } else if (!job.output.empty()) {
        if (pipeline::isGcodeFormat(fmt)) {
            // The plan is summarised already (time, stops); a G-code export needs only the path,
            // so its pieces and arcs (about 70 bytes per input line) go before the text is made.
            result->plan.arcs = {};
            result->plan.pieces = {};
        }
        const pipeline::RenderedOutput rendered = pipeline::renderOutput(*result, options, fmt, precision);
        outSummary.blocks = rendered.blocks;
        outSummary.zFallbackSplines = rendered.zFallbackSplines;
        outSummary.knotFallbackSplines = rendered.knotFallbackSplines;
        outSummary.splinesAsLines = rendered.splinesAsLines;
        outSummary.blocksBy = rendered.blocksBy;
        if (rendered.splinesAsLines > 0)
            o.err += "splinepost: warning: " + std::to_string(rendered.splinesAsLines) +
                     " splines read from the program are written as G1 blocks within half the "
                     "tolerance (the format has no curve for them)\n";
        if (rendered.zFallbackSplines > 0)
            o.err += "splinepost: warning: " + std::to_string(rendered.zFallbackSplines) +
                     " splines move in Z; LinuxCNC's G5.1 is XY only, so they keep their G1 blocks\n";
        if (!write(job.output, rendered.text))
            return o;
        outSummary.written = true;
        outSummary.path = job.output;
        outSummary.format = pipeline::outputFormatName(fmt);
        outSummary.bytes = rendered.text.size();
    }
    if (measureMemory) {
        struct rusage usage {};
        if (getrusage(RUSAGE_SELF, &usage) == 0)
            outSummary.peakRssBytes = static_cast<std::size_t>(usage.ru_maxrss) * 1024; // Linux: kB
    }
    const std::string report = pipeline::makeReport(*result, options, &outSummary);
    o.report = nlohmann::json::parse(report);
    if (!job.report.empty() && !write(job.report, report))
        return o;
    if (!quiet) {
        const auto& ps = result->programStats;
        const auto& fs = result->path.stats;
        const std::string name = std::filesystem::path(job.input).filename().string();
        char line[1024];
        if (result->meshRun) {
            const auto& m = *result->meshRun;
            std::snprintf(line, sizeof line,
                          "%s: %s triangles (%zu degenerate skipped) -> %s passes, %s tool positions (%s, %.3f s)\n",
                          name.c_str(), withThousands(m.mesh.triangles).c_str(), m.mesh.degenerateSkipped,
                          withThousands(m.passes).c_str(), withThousands(m.points).c_str(), m.cutter.c_str(),
                          m.toolpathSeconds);
            o.out += line;
        }
        std::snprintf(line, sizeof line,
                      "%s: %s G01 segments -> %s splines (%s pieces) + %s arcs + %s lines; "
                      "compression %.2f (pieces %.2f); max deviation %.4f mm <= %.4g mm; "
                      "cycle time %.2f s; %.3f s\n",
                      name.c_str(), withThousands(ps.g01Segments).c_str(), withThousands(fs.splines).c_str(),
                      withThousands(fs.pieces).c_str(), withThousands(fs.arcs).c_str(),
                      withThousands(fs.lines).c_str(),
                      fs.splines ? static_cast<double>(ps.g01Segments) / fs.splines : 0.0,
                      fs.pieces ? static_cast<double>(ps.g01Segments) / fs.pieces : 0.0, fs.maxDeviation,
                      options.tolerance, pipeline::cycleTime(*result),
                      pipeline::runSeconds(*result));
        o.out += line;
    }
    return o;
}

} // namespace

int runCli()
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "SplinePost fits CNC G01 programs with quadratic B-splines within a tolerance.\n"
        "Batch use: splinepost --cli INPUT -o OUTPUT --format json [options]\n"
        "       or: splinepost --cli INPUT... -O DIR [--report FILE] [options]\n\n"
        "Exit status: 0 ok, 64 usage error, 65 bad input data, 66 input missing or\n"
        "unreadable, 70 internal error, 73 output not writable. With -O DIR: 0 when every\n"
        "file succeeded, else the status of the first file that failed."));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption cliOption(QStringLiteral("cli"), QStringLiteral("Run headless (batch)."));
    const QCommandLineOption outputOption({QStringLiteral("o"), QStringLiteral("output")},
                                          QStringLiteral("Write the result to FILE."),
                                          QStringLiteral("FILE"));
    const QCommandLineOption formatOption(
        QStringLiteral("format"),
        QStringLiteral("Output format: fanuc (G06.2 NURBS), linuxcnc (G5.1), g01 (normalised "
                       "G01), json (path JSON with the planned speed) or setpoints (CSV "
                       "t,x,y,z,speed,ax,ay,az, one row per period). Default: json."),
        QStringLiteral("FORMAT"), QStringLiteral("json"));
    const QCommandLineOption toleranceOption(
        QStringLiteral("tolerance"),
        QStringLiteral("Two-sided fitting tolerance in mm. Default: 0.01."), QStringLiteral("MM"),
        QStringLiteral("0.01"));
    const QCommandLineOption reportOption(QStringLiteral("report"),
                                          QStringLiteral("Write a JSON run report to FILE."),
                                          QStringLiteral("FILE"));
    const QCommandLineOption machineOption(
        QStringLiteral("machine"), QStringLiteral("Machine profile JSON (see README)."),
        QStringLiteral("FILE"));
    const QCommandLineOption accOption(
        QStringLiteral("acc"),
        QStringLiteral("Axis acceleration bounds in mm/s^2. Default: 3000,3000,1000."),
        QStringLiteral("AX,AY,AZ"));
    const QCommandLineOption feedOption(QStringLiteral("feed"),
                                        QStringLiteral("Maximum feed in mm/min. Default: 6000."),
                                        QStringLiteral("F"));
    const QCommandLineOption alphaOption(
        QStringLiteral("alpha"), QStringLiteral("Curvature breaking coefficient (eq. 2). Default: 4."),
        QStringLiteral("A"));
    const QCommandLineOption breakOption(
        QStringLiteral("break-length"),
        QStringLiteral("G01 segments longer than this stay lines, in mm. Default: 5."),
        QStringLiteral("MM"));
    const QCommandLineOption methodOption(
        QStringLiteral("method"),
        QStringLiteral("Fitting method: approximate (least-squares span chain, default) or paper "
                       "(Algorithm 1 feature points and B-spline interpolation)."),
        QStringLiteral("METHOD"), QStringLiteral("approximate"));
    const QCommandLineOption blendOption(
        QStringLiteral("corner-blend"),
        QStringLiteral("Blend corners within the corner tolerance so the tool need not stop there "
                       "(on, default), or stop at every corner as the paper does (off)."),
        QStringLiteral("on|off"), QStringLiteral("on"));
    const QCommandLineOption arcsOption(
        QStringLiteral("arcs"),
        QStringLiteral("Fit runs at constant Z by circular arcs and lines too, and keep them where "
                       "they make fewer elements than splines (on, default), or splines only (off)."),
        QStringLiteral("on|off"), QStringLiteral("on"));
    const QCommandLineOption cornerTolOption(
        QStringLiteral("corner-tolerance"),
        QStringLiteral("Largest deviation of a corner blend in mm, at most the tolerance. Default: "
                       "the tolerance."),
        QStringLiteral("MM"));
    const QCommandLineOption periodOption(
        QStringLiteral("period"), QStringLiteral("Interpolation sampling period in ms. Default: 1."),
        QStringLiteral("MS"));
    const QCommandLineOption chordOption(
        QStringLiteral("chord-error"),
        QStringLiteral("Interpolation chord tolerance in mm; 0 turns that bound off. Default: 0.001."),
        QStringLiteral("MM"));
    const QCommandLineOption ignoreFeedOption(
        QStringLiteral("ignore-program-feed"),
        QStringLiteral("Plan every cutting move at the machine's maximum feed (for programs whose "
                       "F words are placeholders)."));
    const QCommandLineOption optimizeOption(
        QStringLiteral("optimize"),
        QStringLiteral("G-code output: blocks (default) writes each fitted run as the fit or as its "
                       "Douglas-Peucker polyline, whichever has fewer blocks; time writes the fit "
                       "everywhere (its blended curves plan fastest)."),
        QStringLiteral("blocks|time"), QStringLiteral("blocks"));
    const QCommandLineOption checkSetpointsOption(
        QStringLiteral("check-setpoints"),
        QStringLiteral("Run the setpoint stream and measure it against the bounds (the report's "
                       "plan.setpoint_check). The cycle time comes from the plan either way."));
    const QCommandLineOption precisionOption(
        QStringLiteral("precision"),
        QStringLiteral("Decimals of G-code output. Default: 4 in mm programs, 5 in inch."),
        QStringLiteral("N"));
    const QCommandLineOption verifyOption(
        QStringLiteral("verify"),
        QStringLiteral("splinepost --cli --verify ORIGINAL EXPORTED [--tolerance MM]: measure the "
                       "two-sided distance between the two programs' tool paths; exit 0 when "
                       "within the tolerance, 1 when not."));
    const QCommandLineOption outputDirOption(
        {QStringLiteral("O"), QStringLiteral("output-dir")},
        QStringLiteral("Batch: write each INPUT's output into DIR (INPUT may be several files, run "
                       "on every core; --report then lists every file)."),
        QStringLiteral("DIR"));
    const QCommandLineOption quietOption({QStringLiteral("q"), QStringLiteral("quiet")},
                                         QStringLiteral("No summary line, no progress."));
    // Mesh inputs (STL, OBJ, PLY, OFF, ...): the raster finishing toolpath.
    const QCommandLineOption toolOption(
        QStringLiteral("tool"),
        QStringLiteral("Mesh input: cutter ball:R or flat:R, R the radius in mm. Default: ball:3."),
        QStringLiteral("SHAPE:R"));
    const QCommandLineOption stepoverOption(
        QStringLiteral("stepover"), QStringLiteral("Mesh input: distance between passes in mm. Default: 0.5."),
        QStringLiteral("MM"));
    const QCommandLineOption directionOption(
        QStringLiteral("direction"),
        QStringLiteral("Mesh input: passes along x, y or at an angle in degrees from X. Default: x."),
        QStringLiteral("x|y|DEG"));
    const QCommandLineOption patternOption(
        QStringLiteral("pattern"),
        QStringLiteral("Mesh input: zigzag (linked passes) or oneway (retract between passes). "
                       "Default: zigzag."),
        QStringLiteral("PATTERN"));
    const QCommandLineOption meshScaleOption(
        QStringLiteral("mesh-scale"), QStringLiteral("Mesh input: model units to mm. Default: 1."),
        QStringLiteral("S"));
    const QCommandLineOption yUpOption(QStringLiteral("y-up"),
                                       QStringLiteral("Mesh input: the model is Y-up; turn it Z-up."));
    const QCommandLineOption marginOption(
        QStringLiteral("margin"),
        QStringLiteral("Mesh input: passes extend this far beyond the part, in mm. Default: the tool radius."),
        QStringLiteral("MM"));
    const QCommandLineOption safeOption(
        QStringLiteral("safe-height"),
        QStringLiteral("Mesh input: retract height above the part's top, in mm. Default: 5."),
        QStringLiteral("MM"));
    const QCommandLineOption meshTolOption(
        QStringLiteral("toolpath-tolerance"),
        QStringLiteral("Mesh input: chord tolerance of the G01 toolpath, in mm. Default: 0.002."),
        QStringLiteral("MM"));
    const QCommandLineOption sampleStepOption(
        QStringLiteral("sample-step"),
        QStringLiteral("Mesh input: initial drop-cutter step along a pass, in mm. Default: 0.1."),
        QStringLiteral("MM"));
    const QCommandLineOption cutFeedOption(
        QStringLiteral("cut-feed"),
        QStringLiteral("Mesh input: programmed cutting feed in mm/min. Default: the machine's maximum feed."),
        QStringLiteral("F"));
    const QCommandLineOption plungeOption(
        QStringLiteral("plunge-feed"),
        QStringLiteral("Mesh input: plunge feed in mm/min. Default: a third of the cutting feed."),
        QStringLiteral("F"));
    const QCommandLineOption spindleOption(
        QStringLiteral("spindle"), QStringLiteral("Mesh input: spindle speed in rpm; 0 writes none. Default: 10000."),
        QStringLiteral("RPM"));
    parser.addOptions({cliOption, outputOption, formatOption, toleranceOption, reportOption,
                       machineOption, accOption, feedOption, alphaOption, breakOption, methodOption, blendOption, arcsOption, cornerTolOption, periodOption, chordOption,
                       ignoreFeedOption, optimizeOption, checkSetpointsOption, precisionOption, verifyOption, quietOption, outputDirOption, toolOption,
                       stepoverOption, directionOption, patternOption, meshScaleOption, yUpOption,
                       marginOption, safeOption, meshTolOption, sampleStepOption, cutFeedOption,
                       plungeOption, spindleOption});
    parser.addPositionalArgument(QStringLiteral("INPUT"),
                                 QStringLiteral("G-code program, or mesh (STL, OBJ, PLY, OFF, ...) to "
                                                "make a raster finishing toolpath from."));

    if (!parser.parse(QCoreApplication::arguments()))
        return usageError(parser.errorText().toStdString());
    if (parser.isSet(helpOption)) {
        std::fputs(parser.helpText().toUtf8().constData(), stdout);
        return kExitOk;
    }
    if (parser.isSet(versionOption)) {
        std::printf("splinepost %s\n", SPLINEPOST_VERSION);
        return kExitOk;
    }
    const QStringList inputs = parser.positionalArguments();
    if (parser.isSet(verifyOption)) {
        if (inputs.size() != 2)
            return usageError("--verify needs ORIGINAL and EXPORTED");
        double tol = 0.0;
        if (!parseNumber(parser.value(toleranceOption), tol) || !(tol > 0.0))
            return usageError("--tolerance needs a positive number of mm");
        std::vector<gcode::Program> programs;
        for (const QString& f : inputs) {
            auto p = gcode::readProgramFile(f.toStdString());
            if (!p)
                return reportError(p.error());
            programs.push_back(std::move(p).value());
        }
        const pipeline::VerifyResult v = pipeline::comparePaths(programs[0], programs[1], tol);
        const bool ok = !(v.maxDistance() > tol);
        std::printf("verify: original to exported %s%.5f mm, exported to original %s%.5f mm: %s "
                    "the tolerance %g mm\n",
                    v.capped && v.aToB >= 8 * tol ? ">=" : "", v.aToB,
                    v.capped && v.bToA >= 8 * tol ? ">=" : "", v.bToA, ok ? "within" : "NOT within", tol);
        if (parser.isSet(reportOption)) {
            nlohmann::json j;
            j["verify"] = {{"original", inputs[0].toStdString()}, {"exported", inputs[1].toStdString()},
                           {"tolerance_mm", tol}, {"original_to_exported_mm", v.aToB},
                           {"exported_to_original_mm", v.bToA}, {"capped", v.capped},
                           {"samples", v.samples}, {"within", ok}};
            auto w = util::writeFileAtomically(parser.value(reportOption).toStdString(), j.dump(2) + "\n",
                                              inputs[0].toStdString());
            if (!w) {
                std::fprintf(stderr, "%s\n", w.error().message.c_str());
                return kExitCantCreate;
            }
        }
        return ok ? kExitOk : 1;
    }
    const bool batch = parser.isSet(outputDirOption);
    if (inputs.isEmpty())
        return usageError("missing INPUT");
    if (!batch && inputs.size() != 1)
        return usageError("several INPUTs need an output folder: -O DIR");
    if (batch && parser.isSet(outputOption))
        return usageError("-o names one output; with -O DIR each input gets its own");
    const std::string format = parser.value(formatOption).toStdString();
    const bool gcodeFormat = format == "fanuc" || format == "linuxcnc" || format == "g01";
    if (format != "json" && format != "setpoints" && !gcodeFormat)
        return usageError("unknown --format '" + format + "' (fanuc, linuxcnc, g01, json or setpoints)");
    int precision = -1;
    if (parser.isSet(precisionOption)) {
        bool ok = false;
        precision = parser.value(precisionOption).toInt(&ok);
        if (!ok || precision < 0 || precision > 9)
            return usageError("--precision needs a number of decimals from 0 to 9");
    }
    if (!parser.isSet(outputOption) && !parser.isSet(reportOption) && !batch)
        return usageError("nothing to write: give -o OUTPUT and/or --report FILE");

    pipeline::PipelineOptions options;
    if (parser.isSet(machineOption)) {
        auto profile = planning::readMachineProfile(parser.value(machineOption).toStdString());
        if (!profile) {
            const auto& e = profile.error();
            if (e.diagnostics.empty())
                std::fprintf(stderr, "%s\n", e.message.c_str());
            for (const auto& d : e.diagnostics)
                std::fprintf(stderr, "%s\n", d.format().c_str());
            return e.code == util::ErrorCode::InputMissing ? kExitNoInput : kExitUsage;
        }
        options.machine = *profile;
    }
    const QString method = parser.value(methodOption);
    if (method == QLatin1String("paper"))
        options.fitMethod = fitting::FitMethod::Paper;
    else if (method != QLatin1String("approximate"))
        return usageError("unknown --method '" + method.toStdString() + "' (approximate or paper)");
    if (!parseNumber(parser.value(toleranceOption), options.tolerance))
        return usageError("--tolerance needs a number of mm");
    auto onOff = [&](const QCommandLineOption& o, bool& value) {
        const QString v = parser.value(o);
        if (v != QLatin1String("on") && v != QLatin1String("off"))
            return false;
        value = v == QLatin1String("on");
        return true;
    };
    if (!onOff(blendOption, options.cornerBlend))
        return usageError("--corner-blend needs on or off");
    if (!onOff(arcsOption, options.arcs))
        return usageError("--arcs needs on or off");
    if (parser.isSet(cornerTolOption) &&
        !parseNumber(parser.value(cornerTolOption), options.cornerTolerance))
        return usageError("--corner-tolerance needs a number of mm");
    if (parser.isSet(accOption)) {
        const QStringList parts = parser.value(accOption).split(QLatin1Char(','));
        if (parts.size() != 3)
            return usageError("--acc needs three numbers AX,AY,AZ in mm/s^2");
        for (int i = 0; i < 3; ++i)
            if (!parseNumber(parts[i], options.machine.acceleration[i]))
                return usageError("--acc needs three numbers AX,AY,AZ in mm/s^2");
    }
    if (parser.isSet(feedOption)) {
        double f = 0.0;
        if (!parseNumber(parser.value(feedOption), f))
            return usageError("--feed needs a number of mm/min");
        options.machine.maxFeed = f / util::kSecondsPerMinute;
    }
    if (parser.isSet(periodOption)) {
        double ms = 0.0;
        if (!parseNumber(parser.value(periodOption), ms))
            return usageError("--period needs a number of ms");
        options.machine.period = ms * 1e-3;
    }
    if (parser.isSet(chordOption) &&
        !parseNumber(parser.value(chordOption), options.machine.chordError))
        return usageError("--chord-error needs a number of mm");
    options.ignoreProgramFeed = parser.isSet(ignoreFeedOption);
    options.checkSetpoints = parser.isSet(checkSetpointsOption);
    {
        const QString o = parser.value(optimizeOption);
        if (o == QLatin1String("time"))
            options.optimize = pipeline::Optimize::Time;
        else if (o != QLatin1String("blocks"))
            return usageError("unknown --optimize '" + o.toStdString() + "' (blocks or time)");
    }
    if (parser.isSet(alphaOption) && !parseNumber(parser.value(alphaOption), options.machine.alpha))
        return usageError("--alpha needs a number");
    if (parser.isSet(breakOption) &&
        !parseNumber(parser.value(breakOption), options.machine.breakLength))
        return usageError("--break-length needs a number of mm");
    {
        auto& ro = options.raster;
        if (parser.isSet(toolOption)) {
            if (const std::string why = mesh::Cutter::parse(parser.value(toolOption).toStdString(), ro.cutter);
                !why.empty())
                return usageError("--tool: " + why);
        }
        struct NumberOption {
            const QCommandLineOption& option;
            double& target;
            const char* what;
        };
        double cutFeed = options.machine.maxFeed * util::kSecondsPerMinute, plunge = -1.0;
        const NumberOption numbers[] = {
            {stepoverOption, ro.stepOver, "--stepover needs a number of mm"},
            {meshScaleOption, options.meshImport.scale, "--mesh-scale needs a number"},
            {marginOption, ro.margin, "--margin needs a number of mm"},
            {safeOption, ro.safeHeight, "--safe-height needs a number of mm"},
            {meshTolOption, ro.chordTolerance, "--toolpath-tolerance needs a number of mm"},
            {sampleStepOption, ro.sampleStep, "--sample-step needs a number of mm"},
            {cutFeedOption, cutFeed, "--cut-feed needs a number of mm/min"},
            {plungeOption, plunge, "--plunge-feed needs a number of mm/min"},
            {spindleOption, ro.spindle, "--spindle needs a number of rpm"},
        };
        for (const NumberOption& n : numbers)
            if (parser.isSet(n.option) && !parseNumber(parser.value(n.option), n.target))
                return usageError(n.what);
        ro.setFeeds(cutFeed, plunge);
        ro.minStep = std::min(ro.minStep, ro.sampleStep);
        if (parser.isSet(directionOption)) {
            const QString d = parser.value(directionOption).toLower();
            if (d == QLatin1String("x"))
                ro.angleDeg = 0.0;
            else if (d == QLatin1String("y"))
                ro.angleDeg = 90.0;
            else if (!parseNumber(d, ro.angleDeg))
                return usageError("--direction needs x, y or an angle in degrees");
        }
        if (parser.isSet(patternOption)) {
            const QString p = parser.value(patternOption);
            if (p == QLatin1String("zigzag"))
                ro.pattern = mesh::RasterPattern::ZigZag;
            else if (p == QLatin1String("oneway"))
                ro.pattern = mesh::RasterPattern::OneWay;
            else
                return usageError("unknown --pattern '" + p.toStdString() + "' (zigzag or oneway)");
        }
        options.meshImport.yUp = parser.isSet(yUpOption);
    }
    if (const std::string problems = options.validate(); !problems.empty())
        return usageError(problems);

    {
        pipeline::OutputFormat exportFormat = pipeline::OutputFormat::Json;
        pipeline::parseOutputFormat(format, exportFormat);
        options = pipeline::optionsForExport(options, exportFormat, precision);
    }
    const bool quiet = parser.isSet(quietOption);
    pipeline::OutputFormat fmt = pipeline::OutputFormat::Json;
    pipeline::parseOutputFormat(format, fmt);

    if (!batch) {
        const bool tty = isatty(fileno(stderr)) != 0;
        util::ProgressSink progress;
        if (tty && !quiet)
            progress = [](std::string_view stage, double f) {
                std::fprintf(stderr, "\r%.*s %3d%%", static_cast<int>(stage.size()), stage.data(),
                             static_cast<int>(f * 100.0 + 0.5));
                std::fflush(stderr);
            };
        FileJob job{inputs.front().toStdString(),
                    parser.isSet(outputOption) ? parser.value(outputOption).toStdString() : std::string(),
                    parser.isSet(reportOption) ? parser.value(reportOption).toStdString() : std::string()};
        const FileOutcome outcome = processFile(job, options, fmt, precision, quiet, &progress, tty && !quiet, true);
        std::fputs(outcome.err.c_str(), stderr);
        std::fputs(outcome.out.c_str(), stdout);
        return outcome.exitCode;
    }

    // Batch: every input into the output folder, on every core; one failure fails that file only.
    const std::string dir = parser.value(outputDirOption).toStdString();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir, ec)) {
        std::fprintf(stderr, "splinepost: cannot create the output folder %s\n", dir.c_str());
        return kExitCantCreate;
    }
    std::vector<FileJob> jobs;
    std::set<std::string> taken;
    for (const QString& in : inputs) {
        const std::string stem = std::filesystem::path(in.toStdString()).stem().string();
        std::string name = stem + pipeline::outputSuffix(fmt);
        for (int k = 2; taken.count(name) != 0; ++k)
            name = stem + "-" + std::to_string(k) + pipeline::outputSuffix(fmt);
        taken.insert(name);
        jobs.push_back({in.toStdString(), (std::filesystem::path(dir) / name).string(), std::string()});
    }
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
            FileOutcome outcome = processFile(jobs[k], options, fmt, precision, quiet, nullptr, false, false);
            // Printed in input order, each file as soon as it and those before it are done.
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

    int exitCode = kExitOk;
    std::vector<std::string> failed;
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
        if (outcomes[k].exitCode != kExitOk) {
            failed.push_back(jobs[k].input);
            if (exitCode == kExitOk)
                exitCode = outcomes[k].exitCode;
        }
    }
    if (parser.isSet(reportOption)) {
        nlohmann::json j;
        j["splinepost_version"] = SPLINEPOST_VERSION;
        j["files"] = files;
        j["summary"] = {{"files", jobs.size()}, {"failed", failed.size()}, {"output_dir", dir},
                        {"format", format}};
        auto w = util::writeFileAtomically(parser.value(reportOption).toStdString(), j.dump(2) + "\n");
        if (!w) {
            std::fprintf(stderr, "%s\n", w.error().message.c_str());
            return kExitCantCreate;
        }
    }
    if (!failed.empty()) {
        std::string names;
        for (const std::string& f : failed)
            names += (names.empty() ? "" : ", ") + f;
        std::fprintf(stderr, "splinepost: %zu of %zu files failed: %s\n", failed.size(), jobs.size(), names.c_str());
    } else if (!quiet) {
        std::printf("splinepost: %zu files written to %s\n", jobs.size(), dir.c_str());
    }
    return exitCode;
}

} // namespace sp::app
