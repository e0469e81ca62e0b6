#include "core/planning/vlc.h"

#include "core/geometry/quadrature.h"
#include "core/planning/planner_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::planning {

double accelerationLimitX(const Vec3& d1, const Vec3& d2, const Vec3& A)
{
    double x = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            const double den = std::abs(d2[i] * d1[j] - d2[j] * d1[i]);
            if (den > 0.0)
                x = std::min(x, (A[i] * std::abs(d1[j]) + A[j] * std::abs(d1[i])) / den);
        }
    // A lone moving axis cannot bound x through a pair; a still axis with curvature can.
    for (int i = 0; i < 3; ++i)
        if (d1[i] == 0.0 && d2[i] != 0.0)
            x = std::min(x, A[i] / std::abs(d2[i]));
    return x;
}

double speedLimit(const Vec3& d1, const Vec3& d2, const SpeedBounds& b)
{
    const double s2 = d1.squaredNorm();
    if (!(s2 > 0.0))
        return 0.0;
    return std::sqrt(s2 * std::min(velocityCapX(b.feed, d1, d2, b), accelerationLimitX(d1, d2, b.acceleration)));
}

// The cap is followable at u where the ü it needs (half its slope in x) lies within the
// admissible interval at x = cap. Where a velocity cap binds (feed, axis velocity, chord error)
// the interval is open; on the VLC itself it closes to a point, so the VLC is followable only
// where its slope is that point (within kVlcFollowSlack).
bool capFollowable(const PathPiece& p, double u, const SpeedBounds& bounds)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double xv = velocityCapX(p.feedCap, d1, d2, bounds);
    const double xa = accelerationLimitX(d1, d2, bounds.acceleration);
    const bool velocityBinds = xv < xa;
    const double h = 1e-6;
    const double ua = std::max(0.0, u - h), ub = std::min(1.0, u + h);
    auto capAt = [&](double v) {
        Vec3 e1, e2;
        if (p.kind == PathPiece::Kind::Quadratic) {
            e1 = d1 + (v - u) * d2; // P' is linear, P'' constant on a quadratic
            e2 = d2;
        } else {
            p.derivatives(v, e1, e2);
        }
        return velocityBinds ? velocityCapX(p.feedCap, e1, e2, bounds)
                             : accelerationLimitX(e1, e2, bounds.acceleration);
    };
    // Followable where every axis acceleration P_i''x + P_i'ü with ü = w (half the cap's slope
    // in x) stays within its bound. On the VLC the admissible interval of ü closes to a point:
    // allow for its rounding, measured on the axes' accelerations (a slack on ü itself would
    // grow without bound near a zero of some P_i', where that axis's ü bounds ±A_i/P_i' are
    // huge). The slope is taken on each side: the cap has kinks (they are nodes), and a
    // difference across one is the slope of neither side; the cap is followable at u where it
    // is from one side.
    const double x = velocityBinds ? xv : xa;
    const double slack = velocityBinds ? 1e-9 : kVlcFollowSlack;
    auto admissible = [&](double w) {
        for (int i = 0; i < 3; ++i)
            if (std::abs(d2[i] * x + d1[i] * w) > bounds.acceleration[i] * (1.0 + slack))
                return false;
        return true;
    };
    return (ub > u && admissible(0.5 * (capAt(ub) - x) / (ub - u))) ||
           (ua < u && admissible(0.5 * (x - capAt(ua)) / (u - ua)));
}

// Time along the cap: ∫ du/√x (the cap is smooth and positive).
double capTime(const PathPiece& p, const SpeedBounds& b, double ua, double ub)
{
    return geometry::gaussLegendre8([&](double u) { return 1.0 / std::sqrt(capX(p, u, b)); }, ua, ub);
}

// Time at speed v from ua to ub: the arc length over v, by the same quadrature of |P'| as
// capTime() makes of 1/√x where the cap is v.
double timeAtSpeed(const PathPiece& p, double ua, double ub, double v)
{
    return geometry::gaussLegendre8([&](double u) { return sigmaAt(p, u); }, ua, ub) / v;
}

} // namespace sp::planning
