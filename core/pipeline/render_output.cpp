#include "core/pipeline/render_output.h"

#include "core/export/gcode_writer.h"
#include "core/export/path_json.h"
#include "core/export/setpoints_csv.h"
#include "core/util/tolerances.h"

#include <cstdio>

namespace sp::pipeline {

static_assert(formatOf(exporting::GcodeDialect::LinuxCnc) == OutputFormat::LinuxCnc &&
                  formatOf(exporting::GcodeDialect::G01) == OutputFormat::G01,
              "OutputFormat lists the dialects in GcodeDialect's order");

bool parseOutputFormat(const std::string& name, OutputFormat& out)
{
    if (name == "json" || name == "setpoints") {
        out = name == "json" ? OutputFormat::Json : OutputFormat::Setpoints;
        return true;
    }
    const exporting::Dialect* d = exporting::findDialect(name);
    if (d == nullptr)
        return false;
    out = formatOf(d->id);
    return true;
}

const char* outputFormatName(OutputFormat format)
{
    if (format == OutputFormat::Setpoints)
        return "setpoints";
    return isGcodeFormat(format) ? exporting::dialect(dialectOf(format)).name : "json";
}

const char* outputSuffix(OutputFormat format)
{
    if (format == OutputFormat::Setpoints)
        return ".setpoints.csv";
    return isGcodeFormat(format) ? exporting::dialect(dialectOf(format)).suffix : ".path.json";
}

std::string outputFormatList()
{
    return exporting::dialectList() +
           ", json (path JSON with the planned speed) or setpoints (CSV t,x,y,z,speed,ax,ay,az, one row per period)";
}

std::string outputFormatNames()
{
    std::string out;
    for (const exporting::Dialect& d : exporting::dialects())
        out += std::string(d.name) + ", ";
    return out + "json or setpoints";
}

PipelineOptions optionsForExport(PipelineOptions options, OutputFormat format, int precision)
{
    if (isGcodeFormat(format)) {
        options.exportDecimals = precision;
        options.exportDefaultDecimals = precision < 0;
        options.representFor = dialectOf(format);
    } else {
        options.representFor.reset();
        options.exportDecimals = -1;
        options.exportDefaultDecimals = false;
    }
    return options;
}

RenderedOutput renderOutput(const PipelineResult& result, const PipelineOptions& options,
                            OutputFormat format, int precision)
{
    RenderedOutput out;
    if (format == OutputFormat::Setpoints) {
        out.text = exporting::setpointsToCsv(result.plan, options.machine.period);
        return out;
    }
    if (format == OutputFormat::Json) {
        out.text = exporting::pathToJson(result.program, result.path, options.tolerance, &result.plan);
        return out;
    }
    exporting::GcodeWriteOptions go;
    go.dialect = dialectOf(format);
    go.dialectOptions = options.dialectOptions();
    go.precision = precision;
    go.tolerance = options.tolerance;
    const double cornerTol = options.effectiveCornerTolerance();
    if (options.cornerBlend)
        go.cornerTolerance = cornerTol;
    else
        go.exactStop = true;
    char header[512];
    std::snprintf(header, sizeof header,
                  "SplinePost %s, format %s, tolerance %g mm, machine: A %g %g %g mm/s2, F %g mm/min",
                  SPLINEPOST_VERSION, outputFormatName(format), options.tolerance,
                  options.machine.acceleration.x(), options.machine.acceleration.y(),
                  options.machine.acceleration.z(), options.machine.maxFeed * util::kSecondsPerMinute);
    go.headerComment = header;
    if (format == OutputFormat::Fanuc) {
        // Fanuc has no word for a blend tolerance: say what the cycle time assumed.
        char assumption[160];
        if (options.cornerBlend)
            std::snprintf(assumption, sizeof assumption,
                          ", planned with corners blended within %g mm: the control's smoothing assumed", cornerTol);
        else
            std::snprintf(assumption, sizeof assumption, ", planned with a stop at every corner");
        go.headerComment += assumption;
        go.headerComment += ", smoothing mode " + options.machine.fanucMode + ", increment " + options.machine.increment;
    }
    const exporting::GcodeWriteResult gw = exporting::writeGcode(result.program, result.path, go);
    out.text = gw.text;
    out.blocks = gw.motionBlocks;
    out.zFallbackSplines = gw.zFallbackSplines;
    out.knotFallbackSplines = gw.knotFallbackSplines;
    out.splinesAsLines = gw.splinesAsLines;
    out.blocksBy = gw.blocksBy;
    return out;
}

Compression compression(const PipelineResult& r, std::size_t outputBlocks, std::size_t outputBytes)
{
    const auto& ps = r.programStats;
    Compression c;
    c.inputBlocks = ps.motionBlocks;
    c.inputBytes = r.program.text.size();
    c.outputBlocks = outputBlocks;
    c.outputBytes = outputBytes;
    c.douglasPeuckerBlocks = r.path.stats.douglasPeuckerSegments + (ps.motionBlocks - ps.g01Segments);
    return c;
}

} // namespace sp::pipeline
