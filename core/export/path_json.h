#pragma once
/// @file The path JSON format "splinepost-path", version 1 (documented in the README).

#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"

#include <string>

namespace sp::exporting {

/// The whole tool motion as path JSON: segments in program order, chained end to start.
std::string pathToJson(const gcode::Program& program, const fitting::FittedPath& path,
                       double toleranceMm);

} // namespace sp::exporting
