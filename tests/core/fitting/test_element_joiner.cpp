#include "core/fitting/element_joiner.h"

#include <gtest/gtest.h>

#include <vector>

using namespace sp::fitting;
using sp::geometry::QuadraticBSpline;
using sp::geometry::Vec3;

namespace {
// A straight polyline with a right-angle corner at point 5: (0..5, 0) then (5, 1..5).
std::vector<Vec3> lShape()
{
    std::vector<Vec3> p;
    for (int i = 0; i <= 5; ++i)
        p.emplace_back(i, 0, 0);
    for (int i = 1; i <= 5; ++i)
        p.emplace_back(5, i, 0);
    return p;
}
} // namespace

// Lines that fit one chord become one line; a line that does not, another element.
TEST(ElementJoiner, MergesLinesWithinOneChord)
{
    const std::vector<Vec3> p = lShape();
    FitOptions o;
    o.cornerBlend = false;
    FittedPath path;
    ElementJoiner j(p, o, path, nullptr);
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
        j.offerLine(k, k + 1);
    j.flushGroup();
    const std::vector<RunElement> out = j.take();
    ASSERT_EQ(out.size(), 2u);
    EXPECT_FALSE(out[0].spline);
    EXPECT_EQ(out[0].first, 0u);
    EXPECT_EQ(out[0].last, 5u);
    EXPECT_EQ(out[1].first, 5u);
    EXPECT_EQ(out[1].last, 10u);
    EXPECT_EQ(path.stats.lines, 2u);
    EXPECT_EQ(path.stats.c0Unblended, 1u);
    EXPECT_TRUE(chordFits(p, 0, 5, o.tolerance));
    EXPECT_FALSE(chordFits(p, 0, 6, o.tolerance));
}

// With blends, the corner between the two lines is blended within the corner tolerance: the
// two lines and the blend become one spline from the first point to the last.
TEST(ElementJoiner, BlendsACornerIntoOneSpline)
{
    const std::vector<Vec3> p = lShape();
    FitOptions o;
    FittedPath path;
    ElementJoiner j(p, o, path, nullptr);
    j.offerLine(0, 5);
    j.offerLine(5, 10);
    j.flushGroup();
    const std::vector<RunElement> out = j.take();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].spline);
    EXPECT_EQ(out[0].first, 0u);
    EXPECT_EQ(out[0].last, 10u);
    EXPECT_EQ(path.stats.blendedCorners, 1u);
    ASSERT_EQ(path.splines.size(), 1u);
    const QuadraticBSpline& s = path.splines[0];
    EXPECT_NEAR((s.controlPoints.front() - p.front()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.controlPoints.back() - p.back()).norm(), 0.0, 1e-12);
    EXPECT_LE(path.stats.maxDeviation, o.tolerance);
    ASSERT_EQ(path.splineInfo.size(), 1u);
    EXPECT_EQ(path.splineInfo[0].blendSpans.size(), 1u);
}

// A plunge along Z meeting a cut at constant Z is a stop, not a blend.
TEST(ElementJoiner, APlungeMeetingAFlatCutStops)
{
    const std::vector<Vec3> p{{0, 0, 5}, {0, 0, 0}, {10, 0, 0}};
    FitOptions o;
    FittedPath path;
    ElementJoiner j(p, o, path, nullptr);
    j.offerLine(0, 1);
    j.offerLine(1, 2);
    j.flushGroup();
    EXPECT_EQ(j.take().size(), 2u);
    EXPECT_EQ(path.stats.c0Plunges, 1u);
    EXPECT_EQ(path.stats.blendedCorners, 0u);
}
