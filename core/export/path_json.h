#pragma once
/// @file The path JSON format "splinepost-path", version 1 (documented in the README).

#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/planning/planner.h"

#include <string>

namespace sp::exporting {

/// The whole tool motion as path JSON: segments in program order, chained end to start.
/// With `plan`, each segment also carries its planned motion: "plan": {"t": [t0, t1], "v":
/// [[t, v], ...]}, the speed at the ends of every closed-form stretch of the profile.
std::string pathToJson(const gcode::Program& program, const fitting::FittedPath& path,
                       double toleranceMm, const planning::Plan* plan = nullptr);

} // namespace sp::exporting
