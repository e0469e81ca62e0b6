#pragma once
/// @file The joining of a run's fitted elements (Algorithm 2's output, before it is written):
/// elements arrive in path order, and each is joined to the one before where they meet
/// tangentially or a corner blend (corner_blend.h) can join them; what cannot be joined ends
/// the group, which becomes one spline or one line of the fitted path.

#include "core/fitting/fit_options.h"
#include "core/fitting/fitted_path.h"
#include "core/fitting/fitter.h"
#include "core/fitting/span_chain.h"
#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <optional>
#include <vector>

namespace sp::fitting {

/// Passes statistics on to a live sink with the spline count never going down: joining a run's
/// elements (ElementJoiner) takes back splines already counted while the run was fitted.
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

/// Whether the chord from point a to point b holds every point between within `tolerance`.
bool chordFits(const std::vector<Vec3>& points, std::size_t a, std::size_t b, double tolerance);

/// Joins the elements of one run as they are offered (offerLine(), offerSpline()) and writes
/// the groups to the path. Every written spline and line therefore starts and ends at a point
/// of the polyline (a stop, or the run's ends), which is what export fallbacks rely on.
class ElementJoiner {
public:
    ElementJoiner(const std::vector<Vec3>& points, const FitOptions& options, FittedPath& path,
                  LivePublisher* live)
        : m_p(points), m_opt(options), m_path(path), m_tol(options.tolerance), m_live(live)
    {
    }

    /// A line from point a to point b; neighbouring lines within one chord are merged.
    void offerLine(std::size_t a, std::size_t b);
    /// A spline from point a to point b, through `featurePositions`.
    void offerSpline(std::size_t a, std::size_t b, geometry::QuadraticBSpline spline,
                     std::vector<Vec3> featurePositions);
    /// Writes the open group: call once the run's last element is offered.
    void flushGroup();
    /// The elements written, in path order.
    std::vector<RunElement> take() { return std::move(m_out); }

private:
    using QuadraticBezier = geometry::QuadraticBezier;
    using QuadraticBSpline = geometry::QuadraticBSpline;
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
    void offer(std::size_t a, std::size_t b, std::vector<QuadraticBezier> spans, bool line,
               QuadraticBSpline spline, std::vector<Vec3> featurePositions);
    // Tries to join the offered element a … b (spans, of which `own` are the open group's
    // spans before its tail) at a corner by a blend; the blend's spans to `blend`, where the
    // offered element's first span starts to `bStart`.
    bool blendJoin(std::size_t a, std::size_t b, const std::vector<QuadraticBezier>& spans,
                   const std::vector<QuadraticBezier>& own, std::vector<QuadraticBezier>& blend, double& bStart);
    // A line along the tool axis only (a plunge or a retract) meeting a cut in a plane of
    // constant Z: an exact stop there, not a blend. That is where the tool engages the material,
    // and it keeps each contour level in its own plane (LinuxCNC's G5.1 is XY only). A vertical
    // stretch of a 3D surface path between slopes is blended as any join.
    bool isPlunge(std::size_t a, std::size_t b) const;
    static bool flatInZ(const QuadraticBezier& q);
    // Whether the join at point a, between the group's tail and the offered element a … b whose
    // first span is b0, is a plunge or retract meeting a flat cut.
    bool plungeJoin(std::size_t a, std::size_t b, bool line, const QuadraticBezier& b0) const
    {
        const Group& g = m_group;
        return (line && isPlunge(a, b) && flatInZ(g.tail)) ||
               (g.tailLine && isPlunge(g.tailFirst, a) && flatInZ(b0));
    }
    void append(const QuadraticBezier& q);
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
                     std::vector<std::uint32_t> blendSpans = {});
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
    std::vector<RunElement> m_out;
    Group m_group;
    std::size_t m_nextLive = 0;
};

} // namespace sp::fitting
