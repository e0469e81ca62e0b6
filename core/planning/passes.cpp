#include "core/planning/passes.h"

#include "core/planning/extremal_curves.h"
#include "core/planning/first_change.h"
#include "core/planning/switching_points.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sp::planning {

namespace {

// One step between consecutive nodes of a chain. A chain can be a whole program (every
// join blended), so a step holds no curves: the backward pass keeps the x it starts from at
// the step's end (and its curves, up to a bound), the forward sweep integrates the forward
// curves one step at a time.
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
double curvesX(const PathPiece& p, const std::vector<IntegrationCurve>& cs, double u, double lo, double hi, const Vec3& d1,
               const Vec3& d2)
{
    // Only where the curves are: the envelope must choose from what the plan can be made of.
    if (cs.empty() || u < std::max(lo, cs.front().u0) - 1e-15 || u > std::min(hi, cs.back().u1) + 1e-15)
        return kInf;
    for (const IntegrationCurve& c : cs)
        if (u <= c.u1 + 1e-15)
            return curveXAt(p, c, u, d1, d2);
    return curveXAt(p, cs.back(), u, d1, d2);
}

// Values kept in chunks of 1,024 that are written as they fill: growing the store copies
// nothing, where one vector grown by doubling copied everything again at every doubling, and
// touched fresh memory for each copy (on the bear that was a tenth of the planning time). A run
// of values added together stays within one chunk (add()), so it can be read in place.
template <typename T>
class ChunkedStore {
public:
    static constexpr std::size_t kChunk = 1024;

    std::size_t size() const { return m_size; }
    // Appends n values made by make(i), i < n ≤ kChunk; returns where they start (for at()).
    template <typename Make>
    std::uint32_t add(std::size_t n, Make make)
    {
        if (m_chunks.empty() || m_chunks.back().size() + n > kChunk) {
            m_chunks.emplace_back();
            m_chunks.back().reserve(kChunk); // written only as it fills
        }
        std::vector<T>& chunk = m_chunks.back();
        const auto at = static_cast<std::uint32_t>((m_chunks.size() - 1) * kChunk + chunk.size());
        for (std::size_t i = 0; i < n; ++i)
            chunk.push_back(make(i));
        m_size += n;
        return at;
    }
    std::uint32_t push_back(const T& value)
    {
        return add(1, [&](std::size_t) { return value; });
    }
    const T& at(std::uint32_t where) const { return m_chunks[where / kChunk][where % kChunk]; }
    const T* data(std::uint32_t where) const { return m_chunks[where / kChunk].data() + where % kChunk; }

private:
    std::vector<std::vector<T>> m_chunks;
    std::size_t m_size = 0;
};

// An integration curve as the backward-curve cache keeps it, in 40 bytes where
// IntegrationCurve takes 64: its acceleration is always its axis's bound and its sign ±1, so
// both are restored exactly from the axis.
struct KeptCurve {
    double u0, u1, uRef, h2Ref;
    std::int8_t axis, sign;
    bool singular;

    static KeptCurve of(const IntegrationCurve& c)
    {
        return {c.u0, c.u1, c.uRef, c.h2Ref, static_cast<std::int8_t>(c.axis), static_cast<std::int8_t>(c.sign > 0.0 ? 1 : -1),
                c.singular};
    }
    IntegrationCurve curve(const Vec3& A) const
    {
        IntegrationCurve c;
        c.u0 = u0;
        c.u1 = u1;
        c.axis = axis;
        c.sign = sign;
        c.accel = A[axis];
        c.uRef = uRef;
        c.h2Ref = h2Ref;
        c.singular = singular;
        return c;
    }
};

// The source of the planned profile at a place: the lowest of the three.
enum class Lowest : std::uint8_t { Forward, Backward, Cap };

// Plans pieces [first, last) that start and end at rest and join tangentially in between
// (planChainOnce()).
class ChainPlan {
public:
    ChainPlan(const ChainRequest& r, std::deque<ProfileArc>& arcs)
        : m_pieces(r.pieces), m_first(r.first), m_last(r.last), m_bounds(r.bounds), m_arcs(arcs),
          m_clock(r.startTime), m_nodesIn(r.nodes), m_v0sq(r.v0sq), m_vesq(r.vesq)
    {
    }

