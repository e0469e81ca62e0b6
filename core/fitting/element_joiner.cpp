#include "core/fitting/element_joiner.h"

#include "core/fitting/corner_blend.h"
#include "core/fitting/deviation.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>

namespace sp::fitting {

bool chordFits(const std::vector<Vec3>& points, std::size_t a, std::size_t b, double tolerance)
{
    // Every vertex within tol of the chord puts the whole polyline inside the chord's capsule
    // (it is convex), and the polyline's projection covers the chord, so this one-sided test
    // is two-sided.
    for (std::size_t k = a + 1; k < b; ++k)
        if (geometry::distanceToSegment(points[k], points[a], points[b]) > tolerance)
            return false;
    return true;
}

bool ElementJoiner::isPlunge(std::size_t a, std::size_t b) const
{
    const Vec3 d = m_p[b] - m_p[a];
    return std::abs(d.x()) <= util::kSamePointMm && std::abs(d.y()) <= util::kSamePointMm;
}

bool ElementJoiner::flatInZ(const QuadraticBezier& q)
{
    return std::abs(q.p1.z() - q.p0.z()) <= util::kSamePointMm && std::abs(q.p2.z() - q.p0.z()) <= util::kSamePointMm;
}

void ElementJoiner::append(const QuadraticBezier& q)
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

void ElementJoiner::writeSpline(std::size_t a, std::size_t b, QuadraticBSpline spline,
                                const std::vector<Vec3>& featurePositions, std::size_t pieces,
                                std::vector<std::uint32_t> blendSpans)
{
    const std::size_t features = featurePositions.size();
    ++m_path.stats.splines;
    m_path.stats.pieces += pieces;
    m_path.stats.featurePoints += features;
    m_path.featurePoints.insert(m_path.featurePoints.end(), featurePositions.begin(), featurePositions.end());
    m_out.push_back({true, a, b, static_cast<std::int32_t>(m_path.splines.size())});
    m_path.splines.push_back(std::move(spline));
    m_path.splineInfo.push_back({static_cast<std::uint32_t>(features), std::move(blendSpans)});
}

bool ElementJoiner::blendJoin(std::size_t a, std::size_t b, const std::vector<QuadraticBezier>& spans,
                              const std::vector<QuadraticBezier>& own, std::vector<QuadraticBezier>& blend,
                              double& bStart)
{
    Group& g = m_group;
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
    site.b = spans.front();
    const std::size_t nb = spans.size();
    site.bKeep = nb == 1 ? 1.0 - kMaxTrim : 1.0;
    // Not the element's last span: the next blend may trim that one.
    for (std::size_t k = 1; k + 1 < nb && k <= kNeighbourSpans; ++k)
        site.bOthers.push_back(spans[k]);
    const auto cb = blendCorner(site, m_opt.blendTolerance());
    if (!cb)
        return false;
    ++m_path.stats.blendedCorners;
    m_path.stats.maxDeviation = std::max(m_path.stats.maxDeviation, cb->deviation);
    g.tail = g.tail.piece(g.tailFrom, cb->aEnd);
    g.tailFrom = 0.0;
    blend = cb->spans;
    bStart = cb->bStart;
    return true;
}

void ElementJoiner::offerLine(std::size_t a, std::size_t b)
{
    // Neighbouring lines whose union still lies within the tolerance of one chord become one
    // line (breaking points are where the fit may bend, not where it must). Bounded in points
    // per merged line so that a long collinear chain stays linear in cost.
    constexpr std::size_t kMaxMergedPoints = 4096;
    Group& g = m_group;
    if (g.open && !g.joined && g.line && g.last == a && b - g.first <= kMaxMergedPoints &&
        chordFits(m_p, g.first, b, m_tol)) {
        g.last = b;
        return;
    }
    offer(a, b, {{m_p[a], 0.5 * (m_p[a] + m_p[b]), m_p[b]}}, true, {}, {});
}

void ElementJoiner::offerSpline(std::size_t a, std::size_t b, QuadraticBSpline spline,
                            std::vector<Vec3> featurePositions)
{
    std::vector<QuadraticBezier> spans = spline.toBezier();
    offer(a, b, std::move(spans), false, std::move(spline), std::move(featurePositions));
}

void ElementJoiner::offer(std::size_t a, std::size_t b, std::vector<QuadraticBezier> spans, bool line,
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
        if (!joins && m_opt.cornerBlend && !plunge)
            joins = blendJoin(a, b, spans, own, blend, bStart);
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

void ElementJoiner::flushGroup()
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

void ElementJoiner::publishLive()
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

} // namespace sp::fitting
