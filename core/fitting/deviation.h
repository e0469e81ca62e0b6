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

/// Whether every point of `span` lies within `tolerance` of polyline segments seg0 … seg1−1.
///
/// Certified by adaptive sampling: the distance to a fixed set is 1-Lipschitz along the curve,
/// so between samples a, b joined by an arc of length ℓ it is at most (d_a + d_b + ℓ)/2;
/// intervals are bisected until that bound is within the tolerance (ℓ is bounded above by
/// QuadraticBezier::arcLengthBound), or a sample exceeds it.
SpanCheck checkSpanAgainstPolyline(const QuadraticBezier& span, const std::vector<Vec3>& points,
                                   std::size_t seg0, std::size_t seg1, double tolerance);

} // namespace sp::fitting
