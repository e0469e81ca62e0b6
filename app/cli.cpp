#include "app/cli.h"

#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"

#include <nlohmann/json.hpp>
#include "core/util/file_io.h"
#include "core/util/tolerances.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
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

int reportError(const util::Error& error)
{
    for (const auto& d : error.diagnostics)
        std::fprintf(stderr, "%s\n", d.format().c_str());
    if (error.diagnostics.empty() || error.diagnostics.size() > 1)
        std::fprintf(stderr, "splinepost: %s\n", error.message.c_str());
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

} // namespace

int runCli()
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "SplinePost fits CNC G01 programs with quadratic B-splines within a tolerance.\n"
        "Batch use: splinepost --cli INPUT -o OUTPUT --format json [options]\n\n"
        "Exit status: 0 ok, 64 usage error, 65 bad input data, 66 input missing or\n"
        "unreadable, 70 internal error, 73 output not writable."));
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
    const QCommandLineOption precisionOption(
        QStringLiteral("precision"),
        QStringLiteral("Decimals of G-code output. Default: 4 in mm programs, 5 in inch."),
        QStringLiteral("N"));
    const QCommandLineOption verifyOption(
        QStringLiteral("verify"),
        QStringLiteral("splinepost --cli --verify ORIGINAL EXPORTED [--tolerance MM]: measure the "
                       "two-sided distance between the two programs' tool paths; exit 0 when "
                       "within the tolerance, 1 when not."));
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
                       machineOption, accOption, feedOption, alphaOption, breakOption, methodOption, periodOption, chordOption,
                       ignoreFeedOption, precisionOption, verifyOption, quietOption, toolOption,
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
    if (inputs.size() != 1)
        return usageError(inputs.isEmpty() ? "missing INPUT" : "exactly one INPUT expected");
    const std::string input = inputs.front().toStdString();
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
    if (!parser.isSet(outputOption) && !parser.isSet(reportOption))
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
        ro.feed = cutFeed;
        ro.plungeFeed = plunge >= 0.0 ? plunge : cutFeed / 3.0;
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
        pipeline::OutputFormat fmt = pipeline::OutputFormat::Json;
        pipeline::parseOutputFormat(format, fmt);
        options = pipeline::optionsForExport(options, fmt, precision);
    }
    const bool quiet = parser.isSet(quietOption);
    const bool tty = isatty(fileno(stderr)) != 0;
    util::ProgressSink progress;
    if (tty && !quiet)
        progress = [](std::string_view stage, double f) {
            std::fprintf(stderr, "\r%.*s %3d%%", static_cast<int>(stage.size()), stage.data(),
                         static_cast<int>(f * 100.0 + 0.5));
            std::fflush(stderr);
        };
    auto result = pipeline::runPipeline(input, options, &progress);
    if (tty && !quiet)
        std::fprintf(stderr, "\r\033[K");
    if (!result)
        return reportError(result.error());
    for (const auto& w : result->program.warnings)
        std::fprintf(stderr, "%s\n", w.format().c_str());
    if (result->program.warningCount > result->program.warnings.size())
        std::fprintf(stderr, "splinepost: %zu more warnings not shown\n",
                     result->program.warningCount - result->program.warnings.size());

    auto write = [&](const QCommandLineOption& option, const std::string& text) {
        auto written = util::writeFileAtomically(parser.value(option).toStdString(), text, input);
        if (!written)
            std::fprintf(stderr, "%s\n", written.error().message.c_str());
        return written.ok();
    };
    pipeline::OutputSummary outSummary;
    if (parser.isSet(outputOption)) {
        pipeline::OutputFormat fmt = pipeline::OutputFormat::Json;
        pipeline::parseOutputFormat(format, fmt);
        const pipeline::RenderedOutput rendered = pipeline::renderOutput(*result, options, fmt, precision);
        const std::string& text = rendered.text;
        outSummary.blocks = rendered.blocks;
        outSummary.zFallbackSplines = rendered.zFallbackSplines;
        outSummary.knotFallbackSplines = rendered.knotFallbackSplines;
        if (rendered.zFallbackSplines > 0)
            std::fprintf(stderr, "splinepost: warning: %zu splines move in Z; LinuxCNC's G5.1 "
                                 "is XY only, so they keep their G1 blocks\n",
                         rendered.zFallbackSplines);
        if (!write(outputOption, text))
            return kExitCantCreate;
        outSummary.written = true;
        outSummary.path = parser.value(outputOption).toStdString();
        outSummary.format = format;
        outSummary.bytes = text.size();
    }
    if (parser.isSet(reportOption) &&
        !write(reportOption, pipeline::makeReport(*result, options, &outSummary)))
        return kExitCantCreate;
    if (!quiet) {
        const auto& ps = result->programStats;
        const auto& fs = result->path.stats;
        const std::string name = QFileInfo(inputs.front()).fileName().toStdString();
        if (result->meshRun) {
            const auto& m = *result->meshRun;
            std::printf("%s: %s triangles (%zu degenerate skipped) -> %s passes, %s tool positions "
                        "(%s, %.3f s)\n",
                        name.c_str(), withThousands(m.mesh.triangles).c_str(), m.mesh.degenerateSkipped,
                        withThousands(m.passes).c_str(), withThousands(m.points).c_str(),
                        m.cutter.c_str(), m.toolpathSeconds);
        }
        std::printf("%s: %s G01 segments -> %s splines (%s pieces) + %s lines; "
                    "compression %.2f (pieces %.2f); max deviation %.4f mm <= %.4g mm; "
                    "cycle time %.2f s; %.3f s\n",
                    name.c_str(), withThousands(ps.g01Segments).c_str(),
                    withThousands(fs.splines).c_str(), withThousands(fs.pieces).c_str(),
                    withThousands(fs.lines).c_str(),
                    fs.splines ? static_cast<double>(ps.g01Segments) / fs.splines : 0.0,
                    fs.pieces ? static_cast<double>(ps.g01Segments) / fs.pieces : 0.0,
                    fs.maxDeviation, options.tolerance, result->plan.time,
                    result->readSeconds + result->fitSeconds + result->planSeconds +
                        (result->meshRun ? result->meshRun->importSeconds + result->meshRun->toolpathSeconds : 0.0));
    }
    return kExitOk;
}

} // namespace sp::app
