#include "core/fitting/fitter.h"

#include "core/fitting/arc_chain.h"
#include "core/fitting/breaking_points.h"
#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/fitting/element_joiner.h"
#include "core/fitting/feature_points.h"
#include "core/fitting/run_fit.h"
#include "core/fitting/span_chain.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sp::fitting {

using geometry::QuadraticBezier;
using geometry::QuadraticBSpline;

namespace {

/// Fits the points of one run; see fitPolyline(). Algorithm 2's driver: the breaking points
/// (breaking_points.h), then each range between them fitted (the span chain, or the paper's
/// feature points and interpolation), the elements joined as they come (element_joiner.h).
class RunFitter {
public:
    /// `budget`: the caller only wants a fit of at most this many elements (pieces and
    /// lines); the fit stops once it is known to need more, and stopped() says so.
    RunFitter(const std::vector<Vec3>& points, const machine::MachineProfile& machine, const FitOptions& options,
              FittedPath& path, LivePublisher* live = nullptr, std::size_t budget = static_cast<std::size_t>(-1))
        : m_p(points), m_machine(machine), m_opt(options), m_path(path), m_tol(options.tolerance),
          m_joiner(points, options, path, live),
          m_budget(budget), m_pieces0(path.stats.pieces), m_lines0(path.stats.lines)
    {
    }

    std::vector<RunElement> run();
    bool stopped() const { return m_stopped; }

private:
    struct Range {
        std::size_t a, b;
    };
    void fitRange(std::size_t a, std::size_t b, std::vector<Range>& work);
    std::size_t paperSpanAddition(const QuadraticBSpline& spline, const std::vector<QuadraticBezier>& spans,
                                  std::size_t j, const std::vector<std::size_t>& features, std::size_t a,
                                  std::size_t b, const std::vector<char>& isFeature, double& worstSeen,
                                  std::size_t& splitAt) const;
    void fitRangeByApproximation(std::size_t a, std::size_t b);
    bool chordFits(std::size_t a, std::size_t b) const { return fitting::chordFits(m_p, a, b, m_tol); }
    std::vector<std::size_t> initialFeatures(std::size_t a, std::size_t b) const;
    void offerLine(std::size_t a, std::size_t b) { m_joiner.offerLine(a, b); }
    void offerSpline(std::size_t a, std::size_t b, QuadraticBSpline spline, std::vector<Vec3> featurePositions)
    {
        m_joiner.offerSpline(a, b, std::move(spline), std::move(featurePositions));
    }

