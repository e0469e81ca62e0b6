#include "core/planning/planner.h"
#include "tests/support/reachability.h"
#include "core/planning/switching_points.h"
#include "tests/core/plan_checks.h"
#include "tests/core/planning/pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::planning;
using sp::testing::bounds;
using sp::testing::quadratic;
using sp::testing::splitSpan;
using sp::geometry::QuadraticBezier;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The oracle's time for one piece from rest to rest.
double oracleTime(const PathPiece& p, const SpeedBounds& o, std::size_t steps)
{
    ReachabilityProblem rp;
    rp.derivatives = [&p](double u, Vec3& d1, Vec3& d2) { p.derivatives(u, d1, d2); };
    rp.steps = steps;
    rp.acceleration = o.acceleration;
    rp.velocity = o.velocity;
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
            // x' by central differences. An integration curve is one analytic function on its
            // piece, so its difference may reach past the arc's ends: on arcs much shorter than
            // the step (at a zero of the control axis's velocity, where x is a ratio of two
            // small numbers) a step scaled to the arc would only amplify rounding. The cap has
            // kinks at nodes, which are arc ends: its differences stay inside the arc.
            const bool curve = arc.axis >= 0;
            const double h = curve ? 1e-7 : 1e-7 * std::max(1e-3, arc.u1 - arc.u0);
            const double ul = curve ? std::max(0.0, u - h) : std::max(arc.u0, u - h);
            const double ur = curve ? std::min(1.0, u + h) : std::min(arc.u1, u + h);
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
    auto plan = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0})}, bounds({A, A, A}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, 2 * std::sqrt(L / A), 1e-9);
}

TEST(Planner, LineTrapezoidWithFeed)
{
    const double L = 100, A = 3000, F = 100;
    auto plan = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0}, F)}, bounds({A, A, A}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, L / F + F / A, 1e-9);
}

// The report's `plan.passes`: on a line from rest to rest at no feed the plan is one forward
// and one backward curve on one step; with a feed the cap joins them; on a chain of blends every
// step's profile comes from curves the passes integrated there.
TEST(Planner, PassCountsSayWhatTheProfileIsMadeOf)
{
    const double L = 100, A = 3000;
    auto bang = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0})}, bounds({A, A, A}));
    ASSERT_TRUE(bang.ok());
    EXPECT_EQ(bang->passes.steps, 1u);
    EXPECT_EQ(bang->passes.forwardCurves, 1u);
    EXPECT_EQ(bang->passes.backwardCurves, 1u);
    EXPECT_EQ(bang->passes.stepsOnForward, 1u);
    EXPECT_EQ(bang->passes.stepsOnBackward, 1u);
    EXPECT_EQ(bang->passes.stepsOnCap, 0u);
    auto trapezoid = planPieces({quadratic({0, 0, 0}, {L / 2, 0, 0}, {L, 0, 0}, 100.0)}, bounds({A, A, A}));
    ASSERT_TRUE(trapezoid.ok());
    EXPECT_EQ(trapezoid->passes.stepsOnCap, 1u);
    EXPECT_EQ(trapezoid->passes.stepsOnForward, 1u);
    EXPECT_EQ(trapezoid->passes.stepsOnBackward, 1u);

    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-20, 20);
    std::vector<PathPiece> chain;
    for (int i = 0; i < 6; ++i) {
        const PathPiece p = quadratic({0, 0, 0}, {U(rng), U(rng), 0.3 * U(rng)}, {U(rng), U(rng), 0.3 * U(rng)});
        std::vector<PathPiece> quarters = splitSpan(p, 2); // C1 between them
        quarters.front().stopBefore = true;
        chain.insert(chain.end(), quarters.begin(), quarters.end());
    }
    for (PathPiece& q : chain)
        q.feedCap = 150.0;
    auto plan = planPieces(chain, bounds({2000, 2000, 1000}));
    ASSERT_TRUE(plan.ok());
    const PassCounts& c = plan->passes;
    EXPECT_GE(c.steps, chain.size());
    EXPECT_LE(c.stepsOnForward, c.forwardCurves);
    EXPECT_LE(c.stepsOnBackward, c.backwardCurves);
    EXPECT_LE(c.forwardCurves, c.steps);
    EXPECT_GE(c.stepsOnForward + c.stepsOnBackward + c.stepsOnCap, c.steps);
    EXPECT_GT(c.stepsOnForward, 0u);
    EXPECT_GT(c.stepsOnBackward, 0u);
    // Each of the 6 spans starts and ends at rest: its first step accelerates, its last decelerates.
    EXPECT_GE(c.stepsOnForward, 6u);
    EXPECT_GE(c.stepsOnBackward, 6u);
}

