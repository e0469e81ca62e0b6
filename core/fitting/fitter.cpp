#include "core/fitting/fitter.h"

#include "core/fitting/arc_chain.h"
#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/corner_blend.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/geometry/douglas_peucker.h"
#include "core/fitting/feature_points.h"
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

/// Passes statistics on to a live sink with the spline count never going down: joining a run's
/// elements (joinElements) takes back splines already counted while the run was fitted.
class LivePublisher {
public:
    explicit LivePublisher(const FitStatsSink* sink) : m_sink(sink) {}
    void operator()(const FitStats& stats)
    {
        if (m_sink == nullptr || !*m_sink || stats.splines < m_last)
            return;
        m_last = stats.splines;
        (*m_sink)(stats);
    }

private:
    const FitStatsSink* m_sink;
    std::size_t m_last = 0;
};

/// Fits the points of one run; see fitPolyline().
class RunFitter {
public:
    /// `budget`: the caller only wants a fit of at most this many elements (pieces and
    /// lines); the fit stops once it is known to need more, and stopped() says so.
    RunFitter(const std::vector<Vec3>& points, const FitOptions& options, FittedPath& path,
              LivePublisher* live = nullptr, std::size_t budget = static_cast<std::size_t>(-1))
        : m_p(points), m_opt(options), m_path(path), m_tol(options.tolerance), m_live(live),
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
    // Elements arrive in path order (offerLine, offerSpline) and are joined as they come: a
    // line that fits one chord with the line before extends it; an element that meets the one
    // before tangentially, or after a corner blend (corner_blend.h), continues its spline. What
    // cannot be joined ends the group, which is then written (writeLine, writeSpline). Every
    // written spline and line therefore starts and ends at a point of the polyline (a stop, or
    // the run's ends), which is what export fallbacks rely on.
    // Spans either side of a corner that a blend's check may count as covering the polyline.
    static constexpr std::size_t kNeighbourSpans = 3;
    struct Group {
        bool open = false;
        std::size_t first = 0, last = 0;
        bool joined = false;  // false: one element as offered (below); true: spans + tail
        bool line = false;
        bool tailLine = false; // the tail's element is a line
        QuadraticBSpline spline;
        std::vector<Vec3> features;
        std::optional<TangentChainBuilder> chain; // the final spans so far
        std::vector<QuadraticBezier> recent;      // the last kNeighbourSpans of them
        QuadraticBezier tail{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}; // kept over [tailFrom, 1]
        double tailFrom = 0.0;
        std::size_t tailFirst = 0; // first polyline point of the tail's element
        std::vector<std::uint32_t> blendSpans; // in the chain, SplineInfo::blendSpans
    };
    void offerLine(std::size_t a, std::size_t b);
    void offerSpline(std::size_t a, std::size_t b, QuadraticBSpline spline,
                     std::vector<Vec3> featurePositions);
    void offer(std::size_t a, std::size_t b, std::vector<QuadraticBezier> spans, bool line,
               QuadraticBSpline spline, std::vector<Vec3> featurePositions);
    void flushGroup();
    // A line along the tool axis only (a plunge or a retract) meeting a cut in a plane of
    // constant Z: an exact stop there, not a blend. That is where the tool engages the material,
    // and it keeps each contour level in its own plane (LinuxCNC's G5.1 is XY only). A vertical
    // stretch of a 3D surface path between slopes is blended as any join.
    bool isPlunge(std::size_t a, std::size_t b) const
    {
        const Vec3 d = m_p[b] - m_p[a];
        return std::abs(d.x()) <= util::kSamePointMm && std::abs(d.y()) <= util::kSamePointMm;
    }
    static bool flatInZ(const QuadraticBezier& q)
    {
        return std::abs(q.p1.z() - q.p0.z()) <= util::kSamePointMm &&
               std::abs(q.p2.z() - q.p0.z()) <= util::kSamePointMm;
    }
    // Whether the join at point a, between the group's tail and the offered element a … b whose
    // first span is b0, is a plunge or retract meeting a flat cut.
    bool plungeJoin(std::size_t a, std::size_t b, bool line, const QuadraticBezier& b0) const
    {
        const Group& g = m_group;
        return (line && isPlunge(a, b) && flatInZ(g.tail)) ||
               (g.tailLine && isPlunge(g.tailFirst, a) && flatInZ(b0));
    }
    void append(const QuadraticBezier& q)
    {
        Group& g = m_group;
        if (g.chain)
            g.chain->add(q);
        else
            g.chain.emplace(q);
        if (g.recent.size() == kNeighbourSpans)
            g.recent.erase(g.recent.begin());
        g.recent.push_back(q);
    }
    void publishLive();
    // Publishes about every 1% of the run's points (point index `at` reached).
    void publishLiveAt(std::size_t at)
    {
        if (m_live == nullptr || at < m_nextLive)
            return;
        m_nextLive = at + std::max<std::size_t>(1, m_p.size() / 100);
        publishLive();
    }
    void writeSpline(std::size_t a, std::size_t b, QuadraticBSpline spline,
                     const std::vector<Vec3>& featurePositions, std::size_t pieces,
                     std::vector<std::uint32_t> blendSpans = {})
    {
        const std::size_t features = featurePositions.size();
        ++m_path.stats.splines;
        m_path.stats.pieces += pieces;
        m_path.stats.featurePoints += features;
        m_path.featurePoints.insert(m_path.featurePoints.end(), featurePositions.begin(),
                                    featurePositions.end());
        m_out.push_back({true, a, b, static_cast<std::int32_t>(m_path.splines.size())});
        m_path.splines.push_back(std::move(spline));
        m_path.splineInfo.push_back({static_cast<std::uint32_t>(features), std::move(blendSpans)});
    }
    bool chordFits(std::size_t a, std::size_t b) const;
    bool absorbableTurn(std::size_t a, std::size_t k, std::size_t b) const;
    std::vector<std::size_t> initialFeatures(std::size_t a, std::size_t b) const;
    void writeLine(std::size_t a, std::size_t b)
    {
        m_out.push_back({false, a, b, -1});
        ++m_path.stats.lines;
    }

