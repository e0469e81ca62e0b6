#pragma once
/// @file Integration curves in closed form (paper §4.1, eq. (6)).

#include "core/geometry/quadratic_bezier.h"

namespace sp::planning {

/// The motion that holds axis H at acceleration s·A_H (s = ±1) along a path: with ḣ the axis
/// speed, d(ḣ²)/dH = 2ḧ = 2sA_H, so ḣ² = n + 2sA_H·H(u) and, since ḣ = H'·v/σ,
/// v² = (σ/H')²·(n + 2sA_H·H(u)) — eq. (6). Valid where H' ≠ 0 (the control axis moves).
struct IntegrationCurve {
    int axis = 0;       ///< H: 0, 1, 2 for X, Y, Z
    double sign = 1.0;  ///< s
    double accel = 0.0; ///< A_H [mm/s²]
    double n = 0.0;     ///< the constant of eq. (6) [mm²/s²]

    /// The curve of control axis `axis` through speed v at parameter u of `path`.
    static IntegrationCurve through(const geometry::QuadraticBezier& path, int axis, double sign,
                                    double accel, double u, double v);
    /// v² at u [mm²/s²]; negative where the curve cannot reach (the motion would reverse).
    double speedSquared(const geometry::QuadraticBezier& path, double u) const;
};

} // namespace sp::planning
