#pragma once
// An independent, brute-force two-sided distance between a fitted run and its polyline: dense
// sampling of both against everything of the other, no windows, no certificates. Slow and
// simple on purpose, so that it can check the fitter's own bookkeeping.

#include "core/fitting/fitted_path.h"
#include "core/fitting/fitter.h"

#include <algorithm>
#include <vector>

namespace sp::testing {

using fitting::RunElement;
using geometry::QuadraticBezier;
using geometry::Vec3;

struct Curve {
    std::vector<QuadraticBezier> spans; // lines as straight spans
};

inline Curve curveOf(const std::vector<Vec3>& pts, const std::vector<RunElement>& elems,
                     const fitting::FittedPath& path)
{
    Curve c;
    for (const auto& e : elems) {
        if (e.spline) {
            for (const auto& bz : path.splines[static_cast<std::size_t>(e.splineIndex)].toBezier())
                c.spans.push_back(bz);
        } else {
            c.spans.push_back({pts[e.first], 0.5 * (pts[e.first] + pts[e.last]), pts[e.last]});
        }
    }
    return c;
}

inline double distanceToCurve(const Curve& c, const Vec3& p)
{
    double best = 1e300;
    for (const auto& s : c.spans)
        best = std::min(best, s.distanceTo(p));
    return best;
}

inline double distanceToPolyline(const std::vector<Vec3>& pts, const Vec3& p)
{
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        best = std::min(best, geometry::distanceToSegment(p, pts[i], pts[i + 1]));
    return best;
}

/// Two-sided maximum distance, sampled `samples` times per span and per polyline segment.
inline double twoSidedDistance(const std::vector<Vec3>& pts, const Curve& c, int samples = 64)
{
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        for (int k = 0; k <= samples; ++k) {
            const double t = static_cast<double>(k) / samples;
            worst = std::max(worst, distanceToCurve(c, (1 - t) * pts[i] + t * pts[i + 1]));
        }
    for (const auto& s : c.spans)
        for (int k = 0; k <= samples; ++k)
            worst = std::max(worst, distanceToPolyline(pts, s.point(static_cast<double>(k) / samples)));
    return worst;
}

/// The elements cover the run: they chain from point 0 to the last point.
inline bool chains(const std::vector<Vec3>& pts, const std::vector<RunElement>& elems)
{
    if (elems.empty())
        return pts.size() < 2;
    if (elems.front().first != 0 || elems.back().last != pts.size() - 1)
        return false;
    for (std::size_t i = 1; i < elems.size(); ++i)
        if (elems[i].first != elems[i - 1].last)
            return false;
    return true;
}

} // namespace sp::testing
