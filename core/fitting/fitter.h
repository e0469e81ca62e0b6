#pragma once
/// @file Algorithm 2 of the paper: group G01 points, break them by distance and curvature, select
/// feature points (Algorithm 1), interpolate them with quadratic B-splines, and enforce the
/// two-sided tolerance.

#include "core/fitting/fit_options.h"
#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"

#include <functional>
#include <vector>

namespace sp::fitting {

/// One fitted element of a polyline run: points first … last of the run (inclusive).
struct RunElement {
    bool spline = false;       ///< false: a line from point first to point last
    std::size_t first = 0, last = 0;
    std::int32_t splineIndex = -1;
};

/// Fits one polyline (the points of one G1 run, consecutive duplicates already removed).
/// Splines are appended to `path.splines`, statistics added to `path.stats`.
/// @post every point is within options.tolerance of the elements, and every point of the
///       elements within options.tolerance of the polyline (certified; path.stats.maxDeviation
///       holds the largest measured value).
std::vector<RunElement> fitPolyline(const std::vector<Vec3>& points, const machine::MachineProfile& machine,
                                    const FitOptions& options, FittedPath& path);

/// Algorithm 2 over a whole program: G1 runs are fitted, everything else (rapids, arcs, G1
/// blocks with other words) is carried over as it is. Segments chain end to start in program
/// order. `liveStats`, when given, receives the statistics so far about every 1% of the
/// motions (from the fitting thread). The machine gives κmax (eq. 2), the break length and the
/// feed and accelerations an arc's stops are weighed at. Errors: InvalidOptions, Cancelled.
using FitStatsSink = std::function<void(const FitStats&)>;
util::Expected<FittedPath> fitProgram(const gcode::Program& program, const machine::MachineProfile& machine,
                                      const FitOptions& options,
                                      const util::ProgressSink* progress = nullptr,
                                      const util::CancelToken* cancel = nullptr,
                                      const FitStatsSink* liveStats = nullptr);

} // namespace sp::fitting
