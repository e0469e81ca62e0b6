#pragma once
/// @file Circular arcs and lines for planar runs (G2/G3 and G1 in the XY plane).
///
/// Contours drawn in CAD are lines and circles, and curves sampled from them are followed by
/// arcs much further than by quadratic spans, which cannot make a circle (an arc compressor
/// such as ArcWelder needs fewer blocks than the best quadratic fit on 2D engravings). An arc
/// is one block in every dialect, so for a run at
/// constant Z the fitter also makes a chain of arcs and lines and keeps it where it has fewer
/// elements than the spline fit (fitter.cpp).

#include "core/geometry/vec3.h"

#include <vector>

namespace sp::fitting {

using geometry::Vec3;

struct ChainArc {
    bool line = false;      ///< a straight element from point first to point last
    Vec3 center = Vec3::Zero(); ///< arcs: [mm], at the run's Z
    bool clockwise = false; ///< arcs: seen from +Z (G2)
    /// The axis normal to the arc's plane (2: XY, 1: ZX, 0: YZ), where the fitter fitted it in
    /// that plane's coordinates (fitter.cpp): center and clockwise are then in the plane's
    /// own sense (G18 seen from +Y, G19 from +X).
    int normal = 2;
    std::size_t first = 0, last = 0; ///< polyline points covered (inclusive)
    /// Starts in the end direction of the element before (to util::kCornerAngleRad, where the
    /// planner would stop otherwise); false for the first element.
    bool tangentToPrevious = false;
};

struct ArcChainResult {
    std::vector<ChainArc> elements;
    double maxDeviation = 0.0; ///< certified bound of the two-sided distance [mm]
};

/// Whether points a … b all have the Z of point a (to kSamePointMm).
bool planarRun(const std::vector<Vec3>& p, std::size_t a, std::size_t b);

/// Fits points a … b of `p` (a planar run) by a chain of arcs and lines through polyline
/// points, each as long as a two-sided check within `tolerance` allows. An element that starts
/// in the direction the one before ends (a tangent arc: the circle through its end points
/// tangent to that direction) is preferred unless one that may turn there (a line, or the arc
/// through its end points with the least-squares centre) covers 25% more points, as the span
/// chain does.
/// @pre planarRun(p, a, b), a < b
/// @post elements chain from a to b; every polyline point between an element's ends is within
///       the tolerance of it and every point of it within the tolerance of that polyline.
/// `prune`: skip the search for a circle where a bound on its vertices shows that none fits
/// (the same chain, faster); false searches everywhere, for tests.
ArcChainResult fitArcChain(const std::vector<Vec3>& p, std::size_t a, std::size_t b, double tolerance,
                           bool prune = true);

/// Direction of travel at the start and at the end of an element [unit vector in XY].
Vec3 startDirection(const ChainArc& e, const std::vector<Vec3>& p);
Vec3 endDirection(const ChainArc& e, const std::vector<Vec3>& p);

} // namespace sp::fitting
