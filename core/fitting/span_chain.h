#pragma once
/// @file Least-squares approximation by a greedy chain of tangent-continuous quadratic spans.
///
/// The paper interpolates its feature points (§3.3); between them the spline overshoots the
/// polyline, and a two-sided tolerance then forces many extra feature points (measured in
/// ../shared/reference/fitting-notes.md and by our corpus test). Approximating instead of
/// interpolating keeps the spans long: each span is extended (doubling, then bisection) while
/// a least-squares quadratic through its end points still passes the two-sided check.

#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <vector>

namespace sp::fitting {

using geometry::QuadraticBezier;
using geometry::Vec3;

struct ChainSpan {
    QuadraticBezier bezier;
    std::size_t first = 0, last = 0; ///< polyline points covered (inclusive)
    bool tangentToPrevious = false;  ///< its start tangent continues the previous span's end
};

struct ChainResult {
    std::vector<ChainSpan> spans;
    double maxDeviation = 0.0; ///< measured two-sided [mm]
};

/// Fits points a … b of `p` (cumulative length `s`) within `tolerance`, two-sided.
/// @post spans chain from a to b; each is certified within the tolerance of the polyline
///       between its points, and those points within the tolerance of it.
ChainResult fitSpanChain(const std::vector<Vec3>& p, const std::vector<double>& s, std::size_t a,
                         std::size_t b, double tolerance);

/// The quadratic B-spline whose Bézier spans are `spans`, which must join with tangent
/// continuity (each middle control point, the join and the next middle control point in a line,
/// in that order). Knot intervals h_i follow from the legs at each join J_i:
/// |J_i − M_i| : |M_{i+1} − J_i| = h_i : h_{i+1}, which makes the spline C1 in its parameter;
/// they are scaled so that the knot span equals the chain's approximate arc length [mm].
geometry::QuadraticBSpline splineFromTangentChain(const std::vector<QuadraticBezier>& spans);

/// Whether span b continues span a tangentially with non-degenerate legs, so that both can be
/// in one B-spline.
bool joinsTangentially(const QuadraticBezier& a, const QuadraticBezier& b);

} // namespace sp::fitting
