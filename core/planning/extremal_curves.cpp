#include "core/planning/extremal_curves.h"

#include "core/planning/first_change.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <type_traits>

namespace sp::planning {

namespace {

/// At most six curves: one per axis, and one more per axis that stands still at a switching
/// point. Held in place: the integration asks for them at every transition, so the storage is
/// not initialised (six curves of 64 bytes written at every transition were 2% of planning);
/// only the first size() are ever read.
class CurveSet {
public:
    CurveSet() {} // NOLINT: m_raw stays uninitialised on purpose
    void push_back(const IntegrationCurve& c) { new (&m_raw[m_size++]) IntegrationCurve(c); }
    std::size_t size() const { return m_size; }
    IntegrationCurve& operator[](std::size_t i) { return *std::launder(reinterpret_cast<IntegrationCurve*>(&m_raw[i])); }
    const IntegrationCurve* begin() const { return std::launder(reinterpret_cast<const IntegrationCurve*>(&m_raw[0])); }
    const IntegrationCurve* end() const { return begin() + m_size; }

private:
    static_assert(std::is_trivially_destructible_v<IntegrationCurve> && std::is_trivially_copyable_v<IntegrationCurve>);
    struct alignas(IntegrationCurve) Slot {
        unsigned char bytes[sizeof(IntegrationCurve)];
    };
    Slot m_raw[6];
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

/// The curves of the candidate control axes at (u, x), appended to `out` best first (d1 = P'(u),
/// d2 = P''(u)): for forward integration the axis of the least upper bound of ü (maximum
/// acceleration), for backward the greatest lower bound (maximum deceleration). Near-ties, and
/// points where an axis stands still (its bound is then undefined), are decided by looking a
/// little ahead: the trajectory follows the lowest of the candidate curves (x' = 2·min or 2·max
/// of the bounds).
void candidateAxes(const PathPiece& p, double u, double x, double dir, double uLimit, const Vec3& A, const Vec3& d1,
                   const Vec3& d2, CurveSet& out)
{
    const double sigma = d1.norm();
    struct Cand {
        int axis;
        double sign, bound, ahead;
    };
    std::array<Cand, 3> cands; // the first n are written
    std::size_t n = 0;
    constexpr double kNotYet = std::numeric_limits<double>::quiet_NaN();
    const double step = std::max(1e-9, 1e-7 * std::abs(uLimit - u));
    const double ahead = std::clamp(u + dir * step, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d1[i]) <= kMovingAxis * sigma)
            continue;
        const double s = d1[i] > 0 ? 1.0 : -1.0;
        const double b = dir > 0 ? (s * A[i] - d2[i] * x) / d1[i] : (-s * A[i] - d2[i] * x) / d1[i];
        // Forward: the active bound is a_i = s·A_i; backward: a_i = −s·A_i.
        cands[n++] = {i, dir > 0 ? s : -s, b, kNotYet};
    }
    auto curveOf = [&](const Cand& k) { return curveThroughAt(p, k.axis, k.sign, A[k.axis], u, x, d1, d2); };
    // x a little ahead, which only a near-tie reads: computed then.
    auto aheadX = [&](Cand& k) {
        if (std::isnan(k.ahead))
            k.ahead = curveX(p, curveOf(k), ahead);
        return k.ahead;
    };
    auto before = [&](Cand& l, Cand& r) {
        const double scale = std::abs(l.bound) + std::abs(r.bound) + 1e-300;
        if (std::abs(l.bound - r.bound) > 1e-9 * scale)
            return dir > 0 ? l.bound < r.bound : l.bound > r.bound;
        return aheadX(l) < aheadX(r);
    };
    for (std::size_t i = 1; i < n; ++i) // insertion sort of at most three
        for (std::size_t j = i; j > 0 && before(cands[j], cands[j - 1]); --j)
            std::swap(cands[j], cands[j - 1]);
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(curveOf(cands[i]));
}

/// The extremal curves that may continue the integration at u (x = u̇² there), for
/// integrateExtremal(). At a zero of some P_K' (a switching point of §4.1) on K's own bound
/// x = A_K/|P_K''|, the extremal curve is K's with ḣ_K = 0 there: n = −2sA_K K(u). Elsewhere the
/// axis is stepped off by a negligible amount (u moves), where its curve is well conditioned.
/// d1, d2: P' and P'' at the u given; the curves are appended to `cands`.
void continuations(const PathPiece& p, double& u, double x, double dir, double uEnd, const Vec3& A,
                   const IntegrationCurve* singularBefore, const Vec3& d1, const Vec3& d2, CurveSet& cands)
{
    const double uAt = u; // where d1, d2 are
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(d1[i]) <= kSingular * d1.norm() && d2[i] != 0.0))
            continue;
        const double xk = A[i] / std::abs(d2[i]);
        if (std::abs(x - xk) <= 1e-6 * xk) {
            IntegrationCurve sc;
            sc.axis = i;
            sc.sign = d2[i] > 0 ? 1.0 : -1.0;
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
    Vec3 n1 = d1, n2 = d2;
    if (u != uAt)
        p.derivatives(u, n1, n2);
    const std::size_t axes = cands.size();
    candidateAxes(p, u, x, dir, uEnd, A, n1, n2, cands);
    // Continuing on the same singular curve after an event: keep it exact.
    for (std::size_t i = axes; singularBefore && i < cands.size(); ++i)
        if (cands[i].axis == singularBefore->axis && cands[i].sign == singularBefore->sign)
            cands[i] = *singularBefore;
}

