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

// cubicRootFreeOn() may only say "no root" where there is none: on random cubics and intervals
// it clears, the polynomial (in long double, at 257 places) keeps one sign. It must also clear
// most intervals where solveCubic() finds no root nearby (else it saves nothing). (Against
// solveCubic()'s roots this would not hold: with a leading coefficient 1e-9 of the others, one
// of its roots can land where the polynomial has none.)
TEST(Polynomial, RootFreeIntervalsHoldNoRoot)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coef(-10.0, 10.0), place(-2.0, 2.0), width(0.0, 1.0);
    int cleared = 0, farFromRoots = 0;
    for (int k = 0; k < 100000; ++k) {
        // Cubics through chosen roots (two of them close together) and with random coefficients.
        double a, b, c, d;
        if (k % 2 == 0) {
            const double r0 = place(rng), r1 = r0 + 1e-3 * width(rng), r2 = place(rng), s = coef(rng);
            a = s;
            b = -s * (r0 + r1 + r2);
            c = s * (r0 * r1 + r0 * r2 + r1 * r2);
            d = -s * r0 * r1 * r2;
        } else {
            a = coef(rng) * (k % 10 == 1 ? 1e-9 : 1.0);
            b = coef(rng);
            c = coef(rng);
            d = coef(rng);
        }
        const double lo = place(rng), hi = lo + width(rng);
        std::array<double, 3> r{};
        const int n = solveCubic(a, b, c, d, r);
        bool nearRoot = false;
        for (int i = 0; i < n; ++i)
            nearRoot = nearRoot || (r[i] >= lo - 0.1 && r[i] <= hi + 0.1);
        if (!nearRoot)
            ++farFromRoots;
        if (!cubicRootFreeOn(a, b, c, d, lo, hi))
            continue;
        ++cleared;
        auto p = [&](long double x) { return ((a * x + b) * x + c) * x + d; };
        const bool positive = p(lo) > 0;
        for (int q = 0; q <= 256; ++q) {
            const long double x = lo + (static_cast<long double>(hi) - lo) * q / 256;
            ASSERT_EQ(p(x) > 0, positive) << a << "x³+" << b << "x²+" << c << "x+" << d << " at " << static_cast<double>(x);
            ASSERT_NE(p(x), 0.0L);
        }
    }
    EXPECT_GT(cleared, farFromRoots / 2);
}
