#include "core/fitting/span_chain.h"

#include "core/fitting/corner_blend.h"
#include "core/fitting/deviation.h"
#include "core/fitting/longest_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::fitting {

namespace {

// Legs shorter than this fraction of the span chord make the tangent direction meaningless.
constexpr double kMinLegFraction = 1e-6;
// A span that breaks tangent continuity (a C0 join, where the planner must stop) is taken
// only when it covers this many times the points of the tangent-continuous one. Measured on
// the corpus at 0.01 mm: 1.25 costs about 1% more elements than 1.0 (always the longer) and
// halves the number of C0 joins on the bundled vase; 2.0 costs 4-10%.
constexpr double kFreeSpanGain = 1.25;
// Parameter corrections (closest-point reprojection) after the chord-length start.
constexpr int kReparameterisations = 2;

// The smallest radius of curvature of a quadratic span: |B' × B''| is constant on it, so the
// curvature is largest where |B'| is smallest, at the vertex of the parabola (clamped).
double minimumRadius(const QuadraticBezier& q)
{
    const Vec3 d2 = q.secondDerivative();
    const Vec3 l0 = q.p1 - q.p0;
    const double dd = d2.squaredNorm();
    if (!(dd > 0.0))
        return std::numeric_limits<double>::infinity(); // straight
    const double u = std::clamp(-2.0 * l0.dot(d2) / dd, 0.0, 1.0); // B'(u) = 2 l0 + u B''
    const Vec3 d1 = q.derivative(u);
    const double cross = d1.cross(d2).norm();
    if (!(cross > 0.0))
        return std::numeric_limits<double>::infinity();
    return std::pow(d1.norm(), 3) / cross;
}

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
        // No near-cusp spans: a radius of curvature below the tolerance is never what the data
        // needs (even a 90° corner is blended with a larger one) and forces the speed to
        // nearly zero; such a span comes from a leg squeezed to almost nothing by the tangent
        // constraint or by the least-squares solve. Rejected, the chain takes a shorter span.
        if (minimumRadius(f.bz) < m_tol)
            return f;
        const SpanCheck sc = checkSpanAgainstPolyline(f.bz, m_p, a, e, m_tol, m_u.data());
        if (!sc.ok)
            return f;
        f.pointDeviation = std::max(f.pointDeviation, sc.measured);
        f.ok = true;
        return f;
    }

    // The longest span from a (at most to b) that passes (longest_search.h; no probes, which
    // cost the span chain fits more than they gain).
    bool longest(std::size_t a, std::size_t b, const Vec3* tangent, std::size_t guess,
                 std::size_t& bestEnd, SpanFit& best)
    {
        struct Found {
            bool ok = false;
            SpanFit fit;
            std::size_t end = 0;
        };
        const Found f = longestFeasible(a, b, guess, 0, [&](std::size_t s, std::size_t e) {
            const SpanFit sf = fit(s, e, tangent);
            return Found{sf.ok, sf, e};
        });
        if (!f.ok)
            return false;
        bestEnd = f.end;
        best = f.fit;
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
    // Quadratic spans fitted under the tangent constraint agree to rounding, far inside kC1Angle.
    const double n0 = (a.p2 - a.p1).norm(), n1 = (b.p1 - b.p0).norm();
    const double scale = std::max((a.p2 - a.p0).norm(), (b.p2 - b.p0).norm());
    if (n0 <= kMinLegFraction * scale || n1 <= kMinLegFraction * scale)
        return false;
    return joinAngle(a, b) <= kC1Angle;
}

ChainResult fitSpanChain(const std::vector<Vec3>& p, const std::vector<double>& s, std::size_t a,
                         std::size_t b, double tolerance, std::size_t maxSpans)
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
        if (out.spans.size() > maxSpans) {
            out.stopped = true;
            return out;
        }
        const Vec3 leg = best.bz.p2 - best.bz.p1;
        haveTangent = leg.norm() > kMinLegFraction * (best.bz.p2 - best.bz.p0).norm();
        if (haveTangent)
            tangent = leg.normalized();
        guess = end - cur;
        cur = end;
    }
    return out;
}

TangentChainBuilder::TangentChainBuilder(const QuadraticBezier& first)
{
    m_spline.knots.assign(3, 0.0);
    m_spline.controlPoints.push_back(first.p0);
    m_h = lengthOf(first);
    push(first);
}

double TangentChainBuilder::lengthOf(const QuadraticBezier& q)
{
    // Half the control polygon bounds the arc length from above; their mean with the chord is
    // an estimate, only the scale of the parameter depends on it.
    const double poly = (q.p1 - q.p0).norm() + (q.p2 - q.p1).norm();
    return std::max(0.5 * (poly + (q.p2 - q.p0).norm()), 1e-12);
}

void TangentChainBuilder::push(const QuadraticBezier& q)
{
    m_spline.controlPoints.push_back(q.p1);
    m_u += m_h;
    m_last = q;
    ++m_spans;
}

void TangentChainBuilder::add(const QuadraticBezier& next)
{
    // A simple knot at the join makes the spline C1 in its parameter, which fixes the ratio of
    // the neighbouring knot intervals to the legs there: h_{i+1} = h_i·|M_{i+1} − J_i| /
    // |J_i − M_i|. Along a long chain (a whole raster line with its blends) those ratios
    // multiply and the intervals drift away from the spans' lengths without bound, until knots
    // collapse in floating point and at the written precision. Where an interval would drift
    // more than kMaxDrift from its span's length, the join gets a double knot instead: the
    // join point becomes a control point, the spline is C0 in its parameter there but still
    // tangent continuous in space (the legs stay collinear), and the next interval restarts at
    // its span's length. Fanuc G06.2 allows up to P equal knots.
    constexpr double kMaxDrift = 4.0;
    const double in = (m_last.p2 - m_last.p1).norm();
    const double out = (next.p1 - next.p0).norm();
    const double natural = lengthOf(next);
    const double h = in > 0.0 && out > 0.0 ? m_h * out / in : 0.0;
    m_spline.knots.push_back(m_u);
    if (h > natural / kMaxDrift && h < natural * kMaxDrift) {
        m_h = h;
    } else {
        m_spline.knots.push_back(m_u);
        m_spline.controlPoints.push_back(m_last.p2);
        m_h = natural;
    }
    push(next);
}

geometry::QuadraticBSpline TangentChainBuilder::finish()
{
    m_spline.knots.insert(m_spline.knots.end(), 3, m_u);
    m_spline.controlPoints.push_back(m_last.p2);
    return std::move(m_spline);
}

geometry::QuadraticBSpline splineFromTangentChain(const std::vector<QuadraticBezier>& spans)
{
    TangentChainBuilder b(spans.front());
    for (std::size_t i = 1; i < spans.size(); ++i)
        b.add(spans[i]);
    return b.finish();
}

} // namespace sp::fitting