/// Whether every axis but the curve's own is clearly within its bound at u (by 1e-6 of it).
bool othersWithin(const PathPiece& p, const IntegrationCurve& c, double u, const Vec3& A)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    const double x = curveXAt(p, c, u, d1, d2);
    if (!std::isfinite(x))
        return false;
    const double half = curveSlopeAt(p, c, u, d1, d2) / 2.0;
    for (int K = 0; K < 3; ++K)
        if (K != c.axis && !(std::abs(d2[K] * x + d1[K] * half) < A[K] * (1.0 - 1e-6)))
            return false;
    return true;
}

/// The first candidate whose curve stays within every axis bound just ahead of u, and where
/// its arc ends: at its next event, or where a sampled check finds it leaving the bounds (a
/// bound that was tight at the start and tightens further has no root to find). False when
/// none continues. `last`: the final transition allowed, which runs to uEnd.
bool chooseContinuation(const PathPiece& p, const CurveSet& cands, double u, double dir, double uEnd,
                        const Vec3& A, bool last, IntegrationCurve& c, double& e)
{
    e = uEnd;
    bool found = false;
    for (const IntegrationCurve& cand : cands) {
        double ev = last ? uEnd : nextEvent(p, cand, u, dir, uEnd, A);
        constexpr int kChecks = 8;
        constexpr double kAllowed = kVlcSlack * 10;
        auto excess = [&](double v) { return violation(p, cand, v, A) - kAllowed; };
        double prev = u, fPrev = -kInf; // fPrev: excess at prev, computed when needed at u
        bool immediate = false;
        // On a quadratic piece nextEvent() has every place where another axis reaches its
        // bound as a root of a cubic; where no other axis is near its bound at u, the curve
        // can leave the bounds before ev only through one of them, and needs no check.
        const int checks = !last && p.kind == PathPiece::Kind::Quadratic && othersWithin(p, cand, u, A) ? 0 : kChecks;
        for (int k = 1; k <= checks; ++k) {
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

/// On a line (PathPiece::straight()) each axis acceleration is P_i'·ü with P' constant: the
/// same axis binds all along (candidateAxes()' first, the one of the least A_i/|P_i'|), ü is
/// constant and x linear in u, and nothing happens before the step's end (moving away from the
/// start x only grows, so ḣ² has no zero ahead, and the acceleration VLC A_i/|P_i''| is
/// unbounded). One curve covers the step; false where the start is not finite or no axis moves.
bool lineCurve(const PathPiece& p, double u, double x, double dir, double uEnd, const Vec3& A, IntegrationCurve& c)
{
    if (!std::isfinite(x) || x < 0.0)
        return false;
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    CurveSet cands;
    candidateAxes(p, u, x, dir, uEnd, A, d1, d2, cands);
    if (cands.begin() == cands.end())
        return false;
    c = *cands.begin();
    return true;
}

} // namespace

double integrateExtremal(const PathPiece& p, double ua, double ub, double x, double dir, const Vec3& A,
                         std::vector<IntegrationCurve>& out, double& xFar)
{
    const std::size_t first = out.size();
    double u = dir > 0 ? ua : ub;
    const double uEnd = dir > 0 ? ub : ua;
    if (IntegrationCurve line; p.straight() && lineCurve(p, u, x, dir, uEnd, A, line)) {
        line.u0 = ua;
        line.u1 = ub;
        out.push_back(line);
        xFar = curveX(p, line, uEnd);
        return uEnd;
    }
    double reached = uEnd;
    bool exceeded = false;
    IntegrationCurve prev;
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
        CurveSet cands;
        continuations(p, u, x, dir, uEnd, A, havePrev && prev.singular ? &prev : nullptr, d1, d2, cands);
        IntegrationCurve c;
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

} // namespace sp::planning
