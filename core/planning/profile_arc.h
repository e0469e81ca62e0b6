#pragma once
/// @file The planned profile's element: one stretch of the motion on one piece, in closed form,
/// and what it gives at a parameter.

#include "core/planning/integration_curve.h"
#include "core/planning/path_piece.h"
#include "core/planning/vlc.h"

#include <cstdint>
#include <vector>

namespace sp::planning {

/// One stretch of the planned motion on one piece, in closed form.
///
/// axis ≥ 0: an integration curve of eq. (6): the control axis H = axis is held at acceleration
/// sign·A_axis (the plan's bound), and x(u) = u̇² = (n + 2·sign·A·H(u)) / H'(u)² with n = h2Ref −
/// 2·sign·A·H(uRef) (ḣ² = h2Ref at uRef; stored so, x is evaluated without cancellation).
/// axis = −1: the motion follows the speed cap (feed, axis velocity or chord-error bound).
/// 48 bytes: a million-line program has about a million arcs. Arcs are contiguous in time, so
/// an arc ends when the next begins (arcEndTime()).
struct ProfileArc {
    std::uint32_t piece = 0;
    std::int8_t axis = -1;
    bool singular = false; ///< starts where H' = 0 with ḣ = 0 (x = sA/H'' on a quadratic)
    std::int8_t sign = 1;  ///< ±1
    double u0 = 0.0, u1 = 0.0; ///< parameter range on the piece
    double t0 = 0.0;           ///< start time [s]
    double uRef = 0.0, h2Ref = 0.0;
};

/// The integration curve a profile arc stores (its acceleration is the bound of its axis).
IntegrationCurve curveOf(const SpeedBounds& bounds, const ProfileArc& arc);

/// x = u̇² of an arc on its piece at u.
double arcXOn(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u);

} // namespace sp::planning
