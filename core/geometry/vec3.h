#pragma once
/// @file Vec3: the one point/vector type of core (Eigen, double precision, mm).

#include <Eigen/Core>
#include <Eigen/Geometry> // cross()

#include <cmath>

namespace sp::geometry {

using Vec3 = Eigen::Vector3d; ///< [mm] or [mm/unit parameter] for derivatives

/// The square of the distance from `p` to the segment [a, b] [mm²]; a degenerate segment is its
/// end point. For comparisons in hot loops: no square root.
inline double squaredDistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a, ap = p - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0)
        return ap.squaredNorm();
    double t = ap.dot(ab) / len2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return (ap - t * ab).squaredNorm();
}

/// Distance from `p` to the segment [a, b] [mm]; a degenerate segment is its end point.
inline double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    return std::sqrt(squaredDistanceToSegment(p, a, b));
}

} // namespace sp::geometry