    ChainOutcome run()
    {
        makeSteps();
        m_counts.steps += m_steps.size();
        backwardPass();
        // Steps 3-5: the planned curve is the lower envelope of the forward curves, the
        // backward curves and the cap. With a node at every switching point, the backward curve
        // from a node on the VLC is what the repair of step 5 computes; the envelope is taken
        // per step. Forward pass (step 2: maximum acceleration from v0 = 0, clipped at nodes)
        // together with the envelope, step by step.
        double v2 = kInf; // clipped to v0² at the first node
        for (std::size_t k = 0; k < m_steps.size(); ++k)
            v2 = forwardStep(k, std::min(v2, k == 0 ? capV2(0) : m_nodeCap[k - 1]));
        return {m_clock, m_followable, std::move(m_extra), m_counts};
    }

private:
    // The steps: each piece's nodes (none inside where the cap is one constant speed), with the extra
    // nodes of an earlier attempt.
    void makeSteps()
    {
        std::sort(m_nodesIn.begin(), m_nodesIn.end());
        std::size_t next = 0; // into m_nodesIn
        m_flatCap.assign(m_last - m_first, 0.0);
        m_closedForm.assign(m_last - m_first, 0);
        for (std::size_t pi = m_first; pi < m_last; ++pi) {
            const double flat = constantCapSpeed(m_pieces[pi], m_bounds);
            const bool simple = flat > 0.0;
            m_flatCap[pi - m_first] = flat;
            std::vector<double>& nodes = m_nodes;
            bool closedForm = true; // a constant cap is followable all along
            if (simple)
                nodes.assign({0.0, 1.0});
            else
                closedForm = pieceNodes(m_pieces[pi], m_bounds, nodes);
            if (next < m_nodesIn.size() && m_nodesIn[next].first == pi) {
                closedForm = false; // an earlier attempt found a change between its nodes
                for (; next < m_nodesIn.size() && m_nodesIn[next].first == pi; ++next)
                    nodes.push_back(m_nodesIn[next].second);
                std::sort(nodes.begin(), nodes.end());
                nodes.erase(std::unique(nodes.begin(), nodes.end(),
                                        [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                            nodes.end());
            }
            m_closedForm[pi - m_first] = closedForm ? 1 : 0;
            for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
                m_steps.add(static_cast<std::uint32_t>(pi), nodes[k + 1]);
        }
    }

    // v² caps at the step boundaries: both sides of a piece boundary (a knot) count; v0² at the
    // start and ve² at the end (at rest for a whole chain).
    // The cap's x at each side is kept for the envelope's reads at the step ends
    // (m_capXEnd[k - 1], m_capXStart[k]).
    double capV2(std::size_t k)
    {
        if (k == 0)
            return m_v0sq;
        if (k == m_steps.size())
            return m_vesq;
        const Step a = m_steps[k - 1], b = m_steps[k];
        // v² = x·σ² from one evaluation of the derivatives at each side; inside a piece both
        // sides are the same place (a step starts where the one before it on its piece ends).
        auto capAt = [&](const PathPiece& p, double u, double& x) {
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            const double sigma = d1.norm();
            x = capXAt(p, d1, d2, m_bounds);
            return x * (sigma * sigma);
        };
        const double va = capAt(m_pieces[a.piece], a.ub, m_capXEnd[k - 1]);
        if (a.piece == b.piece) {
            m_capXStart[k] = m_capXEnd[k - 1];
            return va;
        }
        return std::min(va, capAt(m_pieces[b.piece], b.ua, m_capXStart[k]));
    }

    // On a piece whose cap is one constant speed v_c (constantCapSpeed()) a state at v_c stays at
    // or above it in both directions (v_c is followable there: the extremal curves cannot cross
    // it from above): a step entered at v_c from both sides is travelled at v_c, and its passes
    // need no integration.
    double flatCap(const Step& s) const { return m_flatCap[s.piece - m_first]; }
    bool flatStep(const Step& s) const { return flatCap(s) > 0.0; }
    bool atFlatCap(const Step& s, double v2sq) const { return v2sq >= flatCap(s) * flatCap(s) * (1.0 - 1e-12); }

    // Backward pass (Algorithm 3): maximum deceleration from ve = 0, clipped at nodes; kept is
    // where each step's backward curves start.
    void backwardPass()
    {
        const std::size_t ns = m_steps.size();
        m_bwdStart.assign(ns, 0.0);
        m_nodeCap.assign(ns, 0.0);
        m_capXStart.assign(ns, kNotRead);
        m_capXEnd.assign(ns, kNotRead);
        double v2 = kInf; // clipped to ve² at the last node
        for (std::size_t k = ns; k-- > 0;) {
            const Step s = m_steps[k];
            const PathPiece& p = m_pieces[s.piece];
            m_nodeCap[k] = capV2(k + 1);
            v2 = std::min(v2, m_nodeCap[k]);
            m_bwdStart[k] = v2;
            if (flatStep(s) && atFlatCap(s, v2)) {
                v2 = kInf; // at or above the feed at the step's start: clipped there to the cap
                continue;
            }
            double xFar = 0.0;
            m_bwd.clear();
            ++m_counts.backwardCurves;
            const double reach =
                integrateExtremal(p, s.ua, s.ub, v2 / std::pow(sigmaAt(p, s.ub), 2), -1.0, m_bounds.acceleration, m_bwd, xFar);
            v2 = std::isfinite(xFar) ? xFar * std::pow(sigmaAt(p, s.ua), 2) : kInf;
            if (m_cachedCurves.size() + m_bwd.size() <= kCachedCurves) {
                const std::uint32_t at = m_cachedCurves.add(m_bwd.size(), [&](std::size_t i) { return KeptCurve::of(m_bwd[i]); });
                const auto where = static_cast<std::uint32_t>(at << kCountBits | m_bwd.size());
                m_cached.push_back({static_cast<std::uint32_t>(k), where, reach});
            }
        }
        m_cursor = m_cached.size();
    }

    // The backward curves of step k as the backward pass integrated them, into m_bwd and
    // m_bwdReach; false where they were not kept. Asked for in increasing k.
    bool cachedBackward(std::size_t k)
    {
        auto entry = [&](std::size_t i) -> const CachedBackward& { return m_cached.at(static_cast<std::uint32_t>(i)); };
        while (m_cursor > 0 && entry(m_cursor - 1).step < k)
            --m_cursor;
        if (m_cursor == 0 || entry(m_cursor - 1).step != k)
            return false;
        const CachedBackward& c = entry(m_cursor - 1);
        const KeptCurve* first = m_cachedCurves.data(c.where >> kCountBits);
        const std::uint32_t count = c.where & ((1u << kCountBits) - 1);
        m_bwd.clear();
        for (std::uint32_t i = 0; i < count; ++i)
            m_bwd.push_back(first[i].curve(m_bounds.acceleration));
        m_bwdReach = c.reach;
        return true;
    }

    // Step k from v² = v2 at its start: its forward and backward curves, their envelope with
    // the cap as profile arcs. Returns v² at its end on the forward curve.
    double forwardStep(std::size_t k, double v2)
    {
        const Step s = m_steps[k];
        const PathPiece& p = m_pieces[s.piece];
        if (flatStep(s) && atFlatCap(s, v2) && atFlatCap(s, m_bwdStart[k])) {
            pushCapArc(s.piece, s.ua, s.ub, timeAtSpeed(p, s.ua, s.ub, flatCap(s)));
            ++m_counts.stepsOnCap;
            return kInf;
        }
        double xFar = 0.0;
        const Vec3& A = m_bounds.acceleration;
        if (!cachedBackward(k)) {
            m_bwd.clear();
            ++m_counts.backwardCurves;
            m_bwdReach = integrateExtremal(p, s.ua, s.ub, m_bwdStart[k] / std::pow(sigmaAt(p, s.ub), 2), -1.0, A, m_bwd, xFar);
        }
        m_fwd.clear();
        Vec3 d1, d2;
        p.derivatives(s.ua, d1, d2);
        const double xStart = v2 / std::pow(d1.norm(), 2);
        double next = kInf;
        if (forwardAbove(p, s, xStart, d1, d2)) {
            // The planned profile is the backward curves or the cap on all of the step, and the
            // next step starts from the cap at the node or above the backward curves there.
            m_fwdReach = s.ua;
            m_fwdAbove = true;
        } else {
            ++m_counts.forwardCurves;
            m_fwdReach = integrateExtremal(p, s.ua, s.ub, xStart, 1.0, A, m_fwd, xFar);
            m_fwdAbove = false;
            next = std::isfinite(xFar) ? xFar * std::pow(sigmaAt(p, s.ub), 2) : kInf;
        }
        const std::vector<std::pair<double, Lowest>>& runs = envelope(k, s);
        bool on[3] = {false, false, false}; // by Lowest
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const double ra = runs[r].first;
            const double rb = r + 1 < runs.size() ? runs[r + 1].first : s.ub;
            if (rb - ra <= kParamEps)
                continue;
            on[static_cast<int>(runs[r].second)] = true;
            if (runs[r].second == Lowest::Cap)
                followCap(s.piece, ra, rb);
            else
                pushCurveArcs(s.piece, runs[r].second == Lowest::Forward ? m_fwd : m_bwd, ra, rb);
        }
        m_counts.stepsOnForward += on[static_cast<int>(Lowest::Forward)] ? 1 : 0;
        m_counts.stepsOnBackward += on[static_cast<int>(Lowest::Backward)] ? 1 : 0;
        m_counts.stepsOnCap += on[static_cast<int>(Lowest::Cap)] ? 1 : 0;
        return next;
    }

    // Whether the forward curve from x = xStart at the step's start would lie above its backward
    // curves on all of it, so that it need not be integrated: it starts above them (by more than
    // rounding), and it can only pass a backward curve from below (its slope in x is 2·max ü
    // where theirs is 2·min ü, §4.1), so the gap only grows. d1, d2: P' and P'' at the start.
    bool forwardAbove(const PathPiece& p, const Step& s, double xStart, const Vec3& d1, const Vec3& d2) const
    {
        if (m_bwd.empty() || m_bwdReach > s.ua || !std::isfinite(xStart))
            return false;
        const double xb = curvesX(p, m_bwd, s.ua, m_bwdReach, s.ub, d1, d2);
        return std::isfinite(xb) && xStart > xb * kBoundSlack;
    }

    // Which of the forward curves, the backward curves and the cap is lowest at u; capX: the
    // cap's x there where it is known (capV2() computed it), else kNotRead.
    Lowest lowest(const PathPiece& p, const Step& s, double u, double capX = kNotRead) const
    {
        Vec3 d1, d2;
        p.derivatives(u, d1, d2);
        const double f = curvesX(p, m_fwd, u, s.ua, m_fwdReach, d1, d2);
        const double b = curvesX(p, m_bwd, u, m_bwdReach, s.ub, d1, d2);
        const double c = std::isnan(capX) ? capXAt(p, d1, d2, m_bounds) : capX;
        if (f <= b && f <= c)
            return Lowest::Forward;
        return b <= c ? Lowest::Backward : Lowest::Cap;
    }

    // x of one source at u (d1 = P'(u), d2 = P''(u)): +inf where its curves are not.
    double sourceX(const PathPiece& p, const Step& s, double u, Lowest src, const Vec3& d1, const Vec3& d2) const
    {
        if (src == Lowest::Forward)
            return curvesX(p, m_fwd, u, s.ua, m_fwdReach, d1, d2);
        if (src == Lowest::Backward)
            return curvesX(p, m_bwd, u, m_bwdReach, s.ub, d1, d2);
        return capXAt(p, d1, d2, m_bounds);
    }

    // Where `from`, lowest at u0, stops being lowest before u1, where `to` is: the first place
    // past the change (to kSearchResolution), and the source lowest there. Where the two are
    // finite at both ends this is their crossing, found by false position on their difference
    // and confirmed by which source is lowest on each side of it; otherwise, or where a third
    // source is lowest in between, the change is bisected.
    std::pair<double, Lowest> sourceChange(const PathPiece& p, const Step& s, Lowest from, double u0, Lowest to,
                                           double u1) const
    {
        auto diff = [&](double w) {
            Vec3 d1, d2;
            p.derivatives(w, d1, d2);
            return sourceX(p, s, w, from, d1, d2) - sourceX(p, s, w, to, d1, d2);
        };
        const double f0 = diff(u0), f1 = diff(u1);
        if (std::isfinite(f0) && std::isfinite(f1) && f0 <= 0.0 && f1 > 0.0) {
            const Change c = firstCrossing(diff, u0, f0, u1, f1);
            if (lowest(p, s, c.kept) == from) {
                const Lowest past = lowest(p, s, c.changed);
                if (past != from)
                    return {c.changed, past};
            }
        }
        const double changed = firstChange([&](double w) { return lowest(p, s, w) == from; }, u0, u1, true).changed;
        return {changed, lowest(p, s, changed)};
    }

    // The lower envelope on a step as runs (start u, source): sampled, then every change of
    // the minimum found (sourceChange()).
    //
    // Between two nodes each pair of the three crosses at most once (§4.1, Algorithm 3): where
    // two curves meet, their slopes in x are 2ü at the ends of the one admissible interval of ü,
    // so the forward curve can only pass the backward one from below; where a curve meets the
    // cap, the side it passes to is decided by whether the cap's own ü lies in that interval,
    // and that changes only where followability does, at a node (pieceNodes()). So a source
    // that is lowest at both ends of a step is lowest on all of it. It is also read at the
    // step's quarter points, where the nodes may have missed a change (the scan of
    // pieceNodes() has a resolution); where the five reads disagree, every change between two
    // of them is found (sourceChange()). (Sampling such a step 16 times instead gave every
    // corpus export and cycle time the same, at four sets of bounds.)
    const std::vector<std::pair<double, Lowest>>& envelope(std::size_t step, const Step& s)
    {
        const PathPiece& p = m_pieces[s.piece];
        std::vector<std::pair<double, Lowest>>& runs = m_runs;
        runs.clear();
        constexpr int kReads = 4; // intervals
        std::array<Lowest, kReads + 1> src;
        std::array<bool, kReads + 1> read{};
        auto at = [&](int k) { return k == kReads ? s.ub : s.ua + (s.ub - s.ua) * k / kReads; };
        auto sourceAt = [&](int k) {
            if (!read[k]) {
                const double capX = k == 0 ? m_capXStart[step] : k == kReads ? m_capXEnd[step] : kNotRead;
                src[k] = lowest(p, s, at(k), capX);
                read[k] = true;
            }
            return src[k];
        };
        runs.push_back({s.ua, sourceAt(0)});
        // On a line whose curves cover the step no scan resolution is involved: the cap is one
        // speed, x grows along the forward curve and falls along the backward one, so the ends
        // decide (a source lowest at both is lowest in between). So they do on a piece whose
        // nodes were all found in closed form (pieceNodes()): no change of followability can
        // lie between them, and a curve that ends inside the step ends above the VLC, so above
        // the other two, which it could then only undercut by crossing one of them twice.
        const bool endsDecide =
            (p.straight() && (m_fwdAbove || m_fwdReach == s.ub) && m_bwdReach == s.ua) ||
            m_closedForm[s.piece - m_first] != 0;
        bool one = sourceAt(kReads) == src[0];
        for (int k = 1; k < kReads && one && !endsDecide; ++k)
            one = sourceAt(k) == src[0];
        if (one)
            return runs;
        Lowest prevSrc = src[0];
        double prevU = s.ua;
        for (int k = 1; k <= kReads; ++k) {
            const double u = at(k);
            // Several changes may lie between two reads: find them one after the other, each
            // new source read just past its boundary.
            Lowest here = sourceAt(k);
            for (int guard = 0; guard < 8 && here != prevSrc; ++guard) {
                const auto [hi, past] = sourceChange(p, s, prevSrc, prevU, here, u);
                prevSrc = past;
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
        // On a piece whose nodes were all found in closed form (pieceNodes()), following the cap
        // is admissible or not all between two nodes, so [ra, rb], within one step, changes at
        // most at its ends: where the ends and the middle are followable, so is the stretch.
        const bool negligible = stretchTime < kNegligibleSeconds;
        const bool okAtStart = negligible || capFollowable(p, ra, m_bounds);
        const bool followed = negligible || (m_closedForm[piece - m_first] != 0 && okAtStart &&
                                             capFollowable(p, 0.5 * (ra + rb), m_bounds) && capFollowable(p, rb, m_bounds));
        bool prevOk = okAtStart;
        double prevU = ra;
        for (int q = 1; q <= kFollowChecks && !followed; ++q) {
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

    void pushCurveArcs(std::uint32_t piece, const std::vector<IntegrationCurve>& curves, double ra, double rb)
    {
        const PathPiece& p = m_pieces[piece];
        for (const IntegrationCurve& c : curves) {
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
    double m_clock;          // when the next arc starts
    ExtraNodes m_nodesIn;    // the request's nodes, sorted
    ExtraNodes m_extra;      // nodes found where a followed stretch is not followable
    PassCounts m_counts;
    const double m_v0sq, m_vesq;
    bool m_followable = true;
    StepList m_steps;
    std::vector<double> m_nodes; // makeSteps()' nodes of one piece, its storage reused
    std::vector<double> m_flatCap;  // per piece of the chain: its constant cap speed, or 0 (constantCapSpeed())
    std::vector<std::uint8_t> m_closedForm; // per piece: 1 where its nodes are all in closed form (pieceNodes())
    std::vector<double> m_bwdStart; // per step: v² where its backward curves start
    std::vector<double> m_nodeCap;  // per step: the cap on v² at its end node (capV2()), for both passes
    // per step: the cap's x at its start and at its end on its piece, where capV2() computed it
    // (not at the chain's ends): kNotRead elsewhere
    std::vector<double> m_capXStart, m_capXEnd;
    static constexpr double kNotRead = std::numeric_limits<double>::quiet_NaN();
    std::vector<IntegrationCurve> m_fwd, m_bwd; // the current step's curves
    double m_fwdReach = 0.0, m_bwdReach = 0.0;
    bool m_fwdAbove = false; // the step's forward curve was not integrated (forwardAbove())
    std::vector<std::pair<double, Lowest>> m_runs; // envelope()'s runs of the current step
    // The backward pass's curves, kept for the forward sweep, which needs the same curves again
    // (the same integration from the same start). Kept up to a bound (16 MB), beyond which they
    // are integrated again: a chain can be a whole program.
    // where: the curves' place in m_cachedCurves, shifted left by kCountBits, or'ed with their
    // count (16 bytes an entry).
    struct CachedBackward {
        std::uint32_t step, where;
        double reach;
    };
    static constexpr std::size_t kCachedCurves = std::size_t{1} << 18;
    static constexpr int kCountBits = 7;
    static_assert(kMaxTransitions + 1 < (1 << kCountBits) && kMaxTransitions + 1 <= static_cast<int>(ChunkedStore<KeptCurve>::kChunk));
    // A chunk is more than half full before the next is begun, so places stay below twice the
    // curves kept plus a chunk.
    static_assert(((2 * kCachedCurves + ChunkedStore<KeptCurve>::kChunk) << kCountBits) < (std::size_t{1} << 32));
    ChunkedStore<CachedBackward> m_cached; // in decreasing step order, as the backward pass runs
    ChunkedStore<KeptCurve> m_cachedCurves;
    std::size_t m_cursor = 0;             // into m_cached, for the forward sweep
};

} // namespace

ChainOutcome planChainOnce(const ChainRequest& request, std::deque<ProfileArc>& arcs)
{
    return ChainPlan(request, arcs).run();
}

} // namespace sp::planning
