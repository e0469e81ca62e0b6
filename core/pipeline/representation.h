#pragma once
/// @file What a G-code export writes for each fitted G1 run: the fit (splines, arcs, lines), or
/// the Douglas–Peucker polyline of the run's points within the same tolerance where that costs
/// fewer blocks. The plan is then made of what is written, so the cycle time, the report and
/// the window describe the program the controller runs.

#include "core/export/gcode_writer.h"
#include "core/export/linuxcnc.h"
#include "core/util/defaults.h"
#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/planning/planner.h"

namespace sp::pipeline {

/// What the representation is chosen for.
enum class Optimize : std::uint8_t {
    /// Per run the fewest blocks of the dialect: the fit, or the polyline with fewer lines of
    /// Douglas–Peucker's and LinuxCNC's own merge (ties: the fit, which is smoother, then
    /// Douglas–Peucker's). In the LinuxCNC dialect the polyline also where LinuxCNC's least
    /// move times (linuxCncSeconds()) would hold the fit back by more than two servo periods
    /// over it: the fewest blocks, but not slower on LinuxCNC than the original program.
    Blocks,
    /// The fit, whose blended curves plan fastest, whatever it costs in blocks; in the LinuxCNC
    /// dialect a polyline where LinuxCNC would run the fit's G5.1 spans more slowly
    /// (linuxCncSeconds()): of the Douglas–Peucker polyline and the one LinuxCNC itself makes of
    /// the run under G64 P Q (linuxCncMergedPolyline()), the one that plans faster by more than
    /// two servo periods (ties within that: the merge, the motion LinuxCNC makes of the original).
    Time,
};

struct RepresentationOptions {
    exporting::GcodeDialect dialect = exporting::GcodeDialect::Fanuc;
    exporting::DialectOptions dialectOptions;
    int precision = -1;     ///< decimals written (as exporting::GcodeWriteOptions::precision)
    double tolerance = util::kDefaultTolerance; ///< the fit's tolerance, rounding allowance taken off [mm]
    Optimize optimize = Optimize::Blocks;
    /// The program's feeds or the machine's (each run's feed), and the corner blend polylines
    /// are planned with when they are compared for time (Optimize::Time, LinuxCNC).
    planning::PlanOptions plan;
    /// The tolerance as given [mm]: LinuxCNC's merge (linuxCncMergedPolyline()) is tested
    /// against it less the rounding of each line's ends as written, not the whole allowance.
    double fullTolerance = util::kDefaultTolerance;
};

struct RepresentationStats {
    std::size_t runs = 0;             ///< fitted G1 runs
    std::size_t runsAsPolyline = 0;   ///< of them written as a polyline
    std::size_t runsAsLinuxCncMerge = 0; ///< of those, as linuxCncMergedPolyline() (else Douglas–Peucker's)
    std::size_t fitBlocks = 0;        ///< motion blocks the fit of every run would cost
    std::size_t polylineBlocks = 0;   ///< the same, every run as its polyline
    std::size_t chosenBlocks = 0;     ///< the same, as chosen
};

/// The Douglas–Peucker polyline of a run's points [mm] (the run's start and the end of each
/// motion that moves), two-sided within `tolerance`: indices of the points kept.
std::vector<std::size_t> runPolyline(const std::vector<geometry::Vec3>& points, double tolerance);

/// Replaces, in `path`, every fitted run whose export would cost more motion blocks than its
/// polyline by that polyline: one line per polyline segment, each join after the first marked
/// PathSegment::blendIn (the controller blends it, LinuxCNC asked by G64 P; the planner plans
/// it as a blend within the corner tolerance).
/// The feeds and the servo period are `machine`'s.
RepresentationStats chooseRepresentation(const gcode::Program& program, fitting::FittedPath& path,
                                         const machine::MachineProfile& machine,
                                         const RepresentationOptions& options);

/// The program as written, on the fitted path's frame: every fitted run of `path` replaced by
/// lines through all of its G1 points, the rest (rapids, arcs and splines of the program, blocks
/// passed through) as in `path`. With `blendJoins` each join inside a run is marked blendIn, so
/// the planner blends it as a controller in G64 P would; without, it stops at every corner
/// (G61). What the fit gains is measured against this (PipelineResult::original).
fitting::FittedPath originalPath(const gcode::Program& program, const fitting::FittedPath& path, bool blendJoins);

} // namespace sp::pipeline
