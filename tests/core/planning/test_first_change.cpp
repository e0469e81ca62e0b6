#include "core/planning/first_change.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using sp::planning::Change;
using sp::planning::firstChange;
using sp::planning::firstCrossing;
using sp::planning::kSearchResolution;

TEST(FirstChange, BracketsThePlaceWhereAPredicateChangesInEitherDirection)
{
    const double at = 0.3141592653589793;
    int calls = 0;
    auto below = [&](double u) {
        ++calls;
        return u < at;
    };
    const Change up = firstChange(below, 0.0, 1.0, true);
    EXPECT_LT(up.kept, at);
    EXPECT_GE(up.changed, at);
    EXPECT_LE(up.changed - up.kept, kSearchResolution);
    EXPECT_LE(calls, 45) << "bisection to 1e-13 of a unit interval";
    // Searching backwards from 1 (where u < at is false) down to 0.
    const Change down = firstChange(below, 1.0, 0.0, false);
    EXPECT_GE(down.kept, at);
    EXPECT_LT(down.changed, at);
    EXPECT_LE(down.kept - down.changed, kSearchResolution);
}

TEST(FirstCrossing, FindsTheSameBracketAsBisectionInFewerSteps)
{
    // A smooth measure: u² − 2 on [1, 2].
    int calls = 0;
    auto f = [&](double u) {
        ++calls;
        return u * u - 2.0;
    };
    const Change c = firstCrossing(f, 1.0, f(1.0), 2.0, f(2.0));
    calls -= 2;
    EXPECT_LE(c.kept, std::sqrt(2.0));
    EXPECT_GE(c.changed, std::sqrt(2.0));
    EXPECT_LE(std::abs(c.changed - c.kept), kSearchResolution);
    EXPECT_LE(f(c.kept), 0.0);
    EXPECT_GT(f(c.changed), 0.0);
    EXPECT_LT(calls, 20) << "bisection takes 44";
    // Backwards, with the measure rising towards smaller u.
    auto g = [](double u) { return 0.5 - u; };
    const Change b = firstCrossing(g, 1.0, g(1.0), 0.0, g(0.0));
    EXPECT_GE(b.kept, 0.5);
    EXPECT_LT(b.changed, 0.5);
    EXPECT_LE(b.kept - b.changed, kSearchResolution);
}

TEST(FirstCrossing, StaysABracketWhereTheMeasureJumpsOrIsInfinite)
{
    // A jump from −1 to +inf at 0.7: false position has nothing to go on; the bracket still
    // closes on the jump, within four times bisection's steps.
    const double inf = std::numeric_limits<double>::infinity();
    int calls = 0;
    auto jump = [&](double u) {
        ++calls;
        return u < 0.7 ? -1.0 : inf;
    };
    const Change c = firstCrossing(jump, 0.0, -1.0, 1.0, inf);
    EXPECT_LT(c.kept, 0.7);
    EXPECT_GE(c.changed, 0.7);
    EXPECT_LE(c.changed - c.kept, kSearchResolution);
    EXPECT_LE(calls, 4 * 45) << "at most four times bisection";
    // A kink: the maximum of two lines, crossing zero on the steep one.
    calls = 0;
    auto kink = [&](double u) {
        ++calls;
        return std::max(1e-3 * (u - 0.9), 50.0 * (u - 0.2));
    };
    const Change k = firstCrossing(kink, 0.0, kink(0.0), 1.0, kink(1.0));
    EXPECT_LE(k.kept, 0.2);
    EXPECT_GE(k.changed, 0.2);
    EXPECT_LE(k.changed - k.kept, kSearchResolution);
    EXPECT_LE(calls, 4 * 45) << "at most four times bisection";
}

TEST(FirstCrossing, ClosesTheBracketOnceTheRootIsFound)
{
    // A smooth measure that is exactly 0 at a representable root: false position lands on it
    // and would then only move that end, leaving bisection to close the bracket (31 calls).
    const double r = 0.3;
    int calls = 0;
    auto f = [&](double u) {
        ++calls;
        const double d = u - r;
        return d * (1.0 + 0.5 * d + 0.3 * d * d);
    };
    const Change c = firstCrossing(f, 0.0, f(0.0), 1.0, f(1.0));
    calls -= 2;
    EXPECT_LE(f(c.kept), 0.0);
    EXPECT_GT(f(c.changed), 0.0);
    EXPECT_LE(std::abs(c.changed - c.kept), kSearchResolution);
    EXPECT_LE(calls, 12);
    // The same searched backwards (the measure rising towards smaller u).
    auto g = [&](double u) { return -f(u); };
    const double g0 = g(1.0), g1 = g(0.0);
    calls = 0;
    const Change b = firstCrossing(g, 1.0, g0, 0.0, g1);
    EXPECT_LE(calls, 12);
    EXPECT_LE(g(b.kept), 0.0);
    EXPECT_GT(g(b.changed), 0.0);
    EXPECT_LE(std::abs(b.changed - b.kept), kSearchResolution);
}