    const std::vector<Vec3>& m_p;
    const FitOptions& m_opt;
    FittedPath& m_path;
    const double m_tol;
    LivePublisher* m_live;
    const std::size_t m_budget;
    const std::size_t m_pieces0, m_lines0; // the path's counts before this run
    bool m_stopped = false;
    // Elements written so far: a lower bound of what the fit will cost.
    std::size_t written() const { return m_path.stats.pieces - m_pieces0 + m_path.stats.lines - m_lines0; }
    std::vector<double> m_s;
    std::vector<double> m_kappa;
    std::vector<RunElement> m_out;
    double m_floor = 0.0;
    Group m_group;
    std::size_t m_nextLive = 0;
};

bool RunFitter::chordFits(std::size_t a, std::size_t b) const
{
    // Every vertex within tol of the chord puts the whole polyline inside the chord's capsule
    // (it is convex), and the polyline's projection covers the chord, so this one-sided test
    // is two-sided.
    for (std::size_t k = a + 1; k < b; ++k)
        if (geometry::distanceToSegment(m_p[k], m_p[a], m_p[b]) > m_tol)
            return false;
    return true;
}

bool RunFitter::absorbableTurn(std::size_t a, std::size_t k, std::size_t b) const
{
    // §3.1 breaks where κ > κmax so that a corner stays a corner. Where the polyline is coarser
    // than the curvature window, κ is the curvature of the circle through a vertex and its
    // neighbours, and on a tight but smooth curve every vertex exceeds κmax: breaking at each
    // one turns the curve into lines and a blend per vertex, more elements than it had
    // segments. A turn θ between legs of length l1, l2 is no corner when a tangent curve
    // crossing the vertex at d = min(l1, l2)/2 from it stays within half the tolerance: its
    // quadratic (control point at the vertex) passes d·sin(θ/2)/2 from the vertex. Such a turn
    // is left to the spline chain, which fits the curve through it; the planner slows there
    // along the velocity limit curve, as the break would have made it.
    const Vec3 u = m_p[k] - m_p[a], v = m_p[b] - m_p[k];
    const double l1 = u.norm(), l2 = v.norm();
    if (!(l1 > 0.0) || !(l2 > 0.0))
        return false;
    const double c = std::clamp(u.dot(v) / (l1 * l2), -1.0, 1.0);
    const double sinHalf = std::sqrt(0.5 * (1.0 - c));
    return 0.5 * std::min(l1, l2) * sinHalf / 2.0 <= m_tol;
}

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

