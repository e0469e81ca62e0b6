#pragma once
/// @file The one entry point GUI and CLI share: read (or make a mesh's toolpath) → fit →
/// choose what the export writes → plan, with the setpoint check and the original program's
/// plans on request; the report of a run.

#include "core/fitting/fit_options.h"
#include "core/util/defaults.h"
#include "core/fitting/fitter.h"
#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/gcode/reader.h"
#include "core/interpolation/interpolator.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/raster.h"
#include "core/planning/planner.h"
#include "core/machine/machine_profile.h"
#include "core/pipeline/representation.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"

#include <memory>
#include <optional>
#include <string>

namespace sp::pipeline {

struct PipelineOptions {
    machine::MachineProfile machine;
    double tolerance = util::kDefaultTolerance; ///< fitting tolerance [mm]
    fitting::FitMethod fitMethod = fitting::FitMethod::Approximate;
    bool cornerBlend = true;      ///< fitting::FitOptions::cornerBlend
    bool arcs = true;             ///< fitting::FitOptions::arcs
    /// fitting::FitOptions::arcStopBudget; −1: the dialect's (printers none, else the default).
    double arcStopBudget = -1.0;
    double cornerTolerance = 0.0; ///< [mm]; 0 = the tolerance (effectiveCornerTolerance())
    /// Plan every cutting move at the machine's maximum feed (programs whose F words are
    /// placeholders); otherwise a lower programmed feed bounds the speed of its block.
    bool ignoreProgramFeed = false;
    /// Cutter radius compensation: the tools' diameters (--tool-table), and whether it is left
    /// to the controller (gcode::ReadOptions::tools, keepCompensation).
    gcode::ToolTable tools;
    bool keepCompensation = false;
    /// Decimals the output will be written with (G-code formats), or −1 when the output keeps
    /// full precision. The fit then leaves room for that rounding inside the tolerance, so the
    /// written program still meets it (exportAllowance()).
    int exportDecimals = -1;
    bool exportDefaultDecimals = false; ///< 4 in mm programs, 5 in inch, decided once read
    /// For a G-code export: the dialect, and what each fitted run is written as
    /// (representation.h), decided before planning so that the plan is of what is written.
    /// Empty: the fit as it is.
    std::optional<exporting::GcodeDialect> representFor;
    Optimize optimize = Optimize::Blocks;

    /// For mesh inputs (mesh::isMeshFile): how the model is read and the toolpath made.
    mesh::ImportOptions meshImport;
    mesh::RasterOptions raster;

    /// Run the setpoint stream after planning to measure it against the bounds (the report's
    /// plan.setpoint_check). Off by default: the plan alone gives the cycle time, and the
    /// stream costs in proportion to the machining time, not to the program.
    bool checkSetpoints = false;

    /// Also plan the original program, every G1 as written, with the same planner and machine
    /// (PipelineResult::original): what the fit gains in cycle time. Costs two more plans of
    /// the program's own segments.
    bool planOriginal = false;

    /// Receives the fitting statistics while the fit runs (GUI live statistics); may be empty.
    fitting::FitStatsSink liveFitStats;

    /// The corner tolerance in force [mm] (fitting::effectiveCornerTolerance()).
    double effectiveCornerTolerance() const { return fitting::effectiveCornerTolerance(cornerTolerance, tolerance); }

    /// How programs are read: on this machine (its arc tolerances).
    gcode::ReadOptions readOptions() const;

    /// The planner's own options (the machine goes to the plan as it is): the program's feeds
    /// or not, and the corner blend in force.
    planning::PlanOptions planOptions() const;

