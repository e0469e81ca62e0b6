#pragma once
/// @file The path as the planner sees it: quadratic pieces (spline spans and lines, which are
/// straight quadratics) and circular/helical arcs, each on u ∈ [0, 1].

#include "core/fitting/fitted_path.h"
#include "core/util/defaults.h"
#include "core/gcode/program.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/machine/machine_profile.h"
#include "core/util/tolerances.h"

#include <vector>

namespace sp::planning {

using geometry::QuadraticBezier;
using geometry::Vec3;

struct PathPiece {
    enum class Kind : std::uint8_t { Quadratic, Arc };
    Kind kind = Kind::Quadratic;
    QuadraticBezier bz{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}; ///< Quadratic: the span; a line has its middle point at the midpoint
    // Arc: P(u) = center + r(u) (cos θ e1 + sin θ e2) + u·rise·normal, θ = theta0 + u·sweep,
    // r(u) = radius + u·radiusChange: the end radius of a G2/G3 may differ from the start's
    // within the reader's tolerance, and the radius is blended as LinuxCNC does, so that the
    // arc ends exactly at its programmed end point.
    // The plane's axes e1, e2 and its normal are coordinate axes (G17/G18/G19), kept as indices:
    // a million-line program has a hundred thousand pieces.
    Vec3 center = Vec3::Zero();
    std::int8_t a0 = 0, a1 = 1, an = 2; ///< e1 = Unit(a0), e2 = Unit(a1), normal = Unit(an)
    double radius = 0.0, radiusChange = 0.0, theta0 = 0.0, sweep = 0.0, rise = 0.0;
    double feedCap = 0.0;     ///< tangential speed bound of this piece [mm/s]
    bool rapid = false;
    std::uint32_t segment = 0; ///< index into FittedPath::segments
    bool stopBefore = false;   ///< the path has a tangent discontinuity at its start

    Vec3 point(double u) const;
    /// P'(u) and P''(u). The planner asks for them at every sample of every step: the
    /// quadratic case is inline.
    void derivatives(double u, Vec3& d1, Vec3& d2) const
    {
        if (kind == Kind::Quadratic) {
            d1 = bz.derivative(u);
            d2 = bz.secondDerivative();
            return;
        }
        arcDerivatives(u, d1, d2);
    }
    double length() const; ///< arc length [mm]
    /// A line: a quadratic whose P'' (twice p0 − 2p1 + p2) is rounding, at most 1e-9 of P'
    /// (a line's middle point is the midpoint, computed: some 1e-16 of the coordinates).
    bool straight() const
    {
        if (kind != Kind::Quadratic)
            return false;
        const Vec3 a = bz.p0 - 2.0 * bz.p1 + bz.p2;
        return a.squaredNorm() <= 1e-18 * (4.0 * (bz.p1 - bz.p0).squaredNorm());
    }
    /// P_axis(ub) − P_axis(ua), computed without cancellation [mm].
    double coordinateDelta(int axis, double ua, double ub) const
    {
        if (kind != Kind::Quadratic)
            return arcCoordinateDelta(axis, ua, ub);
        const double a = bz.p0[axis] - 2.0 * bz.p1[axis] + bz.p2[axis];
        const double b = 2.0 * (bz.p1[axis] - bz.p0[axis]);
        return (ub - ua) * (a * (ua + ub) + b);
    }

private:
    void arcDerivatives(double u, Vec3& d1, Vec3& d2) const;
    double arcCoordinateDelta(int axis, double ua, double ub) const;
};

/// σ = |P'(u)|, the parametric speed of a piece at u [mm].
inline double sigmaAt(const PathPiece& p, double u)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    return d1.norm();
}

/// Junctions whose tangent directions differ by more than this are corners: the speed must be
/// zero there under finite acceleration [rad].
inline constexpr double kCornerAngle = util::kCornerAngleRad;

/// What the plan takes beside the machine (its feeds and bounds): how the program's feeds and
/// its corners are run.
struct PlanOptions {
    bool ignoreProgramFeed = false; ///< every cut at the machine's maxFeed
    /// The deviation the controller may take where it blends the corner between two lines
    /// (fitting::PathSegment::blendIn) [mm]: planned as one quadratic span tangent to both,
    /// with its control point at the corner, cut at most half of either line. 0: no such blends.
    double controllerBlend = 0.0;
};

/// The pieces of a fitted path, in order, with their feed caps (the machine's rapid and
/// cutting feeds, the program's) and the stops between them.
std::vector<PathPiece> buildPieces(const fitting::FittedPath& path, const machine::MachineProfile& machine,
                                   const PlanOptions& options);

} // namespace sp::planning
