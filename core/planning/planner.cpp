#include "core/planning/planner.h"

#include "core/geometry/polynomial.h"
#include "core/planning/first_change.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sp::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// An axis whose parametric speed is below this fraction of σ does not take part in control
// (its bound on ü is effectively infinite there).
constexpr double kMovingAxis = 1e-12;
// Parameter resolution of events inside a step.
constexpr double kParamEps = 1e-13;
// Relative size below which an axis velocity counts as zero at a switching point.
constexpr double kSingular = 1e-9;
// Parameter distance skipped after a singular start when looking for events: the double root
// there splits by about the square root of the rounding error.
constexpr double kSingularSkip = 1e-6;
// Relative width by which the ü interval may appear inverted on the VLC through rounding.
constexpr double kVlcSlack = 1e-7;
// Following the VLC itself is admissible only where its slope is an admissible ü (the interval
// closes to a point there); within this share of the acceleration scale it is taken as followed:
// the axes then exceed their bounds by at most about that share.
constexpr double kVlcFollowSlack = 1e-3;
// Step taken off a zero of an axis velocity before integrating from it [parameter].
constexpr double kNudge = 1e-9;
// Transitions allowed in one step before it is subdivided.
constexpr int kMaxTransitions = 64;
// Relative distance in x below which a curve on a quadratic is its axis's singular curve.
constexpr double kSnapSingular = 1e-9;
// Curves of no length in a row after which an integration is taken to have met the VLC.
constexpr int kMaxStalls = 3;
// An event closer than this to the start of its curve [parameter] makes the other candidate
// axes worth trying.
constexpr double kTinyProgress = 1e-9;

/// A closed-form curve of eq. (6) on [u0, u1] of one piece: x(u) = (n + 2 s A H(u)) / H'(u)².
struct Curve {
    double u0 = 0.0, u1 = 0.0;
    int axis = 0;
    double sign = 1.0, accel = 0.0;
    double uRef = 0.0, h2Ref = 0.0; ///< ḣ² = h2Ref at uRef: n = h2Ref − 2sA·H(uRef) in eq. (6)
    bool singular = false; ///< starts where its control axis stands still (ḣ = 0, H' = 0)
};

// ḣ² along the curve, n + 2sA·H(u), formed from the reference point with a well-conditioned
// coordinate difference (no cancellation between n and 2sA·H near the reference).
double hdot2(const PathPiece& p, const Curve& c, double u)
{
    return c.h2Ref + 2.0 * c.sign * c.accel * p.coordinateDelta(c.axis, c.uRef, u);
}

// x on the curve at u, from the piece's derivatives there (d1 = P'(u), d2 = P''(u)).
double curveXAt(const PathPiece& p, const Curve& c, double u, const Vec3& d1, const Vec3& d2)
{
    if (c.singular && p.kind == PathPiece::Kind::Quadratic) {
        // ḣ = 0 where H' = 0 on a quadratic: H − H_k = (H''/2)(u − u_k)², so x = sA/H''
        // everywhere on the curve, exactly (computing it from n would cancel catastrophically).
        const double lim = d2[c.axis] != 0.0 ? c.sign * c.accel / d2[c.axis] : kInf;
        return lim > 0.0 ? lim : kInf;
    }
    const double hp = d1[c.axis];
    const double num = hdot2(p, c, u);
    if (c.singular && std::abs(hp) <= kSingular * d1.norm()) {
        // Where the control axis stops (H' = 0) on a curve with ḣ = 0 there, both numerator and
        // denominator vanish to second order: x → sA/H'' (removable singularity).
        const double lim = d2[c.axis] != 0.0 ? c.sign * c.accel / d2[c.axis] : kInf;
        return lim > 0.0 ? lim : kInf;
    }
    return hp != 0.0 ? std::max(0.0, num) / (hp * hp) : kInf;
}

double curveX(const PathPiece& p, const Curve& c, double u)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    return curveXAt(p, c, u, d1, d2);
}

// x' along the curve: from ḣ² = n + 2sAH and x = ḣ²/H'²: x' = 2sA/H' − 2ḣ²H''/H'³.
double curveSlopeAt(const PathPiece& p, const Curve& c, double u, const Vec3& d1, const Vec3& d2)
{
    if (c.singular && p.kind == PathPiece::Kind::Quadratic)
        return 0.0; // x is constant on it (see curveX)
    const double hp = d1[c.axis];
    const double h2 = hdot2(p, c, u);
    return 2.0 * c.sign * c.accel / hp - 2.0 * h2 * d2[c.axis] / (hp * hp * hp);
}

Curve curveThrough(const PathPiece& p, int axis, double sign, double accel, double u, double x)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    Curve c;
    c.axis = axis;
    c.sign = sign;
    c.accel = accel;
    c.uRef = u;
    c.h2Ref = d1[axis] * d1[axis] * x;
    c.u0 = c.u1 = u;
    // On a quadratic the curve with x = sA/H'' is the singular one (ḣ = 0 where H' = 0), on
    // which x is constant. A curve through a point that close to it is that curve: formed from
    // n it would be the ratio of two vanishing numbers near the zero of H'.
    if (p.kind == PathPiece::Kind::Quadratic && d2[axis] != 0.0) {
        const double xs = sign * accel / d2[axis];
        if (xs > 0.0 && std::abs(x - xs) <= kSnapSingular * xs)
            c.singular = true;
    }
    return c;
}

/// At most six curves: one per axis, and one more per axis that stands still at a switching
/// point. Held in place: the integration asks for them at every transition.
class CurveSet {
public:
    void push_back(const Curve& c) { m_curves[m_size++] = c; }
    const Curve* begin() const { return m_curves.data(); }
    const Curve* end() const { return m_curves.data() + m_size; }

private:
    std::array<Curve, 6> m_curves{};
    std::size_t m_size = 0;
};

/// The bounds of ü at (u, x) from every moving axis: hi = min of the upper bounds, lo = max of
/// the lower bounds (a_i = P_i''x + P_i'ü ∈ [−A_i, A_i]).
struct UddotBounds {
    double lo = -kInf, hi = kInf;
    int loAxis = -1, hiAxis = -1;
};

UddotBounds uddotBounds(const Vec3& d1, const Vec3& d2, double x, const Vec3& A)
{
    UddotBounds b;
    const double sigma = d1.norm();
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d1[i]) <= kMovingAxis * sigma)
            continue;
        const double s = d1[i] > 0 ? 1.0 : -1.0;
        const double up = (s * A[i] - d2[i] * x) / d1[i];
        const double dn = (-s * A[i] - d2[i] * x) / d1[i];
        if (up < b.hi) {
            b.hi = up;
            b.hiAxis = i;
        }
        if (dn > b.lo) {
            b.lo = dn;
            b.loAxis = i;
        }
    }
    return b;
}

// How far the curve violates the axis bounds at v: max_K |a_K|/A_K − 1 (≤ 0 inside).
double violation(const PathPiece& p, const Curve& c, double v, const Vec3& A)
{
    Vec3 d1, d2;
    p.derivatives(v, d1, d2);
    const double x = curveXAt(p, c, v, d1, d2);
    if (!std::isfinite(x))
        return kInf;
    const double xp = curveSlopeAt(p, c, v, d1, d2);
    double worst = -1.0;
    for (int K = 0; K < 3; ++K)
        worst = std::max(worst, std::abs(d2[K] * x + d1[K] * xp / 2.0) / A[K] - 1.0);
    return worst;
}

