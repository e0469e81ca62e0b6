#include "core/planning/profile_arc.h"

#include <gtest/gtest.h>

#include <vector>

using namespace sp::planning;

namespace {
PathPiece curvedSpan()
{
    PathPiece p;
    p.bz = {Vec3(0, 0, 0), Vec3(2, 1, 0), Vec3(4, 0, 0.5)};
    p.feedCap = 50.0;
    return p;
}
} // namespace

// An arc on the cap gives the cap; an arc on an integration curve gives that curve, with the
// acceleration of its axis from the bounds it was planned for.
TEST(ProfileArc, GivesTheCapOrItsIntegrationCurve)
{
    const std::vector<PathPiece> pieces{curvedSpan()};
    SpeedBounds b;
    b.acceleration = Vec3(1500, 2500, 800);
    ProfileArc onCap;
    onCap.axis = -1;
    onCap.u0 = 0.0;
    onCap.u1 = 1.0;
    ProfileArc onCurve = onCap;
    onCurve.axis = 1;
    onCurve.sign = -1;
    onCurve.uRef = 0.25;
    onCurve.h2Ref = 400.0;
    const IntegrationCurve c = curveOf(b, onCurve);
    EXPECT_EQ(c.axis, 1);
    EXPECT_EQ(c.sign, -1.0);
    EXPECT_EQ(c.accel, 2500.0);
    EXPECT_EQ(c.uRef, 0.25);
    EXPECT_EQ(c.h2Ref, 400.0);
    for (double u : {0.0, 0.3, 0.7, 1.0}) {
        EXPECT_EQ(arcXOn(pieces, b, onCap, u), capX(pieces[0], u, b)) << u;
        EXPECT_GT(arcXOn(pieces, b, onCurve, u), 0.0) << u;
        EXPECT_EQ(arcXOn(pieces, b, onCurve, u), curveX(pieces[0], c, u)) << u;
    }
    // Another axis's bound gives another curve.
    b.acceleration[1] = 500.0;
    EXPECT_NE(arcXOn(pieces, b, onCurve, 0.7), curveX(pieces[0], c, 0.7));
}
