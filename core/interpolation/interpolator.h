#pragma once
/// @file Interpolation at the machine's sampling period (paper §4.2): the setpoint stream.

#include "core/planning/planner.h"

#include <functional>

namespace sp::interpolation {

using geometry::Vec3;

struct Setpoint {
    double t = 0.0;     ///< [s]
    Vec3 position = Vec3::Zero(); ///< [mm]
    double speed = 0.0; ///< planned tangential speed [mm/s]
    Vec3 acceleration = Vec3::Zero(); ///< per axis, by second differences [mm/s²]; 0 on the first
};

struct InterpolationStats {
    std::size_t points = 0;
    double duration = 0.0;          ///< time of the last setpoint [s]
    double maxAxisAccRatio = 0.0;   ///< max over setpoints and axes of |a_i| / A_i
    double maxFeedRatio = 0.0;      ///< max over setpoints of speed / the piece's feed cap
    /// max over consecutive setpoints of the distance between them / (period × the larger feed
    /// cap of their pieces): what the machine is asked to move in one period against the feed.
    double maxStepRatio = 0.0;
};

/// Samples the planned motion every `period` seconds from t = 0; the last setpoint is the end
/// point, at the first period at or after the end of the motion. At each period the parameter
/// is found by Newton–Raphson on the planned time law t(u) (dt/du = 1/u̇), from the first-order
/// guess u + v·T/σ, safeguarded by bisection.
///
/// The paper steps ΔL = v(u_i)·T along the arc length instead; that stalls where v = 0 (every
/// start and stop) and lags the plan by half a period. Following the time law itself keeps the
/// setpoints on the plan, so their second differences, which average the planned acceleration
/// over two periods with positive weights, stay within the axis bounds wherever the plan does.
/// `sink` receives each setpoint once its acceleration is known (one period later).
InterpolationStats interpolate(const planning::Plan& plan, double period,
                               const std::function<void(const Setpoint&)>& sink);

} // namespace sp::interpolation
