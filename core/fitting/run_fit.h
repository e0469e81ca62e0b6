#pragma once
/// @file Inside the fitting stage: one G1 run fitted (fitter.cpp), for the program's driver
/// (fit_program.cpp), which finds the runs and makes their segments.

#include "core/fitting/arc_chain.h"
#include "core/fitting/element_joiner.h"
#include "core/fitting/fit_options.h"
#include "core/fitting/fitted_path.h"
#include "core/fitting/fitter.h"

#include <optional>
#include <vector>

namespace sp::fitting {

/// A run, as splines; or, with arcs on and a 2.5D run (every segment at constant Z or along Z
/// only, as engraving and contour programs are; or the same in the ZX or YZ plane, as the
/// passes of a raster finishing program at constant Y or X and their step-overs are), stretch
/// by stretch, so that each stretch in the plane can become arcs. The joins between stretches
/// are plunges, retracts or step-overs meeting a cut, where the tool stops anyway (the plunge
/// rule of the joiner, counted the same way).
///
/// `feed`: the run's programmed feed [mm/s]. The elements go to `elems`, each with its arc (in
/// program coordinates) or nothing in `arcOf`.
void fitRun(const std::vector<Vec3>& pts, double feed, const machine::MachineProfile& machine,
            const FitOptions& options, FittedPath& path,
            LivePublisher* live, std::vector<RunElement>& elems, std::vector<std::optional<ChainArc>>& arcOf);

} // namespace sp::fitting
