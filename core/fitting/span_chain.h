#pragma once
/// @file Least-squares approximation by a greedy chain of tangent-continuous quadratic spans.
///
/// The paper interpolates its feature points (§3.3); between them the spline overshoots the
/// polyline, and a two-sided tolerance then forces many extra feature points (the corpus test
/// measures how many). Approximating instead of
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
    bool stopped = false; ///< more than maxSpans spans were needed: the chain is incomplete
};

/// Fits points a … b of `p` (cumulative length `s`) within `tolerance`, two-sided. Stops (and
/// says so) once it has more than `maxSpans` spans, for a caller that only wants the chain
/// if it is that short.
/// @post spans chain from a to b (unless stopped); each is certified within the tolerance of
///       the polyline between its points, and those points within the tolerance of it.
ChainResult fitSpanChain(const std::vector<Vec3>& p, const std::vector<double>& s, std::size_t a,
                         std::size_t b, double tolerance,
                         std::size_t maxSpans = static_cast<std::size_t>(-1));

/// The quadratic B-spline whose Bézier spans are `spans`, which must join with tangent
/// continuity (each middle control point, the join and the next middle control point in a line,
/// in that order). Knot intervals h_i follow from the legs at each join J_i:
/// |J_i − M_i| : |M_{i+1} − J_i| = h_i : h_{i+1}, which makes the spline C1 in its parameter,
/// starting from the first span's approximate arc length [mm]; where an interval would drift
/// too far from its span's length, the join gets a double knot (tangent continuous in space,
/// C0 in the parameter; see the implementation).
geometry::QuadraticBSpline splineFromTangentChain(const std::vector<QuadraticBezier>& spans);

/// splineFromTangentChain() one span at a time, for chains too long to hold as spans.
class TangentChainBuilder {
public:
    explicit TangentChainBuilder(const QuadraticBezier& first);
    void add(const QuadraticBezier& next); ///< must continue the last span tangentially
    std::size_t spans() const { return m_spans; }
    geometry::QuadraticBSpline finish();

private:
    static double lengthOf(const QuadraticBezier& q);
    void push(const QuadraticBezier& q);
    geometry::QuadraticBSpline m_spline;
    QuadraticBezier m_last{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    double m_h = 0.0, m_u = 0.0;
    std::size_t m_spans = 0;
};

/// Whether span b continues span a tangentially with non-degenerate legs, so that both can be
/// in one B-spline.
bool joinsTangentially(const QuadraticBezier& a, const QuadraticBezier& b);

} // namespace sp::fitting
