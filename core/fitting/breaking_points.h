#pragma once
/// @file Paper §3.1: the breaking points of a G01 run, where the fit may stop bending, by
/// distance (both ends of a segment longer than the break length) and by curvature (the
/// curvature extrema above κmax of eq. (2)).

#include "core/fitting/fit_options.h"
#include "core/fitting/fitted_path.h"
#include "core/geometry/vec3.h"

#include <vector>

namespace sp::fitting {

struct BreakingPoints {
    std::vector<char> point;       ///< per point of the run: a breaking point (its ends are)
    std::vector<char> longSegment; ///< per segment k (points k, k + 1): longer than the break length
};

/// The breaking points of the run `points` with arc lengths `s` and discrete curvature `kappa`
/// (curvature.h), κmax and the break length from the machine. Each is counted in path.stats (distanceBreaks, curvatureBreaks) and its
/// position added to path.breakingPoints. A run of fewer than two points has none.
BreakingPoints findBreakingPoints(const std::vector<Vec3>& points, const std::vector<double>& s,
                                  const std::vector<double>& kappa, const machine::MachineProfile& machine,
                                  const FitOptions& options, FittedPath& path);

/// Whether the turn at point k, between the legs from point a and to point b, is no corner at
/// the tolerance: a tangent curve through it stays within half of it (the spline chain then
/// fits through the turn).
bool absorbableTurn(const std::vector<Vec3>& points, std::size_t a, std::size_t k, std::size_t b, double tolerance);

} // namespace sp::fitting
