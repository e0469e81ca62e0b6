#pragma once
/// @file Certified distances between fitted spans and the original polyline.

#include "core/geometry/quadratic_bezier.h"

#include <vector>

namespace sp::fitting {

using geometry::QuadraticBezier;
using geometry::Vec3;

/// Distance from `p` to the polyline segments seg0 … seg1−1 of `points` (segment i joins
/// points i and i+1) [mm]. An upper bound of the distance to the whole polyline.
double distanceToPolyline(const std::vector<Vec3>& points, std::size_t seg0, std::size_t seg1,
                          const Vec3& p);

struct SpanCheck {
    double measured = 0.0; ///< largest sampled distance [mm]
    double uWorst = 0.0;   ///< span parameter of that sample
    bool ok = true;        ///< every point of the span is within the tolerance, certified
};

/// Whether every point of `span` lies within `tolerance` of polyline segments seg0 … seg1−1,
/// certified by convex-hull subdivision (see the implementation), with the largest distance
/// sampled on the way.
/// `params`, when given, holds seg1 − seg0 + 1 non-decreasing curve parameters of the points
/// seg0 … seg1 (from 0 to 1): a starting partition that makes the check much cheaper.
SpanCheck checkSpanAgainstPolyline(const QuadraticBezier& span, const std::vector<Vec3>& points,
                                   std::size_t seg0, std::size_t seg1, double tolerance,
                                   const double* params = nullptr);

} // namespace sp::fitting
