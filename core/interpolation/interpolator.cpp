#include "core/interpolation/interpolator.h"

#include <algorithm>
#include <cmath>

namespace sp::interpolation {

using planning::Plan;
using planning::ProfileArc;

namespace {

// Time from ua to ub on a stretch that follows the speed cap: 3-point Gauss–Legendre, accurate
// over the short intervals of one period (the cap is smooth and positive there).
double capTimeBetween(const Plan& plan, const ProfileArc& arc, double ua, double ub)
{
    static const double xg[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static const double wg[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};
    const double m = 0.5 * (ua + ub), h = 0.5 * (ub - ua);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        sum += wg[i] / std::sqrt(planning::arcX(plan, arc, m + h * xg[i]));
    return h * sum;
}

// The parameter on `arc` reached at time t (arc.t0 <= t <= its end). On integration curves the
// time law is closed form (from the arc's start); on cap stretches it is integrated from
// (uBase, tBase), the previous setpoint on the same stretch, or the stretch's start.
double solveParameter(const Plan& plan, const ProfileArc& arc, double t, double guess,
                      double uBase, double tBase)
{
    const bool cap = arc.axis < 0;
    auto timeAt = [&](double u) {
        return cap ? tBase + capTimeBetween(plan, arc, uBase, u)
                   : arc.t0 + planning::arcTimeTo(plan, arc, u);
    };
    double lo = cap ? uBase : arc.u0, hi = arc.u1;
    double u = std::clamp(guess, lo, hi);
    for (int it = 0; it < 60; ++it) {
        const double f = timeAt(u) - t;
        if (std::abs(f) <= 1e-13)
            return u;
        if (f > 0.0)
            hi = u;
        else
            lo = u;
        const double x = planning::arcX(plan, arc, u);
        double next = x > 0.0 ? u - f * std::sqrt(x) : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi); // Newton left the bracket: bisect
        if (hi - lo <= 1e-15 * std::max(1.0, std::abs(hi)))
            return 0.5 * (lo + hi);
        u = next;
    }
    return u;
}

} // namespace

InterpolationStats interpolate(const Plan& plan, double period,
                               const std::function<void(const Setpoint&)>& sink)
{
    InterpolationStats stats;
    if (plan.arcs.empty() || !(period > 0.0))
        return stats;
    const Vec3 A = plan.bounds.acceleration;
    const std::size_t last = static_cast<std::size_t>(std::ceil(plan.time / period - 1e-9));
    std::size_t ai = 0;
    double u = plan.arcs.front().u0;
    std::size_t baseArc = static_cast<std::size_t>(-1);
    double uBase = 0.0, tBase = 0.0;
    Setpoint prev2, prev1;
    double prevCap = plan.pieces[plan.arcs.front().piece].feedCap;
    std::size_t count = 0;
    auto emit = [&](const Setpoint& s) {
        // Second differences need the neighbours: emit the previous setpoint now.
        if (count >= 2) {
            prev1.acceleration = (s.position - 2.0 * prev1.position + prev2.position) / (period * period);
        } else {
            prev1.acceleration.setZero();
        }
        if (count >= 1) {
            for (int i = 0; i < 3; ++i)
                stats.maxAxisAccRatio = std::max(stats.maxAxisAccRatio, std::abs(prev1.acceleration[i]) / A[i]);
            sink(prev1);
        }
        prev2 = prev1;
        prev1 = s;
        ++count;
    };
    for (std::size_t k = 0; k <= last; ++k) {
        const double t = static_cast<double>(k) * period;
        Setpoint s;
        s.t = t;
        double cap = prevCap;
        if (t >= plan.time || k == last) {
            const ProfileArc& end = plan.arcs.back();
            s.position = plan.pieces[end.piece].point(end.u1);
            s.speed = 0.0;
        } else {
            while (ai + 1 < plan.arcs.size() && planning::arcEndTime(plan, ai) < t)
                ++ai;
            const ProfileArc& arc = plan.arcs[ai];
            const planning::PathPiece& piece = plan.pieces[arc.piece];
            if (u < arc.u0 || u > arc.u1 || (ai > 0 && plan.arcs[ai - 1].piece != arc.piece))
                u = arc.u0;
            // First-order guess: u + v·T/σ from the previous setpoint's speed.
            Vec3 d1, d2;
            piece.derivatives(u, d1, d2);
            const double guess = u + prev1.speed * period / std::max(d1.norm(), 1e-300);
            if (baseArc != ai) {
                baseArc = ai;
                uBase = arc.u0;
                tBase = arc.t0;
            }
            u = solveParameter(plan, arc, t, guess, uBase, tBase);
            uBase = u;
            tBase = t;
            piece.derivatives(u, d1, d2);
            s.position = piece.point(u);
            s.speed = d1.norm() * std::sqrt(std::max(0.0, planning::arcX(plan, arc, u)));
            stats.maxFeedRatio = std::max(stats.maxFeedRatio, s.speed / piece.feedCap);
            cap = piece.feedCap;
        }
        if (count >= 1)
            stats.maxStepRatio = std::max(stats.maxStepRatio, (s.position - prev1.position).norm() /
                                                                  (period * std::max(cap, prevCap)));
        prevCap = cap;
        emit(s);
    }
    // The last setpoint: the end point, held from then on.
    prev1.acceleration = count >= 2 ? Vec3((prev2.position - prev1.position) / (period * period)) : Vec3::Zero();
    for (int i = 0; i < 3; ++i)
        stats.maxAxisAccRatio = std::max(stats.maxAxisAccRatio, std::abs(prev1.acceleration[i]) / A[i]);
    sink(prev1);
    stats.points = count;
    stats.duration = prev1.t;
    return stats;
}

} // namespace sp::interpolation