/// Candidate control axes at (u, x), best first: for forward integration the axis of the least
/// upper bound of ü (maximum acceleration), for backward the greatest lower bound (maximum
/// deceleration). Near-ties, and points where an axis stands still (its bound is then
/// undefined), are decided by looking a little ahead: the trajectory follows the lowest of the
/// candidate curves (x' = 2·min or 2·max of the bounds).
CurveSet candidateAxes(const PathPiece& p, double u, double x, double dir, double uLimit,
                                 const Vec3& A)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double sigma = d1.norm();
    struct Cand {
        Curve c;
        double bound, ahead;
    };
    std::array<Cand, 3> cands;
    std::size_t n = 0;
    const double step = std::max(1e-9, 1e-7 * std::abs(uLimit - u));
    const double ahead = std::clamp(u + dir * step, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d1[i]) <= kMovingAxis * sigma)
            continue;
        const double s = d1[i] > 0 ? 1.0 : -1.0;
        const double b = dir > 0 ? (s * A[i] - d2[i] * x) / d1[i] : (-s * A[i] - d2[i] * x) / d1[i];
        // Forward: the active bound is a_i = s·A_i; backward: a_i = −s·A_i.
        const Curve c = curveThrough(p, i, dir > 0 ? s : -s, A[i], u, x);
        cands[n++] = {c, b, curveX(p, c, ahead)};
    }
    auto before = [&](const Cand& l, const Cand& r) {
        const double scale = std::abs(l.bound) + std::abs(r.bound) + 1e-300;
        if (std::abs(l.bound - r.bound) > 1e-9 * scale)
            return dir > 0 ? l.bound < r.bound : l.bound > r.bound;
        return l.ahead < r.ahead;
    };
    for (std::size_t i = 1; i < n; ++i) // insertion sort of at most three
        for (std::size_t j = i; j > 0 && before(cands[j], cands[j - 1]); --j)
            std::swap(cands[j], cands[j - 1]);
    CurveSet out;
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(cands[i].c);
    return out;
}

/// The first parameter after u (in direction dir, up to uEnd) where the curve leaves its
/// validity: another axis reaches its bound (an axis transition), the control axis stops
/// (H' = 0) or the axis speed vanishes (ḣ² = 0). Returns uEnd when none.
///
/// On a quadratic piece the transition is a root of a cubic (§4.1): along the curve of axis H,
/// a_K = s_K A_K multiplied by H'³ reads (n + 2sA_H H)(P_K''H' − P_K'H'') + sA_H P_K' H'² −
/// s_K A_K H'³ = 0, where P_K''H' − P_K'H'' is constant. On an arc, the same conditions are
/// located by sampling and bisection.
double nextEvent(const PathPiece& p, const Curve& c, double u, double dir, double uEnd,
                 const Vec3& A)
{
    // On a quadratic, a singular curve has x constant and ü = 0 (see curveX): every axis
    // acceleration P_K''x is constant along it, so nothing can happen before the step's end.
    if (c.singular && p.kind == PathPiece::Kind::Quadratic)
        return uEnd;
    // A singular start is itself a (double) root of every condition: look past it.
    const double skip = c.singular ? kSingularSkip : kParamEps;
    auto ahead = [&](double r) {
        return dir > 0 ? (r > u + skip && r < uEnd) : (r < u - skip && r > uEnd);
    };
    double best = uEnd;
    auto consider = [&](double r) {
        if (ahead(r) && (dir > 0 ? r < best : r > best))
            best = r;
    };
    const int H = c.axis;
    const double sA = c.sign * c.accel;
    const double cn = c.h2Ref - 2.0 * sA * p.point(c.uRef)[H]; // n of eq. (6)
    if (p.kind == PathPiece::Kind::Quadratic) {
        const Vec3 qa = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2; // P = qa u² + qb u + qc
        const Vec3 qb = 2.0 * (p.bz.p1 - p.bz.p0);
        const Vec3 qc = p.bz.p0;
        const double L = 2.0 * qa[H], M = qb[H]; // H' = L u + M
        std::array<double, 3> roots{};
        if (L != 0.0)
            consider(-M / L);
        const int nq = geometry::solveQuadratic(sA * 2.0 * qa[H], sA * 2.0 * qb[H], cn + sA * 2.0 * qc[H], roots);
        for (int i = 0; i < nq; ++i)
            consider(roots[i]);
        for (int K = 0; K < 3; ++K) {
            if (K == H)
                continue;
            const double C = 2.0 * qa[K] * qb[H] - 2.0 * qa[H] * qb[K];
            const double aK = qa[K], bK = qb[K];
            for (double sK : {1.0, -1.0}) {
                const double c3 = sA * 2.0 * aK * L * L - sK * A[K] * L * L * L;
                const double c2 = C * sA * 2.0 * qa[H] + sA * (4.0 * aK * L * M + bK * L * L) -
                                  3.0 * sK * A[K] * L * L * M;
                const double c1 = C * sA * 2.0 * qb[H] + sA * (2.0 * aK * M * M + 2.0 * bK * L * M) -
                                  3.0 * sK * A[K] * L * M * M;
                const double c0 = C * (cn + sA * 2.0 * qc[H]) + sA * bK * M * M - sK * A[K] * M * M * M;
                const int n = geometry::solveCubic(c3, c2, c1, c0, roots);
                for (int i = 0; i < n; ++i)
                    consider(roots[i]);
            }
        }
        return best;
    }
    // Arc: sample, then bisect the first sign change of the violation measure.
    auto violation = [&](double v) {
        Vec3 d1, d2;
        p.derivatives(v, d1, d2);
        const double hp = d1[H];
        const double h2 = hdot2(p, c, v);
        if (hp == 0.0 || h2 <= 0.0)
            return 1.0;
        const double x = h2 / (hp * hp);
        const double xp = curveSlopeAt(p, c, v, d1, d2);
        double worst = -1.0;
        for (int K = 0; K < 3; ++K) {
            if (K == H)
                continue;
            const double aK = d2[K] * x + d1[K] * xp / 2.0;
            worst = std::max(worst, std::abs(aK) / A[K] - 1.0);
        }
        return worst;
    };
    Vec3 d1s, d2s;
    p.derivatives(u, d1s, d2s);
    const double hpSign = d1s[H] > 0 ? 1.0 : -1.0;
    constexpr int kSamples = 8;
    double prev = u;
    for (int k = 1; k <= kSamples; ++k) {
        const double v = u + (uEnd - u) * k / kSamples;
        Vec3 d1, d2;
        p.derivatives(v, d1, d2);
        const bool bad = violation(v) > 1e-12 || d1[H] * hpSign <= 0.0;
        if (bad) {
            auto isBad = [&](double w) {
                Vec3 e1, e2;
                p.derivatives(w, e1, e2);
                return violation(w) > 1e-12 || e1[H] * hpSign <= 0.0;
            };
            return firstChange(isBad, prev, v, false).kept;
        }
        prev = v;
    }
    return uEnd;
}

