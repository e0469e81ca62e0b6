#include "core/planning/chain_lookahead.h"

#include "core/planning/passes.h"
#include "tests/core/planning/pieces.h"

#include <gtest/gtest.h>

#include <deque>

using namespace sp::planning;
using sp::testing::bounds;
using sp::testing::quadratic;
using sp::testing::splitSpan;

// Where the passes' first plan of a chain is followable, the look-ahead keeps it as it is: the
// same arcs, the same end time, the same counts, appended after what the plan had.
TEST(ChainLookahead, KeepsAFollowableFirstPlan)
{
    const std::vector<PathPiece> pieces = splitSpan(quadratic({0, 0, 0}, {10, 6, 0}, {20, 0, 1}, 150.0), 2);
    const SpeedBounds bounds = sp::testing::bounds();
    std::deque<ProfileArc> once;
    const ChainOutcome o = planChainOnce({pieces, 0, pieces.size(), bounds, 3.0}, once);
    ASSERT_TRUE(o.followable);

    std::deque<ProfileArc> arcs(2); // what the plan had before this chain
    double clock = 3.0;
    PassCounts counts;
    counts.steps = 7;
    planChain(pieces, 0, pieces.size(), bounds, arcs, clock, counts);
    ASSERT_EQ(arcs.size(), once.size() + 2);
    for (std::size_t i = 0; i < once.size(); ++i) {
        EXPECT_EQ(arcs[i + 2].t0, once[i].t0) << i;
        EXPECT_EQ(arcs[i + 2].u0, once[i].u0) << i;
        EXPECT_EQ(arcs[i + 2].piece, once[i].piece) << i;
    }
    EXPECT_EQ(clock, o.endTime);
    EXPECT_EQ(counts.steps, 7 + o.counts.steps);
    EXPECT_EQ(counts.backwardCurves, o.counts.backwardCurves);
    EXPECT_EQ(counts.windowsReplanned, 0u);
}
