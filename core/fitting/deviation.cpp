#include "core/fitting/deviation.h"

#include <algorithm>
#include <limits>

namespace sp::fitting {

double distanceToPolyline(const std::vector<Vec3>& points, std::size_t seg0, std::size_t seg1,
                          const Vec3& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = seg0; i < seg1; ++i)
        best = std::min(best, geometry::distanceToSegment(p, points[i], points[i + 1]));
    return best;
}

SpanCheck checkSpanAgainstPolyline(const QuadraticBezier& span, const std::vector<Vec3>& points,
                                   std::size_t seg0, std::size_t seg1, double tolerance)
{
    SpanCheck result;
    auto dist = [&](double u) {
        const double d = distanceToPolyline(points, seg0, seg1, span.point(u));
        if (d > result.measured) {
            result.measured = d;
            result.uWorst = u;
        }
        return d;
    };
    struct Interval {
        double u0, u1, d0, d1;
    };
    constexpr int kInitial = 4;
    // Below this arc length the bound (d_a + d_b + ℓ)/2 differs from max(d_a, d_b) by less
    // than 1e-4 of the tolerance: accept on the samples.
    const double minArc = 1e-4 * tolerance;
    Interval stack[64];
    int top = 0;
    double uPrev = 0.0, dPrev = dist(0.0);
    if (dPrev > tolerance) {
        result.ok = false;
        return result;
    }
    for (int k = 1; k <= kInitial; ++k) {
        const double u = static_cast<double>(k) / kInitial;
        const double d = dist(u);
        if (d > tolerance) {
            result.ok = false;
            return result;
        }
        stack[top++] = {uPrev, u, dPrev, d};
        uPrev = u;
        dPrev = d;
        while (top > 0) {
            const Interval iv = stack[--top];
            const double len = span.arcLengthBound(iv.u0, iv.u1);
            if (0.5 * (iv.d0 + iv.d1 + len) <= tolerance || len < minArc)
                continue;
            const double um = 0.5 * (iv.u0 + iv.u1);
            const double dm = dist(um);
            if (dm > tolerance) {
                result.ok = false;
                return result;
            }
            if (top + 2 > 64) { // deeper than len < minArc allows for any sane span: not certified
                result.ok = false;
                return result;
            }
            stack[top++] = {um, iv.u1, dm, iv.d1};
            stack[top++] = {iv.u0, um, iv.d0, dm};
        }
    }
    return result;
}

} // namespace sp::fitting