void RunFitter::offerLine(std::size_t a, std::size_t b)
{
    // Neighbouring lines whose union still lies within the tolerance of one chord become one
    // line (breaking points are where the fit may bend, not where it must). Bounded in points
    // per merged line so that a long collinear chain stays linear in cost.
    constexpr std::size_t kMaxMergedPoints = 4096;
    Group& g = m_group;
    if (g.open && !g.joined && g.line && g.last == a && b - g.first <= kMaxMergedPoints &&
        chordFits(g.first, b)) {
        g.last = b;
        return;
    }
    offer(a, b, {{m_p[a], 0.5 * (m_p[a] + m_p[b]), m_p[b]}}, true, {}, {});
}

void RunFitter::offerSpline(std::size_t a, std::size_t b, QuadraticBSpline spline,
                            std::vector<Vec3> featurePositions)
{
    std::vector<QuadraticBezier> spans = spline.toBezier();
    offer(a, b, std::move(spans), false, std::move(spline), std::move(featurePositions));
}

void RunFitter::offer(std::size_t a, std::size_t b, std::vector<QuadraticBezier> spans, bool line,
                      QuadraticBSpline spline, std::vector<Vec3> featurePositions)
{
    Group& g = m_group;
    // A group of one element as offered: its spans, the last as the tail. They go into the
    // group's chain only if the new element joins.
    std::vector<QuadraticBezier> own;
    if (g.open && g.line && !g.joined) {
        const std::size_t f = g.first, l = g.last;
        g.tail = {m_p[f], 0.5 * (m_p[f] + m_p[l]), m_p[l]};
    } else if (g.open && !g.joined) {
        own = g.spline.toBezier();
        g.tail = own.back();
        own.pop_back();
    }
    bool joins = false;
    double bStart = 0.0;
    std::vector<QuadraticBezier> blend;
    if (g.open) {
        if (!g.joined)
            g.tailFirst = g.first, g.tailFrom = 0.0, g.tailLine = g.line;
        const QuadraticBezier& b0 = spans.front();
        if (joinsTangentially(g.tail, b0)) {
            joins = true;
            ++m_path.stats.c1Joins;
        }
        const bool plunge = !joins && plungeJoin(a, b, line, b0);
        if (!joins && m_opt.cornerBlend && !plunge) {
            CornerSite site;
            site.points = &m_p;
            site.corner = a;
            site.first = g.tailFirst;
            site.last = b;
            site.a = g.tail;
            site.aStart = g.tailFrom;
            if (g.joined)
                site.aOthers = g.recent;
            else
                site.aOthers.assign(own.end() - static_cast<std::ptrdiff_t>(std::min(own.size(), kNeighbourSpans)),
                                    own.end());
            site.b = b0;
            const std::size_t nb = spans.size();
            site.bKeep = nb == 1 ? 1.0 - kMaxTrim : 1.0;
            // Not the element's last span: the next blend may trim that one.
            for (std::size_t k = 1; k + 1 < nb && k <= kNeighbourSpans; ++k)
                site.bOthers.push_back(spans[k]);
            if (const auto cb = blendCorner(site, m_opt.blendTolerance())) {
                joins = true;
                ++m_path.stats.blendedCorners;
                m_path.stats.maxDeviation = std::max(m_path.stats.maxDeviation, cb->deviation);
                g.tail = g.tail.piece(g.tailFrom, cb->aEnd);
                g.tailFrom = 0.0;
                blend = cb->spans;
                bStart = cb->bStart;
            }
        }
        if (!joins) {
            FitStats& st = m_path.stats;
            if (!m_opt.cornerBlend)
                ++st.c0Unblended;
            else if (plunge)
                ++st.c0Plunges;
            else if (joinAngle(g.tail, b0) > kMaxBlendTurn)
                ++st.c0Reversals;
            else
                ++st.c0NoBlend;
        }
    }
    if (joins) {
        for (const QuadraticBezier& q : own)
            append(q);
        append(g.tailFrom > 0.0 ? g.tail.piece(g.tailFrom, 1.0) : g.tail);
        for (const QuadraticBezier& q : blend) {
            g.blendSpans.push_back(static_cast<std::uint32_t>(g.chain ? g.chain->spans() : 0));
            append(q);
        }
        g.joined = true;
        g.last = b;
        g.tailFirst = a;
        g.tailLine = line;
        g.tail = spans.back();
        g.tailFrom = spans.size() == 1 ? bStart : 0.0;
        if (spans.size() > 1) {
            append(bStart > 0.0 ? spans.front().piece(bStart, 1.0) : spans.front());
            for (std::size_t k = 1; k + 1 < spans.size(); ++k)
                append(spans[k]);
        }
        publishLiveAt(b);
        return;
    }
    if (g.open)
        flushGroup();
    g = Group{};
    g.open = true;
    g.first = a;
    g.last = b;
    g.line = line;
    g.spline = std::move(spline);
    g.features = std::move(featurePositions);
}