    const std::vector<Vec3>& m_p;
    const machine::MachineProfile& m_machine;
    const FitOptions& m_opt;
    FittedPath& m_path;
    const double m_tol;
    ElementJoiner m_joiner;
    const std::size_t m_budget;
    const std::size_t m_pieces0, m_lines0; // the path's counts before this run
    bool m_stopped = false;
    // Elements written so far: a lower bound of what the fit will cost.
    std::size_t written() const { return m_path.stats.pieces - m_pieces0 + m_path.stats.lines - m_lines0; }
    std::vector<double> m_s;
    std::vector<double> m_kappa;
    double m_floor = 0.0;
};

std::vector<std::size_t> RunFitter::initialFeatures(std::size_t a, std::size_t b) const
{
    std::vector<std::size_t> f;
    f.push_back(a);
    for (std::size_t i : curvatureExtrema(m_kappa, a, b, m_floor))
        f.push_back(i);
    f.push_back(b);
    if (f.size() == 2) {
        // A triplet needs a middle point: the one farthest from the chord.
        std::size_t worst = a + 1;
        double dmax = -1.0;
        for (std::size_t k = a + 1; k < b; ++k) {
            const double d = geometry::distanceToSegment(m_p[k], m_p[a], m_p[b]);
            if (d > dmax) {
                dmax = d;
                worst = k;
            }
        }
        f.insert(f.begin() + 1, worst);
    }
    return f;
}

void RunFitter::fitRangeByApproximation(std::size_t a, std::size_t b)
{
    // Each span of the chain becomes a piece or a line (blends add pieces), so a chain of more
    // spans than the budget leaves is a fit over budget.
    const std::size_t left = m_budget > written() ? m_budget - written() : 0;
    const ChainResult chain = fitSpanChain(m_p, m_s, a, b, m_tol, left);
    if (chain.stopped) {
        m_stopped = true;
        return;
    }
    m_path.stats.maxDeviation = std::max(m_path.stats.maxDeviation, chain.maxDeviation);
    std::vector<QuadraticBezier> group;
    std::size_t groupStart = a;
    auto flush = [&](std::size_t end) {
        if (group.empty())
            return;
        const QuadraticBezier& only = group.front();
        const double chord = (only.p2 - only.p0).norm();
        if (group.size() == 1 &&
            (only.p1 - 0.5 * (only.p0 + only.p2)).norm() <= util::kRelativeEps * 1e3 * chord) {
            offerLine(groupStart, end); // a straight span is a line
        } else {
            // Feature points: the points the spline passes through (its span ends).
            std::vector<Vec3> ends;
            ends.reserve(group.size() + 1);
            for (const QuadraticBezier& q : group)
                ends.push_back(q.p0);
            ends.push_back(group.back().p2);
            offerSpline(groupStart, end, splineFromTangentChain(group), std::move(ends));
        }
        group.clear();
    };
    for (const ChainSpan& span : chain.spans) {
        // Spans fitted under the tangent constraint join tangentially by construction; free
        // spans may too (by symmetry, as on a circle), and then share the spline as well.
        if (!group.empty() && !joinsTangentially(group.back(), span.bezier))
            flush(span.first);
        if (group.empty())
            groupStart = span.first;
        group.push_back(span.bezier);
    }
    flush(b);
}

// Span j of the paper's interpolating spline against the polyline: the free point to make a
// feature point where the span leaves the tolerance (0: it is within), or, in splitAt, where
// to split the range when every point near the span is a feature point already.
std::size_t RunFitter::paperSpanAddition(const QuadraticBSpline& spline, const std::vector<QuadraticBezier>& spans,
                                         std::size_t j, const std::vector<std::size_t>& features, std::size_t a,
                                         std::size_t b, const std::vector<char>& isFeature, double& worstSeen,
                                         std::size_t& splitAt) const
{
    const std::size_t m = features.size() - 1; // spans: m − 1; span j holds feature j + 1
    // Span j covers spline parameters [s_j, s_{j+1}] ⊂ [t_j, t_{j+2}] (midpoint knots), so its
    // original polyline lies between features j and j + 2.
    const std::size_t fa = features[j];
    const std::size_t fb = features[std::min(j + 2, m)];
    const double u0 = spline.knots[j + 2], u1 = spline.knots[j + 3];
    // (a) original points whose parameter falls in this span, against spans j−1..j+1.
    double dPoint = 0.0;
    std::size_t worstPoint = 0;
    for (std::size_t k = fa; k <= fb; ++k) {
        if (m_s[k] < u0 || m_s[k] > u1 || isFeature[k - a])
            continue;
        double d = spans[j].distanceTo(m_p[k]);
        if (j > 0)
            d = std::min(d, spans[j - 1].distanceTo(m_p[k]));
        if (j + 1 < spans.size())
            d = std::min(d, spans[j + 1].distanceTo(m_p[k]));
        if (d > dPoint) {
            dPoint = d;
            worstPoint = k;
        }
    }
    // (b) the span against the polyline between features j and j+2, one segment of margin on
    // each side.
    const std::size_t seg0 = fa > a ? fa - 1 : a;
    const std::size_t seg1 = std::min(fb + 1, b);
    const SpanCheck sc = checkSpanAgainstPolyline(spans[j], m_p, seg0, seg1, m_tol);
    worstSeen = std::max({worstSeen, dPoint, sc.measured});
    if (dPoint <= m_tol && sc.ok)
        return 0;
    if (dPoint > m_tol)
        return worstPoint;
    // The span bulges between points: add the free point nearest in parameter to the worst
    // sample.
    const double uw = u0 + sc.uWorst * (u1 - u0);
    double best = std::numeric_limits<double>::infinity();
    std::size_t add = 0;
    for (std::size_t k = fa + 1; k < fb; ++k) {
        if (isFeature[k - a])
            continue;
        const double dd = std::abs(m_s[k] - uw);
        if (dd < best) {
            best = dd;
            add = k;
        }
    }
    // Every point near this span is already a feature point and the spline still leaves the
    // tolerance: split the range at the span's own feature point.
    if (add == 0)
        splitAt = features[std::min(j + 1, m - 1)];
    return add;
}

void RunFitter::fitRange(std::size_t a, std::size_t b, std::vector<Range>& work)
{
    if (b == a + 1 || chordFits(a, b)) {
        offerLine(a, b);
        return;
    }
    if (m_opt.method == FitMethod::Approximate) {
        fitRangeByApproximation(a, b);
        return;
    }
    std::vector<std::size_t> features = initialFeatures(a, b);
    selectFeaturePoints(m_p, m_s, features, m_tol);

    std::vector<Vec3> fp;
    std::vector<double> fs;
    std::vector<char> isFeature(b - a + 1, 0);
    for (std::size_t f : features)
        isFeature[f - a] = 1;

    for (;;) {
        fp.clear();
        fs.clear();
        for (std::size_t f : features) {
            fp.push_back(m_p[f]);
            fs.push_back(m_s[f]);
        }
        QuadraticBSpline spline = interpolateQuadratic(fp, fs);
        const std::vector<QuadraticBezier> spans = spline.toBezier();
        std::vector<std::size_t> additions;
        std::size_t splitAt = 0;
        double worstSeen = 0.0;
        for (std::size_t j = 0; j < spans.size() && splitAt == 0; ++j)
            if (const std::size_t add = paperSpanAddition(spline, spans, j, features, a, b, isFeature, worstSeen, splitAt))
                additions.push_back(add);
        if (splitAt != 0 && splitAt > a && splitAt < b) {
            ++m_path.stats.guaranteeBreaks;
            m_path.breakingPoints.push_back(m_p[splitAt]);
            work.push_back({splitAt, b});
            work.push_back({a, splitAt});
            return;
        }
        if (additions.empty()) {
            m_path.stats.maxDeviation = std::max(m_path.stats.maxDeviation, worstSeen);
            std::vector<Vec3> at;
            at.reserve(features.size());
            for (std::size_t k : features)
                at.push_back(m_p[k]);
            offerSpline(a, b, std::move(spline), std::move(at));
            return;
        }
        for (std::size_t k : additions)
            isFeature[k - a] = 1;
        features.insert(features.end(), additions.begin(), additions.end());
        std::sort(features.begin(), features.end());
        features.erase(std::unique(features.begin(), features.end()), features.end());
    }
}

std::vector<RunElement> RunFitter::run()
{
    const std::size_t n = m_p.size();
    if (n < 2)
        return {};
    m_s = cumulativeLength(m_p);
    m_kappa = discreteCurvature(m_p, m_s, m_opt.window());
    // Curvature below this bends a break-length chord by less than the tolerance (sagitta
    // κ L²/8): such extrema are noise, not shape.
    m_floor = 8.0 * m_tol / (m_machine.breakLength * m_machine.breakLength);
    // §3.1: breaking points by distance (both ends of a long segment) and by curvature.
    const BreakingPoints breaks = findBreakingPoints(m_p, m_s, m_kappa, m_machine, m_opt, m_path);
    const std::vector<char>& brk = breaks.point;
    const std::vector<char>& longSeg = breaks.longSegment;

    std::vector<Range> work;
    std::size_t a = 0;
    for (std::size_t k = 1; k < n; ++k) {
        if (!brk[k])
            continue;
        if (longSeg[a] && k == a + 1) {
            offerLine(a, k);
        } else {
            work.push_back({a, k});
            while (!work.empty() && !m_stopped) {
                const Range r = work.back();
                work.pop_back();
                fitRange(r.a, r.b, work);
            }
        }
        if (m_stopped || written() > m_budget) {
            m_stopped = true;
            return {};
        }
        a = k;
    }
    m_joiner.flushGroup();
    m_path.stats.breakingPoints = m_path.stats.distanceBreaks + m_path.stats.curvatureBreaks +
                                  m_path.stats.guaranteeBreaks;
    return m_joiner.take();
}

} // namespace

