#include "core/interpolation/interpolator.h"

#include <algorithm>
#include <cmath>

namespace sp::interpolation {

using planning::PathPiece;
using planning::Plan;
using planning::ProfileArc;

namespace {

// 3-point Gauss–Legendre on [−1, 1]: exact for polynomials of degree 5, and accurate to
// rounding over the parameter one period covers (the integrands are smooth there).
constexpr double kGaussX[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kGaussW[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};

// Time from ua to ub on a stretch that follows the speed cap.
double capTimeBetween(const Plan& plan, const ProfileArc& arc, double ua, double ub)
{
    const double m = 0.5 * (ua + ub), h = 0.5 * (ub - ua);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        sum += kGaussW[i] / std::sqrt(planning::arcX(plan, arc, m + h * kGaussX[i]));
    return h * sum;
}

// Arc length from ua to ub on a piece.
double lengthBetween(const PathPiece& p, double ua, double ub)
{
    const double m = 0.5 * (ua + ub), h = 0.5 * (ub - ua);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        sum += kGaussW[i] * sigmaAt(p, m + h * kGaussX[i]);
    return h * sum;
}

// The parameter on `arc` reached at time t by Newton–Raphson on the planned time law
// (dt/du = 1/√x), safeguarded by bisection: on integration curves from the arc's start (closed
// form), on cap stretches from (uBase, tBase), a point of the same stretch already reached.
double solveParameter(const Plan& plan, const ProfileArc& arc, double t, double guess, double uBase,
                      double tBase)
{
    const bool cap = arc.axis < 0;
    auto timeAt = [&](double u) {
        return cap ? tBase + capTimeBetween(plan, arc, uBase, u) : arc.t0 + planning::arcTimeTo(plan, arc, u);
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

// Whether the programmed feed is the speed cap that binds at u (x = F²/σ² there).
bool feedBinds(const Plan& plan, const PathPiece& p, double u)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double xf = p.feedCap * p.feedCap / d1.squaredNorm();
    return planning::capXAt(p, d1, d2, plan.bounds) >= xf * (1.0 - 1e-12);
}

// On a stretch at the feed: the parameter that lies `ds` of arc length past u [mm], by Newton's
// method on the arc length from the guess u + ds/σ(u). Returns a negative value where it does
// not converge or leaves the stretch.
double advanceByLength(const PathPiece& p, double u, double ds, double u1)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double s0 = d1.norm();
    if (!(s0 > 0.0))
        return -1.0;
    // Second-order guess from s(u + w) ≈ σw + σ'w²/2 with σ' = P'·P''/σ; a Newton step then
    // leaves an error of the order of rounding over one period's parameter.
    const double w1 = ds / s0;
    double w = w1 - 0.5 * d1.dot(d2) / (s0 * s0) * w1 * w1;
    for (int it = 0; it < 4; ++it) {
        const double err = ds - lengthBetween(p, u, u + w);
        const double step = err / sigmaAt(p, u + w);
        w += step;
        // Newton's error after a step is about (σ'/2σ)·step²: once a step is below 1e-5 of w,
        // what is left is of the order of 1e-10 of w (w covers one period's feed, a tenth of a
        // millimetre at 6 m/min and 1 ms), below the quadrature's own error. From the
        // second-order guess that is usually the first step, so the step that would only
        // confirm it is not taken.
        if (std::abs(step) <= 1e-5 * std::abs(w))
            break;
    }
    const double v = u + w;
    return v >= u && v <= u1 + 1e-12 ? std::min(v, u1) : -1.0;
}

} // namespace

std::size_t setpointCount(const Plan& plan, double period)
{
    if (plan.arcs.empty() || !(period > 0.0))
        return 0;
    return static_cast<std::size_t>(std::ceil(plan.time / period - 1e-9)) + 1;
}

SetpointStream::SetpointStream(const Plan& plan, double period, bool closedForm)
    : m_plan(plan), m_period(period), m_closedForm(closedForm)
{
    const std::size_t n = setpointCount(plan, period);
    if (n == 0) {
        m_emitted = 1; // nothing to give
        m_last = 0;
        return;
    }
    m_last = n - 1;
    m_u = plan.arcs.front().u0;
    m_t = plan.arcs.front().t0;
    m_prevCap = plan.pieces[plan.arcs.front().piece].feedCap;
}

// The parameter on the current arc at time t (t never decreases between calls).
double SetpointStream::parameterAt(double t)
{
    const auto& arcs = m_plan.arcs;
    while (m_ai + 1 < arcs.size() && planning::arcEndTime(m_plan, m_ai) < t) {
        ++m_ai;
        m_u = arcs[m_ai].u0;
        m_t = arcs[m_ai].t0;
        m_feedAtU = -1;
    }
    const ProfileArc& arc = arcs[m_ai];
    const PathPiece& p = m_plan.pieces[arc.piece];
    if (!(m_u >= arc.u0 && m_u <= arc.u1)) {
        m_u = arc.u0;
        m_t = arc.t0;
        m_feedAtU = -1;
    }
    const double tau = t - arc.t0;
    double u = -1.0;
    if (!m_closedForm) {
        // the general law, below
    } else if (arc.axis >= 0 && p.kind == PathPiece::Kind::Quadratic) {
        const int H = arc.axis;
        if (arc.singular) {
            // x = sA/H'' on the whole curve: u grows linearly in time.
            u = arc.u0 + std::sqrt(planning::arcX(m_plan, arc, arc.u0)) * tau;
        } else {
            // Eq. (6): ḧ = sA, so H moves by ḣ₀τ + sAτ²/2; on the span H(u0 + w) − H(u0) =
            // a w² + H'(u0) w with a = (P0 − 2P1 + P2)_H, solved in the form that does not cancel.
            Vec3 d1, d2;
            p.derivatives(arc.u0, d1, d2);
            const double hp = d1[H];
            const double hdot = hp * std::sqrt(std::max(0.0, planning::arcX(m_plan, arc, arc.u0)));
            const double sA = arc.sign * m_plan.bounds.acceleration[H];
            const double dH = hdot * tau + 0.5 * sA * tau * tau;
            const double a = p.bz.p0[H] - 2.0 * p.bz.p1[H] + p.bz.p2[H];
            const double disc = std::max(0.0, hp * hp + 4.0 * a * dH);
            const double den = hp + std::copysign(std::sqrt(disc), hp);
            if (den != 0.0)
                u = arc.u0 + 2.0 * dH / den;
        }
    } else if (arc.axis < 0) {
        if (m_feedAtU < 0) {
            // The feed binds on the whole stretch where it is the one speed the caps hold it to.
            m_feedWhole = planning::constantCapOn(p, m_plan.bounds, arc.u0, arc.u1) >= p.feedCap;
            m_feedAtU = m_feedWhole || feedBinds(m_plan, p, m_u) ? 1 : 0;
        }
        if (m_feedAtU > 0) {
            // At the programmed feed: the arc length grows as F·t.
            const double v = advanceByLength(p, m_u, p.feedCap * (t - m_t), arc.u1);
            if (v >= 0.0 && (m_feedWhole || feedBinds(m_plan, p, v)))
                u = v;
        }
    }
    m_feedAtU = u >= 0.0 && arc.axis < 0 ? 1 : 0;
    m_speedKnown = m_feedAtU > 0;
    if (!(u >= m_u - 1e-12 && u <= arc.u1 + 1e-12)) {
        // The general law: Newton on the planned t(u) from the first-order guess.
        Vec3 d1, d2;
        p.derivatives(m_u, d1, d2);
        const double v = d1.norm() * std::sqrt(std::max(0.0, planning::arcX(m_plan, arc, m_u)));
        const double guess = m_u + v * (t - m_t) / std::max(d1.norm(), 1e-300);
        u = solveParameter(m_plan, arc, t, guess, m_u, m_t);
        m_feedAtU = 0;
        m_speedKnown = false;
    }
    u = std::clamp(u, m_u, arc.u1);
    m_u = u;
    m_t = t;
    return u;
}

Setpoint SetpointStream::sample(std::size_t k)
{
    Setpoint s;
    s.t = static_cast<double>(k) * m_period;
    double cap = m_prevCap;
    if (s.t >= m_plan.time || k == m_last) {
        const ProfileArc& end = m_plan.arcs.back();
        s.position = m_plan.pieces[end.piece].point(end.u1);
        s.speed = 0.0;
    } else {
        const double u = parameterAt(s.t);
        const ProfileArc& arc = m_plan.arcs[m_ai];
        const PathPiece& piece = m_plan.pieces[arc.piece];
        s.position = piece.point(u);
        if (m_speedKnown) {
            s.speed = piece.feedCap; // the feed binds there (parameterAt)
        } else {
            Vec3 d1, d2;
            piece.derivatives(u, d1, d2);
            s.speed = d1.norm() * std::sqrt(std::max(0.0, planning::arcX(m_plan, arc, u)));
        }
        m_stats.maxFeedRatio = std::max(m_stats.maxFeedRatio, s.speed / piece.feedCap);
        cap = piece.feedCap;
    }
    if (k >= 1)
        m_stats.maxStepRatio = std::max(m_stats.maxStepRatio, (s.position - m_ahead.position).norm() /
                                                                  (m_period * std::max(cap, m_prevCap)));
    m_prevCap = cap;
    return s;
}

bool SetpointStream::next(Setpoint& out)
{
    if (m_emitted > m_last)
        return false;
    if (!m_haveAhead) {
        m_ahead = sample(0);
        m_k = 1;
        m_haveAhead = true;
    }
    Setpoint cur = m_ahead;
    const double T2 = m_period * m_period;
    if (m_emitted < m_last) {
        m_ahead = sample(m_k++);
        cur.acceleration = m_emitted >= 1 ? Vec3((m_ahead.position - 2.0 * cur.position + m_prev2.position) / T2)
                                          : Vec3::Zero();
    } else {
        // The last setpoint: the end point, held from then on.
        cur.acceleration = m_emitted >= 1 ? Vec3((m_prev2.position - cur.position) / T2) : Vec3::Zero();
    }
    const Vec3& A = m_plan.bounds.acceleration;
    for (int i = 0; i < 3; ++i)
        m_stats.maxAxisAccRatio = std::max(m_stats.maxAxisAccRatio, std::abs(cur.acceleration[i]) / A[i]);
    m_prev2 = cur;
    ++m_emitted;
    m_stats.points = m_emitted;
    m_stats.duration = cur.t;
    out = cur;
    return true;
}

InterpolationStats interpolate(const Plan& plan, double period,
                               const std::function<void(const Setpoint&)>& sink)
{
    SetpointStream stream(plan, period);
    Setpoint s;
    while (stream.next(s))
        sink(s);
    return stream.stats();
}

} // namespace sp::interpolation