void RunFitter::flushGroup()
{
    Group& g = m_group;
    if (!g.open)
        return;
    if (!g.joined && g.line) {
        writeLine(g.first, g.last);
    } else {
        QuadraticBSpline spline;
        std::vector<Vec3> features;
        if (g.joined) {
            append(g.tailFrom > 0.0 ? g.tail.piece(g.tailFrom, 1.0) : g.tail);
            spline = g.chain->finish();
        } else {
            spline = std::move(g.spline);
            features = std::move(g.features);
        }
        if (features.empty()) {
            // The points the spline passes through: its span ends.
            const std::size_t n = spline.controlPoints.size();
            features.reserve(spline.spanCount() + 1);
            for (std::size_t i = 2; i < n; ++i)
                if (spline.knots[i + 1] > spline.knots[i])
                    features.push_back(spline.knotSpan(i).p0);
            features.push_back(spline.controlPoints.back());
        }
        const std::size_t pieces = spline.spanCount();
        writeSpline(g.first, g.last, std::move(spline), features, pieces, std::move(g.blendSpans));
    }
    const std::size_t at = g.last;
    g = Group{};
    publishLiveAt(at);
}

void RunFitter::publishLive()
{
    if (m_live == nullptr)
        return;
    // What is written so far, with the open group counted as the spline it will become.
    FitStats s = m_path.stats;
    const Group& g = m_group;
    if (g.open && g.joined) {
        ++s.splines;
        s.pieces += (g.chain ? g.chain->spans() : 0) + 1;
    }
    (*m_live)(s);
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
    m_floor = 8.0 * m_tol / (m_opt.breakLength * m_opt.breakLength);
    const double kappaMax = m_opt.kappaMax();

    // §3.1: breaking points by distance (both ends of a long segment) and by curvature.
    std::vector<char> brk(n, 0);
    brk[0] = brk[n - 1] = 1;
    std::vector<char> longSeg(n, 0);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (m_s[k + 1] - m_s[k] > m_opt.breakLength) {
            longSeg[k] = 1;
            for (std::size_t e : {k, k + 1})
                if (!brk[e]) {
                    brk[e] = 1;
                    ++m_path.stats.distanceBreaks;
                    m_path.breakingPoints.push_back(m_p[e]);
                }
        }
    }
    // Algorithm 2, step 2: the curvature extrema are the initial feature points, and those
    // above κmax are breaking points. "Extremum" is read within the estimator's window: only
    // the largest value within one window on each side breaks (the first of equal values), so
    // one corner is one breaking point however finely it is sampled.
    const double window = m_opt.window();
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        while (m_s[k] - m_s[lo] > window)
            ++lo;
        if (hi < k)
            hi = k;
        while (hi + 1 < n && m_s[hi + 1] - m_s[k] <= window)
            ++hi;
        if (brk[k] || !(m_kappa[k] > kappaMax))
            continue;
        if (absorbableTurn(lo > 0 ? lo - 1 : 0, k, std::min(hi + 1, n - 1)))
            continue;
        bool extremum = true;
        for (std::size_t j = lo; j <= hi && extremum; ++j)
            if (j != k && (m_kappa[j] > m_kappa[k] || (m_kappa[j] == m_kappa[k] && j < k)))
                extremum = false;
        if (extremum) {
            brk[k] = 1;
            ++m_path.stats.curvatureBreaks;
            m_path.breakingPoints.push_back(m_p[k]);
        }
    }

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
    flushGroup();
    m_path.stats.breakingPoints = m_path.stats.distanceBreaks + m_path.stats.curvatureBreaks +
                                  m_path.stats.guaranteeBreaks;
    return std::move(m_out);
}

} // namespace