/// The extremal curves that may continue the integration at u (x = u̇² there), for
/// integrate(). At a zero of some P_K' (a switching point of §4.1) on K's own bound
/// x = A_K/|P_K''|, the extremal curve is K's with ḣ_K = 0 there: n = −2sA_K K(u). Elsewhere the
/// axis is stepped off by a negligible amount (u moves), where its curve is well conditioned.
CurveSet continuations(const PathPiece& p, double& u, double x, double dir, double uEnd, const Vec3& A,
                                 const Curve* singularBefore)
{
    CurveSet cands;
    Vec3 e1, e2;
    p.derivatives(u, e1, e2);
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(e1[i]) <= kSingular * e1.norm() && e2[i] != 0.0))
            continue;
        const double xk = A[i] / std::abs(e2[i]);
        if (std::abs(x - xk) <= 1e-6 * xk) {
            Curve sc;
            sc.axis = i;
            sc.sign = e2[i] > 0 ? 1.0 : -1.0;
            sc.accel = A[i];
            sc.uRef = u;
            sc.h2Ref = 0.0;
            sc.singular = true;
            cands.push_back(sc);
        } else {
            const double nudged = u + dir * kNudge;
            if (dir > 0 ? nudged < uEnd : nudged > uEnd)
                u = nudged;
        }
    }
    for (const Curve& c2 : candidateAxes(p, u, x, dir, uEnd, A)) {
        // Continuing on the same singular curve after an event: keep it exact.
        if (singularBefore && c2.axis == singularBefore->axis && c2.sign == singularBefore->sign)
            cands.push_back(*singularBefore);
        else
            cands.push_back(c2);
    }
    return cands;
}

/// The first candidate whose curve stays within every axis bound just ahead of u, and where
/// its arc ends: at its next event, or where a sampled check finds it leaving the bounds (a
/// bound that was tight at the start and tightens further has no root to find). False when
/// none continues. `last`: the final transition allowed, which runs to uEnd.
bool chooseContinuation(const PathPiece& p, const CurveSet& cands, double u, double dir, double uEnd,
                        const Vec3& A, bool last, Curve& c, double& e)
{
    e = uEnd;
    bool found = false;
    for (const Curve& cand : cands) {
        double ev = last ? uEnd : nextEvent(p, cand, u, dir, uEnd, A);
        constexpr int kChecks = 8;
        constexpr double kAllowed = kVlcSlack * 10;
        auto excess = [&](double v) { return violation(p, cand, v, A) - kAllowed; };
        double prev = u, fPrev = -kInf; // fPrev: excess at prev, computed when needed at u
        bool immediate = false;
        for (int k = 1; k <= kChecks; ++k) {
            const double v = u + (ev - u) * k / kChecks;
            const double fv = excess(v);
            if (fv > 0.0) {
                if (k == 1)
                    fPrev = excess(u);
                // Out of the bounds at u already: the curve cannot start here.
                const double lo = fPrev > 0.0 ? u : firstCrossing(excess, prev, fPrev, v, fv).kept;
                if (std::abs(lo - u) <= kParamEps * 10)
                    immediate = true;
                ev = lo;
                break;
            }
            prev = v;
            fPrev = fv;
        }
        if (immediate)
            continue;
        // At a tie between axes (a transition) rounding can rank the axis being left first;
        // its curve then meets the other axis's bound at once and the integration would
        // crawl. The curve that goes further is the one that stays within every bound.
        if (std::abs(ev - u) <= kTinyProgress && !found) {
            c = cand;
            e = ev;
            found = true;
            continue;
        }
        if (found && std::abs(ev - u) <= std::abs(e - u))
            continue;
        c = cand;
        e = ev;
        return true;
    }
    return found;
}

/// Integrates the extremal curve (maximum acceleration forward, maximum deceleration backward)
/// over [ua, ub] from x at the start (forward: ua; backward: ub). The curves are appended in
/// increasing u. Returns the parameter where the curve first leaves the admissible region
/// (the VLC), or the far end when it stays inside; xFar is x there (valid when it stayed in).
double integrate(const PathPiece& p, double ua, double ub, double x, double dir, const Vec3& A,
                 std::vector<Curve>& out, double& xFar)
{
    const std::size_t first = out.size();
    double u = dir > 0 ? ua : ub;
    const double uEnd = dir > 0 ? ub : ua;
    double reached = uEnd;
    bool exceeded = false;
    Curve prev;
    bool havePrev = false;
    int stalled = 0;
    for (int it = 0; it <= kMaxTransitions; ++it) {
        // Where this curve takes over; u itself may be stepped off a zero of an axis velocity
        // below, but the curve covers the step from here (no gap the envelope could fall into).
        const double uFrom = u;
        Vec3 d1, d2;
        p.derivatives(u, d1, d2);
        const UddotBounds b = uddotBounds(d1, d2, x, A);
        // Nodes are clipped to the VLC itself, where the interval of ü closes to a point:
        // allow for the rounding of that clip.
        if (b.lo > b.hi + kVlcSlack * (std::abs(b.hi) + std::abs(b.lo) + 1e-300)) {
            exceeded = true; // above the VLC: beyond here the curve is of no use (Remark 4.1)
            reached = u;
            break;
        }
        // The extremal curves that may continue here, and the first that stays in the bounds.
        const CurveSet cands =
            continuations(p, u, x, dir, uEnd, A, havePrev && prev.singular ? &prev : nullptr);
        Curve c;
        double e = uEnd;
        const bool found = chooseContinuation(p, cands, u, dir, uEnd, A, it == kMaxTransitions, c, e);
        if (!found) {
            exceeded = true; // no extremal curve continues: above the VLC (Remark 4.1)
            reached = u;
            break;
        }
        // A curve that ends where it starts moves the integration nowhere. A few in a row mean
        // that every extremal curve leaves the bounds at once: the point is on the VLC, and the
        // curve ends there as it does above it.
        stalled = std::abs(e - u) <= kParamEps ? stalled + 1 : 0;
        if (stalled > kMaxStalls) {
            exceeded = true;
            reached = u;
            break;
        }
        c.u0 = std::min(uFrom, e);
        c.u1 = std::max(uFrom, e);
        out.push_back(c);
        prev = c;
        havePrev = true;
        x = curveX(p, c, e);
        u = e;
        if (!std::isfinite(x)) {
            exceeded = true;
            reached = u;
            break;
        }
        if (u == uEnd)
            break;
    }
    // The transitions ran out before the step's end (each is an event of the curves, so this
    // takes a pathological step): the curves end where they got to.
    if (!exceeded && u != uEnd) {
        exceeded = true;
        reached = u;
    }
    if (dir < 0)
        std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    xFar = exceeded ? kInf : x;
    return exceeded ? reached : uEnd;
}

