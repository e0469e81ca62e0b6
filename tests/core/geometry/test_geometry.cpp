#include "core/geometry/polynomial.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sp::geometry;

TEST(Polynomial, CubicRootsOfKnownPolynomials)
{
    struct Case {
        double a, b, c, d;
        std::vector<double> roots;
    } cases[] = {
        {1, -6, 11, -6, {1, 2, 3}},
        {2, 0, 0, -16, {2}},
        {0, 1, -3, 2, {1, 2}},  // degenerate: quadratic
        {0, 0, 2, -1, {0.5}},   // linear
        {1, -3, 3, -1, {1}},    // triple root
    };
    for (const auto& c : cases) {
        std::array<double, 3> r{};
        const int n = solveCubic(c.a, c.b, c.c, c.d, r);
        std::vector<double> got(r.begin(), r.begin() + n);
        std::sort(got.begin(), got.end());
        for (double expected : c.roots) {
            const bool found = std::any_of(got.begin(), got.end(),
                                           [&](double x) { return std::abs(x - expected) < 1e-5; });
            EXPECT_TRUE(found) << "missing root " << expected << " of " << c.a << "x³+" << c.b
                               << "x²+" << c.c << "x+" << c.d;
        }
    }
}

TEST(QuadraticBezier, ThroughThreePointsHitsTheMiddleAtItsParameter)
{
    const Vec3 a(0, 0, 0), b(1, 2, 0.5), c(3, 0, 1);
    for (double u : {0.2, 0.5, 0.7}) {
        const QuadraticBezier bz = QuadraticBezier::through(a, b, c, u);
        EXPECT_LT((bz.point(u) - b).norm(), 1e-12);
        EXPECT_LT((bz.point(0) - a).norm(), 1e-12);
        EXPECT_LT((bz.point(1) - c).norm(), 1e-12);
    }
}

TEST(QuadraticBezier, ExactDistanceMatchesDenseSampling)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-5, 5);
    for (int round = 0; round < 200; ++round) {
        const QuadraticBezier bz{{U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}};
        const Vec3 p(U(rng), U(rng), U(rng));
        double brute = 1e300;
        for (int k = 0; k <= 20000; ++k)
            brute = std::min(brute, (bz.point(k / 20000.0) - p).norm());
        const double exact = bz.distanceTo(p);
        EXPECT_LE(exact, brute + 1e-12) << "round " << round;
        EXPECT_NEAR(exact, brute, 1e-3) << "round " << round;
    }
}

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
