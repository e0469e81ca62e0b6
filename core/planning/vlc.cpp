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

double constantCapOn(const PathPiece& p, const SpeedBounds& b, double u0, double u1, double* maxCurvature)
{
    if (p.kind != PathPiece::Kind::Quadratic)
        return 0.0;
    const Vec3 a = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2; // P' = bv + 2a·u, P'' = 2a
    const Vec3 bv = 2.0 * (p.bz.p1 - p.bz.p0);
    const double aa = a.squaredNorm();
    const double um = aa > 0.0 ? std::clamp(-a.dot(bv) / (2.0 * aa), u0, u1) : u0;
    const Vec3 dm = bv + 2.0 * um * a;
    const double s2min = dm.squaredNorm();
    if (!(s2min > 0.0))
        return 0.0;
    double v = p.feedCap;
    const bool straight = p.straight();
    if (!axisVelocitiesWithinFeed(bv + 2.0 * u0 * a, bv + 2.0 * u1 * a, s2min, v, b.velocity)) {
        if (!straight)
            return 0.0;
        const double s = std::sqrt(s2min);
        for (int i = 0; i < 3; ++i)
            if (bv[i] != 0.0)
                v = std::min(v, b.velocity[i] * s / std::abs(bv[i]));
    }
    // A line (P'' only the rounding of its midpoint, straight()) has no VLC and no chord error:
    // the velocity caps are all. (What eqs. (7)-(8) make of that rounding is some 1e9 times its
    // speed limit at the axis bounds, and the chord error's radius as large.)
    if (straight) {
        if (maxCurvature)
            *maxCurvature = 0.0;
        return v;
    }
    const double xMax = v * v / s2min * kBoundSlack;
    auto vlcAbove = [&](double u) {
        return accelerationLimitX(bv + 2.0 * u * a, 2.0 * a, b.acceleration) > xMax;
    };
    if (!vlcAbove(u0) || !vlcAbove(u1))
        return 0.0;
    for (int i = 0; i < 3; ++i)
        if (a[i] != 0.0) {
            const double r = -bv[i] / (2.0 * a[i]);
            if (r > u0 && r < u1 && !vlcAbove(r))
                return 0.0;
        }
    const double cross = dm.cross(2.0 * a).norm();
    const double rho = cross > 0.0 ? s2min * std::sqrt(s2min) / cross : 0.0;
    if (rho > 0.0 && b.chordError > 0.0 &&
        !(chordErrorBoundT2(rho, b.chordError) / (b.period * b.period) > v * v * kBoundSlack))
        return 0.0;
    if (maxCurvature)
        *maxCurvature = rho > 0.0 ? 1.0 / rho : 0.0;
    return v;
}