/// x = u̇² of the velocity caps only (feed, axis velocity, chord error), not the VLC, from the
/// derivatives at u: capX() without the acceleration term.
double velocityCapX(const PathPiece& p, const Vec3& d1, const Vec3& d2, const SpeedBounds& bounds)
{
    const double s2 = d1.squaredNorm();
    if (!(s2 > 0.0))
        return 0.0;
    // Evaluated at every sample of the envelope and of the node scan: each bound is divided out
    // only where it is the lowest so far.
    double x = p.feedCap * p.feedCap / s2;
    for (int i = 0; i < 3; ++i) {
        const double d = d1[i] * d1[i], v2 = bounds.velocity[i] * bounds.velocity[i];
        if (d != 0.0 && v2 < x * d)
            x = v2 / d;
    }
    if (bounds.chordError > 0.0) {
        const double cross = d1.cross(d2).norm();
        if (cross > 0.0) {
            const double rho = s2 * std::sqrt(s2) / cross;
            const double delta = std::min(bounds.chordError, rho);
            const double c = 4.0 * (2.0 * rho * delta - delta * delta); // x·T²·s2 on the cap
            const double t2s2 = bounds.period * bounds.period * s2;
            if (c < x * t2s2)
                x = c / t2s2;
        }
    }
    return x;
}

/// Whether the profile may follow the speed cap at u: the ü it needs (half the cap's slope in
/// x) lies within the admissible interval at x = cap. Where a velocity cap binds (feed, axis
/// velocity, chord error) the interval is open; on the VLC itself it closes to a point, so
/// the VLC is followable only where its slope is that point (within kVlcFollowSlack).
bool capFollowable(const PathPiece& p, double u, const SpeedBounds& bounds)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double xv = velocityCapX(p, d1, d2, bounds);
    const double xa = accelerationLimitX(d1, d2, bounds.acceleration);
    const bool velocityBinds = xv < xa;
    const double h = 1e-6;
    const double ua = std::max(0.0, u - h), ub = std::min(1.0, u + h);
    auto capAt = [&](double v) {
        Vec3 e1, e2;
        if (p.kind == PathPiece::Kind::Quadratic) {
            e1 = d1 + (v - u) * d2; // P' is linear, P'' constant on a quadratic
            e2 = d2;
        } else {
            p.derivatives(v, e1, e2);
        }
        return velocityBinds ? velocityCapX(p, e1, e2, bounds) : accelerationLimitX(e1, e2, bounds.acceleration);
    };
    // Followable where every axis acceleration P_i''x + P_i'ü with ü = w (half the cap's slope
    // in x) stays within its bound. On the VLC the admissible interval of ü closes to a point:
    // allow for its rounding, measured on the axes' accelerations (a slack on ü itself would
    // grow without bound near a zero of some P_i', where that axis's ü bounds ±A_i/P_i' are
    // huge). The slope is taken on each side: the cap has kinks (they are nodes), and a
    // difference across one is the slope of neither side; the cap is followable at u where it
    // is from one side.
    const double x = velocityBinds ? xv : xa;
    const double slack = velocityBinds ? 1e-9 : kVlcFollowSlack;
    const double c = x; // capAt(u): the same derivatives, the same cap
    auto admissible = [&](double w) {
        for (int i = 0; i < 3; ++i)
            if (std::abs(d2[i] * x + d1[i] * w) > bounds.acceleration[i] * (1.0 + slack))
                return false;
        return true;
    };
    return (ub > u && admissible(0.5 * (capAt(ub) - c) / (ub - u))) ||
           (ua < u && admissible(0.5 * (c - capAt(ua)) / (u - ua)));
}

/// Parameters of the nodes of a piece: its ends, the switching points of §4.1 and a few more
/// where the velocity caps may have their minima.
///
/// On a quadratic span P' is linear and P'' constant, so each pair bound of eq. (7) in
/// x = u̇², (A_i|P_j'| + A_j|P_i'|)/|P_i''P_j' − P_j''P_i'|, is piecewise linear in u: its kinks
/// are the zeros of the P_i', and the VLC's slope discontinuities are those kinks and the
/// intersections of two pair bounds (eq. (9)). There are no tangency switching points: on a
/// linear piece of the VLC with constraints i, j active, the only admissible ü is the constant
/// w = (s_iA_iP_j'' − s_jA_jP_i'')/D, so an extremal trajectory on the VLC has slope x' = 2w
/// while the VLC has slope −w; they never touch tangentially unless w = 0, where the VLC is
/// flat and admissible to follow. The interior knots of a spline are piece ends.
std::vector<double> pieceNodes(const PathPiece& p, const SpeedBounds& bounds)
{
    const Vec3& A = bounds.acceleration;
    std::vector<double> nodes{0.0, 1.0};
    auto add = [&](double u) {
        if (u > 1e-9 && u < 1.0 - 1e-9 && std::isfinite(u))
            nodes.push_back(u);
    };
    if (p.kind == PathPiece::Kind::Quadratic) {
        const Vec3 qa = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2;
        const Vec3 qb = 2.0 * (p.bz.p1 - p.bz.p0);
        std::vector<double> kinks{0.0, 1.0};
        for (int i = 0; i < 3; ++i)
            if (qa[i] != 0.0) {
                const double r = -qb[i] / (2.0 * qa[i]);
                add(r);
                if (r > 0.0 && r < 1.0)
                    kinks.push_back(r);
            }
        std::sort(kinks.begin(), kinks.end());
        // Pair bounds as linear functions α + βu on each sub-interval between kinks.
        for (std::size_t k = 0; k + 1 < kinks.size(); ++k) {
            const double mid = 0.5 * (kinks[k] + kinks[k + 1]);
            double alpha[3], beta[3];
            bool ok[3];
            int idx = 0;
            for (int i = 0; i < 3; ++i)
                for (int j = i + 1; j < 3; ++j, ++idx) {
                    const double D = std::abs(2.0 * qa[i] * (2.0 * qa[j] * mid + qb[j]) -
                                              2.0 * qa[j] * (2.0 * qa[i] * mid + qb[i]));
                    ok[idx] = D > 0.0;
                    if (!ok[idx])
                        continue;
                    const double si = (2.0 * qa[i] * mid + qb[i]) >= 0 ? 1.0 : -1.0;
                    const double sj = (2.0 * qa[j] * mid + qb[j]) >= 0 ? 1.0 : -1.0;
                    // A_i |P_j'| + A_j |P_i'| = A_i s_j (2a_j u + b_j) + A_j s_i (2a_i u + b_i)
                    alpha[idx] = (A[i] * sj * qb[j] + A[j] * si * qb[i]) / D;
                    beta[idx] = (A[i] * sj * 2.0 * qa[j] + A[j] * si * 2.0 * qa[i]) / D;
                }
            for (int m = 0; m < 3; ++m)
                for (int q = m + 1; q < 3; ++q)
                    if (ok[m] && ok[q] && beta[m] != beta[q]) {
                        const double r = (alpha[q] - alpha[m]) / (beta[m] - beta[q]);
                        if (r > kinks[k] && r < kinks[k + 1])
                            add(r);
                    }
        }
        // Curvature maximum (vertex of the parabola), where a chord-error cap is lowest.
        const double aa = qa.squaredNorm();
        if (aa > 0.0)
            add(-qb.dot(qa) / (2.0 * aa));
        add(1.0 / 3.0);
        add(2.0 / 3.0);
    } else {
        // Arcs: the zeros of each axis velocity component (θ at multiples of π/2 in the plane)
        // and a node at least every π/8, where the VLC is evaluated exactly.
        const double sweep = std::abs(p.sweep);
        const int parts = std::max(2, static_cast<int>(std::ceil(sweep / (kPi / 8.0))));
        for (int k = 1; k < parts; ++k)
            add(static_cast<double>(k) / parts);
        const double lo = std::min(p.theta0, p.theta0 + p.sweep), hi = std::max(p.theta0, p.theta0 + p.sweep);
        for (double th = std::ceil(lo / (kPi / 2.0)) * (kPi / 2.0); th < hi; th += kPi / 2.0)
            add((th - p.theta0) / p.sweep);
    }
    // The velocity caps (feed, axis velocity, chord error) can be followed only where the ü
    // they need is admissible; where that changes, the profile must leave or join them, and
    // the passes need a node there (the velocity-limit analogue of the tangency points).
    {
        constexpr int kScan = 32;
        bool prevOk = true;
        double prevU = 0.0;
        for (int k = 0; k <= kScan; ++k) {
            const double u = static_cast<double>(k) / kScan;
            const bool ok = capFollowable(p, u, bounds);
            if (k > 0 && ok != prevOk) {
                const Change c = firstChange([&](double w) { return capFollowable(p, w, bounds); }, prevU, u, prevOk);
                add(c.kept);
                add(c.changed);
            }
            prevOk = ok;
            prevU = u;
        }
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end(),
                            [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                nodes.end());
    return nodes;
}

double sigmaAt(const PathPiece& p, double u)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    return d1.norm();
}