    /// The fit's own options (the machine goes to the fit as it is).
    fitting::FitOptions fitOptions() const;
    /// The controller's rules of the G-code export, from the machine profile.
    exporting::DialectOptions dialectOptions() const;
    /// The decimals the G-code export writes positions with in mm or inch programs
    /// (exportDecimals, or the dialect's: exporting::dialectDecimals()).
    int writtenDecimals(bool inch) const;
    std::string validate() const;
};

/// What a G-code output written with `decimals` decimals may add to the fit's deviation [mm],
/// which the fit leaves free: the rounding of every written point (half a last digit in each
/// axis, √3 times that in space) and a quarter of a last digit for spans written as lines
/// where they are straight to within half a digit (gcode_writer.cpp).
double exportAllowance(int decimals, bool inch);

/// What the mesh stage did, for meshes.
struct MeshRun {
    mesh::MeshStats mesh;
    std::size_t passes = 0;  ///< raster passes
    std::size_t points = 0;  ///< tool positions in the generated program
    std::size_t queries = 0; ///< drop-cutter queries
    double importSeconds = 0.0;
    double toolpathSeconds = 0.0;
    std::string cutter;      ///< "ball R3 mm"
};

/// The original program planned by the same planner as the fit (representation.h: originalPath).
struct OriginalPlans {
    double exactStopCycle = 0.0;   ///< stopping at every corner, as G61 [s], dwells included
    std::size_t exactStopStops = 0;
    double blendedCycle = 0.0;     ///< corners blended within cornerTolerance, as G64 P [s]
    std::size_t blendedStops = 0;
    double cornerTolerance = 0.0;  ///< [mm]
    double seconds = 0.0;          ///< computing time of both plans
    /// The blended plan itself, for the inspector's plot, and per segment of the path it was
    /// planned on the program's motions it covers (first, last).
    std::shared_ptr<const planning::Plan> blendedPlan;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> segmentMotions;
    std::vector<bool> segmentIsLine;
};

struct PipelineResult {
    std::optional<MeshRun> meshRun; ///< set when the input was a mesh
    gcode::Program program;
    gcode::ProgramStats programStats;
    fitting::FittedPath path;
    planning::Plan plan;
    /// How many pieces were planned (plan.pieces.size() after planning: the CLI frees the
    /// pieces before it renders a G-code export).
    std::size_t plannedPieces = 0;
    /// What the export writes for the fitted runs (set where PipelineOptions::representFor is).
    std::optional<RepresentationStats> representation;
    /// The setpoint stream measured (PipelineOptions::checkSetpoints, or the setpoints export).
    std::optional<interpolation::InterpolationStats> setpointCheck;
    /// The original program's plans (PipelineOptions::planOriginal).
    std::optional<OriginalPlans> original;
    double readSeconds = 0.0;
    double fitSeconds = 0.0;
    double planSeconds = 0.0;
    double checkSeconds = 0.0; ///< the setpoint check, when made
};

/// The program's cycle time [s]: the planned motion plus its G4 dwells.
inline double cycleTime(const PipelineResult& r) { return r.plan.time + r.programStats.dwellSeconds; }

/// Computing time of the run [s]: mesh import and toolpath (for meshes), read, fit, plan.
inline double runSeconds(const PipelineResult& r)
{
    return r.readSeconds + r.fitSeconds + r.planSeconds + r.checkSeconds +
           (r.meshRun ? r.meshRun->importSeconds + r.meshRun->toolpathSeconds : 0.0);
}

/// Reads `inputPath`, fits, plans and interpolates it. A mesh (mesh::isMeshFile) is first turned
/// into a raster finishing program (options.raster), which then runs as any program; its text
/// is the result's program text, so the g01 export writes it. Errors: InputMissing, BadInput
/// (with diagnostics), InvalidOptions, Cancelled.
util::Expected<PipelineResult> runPipeline(const std::string& inputPath,
                                           const PipelineOptions& options,
                                           const util::ProgressSink* progress = nullptr,
                                           const util::CancelToken* cancel = nullptr);

/// The same on a program already read (text given by the caller, e.g. the GUI's editor).
util::Expected<PipelineResult> runPipelineOnProgram(gcode::Program program,
                                                    const PipelineOptions& options,
                                                    const util::ProgressSink* progress = nullptr,
                                                    const util::CancelToken* cancel = nullptr);

/// The original program of a run planned twice, stopping at every corner (G61) and blended
/// (G64 P), as PipelineOptions::planOriginal does after the run (the window does it after
/// showing the run). Errors: Cancelled.
util::Expected<OriginalPlans> planOriginalProgram(const PipelineResult& result, const PipelineOptions& options,
                                                  const util::CancelToken* cancel = nullptr);

/// What was written, for the report's `output` and `compression` sections.
struct OutputSummary {
    bool written = false;
    std::string path, format;
    std::size_t bytes = 0;
    std::size_t blocks = 0; ///< motion blocks written (G-code formats)
    exporting::BlocksBy blocksBy;
    std::size_t zFallbackSplines = 0;
    std::size_t knotFallbackSplines = 0;
    std::size_t splinesAsLines = 0;
    std::size_t peakRssBytes = 0; ///< the process's peak resident memory so far (0: not measured)
    bool heapHugePages = false;   ///< GLIBC_TUNABLES asks for glibc's heap on huge pages (util::heapHugePagesAsked())
};

/// The run report (JSON text; fields documented in docs/formats.md).
std::string makeReport(const PipelineResult& result, const PipelineOptions& options,
                       const OutputSummary* output = nullptr);

} // namespace sp::pipeline
