#pragma once
/// @file Where a piece's plan must have a node (paper §4.1): its switching points, the VLC's
/// discrete points and slope discontinuities (eq. (9)), and where following a speed cap stops
/// or starts being admissible.

#include "core/planning/path_piece.h"
#include "core/planning/vlc.h"

#include <vector>

namespace sp::planning {

/// The parameters of the nodes of a piece, sorted: its ends, its switching points, and the
/// places where the velocity caps may have their minima or stop being followable.
std::vector<double> pieceNodes(const PathPiece& p, const SpeedBounds& bounds);

/// The same into `nodes` (its storage reused). True where every node was found in closed form;
/// false where some stretch of the piece was scanned at a resolution (where the cap stops
/// being followable, on arcs and where the chord-error cap may be the cap), so a change may
/// lie between two nodes.
bool pieceNodes(const PathPiece& p, const SpeedBounds& bounds, std::vector<double>& nodes);

/// The speed v_c [mm/s] where the caps hold the piece to one constant speed and moving at v_c
/// keeps every axis within its bound (a sufficient test, in closed form): the feed on a gentle
/// span, or an axis velocity bound on a steep line. Such a piece needs no node inside. 0 where
/// the test does not show it.
double constantCapSpeed(const PathPiece& p, const SpeedBounds& b);

} // namespace sp::planning
