#include "core/fitting/span_chain.h"

#include "core/fitting/deviation.h"

#include <algorithm>
#include <cmath>

namespace sp::fitting {

namespace {

// Legs shorter than this fraction of the span chord make the tangent direction meaningless.
constexpr double kMinLegFraction = 1e-6;
// Tangent directions that agree to this (1 − cos) are the same direction; quadratic spans
// fitted under the tangent constraint agree to rounding.
constexpr double kTangentCosTol = 1e-12;
// A span that breaks tangent continuity (a C0 join, where the planner must stop) is taken
// only when it covers this many times the points of the tangent-continuous one. Measured on
// the corpus at 0.01 mm: 1.25 costs about 1% more elements than 1.0 (always the longer) and
// halves the number of C0 joins on the bundled vase; 2.0 costs 4-10%.
constexpr double kFreeSpanGain = 1.25;
// Parameter corrections (closest-point reprojection) after the chord-length start.
constexpr int kReparameterisations = 2;

struct SpanFit {
    QuadraticBezier bz;
    double pointDeviation = 0.0;
    bool ok = false;
};

class ChainFitter {
public:
    ChainFitter(const std::vector<Vec3>& p, const std::vector<double>& s, double tol)
        : m_p(p), m_s(s), m_tol(tol)
    {
    }

    // Least-squares middle control point for the span a→e with parameters m_u, optionally with
    // the start tangent fixed. Returns false when the constrained fit needs a backward leg.
    bool solveMiddle(std::size_t a, std::size_t e, const Vec3* tangent, Vec3& middle) const
    {
        const Vec3& A = m_p[a];
        const Vec3& C = m_p[e];
        double sbb = 0.0;
        Vec3 sbr = Vec3::Zero();
        auto add = [&](double u, const Vec3& q) {
            const double w = 1.0 - u;
            const double bk = 2.0 * u * w;
            const Vec3 r = q - w * w * A - u * u * C;
            sbb += bk * bk;
            sbr += bk * (tangent != nullptr ? Vec3(r - bk * A) : r);
        };
        if (e == a + 1)
            add(0.5, 0.5 * (A + C)); // no interior point: stay near the chord's midpoint
        for (std::size_t k = a + 1; k < e; ++k)
            add(m_u[k - a], m_p[k]);
        if (sbb <= 0.0)
            return false;
        if (tangent == nullptr) {
            middle = sbr / sbb;
            return true;
        }
        const double lambda = tangent->dot(sbr) / sbb;
        if (!(lambda > kMinLegFraction * (C - A).norm()))
            return false;
        middle = A + lambda * *tangent;
        return true;
    }

    SpanFit fit(std::size_t a, std::size_t e, const Vec3* tangent)
    {
        SpanFit f;
        const std::size_t n = e - a;
        m_u.resize(n + 1);
        const double len = m_s[e] - m_s[a];
        for (std::size_t k = 0; k <= n; ++k)
            m_u[k] = (m_s[a + k] - m_s[a]) / len;
        Vec3 middle;
        for (int it = 0;; ++it) {
            if (!solveMiddle(a, e, tangent, middle))
                return f;
            f.bz = QuadraticBezier{m_p[a], middle, m_p[e]};
            // Reproject the points by one Newton step on (B(u) − P)·B'(u) = 0 from their
            // current parameters. |B(u) − P| at any u bounds the distance from above, so the
            // check below stays conservative without the exact (cubic) closest point.
            f.pointDeviation = 0.0;
            const Vec3 d2 = f.bz.secondDerivative();
            for (std::size_t k = a + 1; k < e; ++k) {
                double u = m_u[k - a];
                const Vec3 r = f.bz.point(u) - m_p[k];
                const Vec3 d1 = f.bz.derivative(u);
                const double den = d1.squaredNorm() + r.dot(d2);
                if (den > 0.0)
                    u = std::clamp(u - r.dot(d1) / den, 0.0, 1.0);
                const double d = std::min(r.norm(), (f.bz.point(u) - m_p[k]).norm());
                if ((f.bz.point(u) - m_p[k]).norm() <= r.norm())
                    m_u[k - a] = u;
                f.pointDeviation = std::max(f.pointDeviation, d);
            }
            if (it == kReparameterisations || f.pointDeviation <= 0.5 * m_tol ||
                f.pointDeviation > 8.0 * m_tol)
                break;
        }
        if (f.pointDeviation > m_tol)
            return f;
        // Reprojected parameters can cross; that means a loop, which the polyline check below
        // catches anyway, but reject it early.
        m_u[0] = 0.0;
        m_u[n] = 1.0;
        for (std::size_t k = 1; k <= n; ++k)
            if (m_u[k] < m_u[k - 1])
                return f;
        const SpanCheck sc = checkSpanAgainstPolyline(f.bz, m_p, a, e, m_tol, m_u.data());
        if (!sc.ok)
            return f;
        f.pointDeviation = std::max(f.pointDeviation, sc.measured);
        f.ok = true;
        return f;
    }

