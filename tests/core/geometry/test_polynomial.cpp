#include "core/geometry/polynomial.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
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

// signChangesOn() finds every change of sign of a polynomial of degree up to 4 on an interval,
// and only those, to the rounding of its evaluation: on polynomials through chosen roots (in
// some, the first two 1e-6 to 2e-6 apart) and with random coefficients, each change of sign
// between 2,049 places (evaluated in long double) has a bracket between them, and each bracket
// is a change of sign, or a root of the polynomial with its coefficients moved by 1e-13 of
// their size on the interval (in long double).
TEST(Polynomial, SignChangesOnFindsEveryChangeOfSign)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coef(-10.0, 10.0), place(-1.5, 1.5), unit(0.0, 1.0);
    int found = 0, brackets = 0;
    for (int k = 0; k < 20000; ++k) {
        const int degree = 1 + k % 4;
        std::array<double, 5> c{};
        if (k % 3 != 2) {
            // s·Π(x − r_i), roots in [-1.5, 1.5].
            c[0] = coef(rng);
            double prevRoot = 0.0;
            for (int i = 0; i < degree; ++i) {
                double r = place(rng);
                if (i == 1 && k % 5 == 0)
                    r = prevRoot + 1e-6 * (1.0 + unit(rng));
                prevRoot = r;
                std::array<double, 5> next{};
                for (int j = 0; j <= i; ++j) {
                    next[static_cast<std::size_t>(j + 1)] += c[static_cast<std::size_t>(j)];
                    next[static_cast<std::size_t>(j)] -= r * c[static_cast<std::size_t>(j)];
                }
                c = next;
            }
        } else {
            for (int i = 0; i <= degree; ++i)
                c[static_cast<std::size_t>(i)] = coef(rng);
        }
        const double lo = place(rng), hi = lo + 2.0 * unit(rng);
        std::array<SignChange, 4> out{};
        const int n = signChangesOn(c, degree, lo, hi, 1e-13, out);
        ASSERT_GE(n, 0);
        auto p = [&](long double x) {
            long double v = c[static_cast<std::size_t>(degree)];
            for (int i = degree - 1; i >= 0; --i)
                v = v * x + c[static_cast<std::size_t>(i)];
            return v;
        };
        auto size = [&](long double x) { // Σ |c_k x^k|
            long double v = 0.0L, xk = 1.0L;
            for (int i = 0; i <= degree; ++i, xk *= std::abs(x))
                v += std::abs(c[static_cast<std::size_t>(i)]) * xk;
            return v;
        };
        for (int i = 0; i < n; ++i) {
            const SignChange& s = out[static_cast<std::size_t>(i)];
            ++brackets;
            EXPECT_LE(s.changed - s.kept, 1e-13 * 1.01);
            EXPECT_GE(s.kept, lo);
            EXPECT_LE(s.changed, hi);
            if (i > 0) {
                EXPECT_GE(s.kept, out[static_cast<std::size_t>(i - 1)].changed);
            }
            // A change of sign, or a root of the polynomial with its coefficients moved by
            // 1e-13 of their size on the interval (the rounding of the evaluation there).
            const bool change = (p(s.kept) < 0) != (p(s.changed) < 0);
            const bool nearRoot = std::min(std::abs(p(s.kept)), std::abs(p(s.changed))) <= 1e-13 * size(std::max(std::abs(lo), std::abs(hi)));
            EXPECT_TRUE(change || nearRoot) << "no change in [" << s.kept << ", " << s.changed << "]";
        }
        constexpr int kPlaces = 2048;
        for (int q = 1; q <= kPlaces; ++q) {
            const long double x0 = lo + (static_cast<long double>(hi) - lo) * (q - 1) / kPlaces;
            const long double x1 = lo + (static_cast<long double>(hi) - lo) * q / kPlaces;
            if ((p(x0) < 0) == (p(x1) < 0))
                continue;
            ++found;
            const bool bracketed = std::any_of(out.begin(), out.begin() + n, [&](const SignChange& s) {
                return s.changed >= x0 - 1e-12 && s.kept <= x1 + 1e-12;
            });
            EXPECT_TRUE(bracketed) << "degree " << degree << ": a change in [" << static_cast<double>(x0) << ", "
                                   << static_cast<double>(x1) << "] was not found";
        }
    }
    std::printf("[ COUNT    ] %d changes of sign between places, %d brackets\n", found, brackets);
    EXPECT_GT(found, 5000);
}
