#include "core/fitting/deviation.h"

#include <algorithm>
#include <cmath>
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

namespace {
// Splits at u = 1/2 (de Casteljau).
void split(const QuadraticBezier& b, QuadraticBezier& left, QuadraticBezier& right)
{
    const Vec3 a = 0.5 * (b.p0 + b.p1), c = 0.5 * (b.p1 + b.p2), m = 0.5 * (a + c);
    left = {b.p0, a, m};
    right = {m, c, b.p2};
}

// The segment of points[seg0 .. seg1] nearest to p, and its distance in d: searched near
// `hint` first (pieces come in curve order), and over the whole window only when that finds
// none within the tolerance (a local search only overestimates).
inline std::size_t nearestSegment(const Vec3& p, const std::vector<Vec3>& points, std::size_t hint, std::size_t seg0,
                                  std::size_t seg1, double tolerance, double& d)
{
    // By squared distance: the same order, one square root at the end.
    std::size_t near = hint;
    double d2 = d * d;
    auto search = [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i) {
            const double di = geometry::squaredDistanceToSegment(p, points[i], points[i + 1]);
            if (di < d2) {
                d2 = di;
                near = i;
            }
        }
    };
    constexpr std::size_t kLocal = 3;
    search(hint > seg0 + kLocal ? hint - kLocal : seg0, std::min(hint + kLocal + 1, seg1));
    if (std::sqrt(d2) > tolerance)
        search(seg0, seg1);
    d = std::sqrt(d2);
    return near;
}

// Whether the piece lies within the tolerance of one of the segments beside segment `near`:
// all three control points in one segment's tube, or in the ball around its end vertex (both
// convex, and the piece is in the hull of its control points).
inline bool certified(const QuadraticBezier& bz, const std::vector<Vec3>& points, std::size_t near, std::size_t seg0,
                      std::size_t seg1, double tolerance)
{
    const double tol2 = tolerance * tolerance;
    auto within = [&](const Vec3& a, const Vec3& b) {
        return geometry::squaredDistanceToSegment(bz.p0, a, b) <= tol2 &&
               geometry::squaredDistanceToSegment(bz.p1, a, b) <= tol2 &&
               geometry::squaredDistanceToSegment(bz.p2, a, b) <= tol2;
    };
    const std::size_t lo = near > seg0 ? near - 1 : seg0;
    for (std::size_t i = lo; i <= near + 1 && i < seg1; ++i)
        if (within(points[i], points[i + 1]) || within(points[i + 1], points[i + 1]))
            return true;
    return false;
}
} // namespace

SpanCheck checkSpanAgainstPolyline(const QuadraticBezier& span, const std::vector<Vec3>& points,
                                   std::size_t seg0, std::size_t seg1, double tolerance,
                                   const double* params)
{
    // Certificate: the distance to one segment is a convex function, and a Bézier piece lies
    // in the convex hull of its control points; so when all three control points of a piece
    // are within the tolerance of one segment, the whole piece is. Pieces that no single
    // segment certifies are split (de Casteljau) until they are, or until a sampled point of
    // the curve is itself out of tolerance. Near a polyline vertex both neighbouring segments
    // are tried; pieces too small to split further (below 1e-4 of the tolerance) are accepted
    // on their sampled distance, which then differs from the true one by less than that.
    SpanCheck result;
    struct Piece {
        QuadraticBezier bz;
        double u0, u1;
        std::size_t hint;
    };
    const double minSize = 1e-4 * tolerance;
    constexpr int kStack = 96;
    Piece stack[kStack];
    int top = 0;
    // With the points' curve parameters known, start from the piece between each pair of
    // neighbouring points' parameters, which usually the segment between them certifies at
    // once; the remaining pieces are subdivided as usual. Pieces are pushed right to left so
    // that they are examined in curve order.
    std::size_t next = seg1; // segments not yet pushed: seg0 .. next − 1
    auto pushInitial = [&]() {
        if (params == nullptr) {
            if (next == seg1) {
                stack[top++] = {span, 0.0, 1.0, seg0};
                next = seg0;
            }
            return;
        }
        while (next > seg0 && top < kStack / 2) {
            --next;
            const std::size_t k = next - seg0;
            const double s0 = params[k], s1 = params[k + 1];
            stack[top++] = {span.piece(s0, s1), s0, s1, next};
        }
    };
    pushInitial();
    while (top > 0 || next > seg0) {
        if (top == 0) {
            pushInitial();
            continue;
        }
        const Piece pc = stack[--top];
        // The nearest segment to the piece's middle point: pieces come left to right, so
        // search near the previous piece's segment first, and the whole window only when that
        // finds nothing within the tolerance (a local search only overestimates).
        double dMid = std::numeric_limits<double>::infinity();
        const std::size_t near = nearestSegment(pc.bz.point(0.5), points, pc.hint, seg0, seg1, tolerance, dMid);
        if (dMid > result.measured) {
            result.measured = dMid;
            result.uWorst = 0.5 * (pc.u0 + pc.u1);
        }
        if (dMid > tolerance) {
            result.ok = false;
            return result;
        }
        if (certified(pc.bz, points, near, seg0, seg1, tolerance))
            continue;
        const double size = (pc.bz.p1 - pc.bz.p0).norm() + (pc.bz.p2 - pc.bz.p1).norm();
        if (size < minSize)
            continue; // sampled distance within tolerance, piece negligibly small
        if (top + 2 > kStack) { // deeper than any sane span needs: not certified
            result.ok = false;
            return result;
        }
        QuadraticBezier l, r;
        split(pc.bz, l, r);
        const double um = 0.5 * (pc.u0 + pc.u1);
        stack[top++] = {r, um, pc.u1, near};
        stack[top++] = {l, pc.u0, um, near};
    }
    return result;
}

} // namespace sp::fitting
