#pragma once
/// @file The junction look-ahead over a chain of pieces between two stops: the chain planned
/// whole, and planned again only in windows around the places where it needs more nodes.

#include "core/planning/planner.h"

#include <deque>
#include <vector>

namespace sp::planning {

/// Plans pieces [first, last) that start and end at rest and join tangentially in between.
///
/// Where the first plan follows a cap it cannot follow (planChainOnce()'s outcome is not
/// followable, with the nodes to add), only a window of pieces around each such place is
/// planned again, with the speeds the first plan has at the window's ends: nodes on the cap
/// only lower the profile, so where the new window plan meets those speeds, nothing outside it
/// changes. A window that does not meet them grows. A chain may be a whole program (every join blended): planning it all
/// again for a few places would double the planning time.
void planChain(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last,
               const SpeedBounds& bounds, std::deque<ProfileArc>& arcs, double& clock, PassCounts& counts);

} // namespace sp::planning
