#pragma once
/// @file The text an export writes, for the CLI and the GUI alike: the same run and the same
/// options give the same bytes.

#include "core/pipeline/pipeline.h"

#include <string>

namespace sp::pipeline {

enum class OutputFormat { Json, Setpoints, Fanuc, LinuxCnc, G01 };

/// "json", "setpoints", "fanuc", "linuxcnc", "g01" ↔ OutputFormat; false when unknown.
bool parseOutputFormat(const std::string& name, OutputFormat& out);
const char* outputFormatName(OutputFormat format);
/// The file-name ending an output in `format` gets (batch outputs, the export dialog's suggestion):
/// ".fanuc.nc", ".linuxcnc.ngc", ".g01.ngc", ".path.json", ".setpoints.csv".
const char* outputSuffix(OutputFormat format);
inline bool isGcodeFormat(OutputFormat f)
{
    return f == OutputFormat::Fanuc || f == OutputFormat::LinuxCnc || f == OutputFormat::G01;
}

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

/// Renders the run in `format`; `precision` as for optionsForExport.
RenderedOutput renderOutput(const PipelineResult& result, const PipelineOptions& options,
                            OutputFormat format, int precision);

} // namespace sp::pipeline
