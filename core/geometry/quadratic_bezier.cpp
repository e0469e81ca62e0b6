#include "core/geometry/quadratic_bezier.h"

#include "core/geometry/polynomial.h"

#include <array>

namespace sp::geometry {

QuadraticBezier QuadraticBezier::through(const Vec3& a, const Vec3& b, const Vec3& c, double ub)
{
    const double w = 1.0 - ub;
    const double denom = 2.0 * ub * w;
    QuadraticBezier bz{a, 0.5 * (a + c), c};
    if (denom > 0.0)
        bz.p1 = (b - w * w * a - ub * ub * c) / denom;
    return bz;
}

double QuadraticBezier::distanceTo(const Vec3& p, double* uClosest) const
{
    // B(u) − p = A u² + 2 Bv u + C with A = p0 − 2p1 + p2, Bv = p1 − p0, C = p0 − p.
    // d/du |B − p|² / 4 = |A|² u³ + 3 A·Bv u² + (2|Bv|² + A·C) u + Bv·C.
    const Vec3 A = p0 - 2.0 * p1 + p2;
    const Vec3 Bv = p1 - p0;
    const Vec3 C = p0 - p;
    std::array<double, 3> roots{};
    const int n = solveCubic(A.squaredNorm(), 3.0 * A.dot(Bv), 2.0 * Bv.squaredNorm() + A.dot(C),
                             Bv.dot(C), roots);
    double bestU = 0.0;
    double best = (p0 - p).squaredNorm();
    const double d1 = (p2 - p).squaredNorm();
    if (d1 < best) {
        best = d1;
        bestU = 1.0;
    }
    for (int i = 0; i < n; ++i) {
        const double u = roots[i];
        if (u > 0.0 && u < 1.0) {
            const double d = (point(u) - p).squaredNorm();
            if (d < best) {
                best = d;
                bestU = u;
            }
        }
    }
    if (uClosest != nullptr)
        *uClosest = bestU;
    return std::sqrt(best);
}

} // namespace sp::geometry
