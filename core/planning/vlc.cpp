#include "core/planning/vlc.h"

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
    const double sigma = d1.norm();
    if (sigma <= 0.0)
        return 0.0;
    double v = b.feed;
    const double xa = accelerationLimitX(d1, d2, b.acceleration);
    if (std::isfinite(xa))
        v = std::min(v, std::sqrt(xa) * sigma);
    for (int i = 0; i < 3; ++i)
        if (d1[i] != 0.0)
            v = std::min(v, b.velocity[i] * sigma / std::abs(d1[i]));
    if (b.chordError > 0.0) {
        const double kappa = d1.cross(d2).norm() / (sigma * sigma * sigma);
        if (kappa > 0.0) {
            const double rho = 1.0 / kappa;
            const double delta = std::min(b.chordError, rho);
            v = std::min(v, 2.0 / b.period * std::sqrt(2.0 * rho * delta - delta * delta));
        }
    }
    return v;
}

} // namespace sp::planning