std::vector<RunElement> fitPolyline(const std::vector<Vec3>& points, const machine::MachineProfile& machine,
                                    const FitOptions& options, FittedPath& path)
{
    RunFitter fitter(points, machine, options, path);
    return fitter.run();
}

namespace {
// With a budget: empty and *stopped where the fit would take more than `budget` elements.
std::vector<RunElement> fitPolylineLive(const std::vector<Vec3>& points, const machine::MachineProfile& machine,
                                        const FitOptions& options, FittedPath& path, LivePublisher* live,
                                        std::size_t budget = static_cast<std::size_t>(-1),
                                        bool* stopped = nullptr)
{
    RunFitter fitter(points, machine, options, path, live, budget);
    std::vector<RunElement> out = fitter.run();
    if (stopped != nullptr)
        *stopped = fitter.stopped();
    return out;
}
// A point in the coordinates of the plane normal to axis `normal` (2: XY, 1: ZX, 0: YZ): its
// in-plane axes as X and Y, in the order G18 (Z, X) and G19 (Y, Z) take them, so that a
// clockwise arc there is the plane's G2; the normal as Z. A cyclic permutation: no mirror.
Vec3 toPlane(const Vec3& p, int normal)
{
    return normal == 2 ? p : normal == 1 ? Vec3(p.z(), p.x(), p.y()) : Vec3(p.y(), p.z(), p.x());
}
Vec3 fromPlane(const Vec3& q, int normal)
{
    return normal == 2 ? q : normal == 1 ? Vec3(q.y(), q.z(), q.x()) : Vec3(q.z(), q.x(), q.y());
}
std::uint8_t planeBit(int normal) { return normal == 2 ? 1 : normal == 1 ? 2 : 4; }

// One stretch of a run: splines, or for a stretch in one principal plane (`normal`, the axis
// normal to it: 2 at constant Z; −1: none) arcs and lines where they make fewer elements (each
// is one block in every dialect, as a span is at best) and their stops stay within
// FitOptions::arcStopBudget. Elements are appended with their point indices shifted by `offset`. `feed`:
// the run's programmed feed [mm/s], 0 for the machine's maximum.
void fitStretch(const std::vector<Vec3>& pts, std::size_t offset, int normal, double feed,
                const machine::MachineProfile& machine, const FitOptions& options, FittedPath& path, LivePublisher* live,
                std::vector<RunElement>& elems, std::vector<std::optional<ChainArc>>& arcOf)
{
    const FittedPath::Mark mark = path.mark();
    std::optional<ArcChainResult> ac;
    std::size_t arcStops = 0;
    double v = 0.0, a = 0.0, length = 0.0;
    auto affordable = [&](std::size_t extraStops) {
        return static_cast<double>(extraStops) * v / a <= options.arcStopBudget * length / v;
    };
    if (normal >= 0 && pts.size() >= 3) {
        std::vector<Vec3> inPlane;
        if (normal != 2)
            for (const Vec3& p : pts)
                inPlane.push_back(toPlane(p, normal));
        ac = fitArcChain(normal != 2 ? inPlane : pts, 0, pts.size() - 1, options.tolerance);
        for (std::size_t k = 1; k < ac->elements.size(); ++k)
            arcStops += !ac->elements[k].tangentToPrevious;
        v = feed > 0.0 ? std::min(feed, machine.maxFeed) : machine.maxFeed;
        const Vec3 acc = toPlane(machine.acceleration, normal);
        a = std::min(acc.x(), acc.y());
        for (std::size_t k = 1; k < pts.size(); ++k)
            length += (pts[k] - pts[k - 1]).norm();
    }
    // Where the arcs' stops are affordable even if the splines had none, the arcs win as soon
    // as the splines need more elements than they: the spline fit stops there.
    // Where the dialect has no spline block (grbl, printers) a spline costs the G1 blocks it
    // stands for: the arcs win where they are fewer than the stretch's segments.
    const std::size_t budget = ac && affordable(arcStops) && options.splineBlocks ? ac->elements.size()
                                                                                   : static_cast<std::size_t>(-1);
    bool overBudget = false;
    std::vector<RunElement> fitted = fitPolylineLive(pts, machine, options, path, live, budget, &overBudget);
    if (ac) {
        std::size_t splineCost = options.splineBlocks ? 0 : pts.size() - 1;
        for (const RunElement& el : fitted)
            if (options.splineBlocks)
                splineCost += el.spline ? path.splines[static_cast<std::size_t>(el.splineIndex)].spanCount() : 1;
        const std::size_t splineStops = path.stats.c0Joins() - mark.stats.c0Joins();
        const std::size_t extraStops = arcStops > splineStops ? arcStops - splineStops : 0;
        if (overBudget || (ac->elements.size() < splineCost && affordable(extraStops))) {
            path.rollBack(mark);
            FitStats& st = path.stats;
            ++st.arcRuns;
            st.maxDeviation = std::max(st.maxDeviation, ac->maxDeviation);
            for (std::size_t k = 0; k < ac->elements.size(); ++k) {
                const ChainArc& ce = ac->elements[k];
                RunElement el;
                el.first = ce.first + offset;
                el.last = ce.last + offset;
                elems.push_back(el);
                ChainArc shifted = ce;
                shifted.first += offset;
                shifted.last += offset;
                shifted.center = fromPlane(ce.center, normal);
                shifted.normal = normal;
                arcOf.push_back(shifted);
                if (ce.line)
                    ++st.lines;
                else
                    ++st.arcs;
                // Arcs are not blended: the planner stops where the direction turns.
                if (k > 0)
                    ++(ce.tangentToPrevious ? st.c1Joins : st.c0ArcCorners);
            }
            return;
        }
    }
    for (RunElement el : fitted) {
        el.first += offset;
        el.last += offset;
        elems.push_back(el);
        arcOf.emplace_back();
    }
}

} // namespace