std::vector<RunElement> fitPolyline(const std::vector<Vec3>& points, const FitOptions& options,
                                    FittedPath& path)
{
    RunFitter fitter(points, options, path);
    return fitter.run();
}

namespace {
// With a budget: empty and *stopped where the fit would take more than `budget` elements.
std::vector<RunElement> fitPolylineLive(const std::vector<Vec3>& points, const FitOptions& options,
                                        FittedPath& path, LivePublisher* live,
                                        std::size_t budget = static_cast<std::size_t>(-1),
                                        bool* stopped = nullptr)
{
    RunFitter fitter(points, options, path, live, budget);
    std::vector<RunElement> out = fitter.run();
    if (stopped != nullptr)
        *stopped = fitter.stopped();
    return out;
}
} // namespace

namespace {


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
                const FitOptions& options, FittedPath& path, LivePublisher* live,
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
        v = feed > 0.0 ? std::min(feed, options.maxFeed) : options.maxFeed;
        const Vec3 acc = toPlane(options.acceleration, normal);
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
    std::vector<RunElement> fitted = fitPolylineLive(pts, options, path, live, budget, &overBudget);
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

// A run, as splines; or, with arcs on and a 2.5D run (every segment at constant Z or along Z
// only, as engraving and contour programs are; or the same in the ZX or YZ plane, as the
// passes of a raster finishing program at constant Y or X and their step-overs are), stretch
// by stretch, so that each stretch in the plane can become arcs. The joins between stretches
// are plunges, retracts or step-overs meeting a cut, where the tool stops anyway (the plunge
// rule of the joiner, counted the same way).
void fitRun(const std::vector<Vec3>& pts, double feed, const FitOptions& options, FittedPath& path,
            LivePublisher* live, std::vector<RunElement>& elems,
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
        elems = fitPolylineLive(pts, options, path, live);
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
        fitStretch(sub, s, flat ? normal : -1, feed, options, path, live, elems, arcOf);
        s = e;
    }
    if (path.stats.arcRuns == mark.stats.arcRuns) {
        // No stretch kept arcs: the run as one, as without arcs (the stretch-wise splines can
        // differ slightly where the plunge rule would not have cut the run).
        path.rollBack(mark);
        whole();
    }
}

// A motion that is not fitted, as its own segment: a spline read from the program, an arc, a
// rapid, a G1 that carries other words. A G1 or rapid of no length adds nothing.
void addUnfitted(const gcode::Program& program, std::size_t i, FittedPath& path)
{
    using gcode::MotionType;
    const gcode::Motion& m = program.motions[i];
    const Vec3& start = program.motionStart(i);
    const bool arc = m.type == MotionType::ArcCW || m.type == MotionType::ArcCCW;
    const bool spline = m.type == MotionType::Quadratic || m.type == MotionType::Nurbs;
    if (!spline && !arc && !((m.end - start).norm() > util::kSamePointMm))
        return;
    PathSegment seg;
    seg.start = start;
    seg.end = m.end;
    seg.feed = m.feed;
    seg.firstMotion = seg.lastMotion = static_cast<std::uint32_t>(i);
    seg.firstLine = seg.lastLine = program.motionLine(i);
    if (spline) {
        // A spline read back from a spline program: carried over as it is.
        seg.type = SegmentType::BSpline;
        seg.spline = static_cast<std::int32_t>(path.splines.size());
        path.splines.push_back(program.splines[static_cast<std::size_t>(m.arc)]);
        path.splineInfo.push_back({0, {}});
    } else if (arc) {
        seg.type = SegmentType::Arc;
        seg.arc = static_cast<std::int32_t>(path.arcs.size());
        path.arcs.push_back(program.arcs[static_cast<std::size_t>(m.arc)]);
        seg.clockwise = m.type == MotionType::ArcCW;
    } else {
        seg.rapid = m.type == MotionType::Rapid;
        if (m.type == MotionType::Linear) {
            ++path.stats.unfittedG01;
            ++path.stats.lines;
            ++path.stats.douglasPeuckerSegments;
        }
    }
    path.segments.push_back(seg);
}