// Time along an integration curve: ḧ = sA is constant, so Δt = Δḣ / (sA), ḣ = H'·√x.
double curveTime(const PathPiece& p, const Curve& c, double ua, double ub)
{
    Vec3 d1a, d2a, d1b, d2b;
    p.derivatives(ua, d1a, d2a);
    p.derivatives(ub, d1b, d2b);
    const double ha = d1a[c.axis] * std::sqrt(curveX(p, c, ua));
    const double hb = d1b[c.axis] * std::sqrt(curveX(p, c, ub));
    const double dt = (hb - ha) / (c.sign * c.accel);
    return std::max(0.0, dt);
}

// ∫ f over [ua, ub] by 8-point Gauss–Legendre.
template <typename F>
double gaussLegendre8(F f, double ua, double ub)
{
    static const double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    const double m = 0.5 * (ua + ub), h = 0.5 * (ub - ua);
    double sum = 0.0;
    for (int i = 0; i < 4; ++i)
        sum += wg[i] * (f(m + h * xg[i]) + f(m - h * xg[i]));
    return h * sum;
}

// Time along the cap: ∫ du/√x (the cap is smooth and positive).
double capTime(const PathPiece& p, const SpeedBounds& b, double ua, double ub)
{
    return gaussLegendre8([&](double u) { return 1.0 / std::sqrt(capX(p, u, b)); }, ua, ub);
}

// Whether only the feed can cap the speed on a spline span, and constant speed at the feed keeps
// every axis within its bound (closed form, sufficient): the feed's x = F²/σ² is largest where σ
// is least; the acceleration VLC is piecewise linear in x between the zeros of the P_i' (eq. (7):
// the pair bounds are linear on a span), so its least value is at an end or at such a zero, and
// it must stay above the feed there; the chord-error cap is least where the curvature is
// largest, which on a span is where σ is least (|P' × P''| is constant); axis velocity bounds at
// or above the feed never bind; and at constant speed F each axis's acceleration is at most
// F²κ_max.
bool feedOnly(const PathPiece& p, const SpeedBounds& b)
{
    if (p.kind != PathPiece::Kind::Quadratic)
        return false;
    const double F = p.feedCap;
    for (int i = 0; i < 3; ++i)
        if (b.velocity[i] < F)
            return false;
    const Vec3 a = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2; // P' = bv + 2a·u, P'' = 2a
    const Vec3 bv = 2.0 * (p.bz.p1 - p.bz.p0);
    const double aa = a.squaredNorm();
    const double um = aa > 0.0 ? std::clamp(-a.dot(bv) / (2.0 * aa), 0.0, 1.0) : 0.0;
    const Vec3 dm = bv + 2.0 * um * a;
    const double s2min = dm.squaredNorm();
    if (!(s2min > 0.0))
        return false;
    const double xfMax = F * F / s2min * (1.0 + 1e-9);
    auto vlcAbove = [&](double u) {
        return accelerationLimitX(bv + 2.0 * u * a, 2.0 * a, b.acceleration) > xfMax;
    };
    if (!vlcAbove(0.0) || !vlcAbove(1.0))
        return false;
    for (int i = 0; i < 3; ++i)
        if (a[i] != 0.0) {
            const double r = -bv[i] / (2.0 * a[i]);
            if (r > 0.0 && r < 1.0 && !vlcAbove(r))
                return false;
        }
    const double cross = dm.cross(2.0 * a).norm();
    if (cross > 0.0) {
        const double rho = s2min * std::sqrt(s2min) / cross;
        if (b.chordError > 0.0) {
            const double delta = std::min(b.chordError, rho);
            if (!(4.0 / (b.period * b.period) * (2.0 * rho * delta - delta * delta) > F * F * (1.0 + 1e-9)))
                return false;
        }
        if (F * F / rho > b.acceleration.minCoeff())
            return false;
    }
    return true;
}

// Time at the feed from ua to ub: the arc length over F, by the same quadrature of |P'| as
// capTime() makes of 1/√x there.
double feedTime(const PathPiece& p, double ua, double ub)
{
    return gaussLegendre8([&](double u) { return sigmaAt(p, u); }, ua, ub) / p.feedCap;
}

// One step between consecutive nodes of a chain. A chain can be a whole program (every
// join blended), so a step holds no curves: the backward pass keeps only the x it starts from
// at the step's end, and the forward sweep integrates both families again, one step at a
// time (the same integration from the same start, hence the same curves).
struct Step {
    std::uint32_t piece;
    double ua, ub;
};

// The steps of a chain, 12 bytes each: the piece and the end parameter (a step starts where
// the one before it on the same piece ends, or at 0).
class StepList {
public:
    void add(std::uint32_t piece, double ub)
    {
        m_piece.push_back(piece);
        m_ub.push_back(ub);
    }
    std::size_t size() const { return m_ub.size(); }
    Step operator[](std::size_t k) const
    {
        const double ua = k > 0 && m_piece[k - 1] == m_piece[k] ? m_ub[k - 1] : 0.0;
        return {m_piece[k], ua, m_ub[k]};
    }

private:
    std::vector<std::uint32_t> m_piece;
    std::vector<double> m_ub;
};

// x of a list of curves at u (the curves cover [front.u0, back.u1] in order); inf outside.
double curvesX(const PathPiece& p, const std::vector<Curve>& cs, double u, double lo, double hi, const Vec3& d1,
               const Vec3& d2)
{
    // Only where the curves are: the envelope must choose from what the plan can be made of.
    if (cs.empty() || u < std::max(lo, cs.front().u0) - 1e-15 || u > std::min(hi, cs.back().u1) + 1e-15)
        return kInf;
    for (const Curve& c : cs)
        if (u <= c.u1 + 1e-15)
            return curveXAt(p, c, u, d1, d2);
    return curveXAt(p, cs.back(), u, d1, d2);
}

} // namespace

