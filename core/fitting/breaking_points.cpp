#include "core/fitting/breaking_points.h"

#include <algorithm>
#include <cmath>

namespace sp::fitting {

bool absorbableTurn(const std::vector<Vec3>& points, std::size_t a, std::size_t k, std::size_t b, double tolerance)
{
    // §3.1 breaks where κ > κmax so that a corner stays a corner. Where the polyline is coarser
    // than the curvature window, κ is the curvature of the circle through a vertex and its
    // neighbours, and on a tight but smooth curve every vertex exceeds κmax: breaking at each
    // one turns the curve into lines and a blend per vertex, more elements than it had
    // segments. A turn θ between legs of length l1, l2 is no corner when a tangent curve
    // crossing the vertex at d = min(l1, l2)/2 from it stays within half the tolerance: its
    // quadratic (control point at the vertex) passes d·sin(θ/2)/2 from the vertex. Such a turn
    // is left to the spline chain, which fits the curve through it; the planner slows there
    // along the velocity limit curve, as the break would have made it.
    const Vec3 u = points[k] - points[a], v = points[b] - points[k];
    const double l1 = u.norm(), l2 = v.norm();
    if (!(l1 > 0.0) || !(l2 > 0.0))
        return false;
    const double c = std::clamp(u.dot(v) / (l1 * l2), -1.0, 1.0);
    const double sinHalf = std::sqrt(0.5 * (1.0 - c));
    return 0.5 * std::min(l1, l2) * sinHalf / 2.0 <= tolerance;
}

BreakingPoints findBreakingPoints(const std::vector<Vec3>& points, const std::vector<double>& s,
                                  const std::vector<double>& kappa, const machine::MachineProfile& machine,
                                  const FitOptions& options, FittedPath& path)
{
    const std::size_t n = points.size();
    if (n < 2)
        return {};
    const double kMax = kappaMax(machine);

    BreakingPoints out;
    std::vector<char>& brk = out.point;
    brk.assign(n, 0);
    brk[0] = brk[n - 1] = 1;
    std::vector<char>& longSeg = out.longSegment;
    longSeg.assign(n, 0);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (s[k + 1] - s[k] > machine.breakLength) {
            longSeg[k] = 1;
            for (std::size_t e : {k, k + 1})
                if (!brk[e]) {
                    brk[e] = 1;
                    ++path.stats.distanceBreaks;
                    path.breakingPoints.push_back(points[e]);
                }
        }
    }
    // Algorithm 2, step 2: the curvature extrema are the initial feature points, and those
    // above κmax are breaking points. "Extremum" is read within the estimator's window: only
    // the largest value within one window on each side breaks (the first of equal values), so
    // one corner is one breaking point however finely it is sampled.
    const double window = options.window();
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        while (s[k] - s[lo] > window)
            ++lo;
        if (hi < k)
            hi = k;
        while (hi + 1 < n && s[hi + 1] - s[k] <= window)
            ++hi;
        if (brk[k] || !(kappa[k] > kMax))
            continue;
        if (absorbableTurn(points, lo > 0 ? lo - 1 : 0, k, std::min(hi + 1, n - 1), options.tolerance))
            continue;
        bool extremum = true;
        for (std::size_t j = lo; j <= hi && extremum; ++j)
            if (j != k && (kappa[j] > kappa[k] || (kappa[j] == kappa[k] && j < k)))
                extremum = false;
        if (extremum) {
            brk[k] = 1;
            ++path.stats.curvatureBreaks;
            path.breakingPoints.push_back(points[k]);
        }
    }
    return out;
}

} // namespace sp::fitting