TEST(Planner, DiagonalLineUsesTheTangentialBound)
{
    const double L = 50;
    const Vec3 d = Vec3(1, 1, 0).normalized() * L;
    auto plan = planPieces({quadratic({0, 0, 0}, d / 2, d)}, bounds({3000, 1000, 1000}));
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, 2 * std::sqrt(L / (1000 * std::sqrt(2.0))), 1e-9);
}

TEST(Planner, SteepLineCruisesAtItsAxisVelocityBound)
{
    // Direction (0.6, 0, −0.8): Z at 100 mm/s holds the tangential speed to 125 mm/s, under the
    // feed; Z's 1000 mm/s² holds the tangential acceleration to 1250 mm/s². Split into tangent
    // pieces, each planned at its constant cap (constantCapSpeed()).
    const double L = 50, vc = 125, at = 1250;
    const Vec3 end = Vec3(0.6, 0, -0.8) * L;
    SpeedBounds o = bounds({3000, 3000, 1000});
    o.velocity = {250, 250, 100};
    const std::vector<PathPiece> ps = splitSpan(quadratic({0, 0, 0}, end / 2, end, 10000.0 / 60.0), 3);
    for (const PathPiece& p : ps)
        EXPECT_NEAR(constantCapSpeed(p, o), vc, 1e-9);
    auto plan = planPieces(ps, o);
    ASSERT_TRUE(plan.ok());
    EXPECT_NEAR(plan->time, L / vc + vc / at, 1e-9);
}

TEST(Planner, LCornerStops)
{
    std::vector<PathPiece> ps{quadratic({0, 0, 0}, {5, 0, 0}, {10, 0, 0}),
                              quadratic({10, 0, 0}, {10, 5, 0}, {10, 10, 0})};
    ps[1].stopBefore = true;
    auto plan = planPieces(ps, bounds({2000, 2000, 2000}));
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(plan->stops, 1u);
    EXPECT_NEAR(plan->time, 2 * 2 * std::sqrt(10.0 / 2000), 1e-9);
}

TEST(Planner, SingleSpansMatchTheOracle)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-20, 20);
    const SpeedBounds o = bounds();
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
    const SpeedBounds o = bounds({2000, 2000, 1000});
    auto plan = planPieces({p}, o);
    ASSERT_TRUE(plan.ok());
    const double oracle = oracleTime(p, o, 20000);
    EXPECT_NEAR(plan->time, oracle, 2e-3 * oracle);
    EXPECT_LE(worstAccelRatio(*plan), 1.0 + 2e-3);
}


TEST(Planner, TangentJunctionsDoNotStopAndMatchTheUnsplitSpan)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(-20, 20);
    const SpeedBounds o = bounds();
    for (int round = 0; round < 10; ++round) {
        const PathPiece p = quadratic({0, 0, 0}, {U(rng), U(rng), 0.3 * U(rng)}, {U(rng), U(rng), 0.3 * U(rng)});
        auto whole = planPieces({p}, o);
        auto pieces = splitSpan(p, 3); // 8 C1 pieces, no stops between them
        auto split = planPieces(pieces, o);
        ASSERT_TRUE(whole.ok() && split.ok());
        EXPECT_EQ(split->stops, 0u);
        EXPECT_NEAR(split->time, whole->time, 1e-6 * whole->time) << "round " << round;
        // Stopping at every junction, as the paper's per-curve planning does, is slower.
        std::vector<PathPiece> stopping = pieces;
        for (auto& q : stopping)
            q.stopBefore = true;
        auto stopped = planPieces(stopping, o);
        ASSERT_TRUE(stopped.ok());
        EXPECT_GT(stopped->time, split->time * 1.05) << "round " << round;
    }
}

