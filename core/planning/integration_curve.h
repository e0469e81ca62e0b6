#pragma once
/// @file Integration curves in closed form (paper §4.1, eq. (6)): the motion that holds one axis
/// H at its acceleration bound s·A_H. With ḣ the axis speed, d(ḣ²)/dH = 2ḧ = 2sA_H, so
/// ḣ² = n + 2sA_H·H(u) and x = u̇² = ḣ²/H'(u)². Here: x and its slope along a curve, the curve
/// through a point, the time along it, how far it leaves the other axes' bounds, and its next
/// event.

#include "core/planning/path_piece.h"
#include "core/planning/planner_tolerances.h"

#include <algorithm>
#include <cmath>

namespace sp::planning {

/// A closed-form curve of eq. (6) on [u0, u1] of one piece: x(u) = (n + 2 s A H(u)) / H'(u)².
struct IntegrationCurve {
    double u0 = 0.0, u1 = 0.0;
    int axis = 0;
    double sign = 1.0, accel = 0.0;
    double uRef = 0.0, h2Ref = 0.0; ///< ḣ² = h2Ref at uRef: n = h2Ref − 2sA·H(uRef) in eq. (6)
    bool singular = false; ///< starts where its control axis stands still (ḣ = 0, H' = 0)
};

// ḣ² along the curve, n + 2sA·H(u), formed from the reference point with a well-conditioned
// coordinate difference (no cancellation between n and 2sA·H near the reference).
inline double hdot2(const PathPiece& p, const IntegrationCurve& c, double u)
{
    return c.h2Ref + 2.0 * c.sign * c.accel * p.coordinateDelta(c.axis, c.uRef, u);
}

// x on the curve at u, from the piece's derivatives there (d1 = P'(u), d2 = P''(u)).
inline double curveXAt(const PathPiece& p, const IntegrationCurve& c, double u, const Vec3& d1, const Vec3& d2)
{
    if (c.singular && p.kind == PathPiece::Kind::Quadratic) {
        // ḣ = 0 where H' = 0 on a quadratic: H − H_k = (H''/2)(u − u_k)², so x = sA/H''
        // everywhere on the curve, exactly (computing it from n would cancel catastrophically).
        const double lim = d2[c.axis] != 0.0 ? c.sign * c.accel / d2[c.axis] : kInf;
        return lim > 0.0 ? lim : kInf;
    }
    const double hp = d1[c.axis];
    const double num = hdot2(p, c, u);
    if (c.singular && std::abs(hp) <= kSingular * d1.norm()) {
        // Where the control axis stops (H' = 0) on a curve with ḣ = 0 there, both numerator and
        // denominator vanish to second order: x → sA/H'' (removable singularity).
        const double lim = d2[c.axis] != 0.0 ? c.sign * c.accel / d2[c.axis] : kInf;
        return lim > 0.0 ? lim : kInf;
    }
    return hp != 0.0 ? std::max(0.0, num) / (hp * hp) : kInf;
}

inline double curveX(const PathPiece& p, const IntegrationCurve& c, double u)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    return curveXAt(p, c, u, d1, d2);
}

// x' along the curve: from ḣ² = n + 2sAH and x = ḣ²/H'²: x' = 2sA/H' − 2ḣ²H''/H'³.
inline double curveSlopeAt(const PathPiece& p, const IntegrationCurve& c, double u, const Vec3& d1, const Vec3& d2)
{
    if (c.singular && p.kind == PathPiece::Kind::Quadratic)
        return 0.0; // x is constant on it (see curveX)
    const double hp = d1[c.axis];
    const double h2 = hdot2(p, c, u);
    return 2.0 * c.sign * c.accel / hp - 2.0 * h2 * d2[c.axis] / (hp * hp * hp);
}

/// The curve of control axis `axis`, acceleration sign·accel, through x = u̇² at u of `p`.
IntegrationCurve curveThrough(const PathPiece& p, int axis, double sign, double accel, double u, double x);
/// The same, given the piece's derivatives at u (d1 = P'(u), d2 = P''(u)).
IntegrationCurve curveThroughAt(const PathPiece& p, int axis, double sign, double accel, double u, double x,
                                const Vec3& d1, const Vec3& d2);

/// How far the curve leaves the axis bounds A at v: max_K |a_K|/A_K − 1 (≤ 0 inside).
inline double violation(const PathPiece& p, const IntegrationCurve& c, double v, const Vec3& A)
{
    Vec3 d1, d2;
    p.derivatives(v, d1, d2);
    const double x = curveXAt(p, c, v, d1, d2);
    if (!std::isfinite(x))
        return kInf;
    const double xp = curveSlopeAt(p, c, v, d1, d2);
    double worst = -1.0;
    for (int K = 0; K < 3; ++K)
        worst = std::max(worst, std::abs(d2[K] * x + d1[K] * xp / 2.0) / A[K] - 1.0);
    return worst;
}

/// Time along the curve from ua to ub [s]: ḧ = sA is constant, so Δt = Δḣ/(sA).
double curveTime(const PathPiece& p, const IntegrationCurve& c, double ua, double ub);

/// The first parameter after u (direction dir, up to uEnd) where the curve stops being valid:
/// another axis reaches its bound, the control axis stops (H' = 0) or ḣ² = 0. uEnd when none.
double nextEvent(const PathPiece& p, const IntegrationCurve& c, double u, double dir, double uEnd,
                 const Vec3& A);

} // namespace sp::planning
