#pragma once
/// @file The text an export writes, for the CLI and the GUI alike: the same run and the same
/// options give the same bytes.

#include "core/pipeline/pipeline.h"

#include <string>

namespace sp::pipeline {

/// What an export writes: path JSON, setpoints, or G-code in one of the dialects
/// (exporting::dialects()).
/// A dialect's format is formatOf() its GcodeDialect: the first three are named here for the
/// code that picks them, the others follow G01 in GcodeDialect's order.
enum class OutputFormat : std::uint8_t { Json, Setpoints, Fanuc, LinuxCnc, G01 };
inline constexpr int kFirstGcodeFormat = static_cast<int>(OutputFormat::Fanuc);

/// The format's name ("json", "setpoints", or the dialect's --format word) ↔ OutputFormat;
/// false when unknown.
bool parseOutputFormat(const std::string& name, OutputFormat& out);
const char* outputFormatName(OutputFormat format);
/// The file-name ending an output in `format` gets (batch outputs, the export dialog's suggestion):
/// ".path.json", ".setpoints.csv", or the dialect's (".fanuc.nc", ".linuxcnc.ngc", …).
const char* outputSuffix(OutputFormat format);
constexpr bool isGcodeFormat(OutputFormat f) { return static_cast<int>(f) >= kFirstGcodeFormat; }
/// The dialect of a G-code format, and the format of a dialect.
constexpr exporting::GcodeDialect dialectOf(OutputFormat f)
{
    return static_cast<exporting::GcodeDialect>(static_cast<int>(f) - kFirstGcodeFormat);
}
constexpr OutputFormat formatOf(exporting::GcodeDialect d)
{
    return static_cast<OutputFormat>(static_cast<int>(d) + kFirstGcodeFormat);
}
/// Every format's name, as --help lists them: "fanuc (G06.2 NURBS), …, json (…) or setpoints (…)".
std::string outputFormatList();
/// The names alone: "fanuc, linuxcnc, …, json or setpoints".
std::string outputFormatNames();

/// The options a run for this export needs: G-code formats fit with room for the rounding of
/// `precision` decimals (−1: the default, 4 in mm, 5 in inch); the others keep full precision.
PipelineOptions optionsForExport(PipelineOptions options, OutputFormat format, int precision);

struct RenderedOutput {
    std::string text;
    std::size_t blocks = 0; ///< motion blocks (G-code formats)
    std::size_t zFallbackSplines = 0;
    std::size_t knotFallbackSplines = 0;
    std::size_t splinesAsLines = 0; ///< splines read from the program written as G1 blocks
    exporting::BlocksBy blocksBy;
};

/// A G-code output against the program it came from and against Douglas–Peucker's program
/// (its polyline of every fitted run, the other motion blocks as they are): the report's
/// `compression` section, the export summary and the window's statistics.
struct Compression {
    std::size_t inputBlocks = 0, inputBytes = 0;   ///< motion blocks and bytes of the program
    std::size_t outputBlocks = 0, outputBytes = 0;
    std::size_t douglasPeuckerBlocks = 0;
    /// input / output, Douglas–Peucker / output, input bytes / output bytes (0: no output)
    double blockRatio() const { return outputBlocks ? double(inputBlocks) / double(outputBlocks) : 0.0; }
    double blockRatioVsDp() const { return outputBlocks ? double(douglasPeuckerBlocks) / double(outputBlocks) : 0.0; }
    double byteRatio() const { return outputBytes ? double(inputBytes) / double(outputBytes) : 0.0; }
};
Compression compression(const PipelineResult& result, std::size_t outputBlocks, std::size_t outputBytes);

/// Renders the run in `format`; `precision` as for optionsForExport.
RenderedOutput renderOutput(const PipelineResult& result, const PipelineOptions& options,
                            OutputFormat format, int precision);

} // namespace sp::pipeline
