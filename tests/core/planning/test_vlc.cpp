#include "core/planning/vlc.h"
#include "core/planning/planner_tolerances.h"
#include "core/planning/switching_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace sp::planning;

namespace {
// Whether some w satisfies |d2_i x + d1_i w| <= A_i for all axes (brute force on intervals).
bool admissible(const Vec3& d1, const Vec3& d2, const Vec3& A, double x)
{
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < 3; ++i) {
        if (d1[i] == 0.0) {
            if (std::abs(d2[i] * x) > A[i])
                return false;
            continue;
        }
        const double a = (-A[i] - d2[i] * x) / d1[i], b = (A[i] - d2[i] * x) / d1[i];
        lo = std::max(lo, std::min(a, b));
        hi = std::min(hi, std::max(a, b));
    }
    return lo <= hi;
}
} // namespace

TEST(Vlc, CircleClosedForm)
{
    // v² = (Ax|nx| + Ay|ny|)·R on a circle of radius R in XY (planning notes).
    const double R = 7.0;
    const Vec3 A(3000, 2000, 1000);
    for (double u = 0.05; u < 6.28; u += 0.1) {
        const Vec3 d1(-R * std::sin(u), R * std::cos(u), 0), d2(-R * std::cos(u), -R * std::sin(u), 0);
        const double v = std::sqrt(accelerationLimitX(d1, d2, A)) * d1.norm();
        const double expected = std::sqrt((A.x() * std::abs(std::cos(u)) + A.y() * std::abs(std::sin(u))) * R);
        EXPECT_NEAR(v, expected, 1e-9 * expected) << "u=" << u;
    }
}

TEST(Vlc, IsTheLargestAdmissibleSpeed)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-5, 5);
    const Vec3 A(3000, 3000, 1000);
    for (int k = 0; k < 2000; ++k) {
        const Vec3 d1(U(rng), U(rng), U(rng)), d2(U(rng), U(rng), U(rng));
        const double x = accelerationLimitX(d1, d2, A);
        ASSERT_TRUE(std::isfinite(x));
        EXPECT_TRUE(admissible(d1, d2, A, x * (1 - 1e-9))) << k;
        EXPECT_FALSE(admissible(d1, d2, A, x * (1 + 1e-6))) << k;
    }
}

TEST(Vlc, StraightLineIsBoundedByFeedAndAxisVelocity)
{
    SpeedBounds b;
    b.feed = 100;
    EXPECT_DOUBLE_EQ(speedLimit({1, 0, 0}, {0, 0, 0}, b), 100);
    b.velocity = {50, 1e9, 1e9};
    EXPECT_NEAR(speedLimit({1, 1, 0}, {0, 0, 0}, b), 50 * std::sqrt(2.0), 1e-9);
}

TEST(Vlc, ChordErrorBound)
{
    SpeedBounds b;
    b.acceleration = {1e12, 1e12, 1e12};
    b.chordError = 0.001;
    b.period = 0.001;
    const double R = 2.0;
    const double v = speedLimit({0, R, 0}, {-R, 0, 0}, b); // circle point, radius R
    EXPECT_NEAR(v, 2.0 / 0.001 * std::sqrt(2 * R * 0.001 - 1e-6), 1e-6);
}


#include "core/planning/planner.h"

TEST(Vlc, CapXIsTheSpeedLimitInParameterTerms)
{
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> U(-5, 5);
    SpeedBounds b;
    b.velocity = {120, 150, 60};
    b.chordError = 0.001;
    for (int k = 0; k < 500; ++k) {
        PathPiece p;
        p.bz = {{U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}};
        p.feedCap = 50 + 10 * std::abs(U(rng));
        const double u = 0.5 + 0.1 * U(rng);
        Vec3 d1, d2;
        p.derivatives(u, d1, d2);
        SpeedBounds bf = b;
        bf.feed = p.feedCap;
        const double v = speedLimit(d1, d2, bf);
        EXPECT_NEAR(capX(p, u, b), v * v / d1.squaredNorm(), 1e-9 * v * v / d1.squaredNorm()) << k;
    }
}

// capFollowable takes a span's cap slope in closed form. Away from the cap's kinks and from
// places where the needed ü is at the edge of its interval, it must decide as a central
// difference of the cap would; the spans mix the feed, axis velocity, chord-error and VLC caps.
TEST(CapFollowable, OnASpanAgreesWithTheCapsNumericalSlope)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-3, 3);
    std::uniform_real_distribution<double> F(20, 400);
    SpeedBounds b;
    b.acceleration = Vec3(2000, 2000, 1000);
    b.velocity = Vec3(250, 300, 80);
    b.period = 0.002;
    int compared = 0, followable = 0;
    for (int k = 0; k < 400; ++k) {
        b.chordError = k % 2 ? 1e-4 : 0.0; // on half the spans it binds below the VLC
        PathPiece p;
        p.bz = {Vec3(U(rng), U(rng), 0.3 * U(rng)), Vec3(U(rng), U(rng), 0.3 * U(rng)), Vec3(U(rng), U(rng), 0.3 * U(rng))};
        p.feedCap = F(rng);
        for (int q = 1; q < 40; ++q) {
            const double u = q / 40.0, h = 1e-5;
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            const double xv = velocityCapX(p.feedCap, d1, d2, b), xa = accelerationLimitX(d1, d2, b.acceleration);
            const bool velocity = xv < xa;
            auto cap = [&](double w) {
                Vec3 e1, e2;
                p.derivatives(w, e1, e2);
                return velocity ? velocityCapX(p.feedCap, e1, e2, b) : accelerationLimitX(e1, e2, b.acceleration);
            };
            const double x = velocity ? xv : xa;
            const double left = (x - cap(u - h)) / h, right = (cap(u + h) - x) / h;
            const double slope = (cap(u + h) - cap(u - h)) / (2 * h);
            if (!(std::abs(left - right) <= 1e-3 * std::abs(slope) + 1e-9 * x) || std::abs(xv - xa) < 1e-3 * x)
                continue; // a kink, or where the binding cap changes
            // The largest axis acceleration at ü = slope/2, over its bound, less one.
            double worst = -1.0;
            for (int i = 0; i < 3; ++i)
                worst = std::max(worst, std::abs(d2[i] * x + d1[i] * 0.5 * slope) / b.acceleration[i] - 1.0);
            const double slack = velocity ? 1e-9 : kVlcFollowSlack; // capFollowable's
            if (std::abs(worst - slack) < 1e-4)
                continue; // at the edge: a difference cannot tell
            const bool expected = worst <= slack;
            EXPECT_EQ(capFollowable(p, u, b), expected) << "piece " << k << " u " << u << " worst " << worst;
            ++compared;
            followable += expected;
        }
    }
    // The cases are mixed enough to mean something.
    std::printf("[ COUNT    ] %d places compared, %d followable\n", compared, followable);
    EXPECT_GT(compared, 5000);
    EXPECT_GT(followable, compared / 20);
    EXPECT_LT(followable, compared - compared / 20);
}
