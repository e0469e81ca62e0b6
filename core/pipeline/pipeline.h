#pragma once
/// @file The one entry point GUI and CLI share: read → fit (→ plan → interpolate → export in
/// later stages).

#include "core/fitting/fit_options.h"
#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/planning/machine_profile.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"

#include <string>

namespace sp::pipeline {

struct PipelineOptions {
    planning::MachineProfile machine;
    double tolerance = 0.01; ///< fitting tolerance [mm]
    fitting::FitMethod fitMethod = fitting::FitMethod::Approximate;

    /// The fitting options this profile and tolerance imply.
    fitting::FitOptions fitOptions() const;
    std::string validate() const;
};

struct PipelineResult {
    gcode::Program program;
    gcode::ProgramStats programStats;
    fitting::FittedPath path;
    double readSeconds = 0.0;
    double fitSeconds = 0.0;
};

/// Reads `inputPath` and fits it. Errors: InputMissing, BadInput (with diagnostics),
/// InvalidOptions, Cancelled.
util::Expected<PipelineResult> runPipeline(const std::string& inputPath,
                                           const PipelineOptions& options,
                                           const util::ProgressSink* progress = nullptr,
                                           const util::CancelToken* cancel = nullptr);

/// The same on a program already read (text given by the caller, e.g. the GUI's editor).
util::Expected<PipelineResult> runPipelineOnProgram(gcode::Program program,
                                                    const PipelineOptions& options,
                                                    const util::ProgressSink* progress = nullptr,
                                                    const util::CancelToken* cancel = nullptr);

/// The run report (JSON text; fields documented in the README).
std::string makeReport(const PipelineResult& result, const PipelineOptions& options);

} // namespace sp::pipeline
