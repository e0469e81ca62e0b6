#include "core/fitting/arc_chain.h"

#include "core/fitting/longest_search.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sp::fitting {

namespace {

// Arcs larger than this are written as lines (a G2 with centre words of six integer digits is
// beyond what controllers read, and over a few mm such an arc is a line anyway) [mm].
constexpr double kMaxRadiusMm = 1e5;
// The sweep of one arc stays below this, far from a full circle (where the end is the start
// and a controller reads a full turn) [rad].
constexpr double kMaxSweep = 1.5 * M_PI;
// Between neighbouring points an arc turns at most this much, so that the order of the points
// along it is clear and the bound of arcError() holds [rad].
constexpr double kMaxStepTurn = 0.5 * M_PI;
// An element that may turn at its start is taken when it covers more points than the one that
// continues the previous direction (the span chain asks for 25% more; for arcs that cost 0.7%
// more elements on the locket outline, which is what arcs are for, and saved stops only at
// engraving feeds, where a stop costs little).
constexpr double kFreeGain = 1.0;
// How many points before the longest element's end the chain tries ending it instead.
constexpr std::size_t kLookBack = 4;
// Ends past a failing one that the search for the longest element still tries.
constexpr std::size_t kProbe = 6;

struct V2 {
    double x, y;
};
V2 xy(const Vec3& p) { return {p.x(), p.y()}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator*(double s, V2 a) { return {s * a.x, s * a.y}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double cross(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
double norm(V2 a) { return std::sqrt(a.x * a.x + a.y * a.y); } // no hypot: coordinates are mm, far from overflow
V2 left(V2 a) { return {-a.y, a.x}; }

struct Candidate {
    bool ok = false;
    ChainArc e;
    double deviation = 0.0;
};

class ArcFitter {
public:
    ArcFitter(const std::vector<Vec3>& p, double tol, bool prune) : m_p(p), m_tol(tol), m_prune(prune)
    {
        m_q.reserve(p.size());
        for (const Vec3& q : p)
            m_q.push_back(xy(q));
        m_invLen.resize(p.size(), 0.0);
        for (std::size_t k = 0; k + 1 < p.size(); ++k) {
            const double l = norm(m_q[k + 1] - m_q[k]);
            m_invLen[k] = l > 0.0 ? 1.0 / l : 0.0;
        }
    }

    // A line from a to e: every point within the tolerance of it, their projections in order
    // (then each polyline segment is within the larger distance of its ends from the line's
    // part between their projections, and that part is covered: both sides hold).
    Candidate line(std::size_t a, std::size_t e) const
    {
        Candidate c;
        const V2 A = xy(m_p[a]);
        const V2 d = xy(m_p[e]) - A;
        const double len = norm(d);
        if (!(len > util::kSamePointMm))
            return c;
        const V2 u = (1.0 / len) * d;
        double prev = 0.0;
        for (std::size_t k = a + 1; k < e; ++k) {
            const V2 r = xy(m_p[k]) - A;
            const double t = dot(r, u);
            const double dev = std::abs(cross(u, r));
            if (dev > m_tol || t < prev || t > len)
                return c;
            prev = t;
            c.deviation = std::max(c.deviation, dev);
        }
        c.ok = true;
        c.e.line = true;
        c.e.first = a;
        c.e.last = e;
        return c;
    }

    // The certified two-sided error of the arc from a to e about `center`, or, once it is known
    // to exceed `cutoff` (3 tolerances unless told), a value above the cutoff: enough to know
    // it fails, or that it loses a comparison.
    double arcError(std::size_t a, std::size_t e, V2 center, bool clockwise, double cutoff = -1.0) const
    {
        if (!(cutoff >= 0.0))
            cutoff = 3.0 * m_tol;
        constexpr double kFail = std::numeric_limits<double>::infinity();
        const double R = norm(m_q[a] - center);
        if (!(R > 2.0 * m_tol) || R > kMaxRadiusMm)
            return kFail;
        const double dir = clockwise ? -1.0 : 1.0;
        // The sweep is summed from an upper bound of each step's angle, atan(x) ≤ min(x, π/2)
        // with x = cross/dot, which keeps the sum on the safe side of kMaxSweep.
        double sweep = 0.0, worst = 0.0;
        V2 prevR = m_q[a] - center;
        double prevNorm = R;
        for (std::size_t k = a + 1; k <= e; ++k) {
            const V2 r = m_q[k] - center;
            const double cr = dir * cross(prevR, r), dt = dot(prevR, r);
            if (cr < 0.0 || dt < 0.0) // backwards, or more than a quarter turn
                return kFail;
            sweep += cr < dt * (0.5 * M_PI) ? cr / dt : 0.5 * M_PI;
            if (sweep > kMaxSweep)
                return kFail;
            // Radial distances of the two vertices, and how far the arc between their angles
            // bulges past their chord's line (R less the centre's distance from it).
            const double rn = std::sqrt(dot(r, r));
            const V2 u = m_invLen[k - 1] * (m_q[k] - m_q[k - 1]);
            const double dLine = std::abs(cross(u, center - m_q[k - 1]));
            const double bound = std::max({std::abs(rn - R), std::abs(prevNorm - R), std::abs(R - dLine)});
            // Near a vertex off the circle the arc can pass its end of the chord (the arc's
            // point at the vertex's angle projects beyond it): there the distance to the
            // chord is at most the root of bound² and that overshoot squared.
            const double before = std::max(0.0, -(R - prevNorm) * dot(u, prevR) / prevNorm);
            const double beyond = std::max(0.0, (R - rn) * dot(u, r) / rn);
            const double over = std::max(before, beyond);
            worst = std::max(worst, std::sqrt(bound * bound + over * over));
            if (worst > cutoff)
                return worst;
            prevR = r;
            prevNorm = rn;
        }
        return sweep > 0.0 ? worst : kFail;
    }

    // The arc from a to e about `center`: the points in order along the sweep (each step below
    // a quarter turn, so each chord lies in the sector between its vertices' rays), and per
    // chord a bound B on both one-sided distances between the chord and the arc between its
    // vertices' angles. Chord to arc: along the chord the distance to the centre is convex, so
    // it differs from R by at most the vertices' radial distances or R − d (d: the centre's
    // distance from the chord's line, below the distance to any of its points). Arc to chord:
    // the arc's signed distance from the chord's line is R·cos(θ − φ) − d, at most R − d, and
    // at least its value at an end, which is within that vertex's radial distance; where the
    // arc's point projects past an end of the chord, the root of B² and that overshoot squared.
    Candidate arc(std::size_t a, std::size_t e, V2 center, bool clockwise) const
    {
        return arcWithError(a, e, center, clockwise, arcError(a, e, center, clockwise));
    }
    // The arc with its error known already.
    Candidate arcWithError(std::size_t a, std::size_t e, V2 center, bool clockwise, double err) const
    {
        Candidate c;
        if (!(err <= m_tol))
            return c;
        c.ok = true;
        c.deviation = err;
        c.e.line = false;
        c.e.center = Vec3(center.x, center.y, m_p[a].z());
        c.e.clockwise = clockwise;
        c.e.first = a;
        c.e.last = e;
        return c;
    }

    // freeUncached(a, e), remembered: the look-back's searches and the next element's try many
    // of the same ends (a pure function of a and e, so what is remembered is what it would give).
    Candidate free(std::size_t a, std::size_t e) const
    {
        Memo& m = m_memo[(a * 0x9E3779B1u + e) & (kMemo - 1)];
        if (m.a != a || m.e != e) {
            m.a = a;
            m.e = e;
            m.c = freeUncached(a, e);
        }
        return m.c;
    }
    // Free to turn at a: a line if one fits, else the circle through both ends with its centre
    // on their bisector placed by least squares on the (linearised) circle equation of the
    // points between.
    Candidate freeUncached(std::size_t a, std::size_t e) const
    {
        Candidate l = line(a, e);
        if (l.ok || e == a + 1)
            return l;
        const V2 A = xy(m_p[a]), E = xy(m_p[e]);
        const V2 M = 0.5 * (A + E);
        const double chord = norm(E - A);
        if (!(chord > util::kSamePointMm))
            return {};
        const V2 N = (1.0 / chord) * left(E - A);
        const double h2 = 0.25 * chord * chord;
        double sdd = 0.0, sdg = 0.0, far = 0.0;
        std::size_t farK = a + 1;
        // The vertices and the chords' middles: the two-sided distance is about both, so the
        // circle should pass between them, not through the vertices.
        auto add = [&](V2 q) {
            const V2 r = q - M;
            const double d = dot(r, N);
            const double g = dot(r, r) - h2;
            sdd += d * d;
            sdg += d * g;
        };
        for (std::size_t k = a; k < e; ++k) {
            if (k > a) {
                add(xy(m_p[k]));
                const double d = std::abs(dot(xy(m_p[k]) - M, N));
                if (d > far) {
                    far = d;
                    farK = k;
                }
            }
            add(0.5 * (xy(m_p[k]) + xy(m_p[k + 1])));
        }
        if (!(sdd > 0.0))
            return {};
        // The least-squares circle, described by its bulge b: the signed distance of the arc's
        // middle from the chord's along N (the arc bends to the right, clockwise, for b > 0).
        const double t = sdg / (2.0 * sdd);
        const double side = dot(xy(m_p[farK]) - M, N) >= 0.0 ? 1.0 : -1.0;
        const double b0 = t + side * std::sqrt(h2 + t * t);
        auto centerOf = [&](double b) {
            const double R = (h2 + b * b) / (2.0 * std::abs(b));
            return M + (b - (b > 0.0 ? R : -R)) * N;
        };
        auto error = [&](double b, double cutoff = -1.0) {
            if (!(std::abs(b) > 1e-12 * chord) || b * side <= 0.0)
                return std::numeric_limits<double>::infinity();
            return arcError(a, e, centerOf(b), b > 0.0, cutoff);
        };
        // Where no circle within twice the tolerance of the least-squares one passes every
        // vertex (bracketMayFit), neither it nor the search below can fit: most ends the
        // longest-element search tries are beyond what fits.
        if (m_prune && !bracketMayFit(a, e, M, N, h2, b0 - 2.0 * m_tol, b0 + 2.0 * m_tol, side))
            return {};
        double bestB = b0, bestErr = error(b0);
        // Searched only where the least-squares circle nearly fits.
        if (!(bestErr <= m_tol) && bestErr <= 3.0 * m_tol) {
            // The points' offsets from the chord change about linearly with b: the circle of
            // least two-sided error is looked for within twice the tolerance of the
            // least-squares one (golden-section search). A new point is only compared with the
            // one kept, so its error is computed no further than it takes to exceed that one's:
            // a point that loses is dropped, and the point kept is always one measured whole.
            constexpr double kGolden = 0.6180339887498949;
            const double cap = 3.0 * m_tol;
            double lo = b0 - 2.0 * m_tol, hi = b0 + 2.0 * m_tol;
            double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
            double f1 = error(x1), f2 = error(x2, std::min(cap, f1));
            for (int it = 0; it < 12; ++it) {
                if (f1 <= f2) {
                    hi = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = hi - kGolden * (hi - lo);
                    f1 = error(x1, std::min(cap, f2));
                } else {
                    lo = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = lo + kGolden * (hi - lo);
                    f2 = error(x2, std::min(cap, f1));
                }
            }
            for (auto [x, f] : {std::pair{x1, f1}, std::pair{x2, f2}})
                if (f < bestErr) {
                    bestErr = f;
                    bestB = x;
                }
        }
        // bestErr is the whole error of bestB's arc (a value cut short always lost to it).
        return arcWithError(a, e, centerOf(bestB), bestB > 0.0, bestErr);
    }

    // Whether a circle through points a and e with its bulge in [lo, hi] (on the side `side`)
    // may pass within the tolerance of every vertex between them: false only where none can,
    // so skipping the search there changes no result. Such a circle has its centre at
    // c = M + w·N, w = (b² − h²)/(2b) increasing with the bulge b, and radius R = √(h² + w²).
    // For a vertex q, with d = (q − M)·N and G = |q − M|² − h², |q − c|² − R² = G − 2wd, which
    // is the radial distance ρ times |q − c| + R; |ρ| ≤ tol then gives |G − 2wd| ≤ tol·(2R +
    // tol) ≤ τ with R at its largest on the bracket: an interval of w per vertex, and the
    // vertices' intervals must meet inside the bracket.
    bool bracketMayFit(std::size_t a, std::size_t e, V2 M, V2 N, double h2, double lo, double hi,
                       double side) const
    {
        constexpr double kTiny = 1e-12;
        if (side > 0.0)
            lo = std::max(lo, kTiny * std::sqrt(h2));
        else
            hi = std::min(hi, -kTiny * std::sqrt(h2));
        if (!(lo < hi))
            return false;
        auto wOf = [&](double b) { return (b * b - h2) / (2.0 * b); };
        double wLo = wOf(lo), wHi = wOf(hi);
        const double w2 = std::max(wLo * wLo, wHi * wHi);
        const double tau = m_tol * (2.0 * std::sqrt(h2 + w2) + m_tol);
        for (std::size_t k = a + 1; k < e; ++k) {
            const V2 r = m_q[k] - M;
            const double d = dot(r, N);
            const double g = dot(r, r) - h2;
            if (d > 0.0) {
                wLo = std::max(wLo, (g - tau) / (2.0 * d));
                wHi = std::min(wHi, (g + tau) / (2.0 * d));
            } else if (d < 0.0) {
                wLo = std::max(wLo, (g + tau) / (2.0 * d));
                wHi = std::min(wHi, (g - tau) / (2.0 * d));
            } else if (std::abs(g) > tau) {
                return false;
            }
            if (wLo > wHi)
                return false;
        }
        return true;
    }

    // Continuing the direction T at a: the circle through a and e tangent to T there (a line
    // where that circle is too large).
    Candidate tangent(std::size_t a, std::size_t e, V2 T) const
    {
        const V2 A = xy(m_p[a]);
        const V2 d = xy(m_p[e]) - A;
        const double dd = dot(d, d);
        if (!(dd > util::kSamePointMm * util::kSamePointMm) || dot(d, T) <= 0.0)
            return {};
        const V2 N = left(T);
        const double kappa = 2.0 * dot(d, N) / dd; // signed curvature, > 0 turning left
        if (std::abs(kappa) * kMaxRadiusMm < 1.0)
            return line(a, e);
        return arc(a, e, A + (1.0 / kappa) * N, kappa < 0.0);
    }

    // The longest candidate from a (at most to b), longest_search.h.
    template <class Fit>
    Candidate longest(std::size_t a, std::size_t b, std::size_t guess, Fit fit) const
    {
        return longestFeasible(a, b, guess, kProbe, fit);
    }

private:
    const std::vector<Vec3>& m_p;
    const double m_tol;
    const bool m_prune;
    struct Memo {
        std::size_t a = static_cast<std::size_t>(-1), e = 0;
        Candidate c;
    };
    static constexpr std::size_t kMemo = 256; // a power of two
    mutable std::vector<Memo> m_memo = std::vector<Memo>(kMemo);
    std::vector<V2> m_q;          // the points in XY
    std::vector<double> m_invLen; // 1 / length of segment k
};

} // namespace

bool planarRun(const std::vector<Vec3>& p, std::size_t a, std::size_t b)
{
    for (std::size_t k = a + 1; k <= b; ++k)
        if (std::abs(p[k].z() - p[a].z()) > util::kSamePointMm)
            return false;
    return true;
}

namespace {
Vec3 directionAt(const ChainArc& e, const std::vector<Vec3>& p, const Vec3& at)
{
    Vec3 d;
    if (e.line) {
        d = p[e.last] - p[e.first];
    } else {
        const Vec3 r = at - e.center;
        d = e.clockwise ? Vec3(r.y(), -r.x(), 0.0) : Vec3(-r.y(), r.x(), 0.0);
    }
    d.z() = 0.0;
    return d.normalized();
}
} // namespace

Vec3 startDirection(const ChainArc& e, const std::vector<Vec3>& p) { return directionAt(e, p, p[e.first]); }
Vec3 endDirection(const ChainArc& e, const std::vector<Vec3>& p) { return directionAt(e, p, p[e.last]); }

ArcChainResult fitArcChain(const std::vector<Vec3>& p, std::size_t a, std::size_t b, double tolerance,
                           bool prune)
{
    ArcChainResult out;
    ArcFitter fitter(p, tolerance, prune);
    // The element from `cur` (to at most `to`) as the chain takes it: the tangent one unless
    // the free one is markedly longer.
    auto step = [&](std::size_t cur, std::size_t to, bool haveDir, V2 dir, std::size_t guess) {
        Candidate t;
        if (haveDir)
            t = fitter.longest(cur, to, guess, [&](std::size_t s, std::size_t e) {
                return fitter.tangent(s, e, dir);
            });
        const std::size_t tLen = t.ok ? t.e.last - cur : 0;
        Candidate f = fitter.longest(cur, to, std::max(guess, tLen + 1),
                                     [&](std::size_t s, std::size_t e) { return fitter.free(s, e); });
        const std::size_t fLen = f.ok ? f.e.last - cur : 0;
        Candidate pick = t.ok && static_cast<double>(fLen) <= kFreeGain * static_cast<double>(tLen) ? t : f;
        if (!pick.ok) {
            // A single segment is always a line (it moves: duplicates are removed).
            pick.ok = true;
            pick.e = ChainArc{};
            pick.e.line = true;
            pick.e.first = cur;
            pick.e.last = cur + 1;
        }
        return pick;
    };
    auto direction = [&](const ChainArc& e, V2& dir) {
        const Vec3 d = endDirection(e, p);
        dir = {d.x(), d.y()};
        return std::isfinite(dir.x) && std::isfinite(dir.y);
    };
    std::size_t cur = a;
    std::size_t guess = 8;
    bool haveDir = false;
    V2 dir{1.0, 0.0};
    while (cur < b) {
        Candidate pick = step(cur, b, haveDir, dir, guess);
        // Ending an element a few points early can let the next reach much further (where a
        // line meets an arc, the longest first element overshoots the tangent point): of the
        // last kLookBack ends, the one whose next element reaches furthest.
        const std::size_t end = pick.e.last;
        if (end < b) {
            std::size_t bestReach = 0;
            Candidate best = pick;
            for (std::size_t j = end; j + kLookBack >= end && j > cur; --j) {
                Candidate c = pick;
                if (j != end) {
                    c = haveDir ? fitter.tangent(cur, j, dir) : Candidate{};
                    if (!c.ok)
                        c = fitter.free(cur, j);
                }
                if (!c.ok)
                    continue;
                // How far the next element reaches (free to turn: cheaper to find, and what
                // the choice is about).
                const std::size_t reach =
                    fitter.longest(j, b, guess, [&](std::size_t s, std::size_t e) { return fitter.free(s, e); }).e.last;
                if (reach > bestReach) {
                    bestReach = reach;
                    best = c;
                }
            }
            pick = best;
        }
        out.elements.push_back(pick.e);
        out.maxDeviation = std::max(out.maxDeviation, pick.deviation);
        haveDir = direction(pick.e, dir);
        guess = pick.e.last - cur;
        cur = pick.e.last;
    }
    // Whether each element starts in the direction the one before ends in, as the planner sees
    // it: it stops where the direction turns by more than kCornerAngleRad.
    for (std::size_t k = 1; k < out.elements.size(); ++k) {
        const Vec3 in = endDirection(out.elements[k - 1], p);
        const Vec3 on = startDirection(out.elements[k], p);
        out.elements[k].tangentToPrevious = std::atan2(in.cross(on).norm(), in.dot(on)) <= util::kCornerAngleRad;
    }
    return out;
}

} // namespace sp::fitting
