#include "core/fitting/fitter.h"

#include "core/fitting/run_fit.h"
#include "core/geometry/douglas_peucker.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sp::fitting {

namespace {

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

util::Expected<FittedPath> fitProgram(const gcode::Program& program, const machine::MachineProfile& machine,
                                      const FitOptions& options,
                                      const util::ProgressSink* progress,
                                      const util::CancelToken* cancel, const FitStatsSink* liveStats)
{
    // The machine's own rules (machine.validate()): a fit for a machine that cannot be is none.
    std::string problems = options.validate();
    util::appendProblems(problems, machine.validate());
    if (!problems.empty())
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
            fitRun(pts, m.feed, machine, options, path, &publish, elems, arcOf);
            addRunSegments(program, i, j, pts, ptMotion, elems, arcOf, path);
        }
        i = j + 1;
    }
    throttle.report(1.0);
    return path;
}

} // namespace sp::fitting