// A run, as splines; or, with arcs on and a 2.5D run (every segment at constant Z or along Z
// only, as engraving and contour programs are; or the same in the ZX or YZ plane, as the
// passes of a raster finishing program at constant Y or X and their step-overs are), stretch
// by stretch, so that each stretch in the plane can become arcs. The joins between stretches
// are plunges, retracts or step-overs meeting a cut, where the tool stops anyway (the plunge
// rule of the joiner, counted the same way).
void fitRun(const std::vector<Vec3>& pts, double feed, const machine::MachineProfile& machine,
            const FitOptions& options, FittedPath& path, LivePublisher* live, std::vector<RunElement>& elems,
            std::vector<std::optional<ChainArc>>& arcOf)
{
    const std::size_t n = pts.size();
    // The axis normal to the run's plane: Z where every segment is at constant Z or along Z;
    // else Y or X where most of the run's length lies at constant Y or X (raster passes, their
    // step-overs and links between them, which are fitted by splines).
    int normal = -1;
    for (int axis : {2, 1, 0}) {
        if (!options.arcs || n < 3 || !(options.arcPlanes & planeBit(axis)))
            continue;
        bool planar = true;
        double inPlane = 0.0, total = 0.0;
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const Vec3 d = toPlane(pts[k + 1] - pts[k], axis);
            const bool flat = std::abs(d.z()) <= util::kSamePointMm;
            planar = planar && (flat || std::hypot(d.x(), d.y()) <= util::kSamePointMm);
            total += d.norm();
            inPlane += flat ? d.norm() : 0.0;
        }
        if (planar || (axis != 2 && inPlane > 0.5 * total)) {
            normal = axis;
            break;
        }
    }
    auto flatSeg = [&](std::size_t k) {
        return std::abs(pts[k + 1][normal] - pts[k][normal]) <= util::kSamePointMm;
    };
    const bool twoAndAHalf = normal >= 0;
    auto whole = [&] {
        elems = fitPolylineLive(pts, machine, options, path, live);
        arcOf.assign(elems.size(), std::nullopt);
    };
    if (!twoAndAHalf)
        return whole();
    const FittedPath::Mark mark = path.mark();
    std::vector<Vec3> sub;
    for (std::size_t s = 0; s + 1 < n;) {
        const bool flat = flatSeg(s);
        std::size_t e = s + 1;
        while (e + 1 < n && flatSeg(e) == flat)
            ++e;
        if (s > 0)
            ++path.stats.c0Plunges;
        sub.assign(pts.begin() + static_cast<std::ptrdiff_t>(s), pts.begin() + static_cast<std::ptrdiff_t>(e) + 1);
        fitStretch(sub, s, flat ? normal : -1, feed, machine, options, path, live, elems, arcOf);
        s = e;
    }
    if (path.stats.arcRuns == mark.stats.arcRuns) {
        // No stretch kept arcs: the run as one, as without arcs (the stretch-wise splines can
        // differ slightly where the plunge rule would not have cut the run).
        path.rollBack(mark);
        whole();
    }
}

} // namespace sp::fitting
