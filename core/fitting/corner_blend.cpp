#include "core/fitting/corner_blend.h"

#include "core/fitting/deviation.h"

#include <algorithm>
#include <cmath>

namespace sp::fitting {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Halvings of the blend size before the corner is left as it is.
constexpr int kAttempts = 10;
// Share of the tolerance the first (largest) blend aims at, at the corner point.
constexpr double kTargetShare = 0.9;
// A one-span blend needs legs within this ratio, else it is made of two spans.
constexpr double kMinLegRatio = 0.2;

double angleBetween(const Vec3& u, const Vec3& v)
{
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The blend from pa (direction da) to pb (direction db): one span where the two tangent lines
// meet ahead of pa and behind pb (always so between two lines in a plane), else two spans
// whose middle control points lie on the tangent lines (a C1 pair: the middle join point on
// the segment between them). legA, legB: the lengths cut from each side.
bool makeBlend(const Vec3& pa, const Vec3& da, const Vec3& pb, const Vec3& db, double legA,
               double legB, std::vector<QuadraticBezier>& out)
{
    out.clear();
    const Vec3 d = pb - pa;
    const double dn = d.norm();
    if (!(dn > 0.0))
        return false;
    const double c = da.dot(db);
    const double det = 1.0 - c * c;
    if (det > 1e-12) {
        // λ·da + μ·db = d in the least-squares sense.
        const double ad = da.dot(d), bd = db.dot(d);
        const double lambda = (ad - c * bd) / det, mu = (bd - c * ad) / det;
        const double residual = (lambda * da + mu * db - d).norm();
        // Legs of very different lengths would make a near-cusp at the short one.
        if (residual <= 1e-9 * dn && lambda > 0.0 && mu > 0.0 &&
            std::min(lambda, mu) >= kMinLegRatio * std::max(lambda, mu)) {
            out.push_back({pa, pa + lambda * da, pb});
            return true;
        }
    }
    const double la = 0.5 * legA, lb = 0.5 * legB;
    const Vec3 q1 = pa + la * da, q2 = pb - lb * db;
    if (!((q2 - q1).norm() > 1e-9 * dn))
        return false;
    const Vec3 m = q1 + (la / (la + lb)) * (q2 - q1);
    out.push_back({pa, q1, m});
    out.push_back({m, q2, pb});
    return true;
}

} // namespace

double joinAngle(const QuadraticBezier& a, const QuadraticBezier& b)
{
    const Vec3 ta = a.derivative(1.0), tb = b.derivative(0.0);
    const double scale = std::max((a.p2 - a.p0).norm(), (b.p2 - b.p0).norm());
    if (!(ta.norm() > 1e-9 * scale) || !(tb.norm() > 1e-9 * scale))
        return kPi;
    return angleBetween(ta, tb);
}

std::optional<CornerBlend> blendCorner(const CornerSite& site, double tolerance)
{
    const std::vector<Vec3>& p = *site.points;
    const QuadraticBezier& a = site.a;
    const QuadraticBezier& b = site.b;
    const double turn = joinAngle(a, b);
    if (turn <= kC1Angle || turn > kMaxBlendTurn)
        return std::nullopt;
    const Vec3& corner = p[site.corner];
    const double speedA = a.derivative(1.0).norm(), speedB = b.derivative(0.0).norm();
    double leg = kTargetShare * 2.0 * tolerance / std::sin(0.5 * turn);
    leg = std::min({leg, kMaxTrim * speedA, kMaxTrim * speedB});

    CornerBlend cb;
    for (int attempt = 0; attempt < kAttempts; ++attempt, leg *= 0.5) {
        cb.aEnd = std::max(1.0 - leg / speedA, 1.0 - kMaxTrim);
        cb.bStart = std::min(leg / speedB, kMaxTrim);
        const QuadraticBezier aKept = a.piece(site.aStart, cb.aEnd);
        const QuadraticBezier bKept = b.piece(cb.bStart, site.bKeep);
        const Vec3 pa = aKept.p2, pb = bKept.p0;
        const Vec3 da = a.derivative(cb.aEnd).normalized(), db = b.derivative(cb.bStart).normalized();
        if (!makeBlend(pa, da, pb, db, (corner - pa).norm(), (pb - corner).norm(), cb.spans))
            continue;
        // The trimmed parts lie within `reach` of the corner (arc length bounds distance).
        const double reach = std::max(a.arcLengthBound(cb.aEnd, 1.0), b.arcLengthBound(0.0, cb.bStart));
        const double near = reach + 2.0 * tolerance;
        // (1) The blend against the polyline segments around the corner (a subset of the
        //     polyline: a pass is certified, a miss only makes the blend smaller).
        std::size_t k0 = site.corner, k1 = site.corner;
        while (k0 > site.first && (p[k0] - corner).norm() <= near)
            --k0;
        while (k1 < site.last && (p[k1] - corner).norm() <= near)
            ++k1;
        bool ok = true;
        cb.deviation = 0.0;
        for (const QuadraticBezier& s : cb.spans) {
            const SpanCheck sc = checkSpanAgainstPolyline(s, p, k0, k1, tolerance);
            cb.deviation = std::max(cb.deviation, sc.measured);
            if (!sc.ok) {
                ok = false;
                break;
            }
        }
        if (!ok)
            continue;
        // (2) Every polyline point of both elements that the removed parts could have covered
        //     (within the tolerance of them, hence within reach + tolerance of the corner),
        //     against what is left of the path there.
        const double cover = reach + tolerance;
        for (std::size_t k = site.first; k <= site.last && ok; ++k) {
            if ((p[k] - corner).norm() > cover)
                continue;
            double dist = std::min(aKept.distanceTo(p[k]), bKept.distanceTo(p[k]));
            for (const QuadraticBezier& s : cb.spans)
                dist = std::min(dist, s.distanceTo(p[k]));
            for (const QuadraticBezier& s : site.aOthers)
                dist = std::min(dist, s.distanceTo(p[k]));
            for (const QuadraticBezier& s : site.bOthers)
                dist = std::min(dist, s.distanceTo(p[k]));
            cb.deviation = std::max(cb.deviation, dist);
            ok = dist <= tolerance;
        }
        if (ok)
            return cb;
    }
    return std::nullopt;
}

} // namespace sp::fitting
