#pragma once
/// @file The extremal curves of paper §4.1 over one step: maximum acceleration (forward) or
/// maximum deceleration (backward), made of integration curves that hand over from one control
/// axis to the next at each axis transition, until the step's end or the VLC.

#include "core/planning/integration_curve.h"

#include <vector>

namespace sp::planning {

/// Integrates the extremal curve (maximum acceleration forward, maximum deceleration backward)
/// over [ua, ub] from x at the start (forward: ua; backward: ub). The curves are appended in
/// increasing u. Returns the parameter where the curve first leaves the admissible region
/// (the VLC), or the far end when it stays inside; xFar is x there (valid when it stayed in).
double integrateExtremal(const PathPiece& p, double ua, double ub, double x, double dir, const Vec3& A,
                         std::vector<IntegrationCurve>& out, double& xFar);

} // namespace sp::planning
