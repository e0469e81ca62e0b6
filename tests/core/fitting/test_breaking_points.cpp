#include "core/fitting/breaking_points.h"

#include "core/fitting/curvature.h"
#include "tests/core/fitting/sample_paths.h"

#include <gtest/gtest.h>

#include <vector>

using namespace sp::fitting;
using sp::geometry::Vec3;

namespace {
BreakingPoints breaksOf(const std::vector<Vec3>& p, const sp::machine::MachineProfile& m, const FitOptions& o,
                        FittedPath& path)
{
    const std::vector<double> s = cumulativeLength(p);
    return findBreakingPoints(p, s, discreteCurvature(p, s, o.window()), m, o, path);
}

// A polyline of short segments along X, then one long segment, then short ones again.
std::vector<Vec3> withALongSegment(double longLength)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= 10; ++i)
        p.emplace_back(0.1 * i, 0, 0);
    for (int i = 0; i <= 10; ++i)
        p.emplace_back(1.0 + longLength + 0.1 * i, 0, 0);
    return p;
}
} // namespace

// §3.1 by distance: both ends of a segment longer than the break length break, and the
// segment is marked; the run's ends are breaking points but not counted.
TEST(BreakingPoints, BothEndsOfALongSegment)
{
    FitOptions o;
    sp::machine::MachineProfile m;
    m.breakLength = 5.0;
    FittedPath path;
    const std::vector<Vec3> p = withALongSegment(6.0);
    const BreakingPoints b = breaksOf(p, m, o, path);
    ASSERT_EQ(b.point.size(), p.size());
    EXPECT_TRUE(b.point.front());
    EXPECT_TRUE(b.point.back());
    EXPECT_TRUE(b.point[10]);
    EXPECT_TRUE(b.point[11]);
    EXPECT_TRUE(b.longSegment[10]);
    EXPECT_FALSE(b.longSegment[9]);
    EXPECT_EQ(path.stats.distanceBreaks, 2u);
    EXPECT_EQ(path.breakingPoints.size(), 2u);
    // Shorter than the break length: no break inside.
    FittedPath short_;
    const BreakingPoints none = breaksOf(withALongSegment(4.0), m, o, short_);
    EXPECT_EQ(std::count(none.point.begin(), none.point.end(), 1), 2);
    EXPECT_EQ(short_.stats.distanceBreaks, 0u);
}

// §3.1 by curvature: a sharp corner (the curvature far above κmax) breaks once, however finely
// its legs are sampled; a smooth curve whose turns a spline takes within the tolerance does not.
TEST(BreakingPoints, OneAtASharpCornerNoneOnATightSmoothCurve)
{
    FitOptions o;
    sp::machine::MachineProfile m;
    std::vector<Vec3> corner;
    for (int i = 0; i <= 50; ++i)
        corner.emplace_back(0.02 * i, 0, 0);
    for (int i = 1; i <= 50; ++i)
        corner.emplace_back(1.0, 0.02 * i, 0);
    FittedPath path;
    const BreakingPoints b = breaksOf(corner, m, o, path);
    EXPECT_EQ(path.stats.curvatureBreaks, 1u);
    EXPECT_TRUE(b.point[50]);

    // A circle of radius 2 mm sampled every 0.3 mm, fitted for F10000: every vertex is above
    // κmax, and every turn is absorbable.
    m.maxFeed = 10000.0 / 60.0;
    const std::vector<Vec3> circle = sp::testing::circle(2.0, 42, 1.0);
    FittedPath smooth;
    breaksOf(circle, m, o, smooth);
    EXPECT_EQ(smooth.stats.curvatureBreaks, 0u);
    EXPECT_TRUE(absorbableTurn(circle, 0, 1, 2, o.tolerance));
    EXPECT_FALSE(absorbableTurn(corner, 0, 50, 100, o.tolerance));
}