namespace {

// The slopes dx/du at u of the caps of a quadratic span that attain the binding one there, the
// velocity caps' (feed, axis velocity, chord error) or the VLC's, in closed form: P' is linear
// and P'' constant on a span, so σ² has the derivative 2P'·P'', |P' × P''| and each pair
// bound's denominator |P_i''P_j' − P_j''P_i'| are constant, and the chord-error cap depends on u
// through σ and ρ = σ³/|P' × P''| only. At a kink two caps (or both signs of a |P_i'| at its
// zero) attain the least value, and the slopes of both sides are returned. `x` is the binding
// cap as velocityCapX() or accelerationLimitX() gives it.
template <typename Emit>
void bindingCapSlopes(const Vec3& d1, const Vec3& d2, double x, bool velocityBinds, double feed,
                      const SpeedBounds& b, Emit emit)
{
    auto attains = [&](double xi) { return std::abs(xi - x) <= 1e-12 * x; };
    const double s2 = d1.squaredNorm();
    const double ds2 = 2.0 * d1.dot(d2); // (σ²)'
    if (velocityBinds) {
        if (attains(feed * feed / s2))
            emit(-feed * feed * ds2 / (s2 * s2));
        for (int i = 0; i < 3; ++i)
            if (d1[i] != 0.0 && attains(b.velocity[i] * b.velocity[i] / (d1[i] * d1[i])))
                emit(-2.0 * b.velocity[i] * b.velocity[i] * d2[i] / (d1[i] * d1[i] * d1[i]));
        if (b.chordError > 0.0) {
            const double cross = d1.cross(d2).norm();
            if (cross > 0.0) {
                const double sigma = std::sqrt(s2);
                const double rho = s2 * sigma / cross;
                const double drho = 1.5 * sigma * ds2 / cross;
                const double c = chordErrorBoundT2(rho, b.chordError);
                const double dc = 8.0 * std::min(b.chordError, rho) * drho; // δ fixed, or δ = ρ
                const double t2 = b.period * b.period;
                if (attains(c / (t2 * s2)))
                    emit((dc * s2 - c * ds2) / (t2 * s2 * s2));
            }
        }
        return;
    }
    const Vec3& A = b.acceleration;
    bool any = false;
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            const double den = std::abs(d2[i] * d1[j] - d2[j] * d1[i]);
            if (!(den > 0.0) || !attains((A[i] * std::abs(d1[j]) + A[j] * std::abs(d1[i])) / den))
                continue;
            // d|P_k'|/du = sign(P_k')·P_k'', both signs at a zero.
            for (double si : {-1.0, 1.0})
                for (double sj : {-1.0, 1.0})
                    if (si * d1[i] >= 0.0 && sj * d1[j] >= 0.0) {
                        emit((A[i] * sj * d2[j] + A[j] * si * d2[i]) / den);
                        any = true;
                    }
        }
    if (!any)
        emit(0.0); // a still axis's A_i/|P_i''| alone, or no bound at all
}

} // namespace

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
    // Followable where every axis acceleration P_i''x + P_i'ü with ü = w (half the cap's slope
    // in x) stays within its bound. On the VLC the admissible interval of ü closes to a point:
    // allow for its rounding, measured on the axes' accelerations (a slack on ü itself would
    // grow without bound near a zero of some P_i', where that axis's ü bounds ±A_i/P_i' are
    // huge). The slope is taken on each side: the cap has kinks (they are nodes), and the cap
    // is followable at u where it is from one side.
    const double x = velocityBinds ? xv : xa;
    const double slack = velocityBinds ? 1e-9 : kVlcFollowSlack;
    auto admissible = [&](double w) {
        for (int i = 0; i < 3; ++i)
            if (std::abs(d2[i] * x + d1[i] * w) > bounds.acceleration[i] * (1.0 + slack))
                return false;
        return true;
    };
    if (p.kind == PathPiece::Kind::Quadratic) {
        if (!(x > 0.0) || !std::isfinite(x))
            return true; // at rest, or on a line whose speed no cap bounds
        bool ok = false;
        bindingCapSlopes(d1, d2, x, velocityBinds, p.feedCap, bounds, [&](double slope) {
            ok = ok || admissible(0.5 * slope);
        });
        return ok;
    }
    // On an arc the slope is a one-sided difference over h of the parameter.
    const double h = 1e-6;
    const double ua = std::max(0.0, u - h), ub = std::min(1.0, u + h);
    auto capAt = [&](double v) {
        Vec3 e1, e2;
        p.derivatives(v, e1, e2);
        return velocityBinds ? velocityCapX(p.feedCap, e1, e2, bounds)
                             : accelerationLimitX(e1, e2, bounds.acceleration);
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
// capTime() makes of 1/√x where the cap is v. On a line |P'| is one constant (straight()), and the
// length is that times ub − ua: half the pieces of a relief, each step of which would otherwise
// take eight evaluations.
double timeAtSpeed(const PathPiece& p, double ua, double ub, double v)
{
    if (p.straight())
        return sigmaAt(p, 0.5 * (ua + ub)) * (ub - ua) / v;
    return geometry::gaussLegendre8([&](double u) { return sigmaAt(p, u); }, ua, ub) / v;
}

} // namespace sp::planning
