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
