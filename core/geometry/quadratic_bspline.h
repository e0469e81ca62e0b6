#pragma once
/// @file Quadratic B-spline (paper eq. (3)): C(u) = Σ Q_i N_{i,2}(u) on a clamped knot vector.

#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/vec3.h"

#include <vector>

namespace sp::geometry {

/// A clamped quadratic B-spline. Invariants (see valid()): knots.size() == controlPoints.size()
/// + 3, the first three and the last three knots equal, knots non-decreasing, at least 3
/// control points. The parameter is in mm of (approximate) arc length, not normalised.
struct QuadraticBSpline {
    std::vector<double> knots;       ///< [mm]
    std::vector<Vec3> controlPoints; ///< [mm]

    bool valid() const;
    /// Number of polynomial spans with non-zero parameter length.
    std::size_t spanCount() const;
    double startParameter() const { return knots.front(); }
    double endParameter() const { return knots.back(); }

    /// Span `i` (0-based among non-empty spans, in order) as a Bézier curve; the span covers
    /// [spanStart(i), spanEnd(i)] of the spline parameter.
    QuadraticBezier span(std::size_t i) const;
    double spanStart(std::size_t i) const;
    double spanEnd(std::size_t i) const;

    /// The span over [knots[i], knots[i+1]] (2 ≤ i < controlPoints.size(); it uses control
    /// points i−2, i−1, i) as a Bézier curve; empty spans give a point.
    QuadraticBezier knotSpan(std::size_t i) const;

    /// All spans as Bézier curves, in order (the knot insertion of each interior knot to
    /// multiplicity two, done in closed form).
    std::vector<QuadraticBezier> toBezier() const;

    /// Point at parameter u ∈ [startParameter(), endParameter()] (de Boor).
    Vec3 point(double u) const;
};

} // namespace sp::geometry
