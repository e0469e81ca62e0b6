#include "core/planning/extremal_curves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sp::planning;

namespace {
PathPiece line(const Vec3& a, const Vec3& b)
{
    PathPiece p;
    p.bz = {a, 0.5 * (a + b), b};
    p.feedCap = 1e6;
    return p;
}
} // namespace

// On a line along X, the forward extremal curve is X at its bound all the way: v² = 2·A_x·s,
// so x = u̇² = 2·A_x·u / L at the far end of [0, 1], from rest.
TEST(ExtremalCurves, OnALineAlongAnAxisAccelerateAtItsBound)
{
    const Vec3 A(2000, 3000, 1000);
    const double L = 10.0;
    const PathPiece p = line({0, 0, 0}, {L, 0, 0});
    std::vector<IntegrationCurve> curves;
    double xFar = 0.0;
    const double end = integrateExtremal(p, 0.0, 1.0, 0.0, +1.0, A, curves, xFar);
    EXPECT_EQ(end, 1.0);
    ASSERT_FALSE(curves.empty());
    EXPECT_EQ(curves.front().axis, 0);
    EXPECT_NEAR(xFar, 2.0 * A.x() / L, 1e-9 * A.x());
    for (double u : {0.25, 0.5, 1.0})
        EXPECT_NEAR(curveX(p, curves.back(), u), 2.0 * A.x() * u / L, 1e-9 * A.x()) << u;
}

// Backward from the far end the curve decelerates at the bound towards it: the mirror image.
TEST(ExtremalCurves, BackwardFromTheEndMirrorsForward)
{
    const Vec3 A(2000, 3000, 1000);
    const PathPiece p = line({0, 0, 0}, {0, 8, 6}); // Y and Z move: Z's bound binds first
    std::vector<IntegrationCurve> fwd, bwd;
    double xf = 0.0, xb = 0.0;
    integrateExtremal(p, 0.0, 1.0, 0.0, +1.0, A, fwd, xf);
    integrateExtremal(p, 0.0, 1.0, 0.0, -1.0, A, bwd, xb);
    EXPECT_NEAR(xf, xb, 1e-9 * xf);
    ASSERT_FALSE(fwd.empty());
    ASSERT_FALSE(bwd.empty());
    EXPECT_EQ(fwd.front().axis, 2);
    EXPECT_EQ(bwd.back().axis, 2);
    // Z at 1000 mm/s² moves 6 of the 10 mm: the speed along the line is 2·(1000/0.6)·s.
    EXPECT_NEAR(xf * 100.0, 2.0 * (1000.0 / 0.6) * 10.0, 1e-6);
}
