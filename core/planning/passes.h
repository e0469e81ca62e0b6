#pragma once
/// @file The forward and backward passes of paper Algorithm 3 over a chain of pieces that join
/// tangentially, and their lower envelope with the speed cap: the planned profile as arcs.

#include "core/planning/integration_curve.h"
#include "core/planning/planner.h"

#include <deque>
#include <utility>
#include <vector>

namespace sp::planning {

/// Nodes to add to a chain before it is planned again: (piece, parameter).
using ExtraNodes = std::vector<std::pair<std::uint32_t, double>>;

/// What planChainOnce() plans: pieces [first, last) of `pieces`, which join tangentially, from
/// v² = v0sq at the start to vesq at the end, its first arc starting at `startTime`, with
/// `nodes` added to the pieces' own (those an earlier attempt found).
struct ChainRequest {
    ChainRequest(const std::vector<PathPiece>& pieces_, std::size_t first_, std::size_t last_,
                 const SpeedBounds& bounds_, double startTime_ = 0.0)
        : pieces(pieces_), first(first_), last(last_), bounds(bounds_), startTime(startTime_)
    {
    }

    const std::vector<PathPiece>& pieces;
    std::size_t first = 0, last = 0;
    const SpeedBounds& bounds;
    double startTime = 0.0;
    double v0sq = 0.0, vesq = 0.0;
    ExtraNodes nodes;
};

/// What it made: the time its last arc ends, whether every stretch following the cap was
/// followable (where not, `extra` holds the nodes to add before planning it again), and what
/// the passes did.
struct ChainOutcome {
    double endTime = 0.0;
    bool followable = true;
    ExtraNodes extra;
    PassCounts counts;
};

/// The passes over one chain, its planned profile appended to `arcs`.
ChainOutcome planChainOnce(const ChainRequest& request, std::deque<ProfileArc>& arcs);

} // namespace sp::planning
