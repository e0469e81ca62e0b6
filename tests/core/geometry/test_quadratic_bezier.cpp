#include "core/geometry/polynomial.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sp::geometry;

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
