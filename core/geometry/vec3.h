#pragma once
/// @file Vec3: the one point/vector type of core (Eigen, double precision, mm).

#include <Eigen/Core>
#include <Eigen/Geometry> // cross()

namespace sp::geometry {

using Vec3 = Eigen::Vector3d; ///< [mm] or [mm/unit parameter] for derivatives

/// Distance from `p` to the segment [a, b] [mm]; a degenerate segment is its end point.
/// The square of distanceToSegment(), without its square root: for comparisons in hot loops.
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

inline double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0)
        return (p - a).norm();
    double t = (p - a).dot(ab) / len2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return (p - (a + t * ab)).norm();
}

} // namespace sp::geometry