double capX(const PathPiece& piece, double u, const SpeedBounds& bounds)
{
    Vec3 d1, d2;
    piece.derivatives(u, d1, d2);
    return capXAt(piece, d1, d2, bounds);
}

double capXAt(const PathPiece& piece, const Vec3& d1, const Vec3& d2, const SpeedBounds& bounds)
{
    // speedLimit() squared and divided by σ², formed directly in x = u̇²: it is evaluated for
    // every sample of the envelope and of the interpolator, so avoid the square roots.
    if (!(d1.squaredNorm() > 0.0))
        return 0.0;
    return std::min(velocityCapX(piece, d1, d2, bounds), accelerationLimitX(d1, d2, bounds.acceleration));
}

namespace {
// The integration curve a profile arc stores (its acceleration is the bound of its axis).
Curve curveOf(const SpeedBounds& bounds, const ProfileArc& arc)
{
    Curve c;
    c.axis = arc.axis;
    c.sign = arc.sign;
    c.accel = bounds.acceleration[arc.axis];
    c.uRef = arc.uRef;
    c.h2Ref = arc.h2Ref;
    c.singular = arc.singular;
    return c;
}

// x = u̇² of an arc on its piece at u.
double arcXOn(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u)
{
    const PathPiece& p = pieces[arc.piece];
    return arc.axis < 0 ? capX(p, u, bounds) : curveX(p, curveOf(bounds, arc), u);
}
} // namespace

double arcX(const Plan& plan, const ProfileArc& arc, double u)
{
    return arcXOn(plan.pieces, plan.bounds, arc, u);
}

double arcTimeTo(const Plan& plan, const ProfileArc& arc, double u)
{
    const PathPiece& p = plan.pieces[arc.piece];
    return arc.axis < 0 ? capTime(p, plan.bounds, arc.u0, u) : curveTime(p, curveOf(plan.bounds, arc), arc.u0, u);
}

namespace {

// Plans pieces [first, last) that start and end at rest and join tangentially in between.
// Returns false when a stretch following the cap was found not followable; `extra` then holds
// the nodes to add (piece, parameter) before planning the chain again.
using ExtraNodes = std::vector<std::pair<std::uint32_t, double>>;
class ChainPlan {
public:
    ChainPlan(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last, const SpeedBounds& bounds,
              std::deque<ProfileArc>& arcs, double& clock, ExtraNodes& extra, double v0sq, double vesq)
        : m_pieces(pieces), m_first(first), m_last(last), m_bounds(bounds), m_arcs(arcs), m_clock(clock),
          m_extra(extra), m_v0sq(v0sq), m_vesq(vesq)
    {
    }