    // The longest span from a (at most to b) that passes: galloping up from `guess` points
    // (the previous span's length, since neighbouring spans are alike), or down from it when it
    // fails, then bisection.
    bool longest(std::size_t a, std::size_t b, const Vec3* tangent, std::size_t guess,
                 std::size_t& bestEnd, SpanFit& best)
    {
        std::size_t good = a, bad = b + 1;
        std::size_t e = std::min(a + std::max<std::size_t>(guess, 1), b);
        SpanFit f = fit(a, e, tangent);
        if (f.ok) {
            good = e;
            best = f;
            for (std::size_t step = std::max<std::size_t>(guess / 4, 1); good < b; step *= 2) {
                e = std::min(good + step, b);
                f = fit(a, e, tangent);
                if (!f.ok) {
                    bad = e;
                    break;
                }
                good = e;
                best = f;
            }
        } else {
            bad = e;
            for (std::size_t len = (e - a) / 2; len >= 1; len /= 2) {
                f = fit(a, a + len, tangent);
                if (f.ok) {
                    good = a + len;
                    best = f;
                    break;
                }
                bad = a + len;
            }
            if (good == a)
                return false;
        }
        while (bad - good > 1 && bad <= b) {
            const std::size_t mid = good + (bad - good) / 2;
            f = fit(a, mid, tangent);
            if (f.ok) {
                good = mid;
                best = f;
            } else {
                bad = mid;
            }
        }
        bestEnd = good;
        return true;
    }

private:
    const std::vector<Vec3>& m_p;
    const std::vector<double>& m_s;
    const double m_tol;
    std::vector<double> m_u;
};

} // namespace

bool joinsTangentially(const QuadraticBezier& a, const QuadraticBezier& b)
{
    const Vec3 l0 = a.p2 - a.p1, l1 = b.p1 - b.p0;
    const double n0 = l0.norm(), n1 = l1.norm();
    const double scale = std::max((a.p2 - a.p0).norm(), (b.p2 - b.p0).norm());
    if (n0 <= kMinLegFraction * scale || n1 <= kMinLegFraction * scale)
        return false;
    return 1.0 - l0.dot(l1) / (n0 * n1) <= kTangentCosTol;
}

ChainResult fitSpanChain(const std::vector<Vec3>& p, const std::vector<double>& s, std::size_t a,
                         std::size_t b, double tolerance)
{
    ChainResult out;
    ChainFitter fitter(p, s, tolerance);
    std::size_t cur = a;
    bool haveTangent = false;
    Vec3 tangent;
    std::size_t guess = 8;
    while (cur < b) {
        std::size_t end = cur + 1;
        SpanFit best;
        bool c1 = false;
        std::size_t endC1 = cur;
        SpanFit bestC1;
        const bool haveC1 = haveTangent && fitter.longest(cur, b, &tangent, guess, endC1, bestC1);
        // Prefer the tangent-continuous span unless the free one is markedly longer.
        if (haveC1 && (!fitter.longest(cur, b, nullptr, endC1 - cur + 1, end, best) ||
                       static_cast<double>(end - cur) <=
                           kFreeSpanGain * static_cast<double>(endC1 - cur))) {
            c1 = true;
            end = endC1;
            best = bestC1;
        } else if (!haveC1 && !fitter.longest(cur, b, nullptr, guess, end, best)) {
            // Cannot happen: a single segment always fits as a straight span. Keep it anyway.
            best.bz = QuadraticBezier{p[cur], 0.5 * (p[cur] + p[cur + 1]), p[cur + 1]};
            end = cur + 1;
        }
        out.spans.push_back({best.bz, cur, end, c1});
        out.maxDeviation = std::max(out.maxDeviation, best.pointDeviation);
        const Vec3 leg = best.bz.p2 - best.bz.p1;
        haveTangent = leg.norm() > kMinLegFraction * (best.bz.p2 - best.bz.p0).norm();
        if (haveTangent)
            tangent = leg.normalized();
        guess = end - cur;
        cur = end;
    }
    return out;
}

geometry::QuadraticBSpline splineFromTangentChain(const std::vector<QuadraticBezier>& spans)
{
    geometry::QuadraticBSpline sp;
    const std::size_t m = spans.size();
    std::vector<double> h(m, 1.0);
    for (std::size_t i = 0; i + 1 < m; ++i) {
        const double in = (spans[i].p2 - spans[i].p1).norm();
        const double out = (spans[i + 1].p1 - spans[i + 1].p0).norm();
        h[i + 1] = h[i] * out / in;
    }
    double length = 0.0, hsum = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        length += (spans[i].p1 - spans[i].p0).norm() + (spans[i].p2 - spans[i].p1).norm();
        hsum += h[i];
    }
    // Half the control polygon bounds the arc length from above; use their mean with the chord
    // as an estimate, only the scale of the parameter depends on it.
    double chord = 0.0;
    for (const auto& bz : spans)
        chord += (bz.p2 - bz.p0).norm();
    const double scale = 0.5 * (length + chord) / hsum;
    sp.knots.assign(3, 0.0);
    double u = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        u += h[i] * scale;
        if (i + 1 < m)
            sp.knots.push_back(u);
    }
    sp.knots.insert(sp.knots.end(), 3, u);
    sp.controlPoints.reserve(m + 2);
    sp.controlPoints.push_back(spans.front().p0);
    for (const auto& bz : spans)
        sp.controlPoints.push_back(bz.p1);
    sp.controlPoints.push_back(spans.back().p2);
    return sp;
}

} // namespace sp::fitting