// An arc of a fitted contour (the cat outline at A = 2000, 2000, 1000 and F10000): the backward
// pass meets the VLC inside a step, where every extremal curve leaves the bounds at once. The
// plan used to stop integrating there without saying so, leave a gap in the path, and the
// stream jumped 0.25 mm in one period (72x the X bound). It must be one continuous motion.
TEST(Planner, ArcWhereTheBackwardPassMeetsTheVlcIsContinuous)
{
    PathPiece p;
    p.kind = PathPiece::Kind::Arc;
    p.center = {56.423647359388063, 12.234238595322079, -1.5};
    p.radius = 8.3356998364303543;
    p.theta0 = -2.2536101675198377;
    p.sweep = 0.68664707842418027;
    p.feedCap = 10000.0 / 60.0;
    p.stopBefore = true;
    SpeedBounds o = bounds({2000, 2000, 1000});
    auto plan = planPieces({p}, o);
    ASSERT_TRUE(plan.ok());
    const auto c = sp::testing::planContinuity(*plan);
    EXPECT_LE(c.maxGap, 1e-12);
    EXPECT_LE(c.maxSpeedJump, 1e-6);
    EXPECT_NEAR(plan->arcs.front().u0, 0.0, 1e-15);
    EXPECT_NEAR(plan->arcs.back().u1, 1.0, 1e-15);
    EXPECT_LE(worstAccelRatio(*plan), 1.0 + 1e-3);
    const auto stats = sp::interpolation::interpolate(*plan, 0.001, [](const auto&) {});
    EXPECT_LE(stats.maxAxisAccRatio, 1.0 + 1e-3);
    EXPECT_LE(stats.maxStepRatio, 1.0 + 1e-9);
    EXPECT_NEAR(oracleTime(p, o, 20000), plan->time, 2e-3 * plan->time);
}

#include "core/fitting/fitter.h"

TEST(Planner, FittedSplinesMatchTheOracle)
{
    // Random smooth paths, fitted; each multi-span spline is planned as its chain of spans and
    // by the oracle in the spline's own (C1) parameter.
    std::mt19937 rng(31);
    std::normal_distribution<double> turn(0.0, 0.12);
    int compared = 0;
    for (int round = 0; round < 12; ++round) {
        std::vector<Vec3> pts{Vec3::Zero()};
        double heading = 0, climb = 0;
        for (int i = 0; i < 300; ++i) {
            heading += turn(rng);
            climb = 0.95 * climb + 0.3 * turn(rng);
            pts.push_back(pts.back() + 0.4 * Vec3(std::cos(heading), std::sin(heading), climb));
        }
        sp::fitting::FittedPath path;
        sp::fitting::FitOptions fo;
        fo.tolerance = 0.01;
        fo.method = round % 2 ? sp::fitting::FitMethod::Paper : sp::fitting::FitMethod::Approximate;
        sp::fitting::fitPolyline(pts, sp::machine::MachineProfile{}, fo, path);
        for (const auto& spline : path.splines) {
            const auto spans = spline.toBezier();
            if (spans.size() < 2)
                continue;
            std::vector<PathPiece> pieces;
            std::vector<double> starts, lengths;
            for (std::size_t i = 0; i < spans.size(); ++i) {
                pieces.push_back(quadratic(spans[i].p0, spans[i].p1, spans[i].p2, 80.0));
                starts.push_back(spline.spanStart(i));
                lengths.push_back(spline.spanEnd(i) - spline.spanStart(i));
            }
            SpeedBounds o = bounds();
            auto plan = planPieces(pieces, o);
            ASSERT_TRUE(plan.ok());
            EXPECT_EQ(plan->stops, 0u) << "a C1 spline is one chain";
            ReachabilityProblem rp;
            rp.sidedDerivatives = [&](double U, int side, Vec3& d1, Vec3& d2) {
                std::size_t i = 0;
                // At a knot, the left side belongs to the span ending there.
                while (i + 1 < spans.size() &&
                       (side < 0 ? U > starts[i] + lengths[i] : U >= starts[i] + lengths[i]))
                    ++i;
                const double h = lengths[i];
                const double u = std::clamp((U - starts[i]) / h, 0.0, 1.0);
                d1 = spans[i].derivative(u) / h;
                d2 = spans[i].secondDerivative() / (h * h);
            };
            rp.derivatives = [&](double U, Vec3& d1, Vec3& d2) { rp.sidedDerivatives(U, 1, d1, d2); };
            for (std::size_t i = 1; i < spans.size(); ++i)
                rp.breaks.push_back(starts[i]);
            rp.u0 = spline.startParameter();
            rp.u1 = spline.endParameter();
            rp.steps = 40000;
            rp.acceleration = o.acceleration;
            rp.feed = 80.0;
            auto oracle = planByReachability(rp);
            ASSERT_TRUE(oracle.ok());
            EXPECT_NEAR(plan->time, oracle->time, 1e-3 * oracle->time) << "round " << round;
            EXPECT_LE(worstAccelRatio(*plan), 1.0 + 1e-3) << "round " << round;
            ++compared;
        }
    }
    EXPECT_GT(compared, 5);
}