    bool run()
    {
        makeSteps();
        backwardPass();
        // Steps 3-5: the planned curve is the lower envelope of the forward curves, the
        // backward curves and the cap. With a node at every switching point, the backward curve
        // from a node on the VLC is what the repair of step 5 computes; the envelope is taken
        // per step. Forward pass (step 2: maximum acceleration from v0 = 0, clipped at nodes)
        // together with the envelope, step by step.
        double v2 = kInf; // clipped to v0² at the first node
        for (std::size_t k = 0; k < m_steps.size(); ++k)
            v2 = forwardStep(k, std::min(v2, capV2(k)));
        return m_followable;
    }

private:
    // The steps: each piece's nodes (none inside where only the feed can bind), with the extra
    // nodes of an earlier attempt.
    void makeSteps()
    {
        std::sort(m_extra.begin(), m_extra.end());
        std::size_t next = 0; // into extra
        m_feedOnly.assign(m_last - m_first, 0);
        for (std::size_t pi = m_first; pi < m_last; ++pi) {
            const bool simple = feedOnly(m_pieces[pi], m_bounds);
            m_feedOnly[pi - m_first] = simple;
            std::vector<double> nodes = simple ? std::vector<double>{0.0, 1.0} : pieceNodes(m_pieces[pi], m_bounds);
            if (next < m_extra.size() && m_extra[next].first == pi) {
                for (; next < m_extra.size() && m_extra[next].first == pi; ++next)
                    nodes.push_back(m_extra[next].second);
                std::sort(nodes.begin(), nodes.end());
                nodes.erase(std::unique(nodes.begin(), nodes.end(),
                                        [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                            nodes.end());
            }
            for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
                m_steps.add(static_cast<std::uint32_t>(pi), nodes[k + 1]);
        }
    }

    // v² caps at the step boundaries: both sides of a piece boundary (a knot) count; v0² at the
    // start and ve² at the end (at rest for a whole chain).
    double capV2(std::size_t k) const
    {
        if (k == 0)
            return m_v0sq;
        if (k == m_steps.size())
            return m_vesq;
        const Step a = m_steps[k - 1], b = m_steps[k];
        const PathPiece& pa = m_pieces[a.piece];
        const PathPiece& pb = m_pieces[b.piece];
        return std::min(capX(pa, a.ub, m_bounds) * std::pow(sigmaAt(pa, a.ub), 2),
                        capX(pb, b.ua, m_bounds) * std::pow(sigmaAt(pb, b.ua), 2));
    }

    // On a feed-only piece a state at the feed stays at or above it in both directions (the
    // feed is followable there: the extremal curves cannot cross it from above): a step entered
    // at the feed from both sides is travelled at the feed, and its passes need no integration.
    static bool atFeed(const PathPiece& p, double v2sq) { return v2sq >= p.feedCap * p.feedCap * (1.0 - 1e-12); }
    bool feedOnlyStep(const Step& s) const { return m_feedOnly[s.piece - m_first] != 0; }

    // Backward pass (Algorithm 3): maximum deceleration from ve = 0, clipped at nodes; kept is
    // where each step's backward curves start.
    void backwardPass()
    {
        const std::size_t ns = m_steps.size();
        m_bwdStart.assign(ns, 0.0);
        double v2 = kInf; // clipped to ve² at the last node
        for (std::size_t k = ns; k-- > 0;) {
            const Step s = m_steps[k];
            const PathPiece& p = m_pieces[s.piece];
            v2 = std::min(v2, capV2(k + 1));
            m_bwdStart[k] = v2;
            if (feedOnlyStep(s) && atFeed(p, v2)) {
                v2 = kInf; // at or above the feed at the step's start: clipped there to the cap
                continue;
            }
            double xFar = 0.0;
            m_bwd.clear();
            const double reach =
                integrate(p, s.ua, s.ub, v2 / std::pow(sigmaAt(p, s.ub), 2), -1.0, m_bounds.acceleration, m_bwd, xFar);
            v2 = std::isfinite(xFar) ? xFar * std::pow(sigmaAt(p, s.ua), 2) : kInf;
            if (m_cachedCurves.size() + m_bwd.size() <= kCachedCurves) {
                m_cached.push_back({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(m_cachedCurves.size()),
                                    static_cast<std::uint32_t>(m_bwd.size()), reach});
                m_cachedCurves.insert(m_cachedCurves.end(), m_bwd.begin(), m_bwd.end());
            }
        }
        m_cursor = m_cached.size();
    }

    // The backward curves of step k as the backward pass integrated them, into m_bwd and
    // m_bwdReach; false where they were not kept. Asked for in increasing k.
    bool cachedBackward(std::size_t k)
    {
        while (m_cursor > 0 && m_cached[m_cursor - 1].step < k)
            --m_cursor;
        if (m_cursor == 0 || m_cached[m_cursor - 1].step != k)
            return false;
        const CachedBackward& c = m_cached[m_cursor - 1];
        m_bwd.assign(m_cachedCurves.begin() + c.offset, m_cachedCurves.begin() + c.offset + c.count);
        m_bwdReach = c.reach;
        return true;
    }

    // Step k from v² = v2 at its start: its forward and backward curves, their envelope with
    // the cap as profile arcs. Returns v² at its end on the forward curve.
    double forwardStep(std::size_t k, double v2)
    {
        const Step s = m_steps[k];
        const PathPiece& p = m_pieces[s.piece];
        if (feedOnlyStep(s) && atFeed(p, v2) && atFeed(p, m_bwdStart[k])) {
            pushCapArc(s.piece, s.ua, s.ub, feedTime(p, s.ua, s.ub));
            return kInf;
        }
        double xFar = 0.0;
        m_fwd.clear();
        const Vec3& A = m_bounds.acceleration;
        m_fwdReach = integrate(p, s.ua, s.ub, v2 / std::pow(sigmaAt(p, s.ua), 2), 1.0, A, m_fwd, xFar);
        const double next = std::isfinite(xFar) ? xFar * std::pow(sigmaAt(p, s.ub), 2) : kInf;
        if (!cachedBackward(k)) {
            m_bwd.clear();
            m_bwdReach = integrate(p, s.ua, s.ub, m_bwdStart[k] / std::pow(sigmaAt(p, s.ub), 2), -1.0, A, m_bwd, xFar);
        }
        const std::vector<std::pair<double, int>> runs = envelope(s);
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const double ra = runs[r].first;
            const double rb = r + 1 < runs.size() ? runs[r + 1].first : s.ub;
            if (rb - ra <= kParamEps)
                continue;
            if (runs[r].second == 2)
                followCap(s.piece, ra, rb);
            else
                pushCurveArcs(s.piece, runs[r].second == 0 ? m_fwd : m_bwd, ra, rb);
        }
        return next;
    }

    // Which of the forward curves (0), the backward curves (1) and the cap (2) is lowest at u.
    int lowest(const PathPiece& p, const Step& s, double u) const
    {
        Vec3 d1, d2;
        p.derivatives(u, d1, d2);
        const double f = curvesX(p, m_fwd, u, s.ua, m_fwdReach, d1, d2);
        const double b = curvesX(p, m_bwd, u, m_bwdReach, s.ub, d1, d2);
        const double c = capXAt(p, d1, d2, m_bounds);
        if (f <= b && f <= c)
            return 0;
        return b <= c ? 1 : 2;
    }

    // The lower envelope on a step as runs (start u, source): sampled, then every change of
    // the minimum bisected.
    std::vector<std::pair<double, int>> envelope(const Step& s) const
    {
        const PathPiece& p = m_pieces[s.piece];
        constexpr int kSamples = 16;
        std::vector<std::pair<double, int>> runs;
        int prevSrc = lowest(p, s, s.ua);
        runs.push_back({s.ua, prevSrc});
        double prevU = s.ua;
        for (int k = 1; k <= kSamples; ++k) {
            const double u = s.ua + (s.ub - s.ua) * k / kSamples;
            // Several changes may lie between two samples: find them one after the other, each
            // new source read just past its boundary.
            for (int guard = 0; guard < 8 && lowest(p, s, u) != prevSrc; ++guard) {
                const int from = prevSrc;
                const double hi =
                    firstChange([&](double w) { return lowest(p, s, w) == from; }, prevU, u, true).changed;
                prevSrc = lowest(p, s, hi);
                runs.push_back({hi, prevSrc});
                prevU = hi;
            }
            prevU = u;
        }
        return runs;
    }

    // Follow the cap exactly on [ra, rb] (the paper's min(vsd, vlim) of §4.2); its time by
    // quadrature, the cap being smooth and positive there. Where the cap varies on a finer scale
    // than the node scan saw (near-cusp spans), a stretch may turn out not followable: then its
    // boundaries become nodes and the chain is planned again.
    void followCap(std::uint32_t piece, double ra, double rb)
    {
        const PathPiece& p = m_pieces[piece];
        constexpr int kFollowChecks = 16;
        // A stretch traversed in less than this is left as it is: whatever it exceeds lasts too
        // short to show in any setpoint (and replanning a chain that may be the whole program
        // for it would double the planning time).
        constexpr double kNegligibleSeconds = 1e-7;
        const double stretchTime = capTime(p, m_bounds, ra, rb);
        bool prevOk = stretchTime < kNegligibleSeconds || capFollowable(p, ra, m_bounds);
        double prevU = ra;
        for (int q = 1; q <= kFollowChecks && stretchTime >= kNegligibleSeconds; ++q) {
            const double uq = ra + (rb - ra) * q / kFollowChecks;
            const bool ok = capFollowable(p, uq, m_bounds);
            if (ok != prevOk || !ok) {
                m_followable = false;
                Change c{prevU, uq};
                if (ok != prevOk)
                    c = firstChange([&](double w) { return capFollowable(p, w, m_bounds); }, prevU, uq, prevOk);
                m_extra.push_back({piece, c.kept});
                m_extra.push_back({piece, c.changed});
            }
            prevOk = ok;
            prevU = uq;
        }
        pushCapArc(piece, ra, rb, stretchTime);
    }

    void pushCapArc(std::uint32_t piece, double u0, double u1, double seconds)
    {
        ProfileArc arc;
        arc.piece = piece;
        arc.u0 = u0;
        arc.u1 = u1;
        arc.axis = -1;
        arc.t0 = m_clock;
        m_clock += seconds;
        m_arcs.push_back(arc);
    }

    void pushCurveArcs(std::uint32_t piece, const std::vector<Curve>& curves, double ra, double rb)
    {
        const PathPiece& p = m_pieces[piece];
        for (const Curve& c : curves) {
            const double a = std::max(ra, c.u0), b = std::min(rb, c.u1);
            if (b - a <= kParamEps)
                continue;
            ProfileArc arc;
            arc.piece = piece;
            arc.u0 = a;
            arc.u1 = b;
            arc.axis = static_cast<std::int8_t>(c.axis);
            arc.sign = static_cast<std::int8_t>(c.sign > 0.0 ? 1 : -1);
            arc.uRef = c.uRef;
            arc.h2Ref = c.h2Ref;
            arc.singular = c.singular;
            arc.t0 = m_clock;
            m_clock += curveTime(p, c, a, b);
            m_arcs.push_back(arc);
        }
    }

    const std::vector<PathPiece>& m_pieces;
    const std::size_t m_first, m_last;
    const SpeedBounds& m_bounds;
    std::deque<ProfileArc>& m_arcs;
    double& m_clock;
    ExtraNodes& m_extra;
    const double m_v0sq, m_vesq;
    bool m_followable = true;
    StepList m_steps;
    std::vector<char> m_feedOnly;  // per piece of the chain: only the feed can bind (feedOnly())
    std::vector<double> m_bwdStart; // per step: v² where its backward curves start
    std::vector<Curve> m_fwd, m_bwd; // the current step's curves
    double m_fwdReach = 0.0, m_bwdReach = 0.0;
    // The backward pass's curves, kept for the forward sweep, which needs the same curves again
    // (the same integration from the same start). Kept up to a bound (16 MB), beyond which they
    // are integrated again: a chain can be a whole program.
    struct CachedBackward {
        std::uint32_t step, offset, count;
        double reach;
    };
    static constexpr std::size_t kCachedCurves = std::size_t{1} << 18;
    std::vector<CachedBackward> m_cached; // in decreasing step order, as the backward pass runs
    std::vector<Curve> m_cachedCurves;
    std::size_t m_cursor = 0;             // into m_cached, for the forward sweep
};

bool planChainOnce(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last,
                   const SpeedBounds& bounds, std::deque<ProfileArc>& arcs, double& clock,
                   ExtraNodes& extra, double v0sq = 0.0, double vesq = 0.0)
{
    return ChainPlan(pieces, first, last, bounds, arcs, clock, extra, v0sq, vesq).run();
}

// v² of an arc at u.
double arcV2(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u)
{
    return arcXOn(pieces, bounds, arc, u) * std::pow(sigmaAt(pieces[arc.piece], u), 2);
}

/// Plans pieces [first, last) that start and end at rest and join tangentially in between.
///
/// Where the first plan follows a cap it cannot follow (planChainOnce() returns false with the
/// nodes to add), only a window of pieces around each such place is planned again, with the
/// speeds the first plan has at the window's ends: nodes on the cap only lower the profile, so
/// where the new window plan meets those speeds, nothing outside it changes. A window that does
/// not meet them grows. A chain may be a whole program (every join blended): planning it all
/// again for a few places would double the planning time.
void planChain(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last,
               const SpeedBounds& bounds, std::deque<ProfileArc>& arcs, double& clock)
{
    ExtraNodes extra;
    std::deque<ProfileArc> chain;
    // Moves the arcs of `from` on pieces below `below` to the plan, `shift` later.
    auto append = [&](std::deque<ProfileArc>& from, double shift,
                      std::size_t below = std::numeric_limits<std::size_t>::max()) {
        for (; !from.empty() && from.front().piece < below; from.pop_front()) {
            ProfileArc a = from.front();
            a.t0 += shift;
            arcs.push_back(a);
        }
    };
    if (planChainOnce(pieces, first, last, bounds, chain, clock, extra)) {
        append(chain, 0.0);
        return;
    }
    const double chainEnd = clock;
    std::sort(extra.begin(), extra.end());
    // Arcs of piece p start at index firstArc(p) of `chain` (pieces in order).
    auto firstArc = [&](std::size_t piece) {
        return static_cast<std::size_t>(
            std::lower_bound(chain.begin(), chain.end(), piece,
                             [](const ProfileArc& a, std::size_t pc) { return a.piece < pc; }) -
            chain.begin());
    };
    struct Window {
        std::size_t ws, we;
        std::deque<ProfileArc> arcs;
        double oldStart, oldEnd, newEnd;
    };
    std::vector<Window> windows;
    constexpr std::size_t kInitialWindow = 4;
    std::size_t e = 0;
    while (e < extra.size()) {
        std::size_t ws = extra[e].first, we = extra[e].first + 1;
        std::size_t half = kInitialWindow;
        for (;;) {
            ws = std::max(first, ws >= half ? ws - half : first);
            we = std::min(last, we + half);
            if (!windows.empty() && ws < windows.back().we) { // overlaps the one before: merge
                ws = windows.back().ws;
                windows.pop_back();
            }
            ExtraNodes local;
            std::size_t f = 0;
            while (f < extra.size() && extra[f].first < ws)
                ++f;
            std::size_t g = f;
            for (; g < extra.size() && extra[g].first < we; ++g)
                local.push_back(extra[g]);
            const std::size_t a0 = firstArc(ws), a1 = firstArc(we);
            const double v0sq = ws == first ? 0.0 : arcV2(pieces, bounds, chain[a0], chain[a0].u0);
            const double vesq = we == last ? 0.0 : arcV2(pieces, bounds, chain[a1], chain[a1].u0);
            const double oldStart = chain[a0].t0;
            const double oldEnd = a1 < chain.size() ? chain[a1].t0 : chainEnd;
            Window w{ws, we, {}, oldStart, oldEnd, oldStart};
            planChainOnce(pieces, ws, we, bounds, w.arcs, w.newEnd, local, v0sq, vesq);
            // The window's plan meets the first plan's speeds at its ends (both are the
            // clipped speeds at nodes; a mismatch means the change reaches beyond).
            const double s0 = w.arcs.empty() ? v0sq : arcV2(pieces, bounds, w.arcs.front(), w.arcs.front().u0);
            const double kMatch = 1e-9;
            bool ok = std::abs(s0 - v0sq) <= kMatch * std::max(v0sq, 1.0);
            if (ok && we < last) {
                // The end: the last arc's end speed, as v².
                const ProfileArc& lastArc = w.arcs.back();
                const double se = arcV2(pieces, bounds, lastArc, lastArc.u1);
                ok = std::abs(se - vesq) <= kMatch * std::max(vesq, 1.0);
            }
            if (ok || (ws == first && we == last)) {
                windows.push_back(std::move(w));
                e = g;
                break;
            }
            half *= 4;
        }
    }
    // Splice: the first plan's arcs outside the windows, shifted by the time the windows
    // before them gained or lost, and the windows' arcs.
    double shift = 0.0;
    for (Window& w : windows) {
        append(chain, shift, w.ws);
        while (!chain.empty() && chain.front().piece < w.we)
            chain.pop_front();
        append(w.arcs, shift);
        shift += w.newEnd - w.oldEnd;
    }
    append(chain, shift);
    clock = chainEnd + shift;
}

} // namespace

util::Expected<Plan> planPieces(std::vector<PathPiece> pieces, const PlanOptions& options,
                                const util::ProgressSink* progress, const util::CancelToken* cancel)
{
    Plan plan;
    plan.pieces = std::move(pieces);
    plan.bounds = options.bounds;
    util::ProgressThrottle throttle(progress, "plan");
    double clock = 0.0;
    std::size_t first = 0;
    const std::size_t n = plan.pieces.size();
    for (std::size_t i = 1; i <= n; ++i) {
        if (i < n && !plan.pieces[i].stopBefore)
            continue;
        if (cancel != nullptr && cancel->cancelled())
            return util::makeError(util::ErrorCode::Cancelled, "planning cancelled");
        const double t0 = clock;
        planChain(plan.pieces, first, i, options.bounds, plan.arcs, clock);
        if (!plan.pieces[first].rapid)
            plan.feedTime += clock - t0;
        if (i < n)
            ++plan.stops;
        first = i;
        throttle.report(static_cast<double>(i) / static_cast<double>(n));
    }
    plan.time = clock;
    return plan;
}

util::Expected<Plan> planPath(const gcode::Program& /*program: the path carries all it needs*/, const fitting::FittedPath& path,
                              const PlanOptions& options, const util::ProgressSink* progress,
                              const util::CancelToken* cancel)
{
    return planPieces(buildPieces(path, options.pieces), options, progress, cancel);
}

} // namespace sp::planning
