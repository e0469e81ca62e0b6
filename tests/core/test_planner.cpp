#include "core/planning/planner.h"
#include "core/planning/reachability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::planning;
using sp::geometry::QuadraticBezier;

namespace {

constexpr double kPi = 3.14159265358979323846;

PathPiece quadratic(const Vec3& a, const Vec3& b, const Vec3& c, double feed = 1e6)
{
    PathPiece p;
    p.bz = {a, b, c};
    p.feedCap = feed;
    return p;
}

PlanOptions options(const Vec3& A = {3000, 3000, 1000})
{
    PlanOptions o;
    o.bounds.acceleration = A;
    o.bounds.chordError = 0.0;
    return o;
}

// The oracle's time for one piece from rest to rest.
double oracleTime(const PathPiece& p, const PlanOptions& o, std::size_t steps)
{
    ReachabilityProblem rp;
    rp.derivatives = [&p](double u, Vec3& d1, Vec3& d2) { p.derivatives(u, d1, d2); };
    rp.steps = steps;
    rp.acceleration = o.bounds.acceleration;
    rp.velocity = o.bounds.velocity;
    rp.feed = p.feedCap;
    auto r = planByReachability(rp);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? r->time : NAN;
}

// Checks the plan's continuous accelerations on a fine grid of every arc: |a_i| <= A_i (1+tol).
double worstAccelRatio(const Plan& plan)
{
    double worst = 0.0;
    for (const ProfileArc& arc : plan.arcs) {
        const PathPiece& p = plan.pieces[arc.piece];
        if (arc.u1 - arc.u0 < 1e-9)
            continue;
        for (int k = 0; k <= 20; ++k) {
            const double u = arc.u0 + (arc.u1 - arc.u0) * k / 20.0;
            const double h = 1e-7 * std::max(1e-3, arc.u1 - arc.u0);
            const double ul = std::max(arc.u0, u - h), ur = std::min(arc.u1, u + h);
            if (ur <= ul)
                continue;
            const double x = arcX(plan, arc, u);
            const double xp = (arcX(plan, arc, ur) - arcX(plan, arc, ul)) / (ur - ul);
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            for (int i = 0; i < 3; ++i)
                worst = std::max(worst, std::abs(d2[i] * x + d1[i] * xp / 2) / plan.bounds.acceleration[i]);
        }
    }
    return worst;
}

} // namespace

TEST(Planner, LineAlongOneAxisIsBangBang)
{
    const double L = 100, A = 3000;
    auto plan = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0})}, options({A, A, A}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, 2 * std::sqrt(L / A), 1e-9);
}

TEST(Planner, LineTrapezoidWithFeed)
{
    const double L = 100, A = 3000, F = 100;
    auto plan = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0}, F)}, options({A, A, A}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, L / F + F / A, 1e-9);
}

TEST(Planner, DiagonalLineUsesTheTangentialBound)
{
    const double L = 50;
    const Vec3 d = Vec3(1, 1, 0).normalized() * L;
    auto plan = planPieces({quadratic({0, 0, 0}, d / 2, d)}, options({3000, 1000, 1000}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, 2 * std::sqrt(L / (1000 * std::sqrt(2.0))), 1e-9);
}

TEST(Planner, LCornerStops)
{
    std::vector<PathPiece> ps{quadratic({0, 0, 0}, {5, 0, 0}, {10, 0, 0}),
                              quadratic({10, 0, 0}, {10, 5, 0}, {10, 10, 0})};
    ps[1].stopBefore = true;
    auto plan = planPieces(ps, options({2000, 2000, 2000}));
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(plan->stops, 1u);
    EXPECT_NEAR(plan->time, 2 * 2 * std::sqrt(10.0 / 2000), 1e-9);
}

TEST(Planner, SingleSpansMatchTheOracle)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-20, 20);
    const PlanOptions o = options();
    for (int round = 0; round < 40; ++round) {
        const PathPiece p = quadratic({0, 0, 0}, {U(rng), U(rng), 0.3 * U(rng)}, {U(rng), U(rng), 0.3 * U(rng)},
                                      round % 2 ? 100.0 : 1e6);
        auto plan = planPieces({p}, o);
        ASSERT_TRUE(plan.ok()) << round;
        const double oracle = oracleTime(p, o, 20000);
        EXPECT_GE(plan->time, oracle * (1 - 2e-3)) << "round " << round << ": faster than the oracle";
        EXPECT_LE(plan->time, oracle * (1 + 1e-3)) << "round " << round;
        EXPECT_LE(worstAccelRatio(*plan), 1.0 + 1e-3) << "round " << round;
    }
}

TEST(Planner, ArcMatchesTheOracle)
{
    PathPiece p;
    p.kind = PathPiece::Kind::Arc;
    p.radius = 10;
    p.theta0 = 0.3;
    p.sweep = 4.0;
    p.rise = 2.0;
    p.feedCap = 1e6;
    const PlanOptions o = options({2000, 2000, 1000});
    auto plan = planPieces({p}, o);
    ASSERT_TRUE(plan.ok());
    const double oracle = oracleTime(p, o, 20000);
    EXPECT_NEAR(plan->time, oracle, 2e-3 * oracle);
    EXPECT_LE(worstAccelRatio(*plan), 1.0 + 2e-3);
}
