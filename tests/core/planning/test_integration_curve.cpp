#include "core/planning/integration_curve.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::planning;

namespace {
PathPiece span()
{
    PathPiece p;
    p.bz = {{0, 0, 0}, {10, 4, 1}, {18, -3, 2}};
    p.feedCap = 1e9;
    return p;
}
} // namespace

TEST(IntegrationCurve, HoldsTheControlAxisAtItsBound)
{
    // Along a quadratic span, the closed-form curve of eq. (6) gives the control axis exactly
    // s·A_H: a_H = H''·x + H'·x'/2, with x' from curveSlopeAt() and from central differences.
    const PathPiece p = span();
    for (int axis : {0, 1}) {
        for (double sign : {1.0, -1.0}) {
            const double A = 2000.0, u0 = 0.3, v = 120.0;
            const double x0 = v * v / sigmaAt(p, u0) / sigmaAt(p, u0);
            const IntegrationCurve c = curveThrough(p, axis, sign, A, u0, x0);
            EXPECT_NEAR(curveX(p, c, u0), x0, 1e-9 * x0);
            for (double u = 0.25; u <= 0.35; u += 0.01) {
                Vec3 d1, d2;
                p.derivatives(u, d1, d2);
                const double x = curveXAt(p, c, u, d1, d2);
                if (!(x > 0.0))
                    continue;
                const double slope = curveSlopeAt(p, c, u, d1, d2);
                const double h = 1e-6;
                EXPECT_NEAR(slope, (curveX(p, c, u + h) - curveX(p, c, u - h)) / (2 * h), 1e-5 * std::abs(slope) + 1e-3);
                EXPECT_NEAR(d2[axis] * x + d1[axis] * slope / 2, sign * A, 1e-9 * A) << "axis " << axis << " u=" << u;
            }
        }
    }
}

TEST(IntegrationCurve, TimeIsTheIntegralOfTheParameterRate)
{
    // dt = du/u̇ = du/√x: the closed form (Δḣ/(sA)) against a fine midpoint sum.
    const PathPiece p = span();
    const IntegrationCurve c = curveThrough(p, 0, 1.0, 2000.0, 0.2, 4.0);
    const double ua = 0.2, ub = 0.4;
    double sum = 0.0;
    const int n = 200000;
    for (int k = 0; k < n; ++k)
        sum += (ub - ua) / n / std::sqrt(curveX(p, c, ua + (k + 0.5) * (ub - ua) / n));
    EXPECT_NEAR(curveTime(p, c, ua, ub), sum, 1e-8 * sum);
}

TEST(IntegrationCurve, NextEventIsWhereAnotherAxisMeetsItsBound)
{
    // Held at X's bound, the curve has Y beyond its own bound at first; the next event is where
    // Y's acceleration comes back to its bound (the cubic of §4.1). The violation counts the
    // control axis too, which is at its bound all along: it is positive before the event and
    // zero from there on.
    const PathPiece p = span();
    const Vec3 A(2000.0, 300.0, 1000.0);
    const double u0 = 0.1;
    const IntegrationCurve c = curveThrough(p, 0, 1.0, A[0], u0, 0.5);
    const double e = nextEvent(p, c, u0, 1.0, 1.0, A);
    ASSERT_LT(e, 1.0) << "Y meets its bound on the span";
    EXPECT_NEAR(violation(p, c, e, A), 0.0, 1e-9);
    for (double u = u0; u < e - 1e-6; u += (e - u0) / 50)
        EXPECT_GT(violation(p, c, u, A), 0.0) << u;
    for (double u = e + 1e-3; u < std::min(1.0, e + 0.05); u += 0.005)
        EXPECT_LE(violation(p, c, u, A), 1e-9) << "Y within its bound past the event, u=" << u;
}
