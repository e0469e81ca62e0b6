#pragma once
/// @file What a G-code export writes for each fitted G1 run: the fit (splines, arcs, lines), or
/// the Douglas–Peucker polyline of the run's points within the same tolerance where that costs
/// fewer blocks. The plan is then made of what is written, so the cycle time, the report and
/// the window describe the program the controller runs.

#include "core/export/gcode_writer.h"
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
    int precision = -1;     ///< decimals written (as exporting::GcodeWriteOptions::precision)
    double tolerance = util::kDefaultTolerance; ///< the fit's tolerance, rounding allowance taken off [mm]
    Optimize optimize = Optimize::Blocks;
    double maxFeed = util::kDefaultMaxFeed; ///< the machine's feed limit [mm/s]
    bool ignoreProgramFeed = false;         ///< every run at maxFeed
    double servoPeriod = util::kDefaultPeriod; ///< the controller's servo period [s]
    /// How polylines are planned when they are compared for time (Optimize::Time, LinuxCNC):
    /// the machine and the corner blend of the export.
    planning::PlanOptions plan;
    /// The tolerance as given [mm]: LinuxCNC's merge (linuxCncMergedPolyline()) is tested
    /// against it less the rounding of each line's ends as written, not the whole allowance.
    double fullTolerance = util::kDefaultTolerance;
};

/// LinuxCNC 2.9's least time for a G5.1, in servo periods: it runs one as about a dozen
/// internal moves of two periods each, whatever its length (measured with its own planner and
/// motion controller on 0.08 mm to 1.3 mm spans: 24–25 periods each; README, "On LinuxCNC's
/// own motion controller").
inline constexpr double kLinuxCncG51Periods = 24.0;
/// The least time of any other move, in servo periods (LinuxCNC: at least 1.02, so two).
inline constexpr double kLinuxCncMovePeriods = 2.0;

/// A lower bound of the time LinuxCNC takes for moves of these lengths at `feed` [s]: each at
/// the feed, but no shorter than its least time (kLinuxCncG51Periods for a G5.1, else
/// kLinuxCncMovePeriods).
double linuxCncSeconds(double length, bool g51, double feed, double servoPeriod);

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

/// The polyline LinuxCNC 2.9 itself makes of a run of G1 moves in G64 P… Q mode (its
/// "naive CAM" merge in the canonical interface, emccanon.cc), with Q = `tolerance`, as indices
/// of the points kept. Greedy, one chain at a time: a point joins the chain when every point of
/// the chain, itself included, lies within Q of the segment from the chain's start to it (the
/// nearest point of the segment), and a chain holds at most 101 points; otherwise the chain is
/// one line from its start to its last point, and the next begins there. On points sampled
/// evenly along a curve it keeps fewer than Douglas–Peucker, whose splits at the farthest point
/// leave pieces of every size. Written with Q0, it is the motion LinuxCNC makes of the original
/// program under G64 P Q (a zero-length move, which ends LinuxCNC's chain, is not among the
/// run's points). With `rounding` (per point, how far the export's rounding moves it [mm]) each
/// line must stay within `tolerance` less the larger rounding of its ends, so that the line as
/// written is within `tolerance` of the points; where the program's own digits are written
/// (rounding 0) the merge is LinuxCNC's.
std::vector<std::size_t> linuxCncMergedPolyline(const std::vector<geometry::Vec3>& points, double tolerance,
                                                const std::vector<double>* rounding = nullptr);

/// Replaces, in `path`, every fitted run whose export would cost more motion blocks than its
/// polyline by that polyline: one line per polyline segment, each join after the first marked
/// PathSegment::blendIn (the controller blends it, LinuxCNC asked by G64 P; the planner plans
/// it as a blend within the corner tolerance).
RepresentationStats chooseRepresentation(const gcode::Program& program, fitting::FittedPath& path,
                                         const RepresentationOptions& options);

/// The program as written, on the fitted path's frame: every fitted run of `path` replaced by
/// lines through all of its G1 points, the rest (rapids, arcs and splines of the program, blocks
/// passed through) as in `path`. With `blendJoins` each join inside a run is marked blendIn, so
/// the planner blends it as a controller in G64 P would; without, it stops at every corner
/// (G61). What the fit gains is measured against this (PipelineResult::original).
fitting::FittedPath originalPath(const gcode::Program& program, const fitting::FittedPath& path, bool blendJoins);

} // namespace sp::pipeline
