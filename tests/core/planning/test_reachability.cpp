// The reachability planner is the oracle the closed-form planner will be tested against; here it
// is itself checked against closed forms (a line's bang-bang and trapezoid motions, a circle
// under its velocity limit curve).
#include "tests/support/reachability.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::planning;

namespace {

constexpr double kPi = 3.14159265358979323846;

ReachabilityProblem line(const Vec3& d, double length, std::size_t steps)
{
    ReachabilityProblem p;
    const Vec3 dir = d.normalized() * length;
    p.derivatives = [dir](double, Vec3& d1, Vec3& d2) {
        d1 = dir;
        d2.setZero();
    };
    p.steps = steps;
    return p;
}

} // namespace

TEST(ReachabilityOracle, LineAlongOneAxis)
{
    const double L = 100.0, A = 3000.0;
    const double exact = 2.0 * std::sqrt(L / A);
    double previous = 1e9;
    for (std::size_t steps : {250u, 1000u, 4000u}) {
        ReachabilityProblem p = line({1, 0, 0}, L, steps);
        auto r = planByReachability(p);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_GE(r->time, exact * (1 - 1e-9)) << "converges from above";
        EXPECT_LE(r->time, previous + 1e-12) << "and decreases with refinement";
        previous = r->time;
    }
    EXPECT_NEAR(previous, exact, 1e-3 * exact);
}

TEST(ReachabilityOracle, TrapezoidWithFeed)
{
    const double L = 100.0, A = 3000.0, F = 100.0;
    ReachabilityProblem p = line({1, 0, 0}, L, 4000);
    p.feed = F;
    auto r = planByReachability(p);
    ASSERT_TRUE(r.ok());
    const double exact = L / F + F / A;
    EXPECT_GE(r->time, exact * (1 - 1e-9));
    EXPECT_NEAR(r->time, exact, 1e-3 * exact);
    EXPECT_NEAR(r->speed[2000], F, 1e-9 * F);
}

TEST(ReachabilityOracle, DiagonalUsesTheTangentialBound)
{
    const double L = 50.0;
    ReachabilityProblem p = line({1, 1, 0}, L, 4000);
    p.acceleration = {3000, 1000, 1000};
    auto r = planByReachability(p);
    ASSERT_TRUE(r.ok());
    const double At = 1000.0 * std::sqrt(2.0); // min_i A_i / |d_i|
    const double exact = 2.0 * std::sqrt(L / At);
    EXPECT_NEAR(r->time, exact, 1e-3 * exact);
}

TEST(ReachabilityOracle, CircleStaysUnderItsVelocityLimitCurve)
{
    const double R = 10.0, A = 2000.0;
    ReachabilityProblem p;
    p.derivatives = [R](double u, Vec3& d1, Vec3& d2) {
        d1 = {-R * std::sin(u), R * std::cos(u), 0};
        d2 = {-R * std::cos(u), -R * std::sin(u), 0};
    };
    p.u0 = 0;
    p.u1 = 2 * kPi;
    p.steps = 6000;
    p.acceleration = {A, A, A};
    auto r = planByReachability(p);
    ASSERT_TRUE(r.ok()) << r.error().message;
    double closest = 1e9;
    for (std::size_t i = 0; i < r->u.size(); ++i) {
        const double u = r->u[i];
        const double vlc = std::sqrt(A * (std::abs(std::cos(u)) + std::abs(std::sin(u))) * R);
        EXPECT_LE(r->speed[i], vlc * (1 + 2e-3)) << "u=" << u;
        closest = std::min(closest, vlc - r->speed[i]);
    }
    EXPECT_LT(closest, 0.01 * std::sqrt(A * R)) << "the VLC binds somewhere on a full circle";
    // Its minimum, sqrt(A R), where the normal is along an axis: at u = π the speed is at most that.
    EXPECT_LE(r->speed[3000], std::sqrt(A * R) * (1 + 2e-3));
}

TEST(ReachabilityOracle, InadmissibleStartSpeedIsAnError)
{
    ReachabilityProblem p = line({1, 0, 0}, 1.0, 100);
    p.v0 = 1000.0; // cannot stop within 1 mm at 3000 mm/s²
    auto r = planByReachability(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::BadInput);
}
