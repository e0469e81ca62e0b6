#include "core/geometry/polynomial.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sp::geometry;

TEST(QuadraticBSpline, BezierSpansAgreeWithDeBoorAndJoinC1)
{
    QuadraticBSpline s;
    s.knots = {0, 0, 0, 1, 2.5, 4, 4, 4};
    s.controlPoints = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {5, 1, 0}, {6, 0, 2}};
    ASSERT_TRUE(s.valid());
    const auto spans = s.toBezier();
    ASSERT_EQ(spans.size(), 3u);
    ASSERT_EQ(s.spanCount(), 3u);
    for (std::size_t i = 0; i + 1 < spans.size(); ++i) {
        EXPECT_LT((spans[i].p2 - spans[i + 1].p0).norm(), 1e-12);
        // C1 in the spline parameter: dC/du = B'(1)/h_i = B'(0)/h_{i+1}.
        const double h0 = s.spanEnd(i) - s.spanStart(i), h1 = s.spanEnd(i + 1) - s.spanStart(i + 1);
        EXPECT_LT((spans[i].derivative(1) / h0 - spans[i + 1].derivative(0) / h1).norm(), 1e-12);
    }
    EXPECT_LT((s.point(0) - s.controlPoints.front()).norm(), 1e-12);
    EXPECT_LT((s.point(4) - s.controlPoints.back()).norm(), 1e-12);
    EXPECT_LT((s.point(1.75) - spans[1].point(0.5)).norm(), 1e-12);
}

TEST(QuadraticBSpline, ValidRejectsBrokenKnotVectors)
{
    QuadraticBSpline s;
    s.controlPoints = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}};
    s.knots = {0, 0, 0, 1, 1, 1};
    EXPECT_TRUE(s.valid());
    s.knots = {0, 0, 0, 1, 1};
    EXPECT_FALSE(s.valid());
    s.knots = {0, 0, 1, 1, 1, 1};
    EXPECT_FALSE(s.valid());
    s.knots = {0, 0, 0, 0, 0, 0};
    EXPECT_FALSE(s.valid());
}
