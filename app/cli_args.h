#pragma once
/// @file The command line parsed into one value: which mode, which files, and the pipeline's
/// options, from the option table (core/pipeline/option_table.h).

#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"

#include <string>
#include <vector>

namespace sp::app {

enum class CliMode { Help, Version, Verify, One, Batch };

struct CliArgs {
    CliMode mode = CliMode::One;
    std::string helpText;            ///< for CliMode::Help
    std::vector<std::string> inputs; ///< the positional arguments
    std::string output, outputDir, report; ///< empty when not given
    std::string machineFile;               ///< --machine, read as an input
    std::string toolTableFile;             ///< --tool-table, read as an input
    std::string format;              ///< as written (batch report)
    pipeline::OutputFormat fmt = pipeline::OutputFormat::Json;
    int precision = -1; ///< decimals of G-code output; −1: the unit's default
    bool quiet = false;
    pipeline::PipelineOptions options; ///< made ready for the export (optionsForExport)
};

/// Parses the process arguments (a QCoreApplication must exist). Returns the exit code when
/// the command line is wrong (usage, or a machine profile that cannot be read; the problems
/// printed once each), else −1 and `args`.
int parseArguments(CliArgs& args);

} // namespace sp::app
