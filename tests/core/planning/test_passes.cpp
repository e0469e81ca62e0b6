#include "core/planning/passes.h"

#include "tests/core/planning/pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

using namespace sp::planning;
using sp::testing::bounds;
using sp::testing::quadratic;
using sp::testing::splitSpan;

namespace {
// A curved span split into 8 pieces that join tangentially: one chain.
std::vector<PathPiece> chainOfEight()
{
    return splitSpan(quadratic({0, 0, 0}, {20, 12, 0}, {40, 0, 2}, 200.0), 3);
}

// The arcs cover pieces [first, last) in order, each from u = 0 to 1 without gaps, and follow
// each other in time from `start`.
void expectCovering(const std::deque<ProfileArc>& arcs, std::size_t first, std::size_t last, double start)
{
    ASSERT_FALSE(arcs.empty());
    EXPECT_EQ(arcs.front().piece, first);
    EXPECT_EQ(arcs.front().u0, 0.0);
    EXPECT_EQ(arcs.back().piece, last - 1);
    EXPECT_DOUBLE_EQ(arcs.back().u1, 1.0);
    EXPECT_EQ(arcs.front().t0, start);
    for (std::size_t i = 1; i < arcs.size(); ++i) {
        const ProfileArc &a = arcs[i - 1], &b = arcs[i];
        EXPECT_GE(b.t0, a.t0) << i;
        if (a.piece == b.piece)
            EXPECT_NEAR(b.u0, a.u1, 1e-12) << i;
        else
            EXPECT_EQ(b.piece, a.piece + 1) << i;
    }
}
} // namespace

// One chain planned by the passes: from rest to rest, its arcs cover every piece, the outcome
// says when the last ends and what the passes did, and a later start moves every arc by as
// much without changing the plan.
TEST(Passes, PlanOneChainFromRestToRest)
{
    const std::vector<PathPiece> pieces = chainOfEight();
    const SpeedBounds bounds = sp::testing::bounds();
    std::deque<ProfileArc> arcs;
    const ChainOutcome o = planChainOnce({pieces, 0, pieces.size(), bounds}, arcs);
    EXPECT_TRUE(o.followable);
    EXPECT_TRUE(o.extra.empty());
    expectCovering(arcs, 0, pieces.size(), 0.0);
    EXPECT_GT(o.endTime, 0.0);
    EXPECT_GE(o.counts.steps, pieces.size());
    EXPECT_EQ(o.counts.backwardCurves, o.counts.steps); // the backward pass integrates every step
    EXPECT_LE(o.counts.forwardCurves, o.counts.steps);
    EXPECT_EQ(o.counts.windowsReplanned, 0u);
    // At rest at both ends.
    EXPECT_NEAR(arcXOn(pieces, bounds, arcs.front(), 0.0), 0.0, 1e-9);
    EXPECT_NEAR(arcXOn(pieces, bounds, arcs.back(), 1.0), 0.0, 1e-9);

    std::deque<ProfileArc> later;
    ChainRequest r{pieces, 0, pieces.size(), bounds};
    r.startTime = 5.0;
    const ChainOutcome o2 = planChainOnce(r, later);
    ASSERT_EQ(later.size(), arcs.size());
    EXPECT_NEAR(o2.endTime - 5.0, o.endTime, 1e-12);
    for (std::size_t i = 0; i < arcs.size(); ++i) {
        EXPECT_NEAR(later[i].t0 - 5.0, arcs[i].t0, 1e-12) << i;
        EXPECT_EQ(later[i].u1, arcs[i].u1) << i;
    }
}

// A chain that starts and ends moving (a window of a longer chain) takes less time than the
// same pieces from rest to rest, and starts at the speed asked for.
TEST(Passes, PlanAWindowBetweenGivenSpeeds)
{
    const std::vector<PathPiece> pieces = chainOfEight();
    const SpeedBounds bounds = sp::testing::bounds();
    std::deque<ProfileArc> rest, moving;
    const ChainOutcome still = planChainOnce({pieces, 2, 6, bounds}, rest);
    ChainRequest r{pieces, 2, 6, bounds};
    const double v0 = 50.0;
    r.v0sq = v0 * v0;
    r.vesq = v0 * v0;
    const ChainOutcome o = planChainOnce(r, moving);
    expectCovering(moving, 2, 6, 0.0);
    EXPECT_LT(o.endTime, still.endTime);
    const double x0 = arcXOn(pieces, bounds, moving.front(), 0.0);
    EXPECT_NEAR(x0 * std::pow(sigmaAt(pieces[2], 0.0), 2), v0 * v0, 1e-6 * v0 * v0);
}
