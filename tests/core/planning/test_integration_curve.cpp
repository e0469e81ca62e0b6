#include "core/planning/integration_curve.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::planning;

TEST(IntegrationCurve, HoldsTheControlAxisAtItsBound)
{
    // Along a quadratic span, the closed-form curve of eq. (6) must give the control axis
    // exactly s·A_H: a_H = H''·x + H'·x'/2 with x = v²/σ² (x' by central differences).
    const sp::geometry::QuadraticBezier path{{0, 0, 0}, {10, 4, 1}, {18, -3, 2}};
    for (int axis : {0, 1}) {
        for (double sign : {1.0, -1.0}) {
            const double A = 2000.0;
            const auto c = IntegrationCurve::through(path, axis, sign, A, 0.3, 120.0);
            EXPECT_NEAR(std::sqrt(c.speedSquared(path, 0.3)), 120.0, 1e-9);
            for (double u = 0.25; u <= 0.35; u += 0.01) {
                auto x = [&](double uu) { return c.speedSquared(path, uu) / path.derivative(uu).squaredNorm(); };
                const double h = 1e-6;
                if (x(u - h) <= 0 || x(u + h) <= 0)
                    continue;
                const double dx = (x(u + h) - x(u - h)) / (2 * h);
                const double a = path.secondDerivative()[axis] * x(u) + path.derivative(u)[axis] * dx / 2;
                EXPECT_NEAR(a, sign * A, 1e-3 * A) << "axis " << axis << " u=" << u;
            }
        }
    }
}
