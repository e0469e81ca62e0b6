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

/// Plans pieces [first, last), from v² = v0sq at the start to vesq at the end, appending its
/// arcs to `arcs` and advancing `clock`. Returns false when a stretch following the cap was
/// found not followable; `extra` then holds the nodes to add before planning it again.
bool planChainOnce(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last,
                   const SpeedBounds& bounds, std::deque<ProfileArc>& arcs, double& clock,
                   ExtraNodes& extra, PassCounts& counts, double v0sq = 0.0, double vesq = 0.0);

/// The integration curve a profile arc stores (its acceleration is the bound of its axis).
IntegrationCurve curveOf(const SpeedBounds& bounds, const ProfileArc& arc);

/// x = u̇² of an arc on its piece at u.
double arcXOn(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u);

} // namespace sp::planning
