#include "app/cli_args.h"

#include "app/cli.h"
#include "core/pipeline/option_table.h"
#include "core/machine/machine_profile.h"
#include "core/util/tolerances.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>

namespace sp::app {

namespace {

int usageError(const std::string& message)
{
    std::fprintf(stderr, "splinepost: %s\nTry 'splinepost --help' for more information.\n",
                 message.c_str());
    return kExitUsage;
}

QString q(const char* s) { return QString::fromUtf8(s); }

/// The parser's options, one per row of the option table, in its order.
std::map<std::string, QCommandLineOption> addTableOptions(QCommandLineParser& parser)
{
    std::map<std::string, QCommandLineOption> out;
    for (const pipeline::OptionSpec& s : pipeline::optionTable()) {
        QStringList names;
        if (s.shortName)
            names << QString(QLatin1Char(s.shortName));
        names << q(s.name);
        const QString help = QString::fromStdString(pipeline::optionHelp(s));
        QCommandLineOption option = s.type == pipeline::OptionType::Flag
                                        ? QCommandLineOption(names, help)
                                        : QCommandLineOption(names, help, q(s.valueName));
        parser.addOption(option);
        out.emplace(s.name, option);
    }
    return out;
}

/// An input the options name that could not be read: its located problems, else its message;
/// the exit code for it (`bad`: the one for a file that is there but wrong).
int inputError(const util::Error& e, int bad)
{
    if (e.diagnostics.empty())
        std::fprintf(stderr, "splinepost: %s\n", e.message.c_str());
    for (const auto& d : e.diagnostics)
        std::fprintf(stderr, "%s\n", d.format().c_str());
    return e.code == util::ErrorCode::InputMissing ? kExitNoInput : bad;
}

/// The machine profile (--machine), read before the options that override it.
int readMachine(const std::string& path, pipeline::PipelineOptions& options)
{
    auto profile = pipeline::readCheckedMachineProfile(path);
    if (!profile)
        return inputError(profile.error(), kExitUsage);
    options.machine = *profile;
    return -1;
}

/// The tool table (--tool-table, in --tool-table-units).
int readTools(const std::string& path, const std::string& units, pipeline::PipelineOptions& options)
{
    if (units != "mm" && units != "inch")
        return usageError("unknown --tool-table-units '" + units + "' (mm or inch)");
    auto tools = gcode::readToolTable(path, units == "inch" ? util::kMmPerInch : 1.0);
    if (!tools)
        return inputError(tools.error(), kExitDataError);
    options.tools = *tools;
    return -1;
}

/// Which files the mode needs, and that there is something to write.
std::string checkFiles(const CliArgs& a)
{
    if (a.mode == CliMode::Verify)
        return a.inputs.size() == 2 ? "" : "--verify needs ORIGINAL and EXPORTED";
    if (a.inputs.empty())
        return "missing INPUT";
    if (a.mode == CliMode::One && a.inputs.size() != 1)
        return "several INPUTs need an output folder: -O DIR";
    if (a.mode == CliMode::Batch && !a.output.empty())
        return "-o names one output; with -O DIR each input gets its own";
    if (a.mode == CliMode::One && a.output.empty() && a.report.empty())
        return "nothing to write: give -o OUTPUT and/or --report FILE";
    return {};
}

// The format an output's name implies where --format is not given: json for .json, setpoints for
// .csv, the default where no single output is named (a report alone, a batch), else none (empty):
// a G-code name does not say for which controller.
std::string formatFromName(const CliArgs& a)
{
    const std::string fallback = pipeline::optionDefault(*pipeline::findOption("format"));
    if (a.mode != CliMode::One || a.output.empty())
        return fallback;
    std::string ext = std::filesystem::path(a.output).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json" ? "json" : ext == ".csv" ? "setpoints" : std::string();
}

} // namespace

int parseArguments(CliArgs& a)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "SplinePost fits CNC G01 programs with quadratic B-splines within a tolerance.\n"
        "Batch use: splinepost --cli INPUT -o OUTPUT --format json [options]\n"
        "       or: splinepost --cli INPUT... -O DIR [--report FILE] [options]\n\n"
        "Exit status: 0 ok, 64 usage error, 65 bad input data, 66 input missing or\n"
        "unreadable, 70 internal error, 73 output not writable. With -O DIR: 0 when every\n"
        "file succeeded, else the status of the first file that failed."));
    const auto options = addTableOptions(parser);
    parser.addPositionalArgument(QStringLiteral("INPUT"),
                                 QStringLiteral("G-code program, or mesh (STL, OBJ, PLY, OFF, ...) to "
                                                "make a raster finishing toolpath from."));
    if (!parser.parse(QCoreApplication::arguments()))
        return usageError(parser.errorText().toStdString());
    auto isSet = [&](const char* name) { return parser.isSet(options.at(name)); };
    auto value = [&](const char* name) { return parser.value(options.at(name)).toStdString(); };
    if (isSet("help")) {
        a.mode = CliMode::Help;
        a.helpText = parser.helpText().toStdString();
        return -1;
    }
    if (isSet("version")) {
        a.mode = CliMode::Version;
        return -1;
    }
    for (const QString& in : parser.positionalArguments())
        a.inputs.push_back(in.toStdString());
    a.mode = isSet("verify") ? CliMode::Verify : isSet("output-dir") ? CliMode::Batch : CliMode::One;
    a.output = value("output");
    a.outputDir = value("output-dir");
    a.report = value("report");
    a.machineFile = value("machine");
    a.quiet = isSet("quiet");
    if (const std::string why = checkFiles(a); !why.empty())
        return usageError(why);

    if (isSet("machine"))
        if (const int code = readMachine(value("machine"), a.options); code >= 0)
            return code;
    a.toolTableFile = value("tool-table");
    if (isSet("tool-table"))
        if (const int code = readTools(a.toolTableFile, isSet("tool-table-units") ? value("tool-table-units") : "mm",
                                       a.options);
            code >= 0)
            return code;
    std::string problems;
    for (const pipeline::OptionSpec& s : pipeline::optionTable())
        if (parser.isSet(options.at(s.name)))
            util::appendProblems(problems, pipeline::applyOption(s, value(s.name), a.options));
    a.format = isSet("format") ? value("format") : formatFromName(a);
    if (a.format.empty())
        util::appendProblems(problems, "-o " + a.output + ": which format? Give --format " + pipeline::outputFormatNames() +
                                           " (only a .json or .csv name says it)");
    else if (!pipeline::parseOutputFormat(a.format, a.fmt))
        util::appendProblems(problems, "unknown --format '" + a.format + "' (" + pipeline::outputFormatNames() + ")");
    if (isSet("precision")) {
        double d = 0.0;
        std::string why = pipeline::parseOptionNumber(*pipeline::findOption("precision"), value("precision"), d);
        if (why.empty() && d != static_cast<int>(d))
            why = "--precision needs a whole number of decimals";
        util::appendProblems(problems, why);
        a.precision = why.empty() ? static_cast<int>(d) : -1;
    }
    // A mesh's feeds follow the machine unless given: the cut at its maximum feed, the plunge
    // at a third of the cut.
    auto& raster = a.options.raster;
    raster.setFeeds(isSet("cut-feed") ? raster.feed : a.options.machine.maxFeed * util::kSecondsPerMinute,
                    isSet("plunge-feed") ? raster.plungeFeed : -1.0);
    raster.minStep = std::min(raster.minStep, raster.sampleStep);
    if (a.mode != CliMode::Verify) // --verify reads two programs with the tolerance only
        util::appendProblems(problems, a.options.validate());
    if (!problems.empty())
        return usageError(problems);
    a.options = pipeline::optionsForExport(a.options, a.fmt, a.precision);
    return -1;
}

} // namespace sp::app