// The segments of a fitted run of motions i … j: its points `pts` (ptMotion: the motion
// ending at each) became `elems`, some of them arcs.
void addRunSegments(const gcode::Program& program, std::size_t i, std::size_t j, const std::vector<Vec3>& pts,
                    const std::vector<std::uint32_t>& ptMotion, const std::vector<RunElement>& elems,
                    const std::vector<std::optional<ChainArc>>& arcOf, FittedPath& path)
{
    const double feed = program.motions[i].feed;
    for (std::size_t e = 0; e < elems.size(); ++e) {
        const RunElement& el = elems[e];
        PathSegment seg;
        seg.type = el.spline ? SegmentType::BSpline : SegmentType::Line;
        seg.spline = el.splineIndex;
        if (arcOf[e] && !arcOf[e]->line) {
            seg.type = SegmentType::Arc;
            seg.clockwise = arcOf[e]->clockwise;
            seg.arc = static_cast<std::int32_t>(path.arcs.size());
            gcode::ArcData ad;
            ad.center = arcOf[e]->center;
            ad.plane = arcOf[e]->normal == 2   ? gcode::Plane::XY
                       : arcOf[e]->normal == 1 ? gcode::Plane::ZX
                                               : gcode::Plane::YZ;
            path.arcs.push_back(ad);
        }
        seg.start = pts[el.first];
        seg.end = pts[el.last];
        seg.feed = feed;
        // Motions: from the one after the element's first point (the run's first for the first
        // element) to the one ending at its last point (the run's last for the last element, so
        // trailing zero-length moves are covered too).
        seg.firstMotion = e == 0 ? static_cast<std::uint32_t>(i) : ptMotion[el.first] + 1;
        seg.lastMotion = e + 1 == elems.size() ? static_cast<std::uint32_t>(j) : ptMotion[el.last];
        seg.firstLine = program.motionLine(seg.firstMotion);
        seg.lastLine = program.motionLine(seg.lastMotion);
        seg.run = static_cast<std::int32_t>(path.stats.runs - 1);
        path.segments.push_back(seg);
    }
}

// Which motions make a G1 run (paper §3.1's groups before breaking).
struct RunRules {
    const gcode::Program& program;
    const FitOptions& options;

    // The filament a printer's G1 extrudes per mm of its motion, 0 for a move without E, −1 for
    // one that extrudes nothing forward or moves nowhere.
    double extrusionRatio(std::size_t mi) const
    {
        const gcode::Extrusion* x = program.extrusionOf(mi);
        if (x == nullptr)
            return 0.0;
        const double length = (program.motions[mi].end - program.motionStart(mi)).norm();
        return length > util::kSamePointMm && x->delta > 0.0 ? x->delta / length : -1.0;
    }
    // A plain G1 on known axes; with FitOptions::extrusion also one whose only extra word is E.
    bool fittable(std::size_t mi) const
    {
        const gcode::Motion& m = program.motions[mi];
        if (m.type != gcode::MotionType::Linear || !program.onKnownAxes(mi))
            return false;
        if (!(program.blocks[m.block].flags & gcode::kExtraWords))
            return true;
        const gcode::Extrusion* x = program.extrusionOf(mi);
        return options.extrusion && x != nullptr && x->onlyE && extrusionRatio(mi) > 0.0;
    }
    // Whether motions mi and mi+1 may share a run: same feed, and no block other than blank
    // lines between them (a comment or a modal line ends the run, so that export keeps it).
    bool continues(std::size_t mi) const
    {
        const gcode::Motion& m0 = program.motions[mi];
        const gcode::Motion& m1 = program.motions[mi + 1];
        if (std::abs(m0.feed - m1.feed) > util::kRelativeEps * std::max(m0.feed, m1.feed))
            return false;
        // (O-word statements are not written: they do not end a run either.)
        for (std::uint32_t b = m0.block + 1; b < m1.block; ++b)
            if (program.blocks[b].kind != gcode::BlockKind::Empty && program.blocks[b].kind != gcode::BlockKind::Control)
                return false;
        return m1.block != m0.block;
    }
    // Whether motion k extrudes as the run from motion i does: both not at all, or at the same
    // rate per mm (FitOptions::kExtrusionRatioSpread), in the same E mode.
    bool extrudesAlike(std::size_t i, std::size_t k) const
    {
        const double r0 = extrusionRatio(i), r1 = extrusionRatio(k);
        if (r0 == 0.0 || r1 == 0.0)
            return r0 == r1;
        return program.extrusionOf(i)->relative == program.extrusionOf(k)->relative &&
               std::abs(r1 - r0) <= FitOptions::kExtrusionRatioSpread * r0;
    }
};

} // namespace

