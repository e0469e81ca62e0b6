#pragma once
/// @file The planner's numeric tolerances, in one place: what counts as zero, as on a curve and
/// as an event to the passes of paper §4 (kParamEps is also the resolution to which
/// first_change.h searches).

#include <limits>

namespace sp::planning {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// An axis whose parametric speed is below this fraction of σ does not take part in control
// (its bound on ü is effectively infinite there).
inline constexpr double kMovingAxis = 1e-12;
// Parameter resolution of events inside a step.
inline constexpr double kParamEps = 1e-13;
// Relative size below which an axis velocity counts as zero at a switching point.
inline constexpr double kSingular = 1e-9;
// Parameter distance skipped after a singular start when looking for events: the double root
// there splits by about the square root of the rounding error.
inline constexpr double kSingularSkip = 1e-6;
// Relative width by which the ü interval may appear inverted on the VLC through rounding.
inline constexpr double kVlcSlack = 1e-7;
// Following the VLC itself is admissible only where its slope is an admissible ü (the interval
// closes to a point there); within this share of the acceleration scale it is taken as followed:
// the axes then exceed their bounds by at most about that share.
inline constexpr double kVlcFollowSlack = 1e-3;
// Step taken off a zero of an axis velocity before integrating from it [parameter].
inline constexpr double kNudge = 1e-9;
// Transitions allowed in one step before it is subdivided.
inline constexpr int kMaxTransitions = 64;
// Relative distance in x below which a curve on a quadratic is its axis's singular curve.
inline constexpr double kSnapSingular = 1e-9;
// Curves of no length in a row after which an integration is taken to have met the VLC.
inline constexpr int kMaxStalls = 3;
// An event closer than this to the start of its curve [parameter] makes the other candidate
// axes worth trying.
inline constexpr double kTinyProgress = 1e-9;
// A bound counts as held up to this factor: what the closed forms and the tests of the caps
// may differ by through rounding.
inline constexpr double kBoundSlack = 1.0 + 1e-9;

} // namespace sp::planning
