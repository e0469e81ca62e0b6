#pragma once
/// @file Quadratic Bézier curve B(u) = (1−u)²P0 + 2u(1−u)P1 + u²P2, u ∈ [0, 1].

#include "core/geometry/vec3.h"

namespace sp::geometry {

struct QuadraticBezier {
    Vec3 p0, p1, p2; ///< control points [mm]

    Vec3 point(double u) const
    {
        const double w = 1.0 - u;
        return w * w * p0 + 2.0 * u * w * p1 + u * u * p2;
    }
    /// dB/du [mm]
    Vec3 derivative(double u) const { return 2.0 * ((1.0 - u) * (p1 - p0) + u * (p2 - p1)); }
    /// d²B/du², constant on the span [mm]
    Vec3 secondDerivative() const { return 2.0 * (p2 - 2.0 * p1 + p0); }

    /// The part over [s, t] as a Bézier curve of its own (blossoming): same points, same
    /// tangent directions at the cut.
    QuadraticBezier piece(double s, double t) const
    {
        const Vec3 mid = (1 - s) * (1 - t) * p0 + ((1 - s) * t + s * (1 - t)) * p1 + s * t * p2;
        return {point(s), mid, point(t)};
    }

    /// Quadratic Bézier through a, b, c with b reached at parameter `ub` ∈ (0, 1) (paper §3.2:
    /// chord-length parameter of the middle point).
    static QuadraticBezier through(const Vec3& a, const Vec3& b, const Vec3& c, double ub);

    /// Distance from `p` to the curve [mm], exact: the stationary points of |B(u)−p|² are the
    /// real roots of a cubic, compared with both end points. Writes the closest parameter.
    double distanceTo(const Vec3& p, double* uClosest = nullptr) const;

    /// Upper bound of the arc length between u0 and u1 [mm]: |B'| is the norm of a linear
    /// function, hence convex, so its maximum over [u0, u1] is at an end.
    double arcLengthBound(double u0, double u1) const
    {
        const double s = std::max(derivative(u0).norm(), derivative(u1).norm());
        return s * (u1 - u0);
    }
};

} // namespace sp::geometry