util::Expected<FittedPath> fitProgram(const gcode::Program& program, const FitOptions& options,
                                      const util::ProgressSink* progress,
                                      const util::CancelToken* cancel, const FitStatsSink* liveStats)
{
    if (const std::string problems = options.validate(); !problems.empty())
        return util::makeError(util::ErrorCode::InvalidOptions, problems);

    using gcode::BlockKind;
    using gcode::MotionType;
    FittedPath path;
    const auto& motions = program.motions;
    const std::size_t nm = motions.size();
    util::ProgressThrottle throttle(progress, "fit");
    LivePublisher publish(liveStats);

    const RunRules rules{program, options};
    std::vector<Vec3> pts;
    std::vector<std::uint32_t> ptMotion; // motion whose end is the point
    if (options.douglasPeuckerBaseline)
        path.polylineStart.push_back(0); // run r's polyline ends where run r + 1's begins
    std::size_t i = 0;
    std::size_t nextLive = 0;
    while (i < nm) {
        if (cancel != nullptr && cancel->cancelled())
            return util::makeError(util::ErrorCode::Cancelled, "fitting cancelled");
        throttle.report(static_cast<double>(i) / static_cast<double>(nm));
        if (i >= nextLive) {
            publish(path.stats);
            nextLive = i + std::max<std::size_t>(1, nm / 100);
        }
        if (!rules.fittable(i)) {
            addUnfitted(program, i, path);
            ++i;
            continue;
        }
        const gcode::Motion& m = motions[i];
        const Vec3& start = program.motionStart(i);
        // A G1 run: i … j.
        std::size_t j = i;
        while (j + 1 < nm && rules.fittable(j + 1) && rules.continues(j) && rules.extrudesAlike(i, j + 1))
            ++j;
        pts.clear();
        ptMotion.clear();
        pts.reserve(j - i + 2); // a run can be the whole program: no doubling copies
        ptMotion.reserve(j - i + 2);
        pts.push_back(start);
        ptMotion.push_back(static_cast<std::uint32_t>(i)); // the run's start
        for (std::size_t k = i; k <= j; ++k) {
            if ((motions[k].end - pts.back()).norm() > util::kSamePointMm) {
                pts.push_back(motions[k].end);
                ptMotion.push_back(static_cast<std::uint32_t>(k));
            }
        }
        ++path.stats.runs;
        if (options.douglasPeuckerBaseline) {
            if (pts.size() >= 2) {
                const std::vector<std::size_t> keep = geometry::douglasPeucker(pts, options.tolerance);
                path.stats.douglasPeuckerSegments += keep.size() - 1;
                path.polylineKeep.insert(path.polylineKeep.end(), keep.begin(), keep.end());
            }
            path.polylineStart.push_back(path.polylineKeep.size());
        }
        if (pts.size() >= 2) {
            path.stats.points += pts.size();
            std::vector<RunElement> elems;
            std::vector<std::optional<ChainArc>> arcOf;
            fitRun(pts, m.feed, options, path, &publish, elems, arcOf);
            addRunSegments(program, i, j, pts, ptMotion, elems, arcOf, path);
        }
        i = j + 1;
    }
    throttle.report(1.0);
    return path;
}

} // namespace sp::fitting
