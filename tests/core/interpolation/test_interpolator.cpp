#include "core/interpolation/interpolator.h"
#include "tests/core/planning/pieces.h"

#include <gtest/gtest.h>

#include <random>

using namespace sp::planning;
using sp::geometry::Vec3;
using sp::testing::bounds;
using sp::testing::quadratic;
using sp::testing::splitSpan;

TEST(Interpolator, StreamFollowsThePlanWithinTheBounds)
{
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> U(-30, 30);
    for (int round = 0; round < 10; ++round) {
        SpeedBounds o = bounds();
        std::vector<PathPiece> pieces = splitSpan(
            quadratic({0, 0, 0}, {U(rng), U(rng), 0.2 * U(rng)}, {U(rng), U(rng), 0.2 * U(rng)}, 120.0), 2);
        pieces.push_back(quadratic(pieces.back().bz.p2, pieces.back().bz.p2 + Vec3(5, 0, 0),
                                   pieces.back().bz.p2 + Vec3(10, 0, 0), 120.0));
        pieces.back().stopBefore = true;
        auto plan = planPieces(pieces, o);
        ASSERT_TRUE(plan.ok());
        const double T = 0.001;
        std::vector<sp::interpolation::Setpoint> pts;
        const auto stats = sp::interpolation::interpolate(*plan, T, [&](const auto& s) { pts.push_back(s); });
        ASSERT_GE(pts.size(), 3u);
        EXPECT_EQ(pts.size(), stats.points);
        EXPECT_NEAR(pts.front().t, 0.0, 1e-15);
        EXPECT_LT((pts.front().position - pieces.front().bz.p0).norm(), 1e-12);
        EXPECT_LT((pts.back().position - pieces.back().bz.p2).norm(), 1e-12) << "the last lands on the end";
        EXPECT_GE(pts.back().t, plan->time - 1e-12);
        EXPECT_LT(pts.back().t, plan->time + T);
        for (std::size_t i = 1; i < pts.size(); ++i)
            EXPECT_NEAR(pts[i].t - pts[i - 1].t, T, 1e-12);
        EXPECT_LE(stats.maxAxisAccRatio, 1.005) << "round " << round;
        EXPECT_LE(stats.maxFeedRatio, 1.0 + 1e-9) << "round " << round;
    }
}

TEST(SetpointStream, TheFastPathIsTheGeneralOneAndEndsWithThePlan)
{
    // A line, a tangent curve and a corner: the stream's closed-form step (the default) and its
    // general Newton step give the same setpoints, one period apart, ending within one period
    // of the planned time at the last point.
    std::vector<PathPiece> pieces = splitSpan(quadratic({0, 0, 0}, {20, 5, 0}, {30, -10, 1}, 150.0), 3);
    pieces.push_back(quadratic(pieces.back().bz.p2, pieces.back().bz.p2 + Vec3(0, 6, 0),
                               pieces.back().bz.p2 + Vec3(0, 12, 0), 150.0));
    pieces.back().stopBefore = true;
    auto plan = planPieces(pieces, bounds());
    ASSERT_TRUE(plan.ok());
    const double T = 0.001;
    sp::interpolation::SetpointStream fast(*plan, T), general(*plan, T, false);
    sp::interpolation::Setpoint a, b, last;
    std::size_t n = 0;
    while (fast.next(a)) {
        ASSERT_TRUE(general.next(b)) << n;
        // Within a hundredth of the last digit a G-code output writes (the closed form rounds
        // differently from Newton's method near a zero of the control axis's velocity).
        EXPECT_LE((a.position - b.position).norm(), 1e-6) << n;
        EXPECT_NEAR(a.t, b.t, 1e-15);
        EXPECT_NEAR(a.t, static_cast<double>(n) * T, 1e-9) << n;
        last = a;
        ++n;
    }
    EXPECT_FALSE(general.next(b)) << "both streams end together";
    EXPECT_GT(n, 100u);
    EXPECT_GE(last.t, plan->time - 1e-12);
    EXPECT_LT(last.t, plan->time + T);
    EXPECT_LT((last.position - pieces.back().bz.p2).norm(), 1e-12);
}
