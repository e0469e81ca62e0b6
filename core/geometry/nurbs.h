#pragma once
/// @file NURBS curves of any order as spline programs write them (Fanuc G06.2, LinuxCNC
/// G5.2/G5.3), and their conversion to the quadratic B-splines the planner runs on.

#include "core/geometry/quadratic_bspline.h"
#include "core/geometry/vec3.h"

#include <string>
#include <vector>

namespace sp::geometry {

/// A clamped NURBS curve. Invariants (see problem()): 2 ≤ order, knots.size() ==
/// controlPoints.size() + order, the first `order` and the last `order` knots equal, knots
/// non-decreasing, no interior knot more than `order` times, weights empty (all 1) or one
/// positive weight per control point.
struct NurbsCurve {
    int order = 3;                   ///< degree + 1 (Fanuc's P, LinuxCNC's L)
    std::vector<double> knots;       ///< any unit; only their ratios matter
    std::vector<Vec3> controlPoints; ///< [mm]
    std::vector<double> weights;     ///< empty: a non-rational curve

    bool rational() const;
    /// Why the curve is not valid, or an empty string.
    std::string problem() const;
    /// Point at parameter u ∈ [knots.front(), knots.back()] [mm].
    Vec3 point(double u) const;
};

/// The uniform clamped knot vector LinuxCNC builds for G5.2 (integer knots 0 … n − order + 1
/// for n control points).
std::vector<double> uniformClampedKnots(std::size_t controlPoints, int order);

/// Result of toQuadratic.
struct QuadraticApproximation {
    QuadraticBSpline spline; ///< the parameter in mm of approximate path length
    bool exact = false;      ///< a non-rational quadratic: the same curve, knots rescaled
    double maxError = 0.0;   ///< the largest parametric distance measured at the checks [mm]
    bool complete = true;    ///< false: it needs more than 128 pieces per control point (spline unset)
};

/// The curve as a clamped quadratic B-spline. A non-rational quadratic is carried over exactly
/// (only the knots are shifted and scaled to mm of path length). Any other curve is cut at its
/// knots into polynomial pieces, and each piece is replaced by two quadratic spans that share
/// its end points and end tangents (a quadratic Hermite pair), halving the piece until 32
/// checks along it are within `maxErrorMm` (at least 1e-9 of the curve's size, what double
/// precision resolves) of the curve at the same parameter. Joins where the
/// curve is C1 (an interior knot repeated fewer than order − 1 times, and every join inside a
/// piece) are single knots, so the result is C1 there too; at the curve's own corners
/// (multiplicity ≥ order − 1) it has a double knot.
/// @pre curve.problem().empty(), maxErrorMm > 0
QuadraticApproximation toQuadratic(const NurbsCurve& curve, double maxErrorMm);

} // namespace sp::geometry
