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

/// Setpoints a plan has at `period`: one at t = 0 and one per period up to the first at or
/// after the end of the motion (closed form; nothing is interpolated).
std::size_t setpointCount(const planning::Plan& plan, double period);

/// The setpoint stream of a plan, one setpoint at a time, in order (pull: nothing is held but
/// the last three). Samples the planned motion every `period` seconds from t = 0; the last
/// setpoint is the end point, at the first period at or after the end of the motion.
///
/// The parameter at each period comes from the planned time law itself, in closed form where
/// the plan has one: on an integration curve of eq. (6) the control axis H moves at constant
/// acceleration ±A_H, so H(t) is a parabola in t and u follows from H(u) (a quadratic equation
/// on a spline span, Newton's method on an arc); on a stretch at the programmed feed the arc
/// length grows as F·t, and u follows from the span's arc length (Newton's method on
/// ∫|P'|, from the first-order guess u + F·T/σ). Elsewhere (the VLC or another speed cap
/// followed) Newton–Raphson on the planned t(u), dt/du = 1/u̇, safeguarded by bisection.
///
/// The paper steps ΔL = v(u_i)·T along the arc length instead; that stalls where v = 0 (every
/// start and stop) and lags the plan by half a period. Following the time law itself keeps the
/// setpoints on the plan, so their second differences, which average the planned acceleration
/// over two periods with positive weights, stay within the axis bounds wherever the plan does.
class SetpointStream {
public:
    /// `closedForm` false takes the general law everywhere (Newton on t(u)): slower, for
    /// checking the closed forms against it.
    SetpointStream(const planning::Plan& plan, double period, bool closedForm = true);

    /// The next setpoint, its acceleration known (computed one period ahead); false after the
    /// last.
    bool next(Setpoint& out);
    /// Setpoints in the whole stream (setpointCount()).
    std::size_t count() const { return m_last + 1; }
    /// What the stream has shown so far (all of it once next() has returned false).
    const InterpolationStats& stats() const { return m_stats; }

private:
    Setpoint sample(std::size_t k);
    double parameterAt(double t);

    const planning::Plan& m_plan;
    double m_period;
    bool m_closedForm = true;
    std::size_t m_last = 0; ///< index of the last setpoint
    std::size_t m_k = 0;    ///< next setpoint to sample
    std::size_t m_emitted = 0;
    // Where the stream is on the plan: arc m_ai, parameter m_u reached at time m_t.
    std::size_t m_ai = 0;
    double m_u = 0.0, m_t = 0.0;
    int m_feedAtU = -1;        ///< whether the feed binds at m_u: 1 yes, 0 no, −1 not known
    bool m_speedKnown = false; ///< the speed at m_u is the piece's feed
    bool m_feedWhole = false;  ///< the feed binds on the whole current arc
    double m_prevCap = 0.0;
    Setpoint m_prev2, m_prev1, m_ahead;
    bool m_haveAhead = false;
    InterpolationStats m_stats;
};

/// Runs the whole stream through `sink` (each setpoint once its acceleration is known).
InterpolationStats interpolate(const planning::Plan& plan, double period,
                               const std::function<void(const Setpoint&)>& sink);

} // namespace sp::interpolation
