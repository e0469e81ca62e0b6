#include "core/planning/integration_curve.h"

#include "core/geometry/polynomial.h"
#include "core/planning/first_change.h"

#include <algorithm>
#include <array>

namespace sp::planning {

IntegrationCurve curveThrough(const PathPiece& p, int axis, double sign, double accel, double u, double x)
{
    Vec3 d1, d2;
    p.derivatives(u, d1, d2);
    return curveThroughAt(p, axis, sign, accel, u, x, d1, d2);
}

IntegrationCurve curveThroughAt(const PathPiece& p, int axis, double sign, double accel, double u, double x,
                                const Vec3& d1, const Vec3& d2)
{
    IntegrationCurve c;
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

// ḣ = H'·√x at both ends.
double curveTime(const PathPiece& p, const IntegrationCurve& c, double ua, double ub)
{
    Vec3 d1a, d2a, d1b, d2b;
    p.derivatives(ua, d1a, d2a);
    p.derivatives(ub, d1b, d2b);
    const double ha = d1a[c.axis] * std::sqrt(curveXAt(p, c, ua, d1a, d2a));
    const double hb = d1b[c.axis] * std::sqrt(curveXAt(p, c, ub, d1b, d2b));
    const double dt = (hb - ha) / (c.sign * c.accel);
    return std::max(0.0, dt);
}

/// The first parameter after u (in direction dir, up to uEnd) where the curve leaves its
/// validity: another axis reaches its bound (an axis transition), the control axis stops
/// (H' = 0) or the axis speed vanishes (ḣ² = 0). Returns uEnd when none.
///
/// On a quadratic piece the transition is a root of a cubic (§4.1): along the curve of axis H,
/// a_K = s_K A_K multiplied by H'³ reads (n + 2sA_H H)(P_K''H' − P_K'H'') + sA_H P_K' H'² −
/// s_K A_K H'³ = 0, where P_K''H' − P_K'H'' is constant. On an arc, the same conditions are
/// located by sampling and bisection.
namespace {

// The nearest event ahead of u, in the direction dir, before uEnd: events closer to u than
// `skip` are not ahead.
struct NearestAhead {
    double u, dir, uEnd, skip;
    double best;

    void consider(double r)
    {
        const bool ahead = dir > 0 ? (r > u + skip && r < uEnd) : (r < u - skip && r > uEnd);
        if (ahead && (dir > 0 ? r < best : r > best))
            best = r;
    }
};

// nextEvent() on a quadratic: the roots of H' and of the quadratic and cubics of the axes.
double nextEventOnQuadratic(const PathPiece& p, const IntegrationCurve& c, NearestAhead& next, const Vec3& A)
{
    const int H = c.axis;
    const double sA = c.sign * c.accel;
    const double u = next.u;
    // n of eq. (6), from the control axis's coordinate alone (as QuadraticBezier::point()
    // computes it).
    const double w = 1.0 - c.uRef;
    const double hRef = w * w * p.bz.p0[H] + 2.0 * c.uRef * w * p.bz.p1[H] + c.uRef * c.uRef * p.bz.p2[H];
    const double cn = c.h2Ref - 2.0 * sA * hRef;
    const Vec3 qa = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2; // P = qa u² + qb u + qc
    const Vec3 qb = 2.0 * (p.bz.p1 - p.bz.p0);
    const Vec3 qc = p.bz.p0;
    const double L = 2.0 * qa[H], M = qb[H]; // H' = L u + M
    std::array<double, 3> roots{};
    if (L != 0.0)
        next.consider(-M / L);
    const int nq = geometry::solveQuadratic(sA * 2.0 * qa[H], sA * 2.0 * qb[H], cn + sA * 2.0 * qc[H], roots);
    for (int i = 0; i < nq; ++i)
        next.consider(roots[i]);
    for (int K = 0; K < 3; ++K) {
        if (K == H)
            continue;
        const double C = 2.0 * qa[K] * qb[H] - 2.0 * qa[H] * qb[K];
        const double aK = qa[K], bK = qb[K];
        // c_j = t_j − s_K·w_j: the part without s_K once for both signs (s_K = ±1 and a
        // negation is exact, so each coefficient has the bits it had formed whole).
        const double t3 = sA * 2.0 * aK * L * L;
        const double t2 = C * sA * 2.0 * qa[H] + sA * (4.0 * aK * L * M + bK * L * L);
        const double t1 = C * sA * 2.0 * qb[H] + sA * (2.0 * aK * M * M + 2.0 * bK * L * M);
        const double t0 = C * (cn + sA * 2.0 * qc[H]) + sA * bK * M * M;
        const double w3 = A[K] * L * L * L, w2 = 3.0 * A[K] * L * L * M, w1 = 3.0 * A[K] * L * M * M,
                     w0 = A[K] * M * M * M;
        for (const bool up : {true, false}) { // s_K = +1, −1
            const double c3 = up ? t3 - w3 : t3 + w3;
            const double c2 = up ? t2 - w2 : t2 + w2;
            const double c1 = up ? t1 - w1 : t1 + w1;
            const double c0 = up ? t0 - w0 : t0 + w0;
            // Only a root between u and the nearest event so far matters: where the cubic
            // has none there (one sign on the interval), it is not solved.
            if (geometry::cubicRootFreeOn(c3, c2, c1, c0, std::min(u, next.best), std::max(u, next.best)))
                continue;
            const int n = geometry::solveCubic(c3, c2, c1, c0, roots);
            for (int i = 0; i < n; ++i)
                next.consider(roots[i]);
        }
    }
    return next.best;
}

// nextEvent() on an arc: sample, then bisect the first sign change of the violation measure.
double nextEventOnArc(const PathPiece& p, const IntegrationCurve& c, double u, double uEnd, const Vec3& A)
{
    const int H = c.axis;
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

} // namespace

double nextEvent(const PathPiece& p, const IntegrationCurve& c, double u, double dir, double uEnd,
                 const Vec3& A)
{
    // On a quadratic, a singular curve has x constant and ü = 0 (see curveX): every axis
    // acceleration P_K''x is constant along it, so nothing can happen before the step's end.
    if (c.singular && p.kind == PathPiece::Kind::Quadratic)
        return uEnd;
    if (p.kind != PathPiece::Kind::Quadratic)
        return nextEventOnArc(p, c, u, uEnd, A);
    // A singular start is itself a (double) root of every condition: look past it.
    NearestAhead next{u, dir, uEnd, c.singular ? kSingularSkip : kParamEps, uEnd};
    return nextEventOnQuadratic(p, c, next, A);
}

} // namespace sp::planning
