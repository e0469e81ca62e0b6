#include "core/pipeline/representation.h"

#include "core/geometry/douglas_peucker.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::pipeline {

using exporting::linuxCncMergedPolyline;
using exporting::linuxCncSeconds;

using fitting::PathSegment;
using fitting::SegmentType;
using geometry::Vec3;

std::vector<std::size_t> runPolyline(const std::vector<Vec3>& points, double tolerance)
{
    // Every point is within the tolerance of the polyline (Douglas–Peucker's test), and every
    // point of the polyline within it of the points' polyline: each chord lies in the tube of
    // its radius around the points it replaces, and their polyline runs from the chord's start
    // to its end, so each point of the chord has one of them at its foot.
    return geometry::douglasPeucker(points, tolerance);
}

namespace {

// A run of the path: segments [first, last] with the same PathSegment::run.
struct RunRange {
    std::size_t first = 0, last = 0;
};

std::vector<RunRange> fittedRuns(const fitting::FittedPath& path)
{
    std::vector<RunRange> runs;
    for (std::size_t si = 0; si < path.segments.size(); ++si) {
        const PathSegment& s = path.segments[si];
        if (s.run < 0)
            continue;
        if (!runs.empty() && path.segments[runs.back().last].run == s.run && runs.back().last + 1 == si)
            runs.back().last = si;
        else
            runs.push_back({si, si});
    }
    return runs;
}

/// A run's points as the fitter took them (its start and the end of each motion that moves),
/// with the motion each ends.
struct RunPoints {
    std::vector<Vec3> points;
    std::vector<std::uint32_t> motion;
};

void runPoints(const gcode::Program& program, std::uint32_t m0, std::uint32_t m1, RunPoints& out)
{
    out.points.clear();
    out.motion.clear();
    out.points.push_back(program.motionStart(m0));
    out.motion.push_back(m0);
    for (std::uint32_t mi = m0; mi <= m1; ++mi)
        if ((program.motions[mi].end - out.points.back()).norm() > util::kSamePointMm) {
            out.points.push_back(program.motions[mi].end);
            out.motion.push_back(mi);
        }
}

/// The polyline of run `run` of points `pts`: the one the fit kept (FittedPath::polylineKeep)
/// where it has one for that many points, else runPolyline().
std::vector<std::size_t> polylineOf(const fitting::FittedPath& path, std::int32_t run, const std::vector<Vec3>& pts,
                                    double tolerance)
{
    const std::size_t r = static_cast<std::size_t>(run);
    if (run >= 0 && r + 1 < path.polylineStart.size()) {
        const auto first = path.polylineKeep.begin() + static_cast<std::ptrdiff_t>(path.polylineStart[r]);
        const auto last = path.polylineKeep.begin() + static_cast<std::ptrdiff_t>(path.polylineStart[r + 1]);
        if (last - first >= 2 && *first == 0 && *(last - 1) + 1 == pts.size())
            return std::vector<std::size_t>(first, last);
    }
    return runPolyline(pts, tolerance);
}

/// Replaces, run by run, the fitted segments of `path` by lines through the run's points that
/// `choose` keeps (indices into RunPoints::points, first and last included); a run for which
/// it keeps fewer than two stays as fitted. Joins after the first line are marked blendIn
/// where `blendJoins` is set. Returns how many runs were replaced.
template <class Choose>
std::size_t replaceRunsByLines(const gcode::Program& program, fitting::FittedPath& path, bool blendJoins,
                               Choose&& choose)
{
    std::vector<PathSegment> out;
    out.reserve(path.segments.size());
    std::size_t copied = 0; // segments before this are in `out`
    std::size_t replaced = 0;
    RunPoints rp;
    for (const RunRange& rr : fittedRuns(path)) {
        const PathSegment& head = path.segments[rr.first];
        const std::uint32_t m0 = head.firstMotion, m1 = path.segments[rr.last].lastMotion;
        runPoints(program, m0, m1, rp);
        const std::vector<std::size_t> keep = choose(head.run, rp);
        if (keep.size() < 2)
            continue;
        ++replaced;
        out.insert(out.end(), path.segments.begin() + static_cast<std::ptrdiff_t>(copied),
                   path.segments.begin() + static_cast<std::ptrdiff_t>(rr.first));
        for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
            PathSegment seg;
            seg.type = SegmentType::Line;
            seg.start = rp.points[keep[k]];
            seg.end = rp.points[keep[k + 1]];
            seg.feed = head.feed;
            seg.run = head.run;
            seg.firstMotion = k == 0 ? m0 : rp.motion[keep[k]] + 1;
            seg.lastMotion = k + 2 == keep.size() ? m1 : rp.motion[keep[k + 1]];
            seg.firstLine = program.motionLine(seg.firstMotion);
            seg.lastLine = program.motionLine(seg.lastMotion);
            seg.blendIn = blendJoins && k > 0;
            out.push_back(seg);
        }
        copied = rr.last + 1;
    }
    if (replaced > 0) {
        out.insert(out.end(), path.segments.begin() + static_cast<std::ptrdiff_t>(copied), path.segments.end());
        path.segments = std::move(out);
    }
    return replaced;
}

// The fitted segments the writer writes as the program's own blocks (those starting at the
// motions `asProgram`, in runs not replaced by polylines) become the program's lines, one per
// motion that moves, their joins blended as the controller blends G1 joins: what is planned
// is what is written (the same blocks plan the same in every dialect). The writer writes
// them as it did: a line of one motion is that motion's block.
void planAsWritten(const gcode::Program& program, fitting::FittedPath& path, const std::vector<std::uint32_t>& asProgram,
                   const std::vector<std::uint8_t>& replacedRun)
{
    if (asProgram.empty())
        return;
    std::vector<PathSegment> out;
    out.reserve(path.segments.size());
    std::int32_t linesOfRun = -1; // the run whose lines were pushed last, −1: none
    for (const PathSegment& seg : path.segments) {
        const bool kept = seg.run >= 0 && !(static_cast<std::size_t>(seg.run) < replacedRun.size() &&
                                            replacedRun[static_cast<std::size_t>(seg.run)]);
        if (!kept || seg.lastMotion == seg.firstMotion ||
            !std::binary_search(asProgram.begin(), asProgram.end(), seg.firstMotion)) {
            out.push_back(seg);
            // The join of the program's lines with the element after them is a G1 join too.
            out.back().blendIn = seg.blendIn || (seg.run >= 0 && seg.run == linesOfRun);
            linesOfRun = -1;
            continue;
        }
        // ... and so is the join with the element before them in the run.
        bool first = !(out.size() > 0 && out.back().run == seg.run);
        for (std::uint32_t mi = seg.firstMotion; mi <= seg.lastMotion; ++mi) {
            const Vec3& a = program.motionStart(mi);
            const Vec3& b = program.motions[mi].end;
            if (!((b - a).norm() > util::kSamePointMm))
                continue;
            PathSegment line;
            line.type = SegmentType::Line;
            line.start = a;
            line.end = b;
            line.feed = seg.feed;
            line.run = seg.run;
            line.firstMotion = line.lastMotion = mi;
            line.firstLine = line.lastLine = program.motionLine(mi);
            line.blendIn = first ? seg.blendIn : true;
            first = false;
            out.push_back(line);
        }
        linesOfRun = seg.run;
    }
    path.segments = std::move(out);
}

// The feed a run is cut at [mm/s].
double runFeed(double programmed, const machine::MachineProfile& machine, const RepresentationOptions& o)
{
    return o.plan.ignoreProgramFeed || !(programmed > 0.0) ? machine.maxFeed : std::min(programmed, machine.maxFeed);
}

// A run as fitted, on LinuxCNC: its feed [mm/s], and the time LinuxCNC's least move times add
// over moving at that feed [s] (its G5.1 spans, straight spans, arcs and lines as the writer
// writes them). The penalty is infinite for a run with a spline that moves in Z: G5.1 is XY
// only, so the writer would keep the original G1 blocks there, not the fit that was planned;
// the polyline is written and planned instead.
struct LinuxCncRun {
    double feed = 0.0;
    double penalty = 0.0;
};

std::vector<LinuxCncRun> linuxCncFitRuns(const fitting::FittedPath& path, const machine::MachineProfile& machine,
                                         const RepresentationOptions& o)
{
    std::vector<LinuxCncRun> t;
    for (const PathSegment& seg : path.segments) {
        if (seg.run < 0)
            continue;
        const std::size_t r = static_cast<std::size_t>(seg.run);
        if (t.size() <= r)
            t.resize(r + 1);
        const double f = runFeed(seg.feed, machine, o);
        t[r].feed = f;
        auto add = [&](double length, bool g51) {
            t[r].penalty += linuxCncSeconds(length, g51, f, machine.period) - length / f;
        };
        if (seg.type != SegmentType::BSpline) {
            add((seg.end - seg.start).norm(), false);
            continue;
        }
        const auto& sp = path.splines[static_cast<std::size_t>(seg.spline)];
        bool flat = true;
        for (const Vec3& q : sp.controlPoints)
            flat = flat && std::abs(q.z() - sp.controlPoints.front().z()) <= util::kSamePointMm;
        if (!flat) {
            t[r].penalty = std::numeric_limits<double>::infinity();
            continue;
        }
        for (const auto& bz : sp.toBezier()) {
            // A span's length lies between its chord and its control polygon.
            const double l = 0.5 * ((bz.p2 - bz.p0).norm() + (bz.p1 - bz.p0).norm() + (bz.p2 - bz.p1).norm());
            const bool straight = (bz.p1 - 0.5 * (bz.p0 + bz.p2)).norm() <= util::kSamePointMm;
            add(l, !straight);
        }
    }
    return t;
}

// The planned time of the polyline through pts[keep] at `feed` [mm/s], from rest to rest, its
// joins blended as the controller blends them [s].
double polylinePlanSeconds(const std::vector<Vec3>& pts, const std::vector<std::size_t>& keep, double feed,
                           const machine::MachineProfile& machine, const planning::PlanOptions& plan)
{
    fitting::FittedPath path;
    path.segments.reserve(keep.size());
    for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
        PathSegment seg;
        seg.type = SegmentType::Line;
        seg.start = pts[keep[k]];
        seg.end = pts[keep[k + 1]];
        seg.feed = feed;
        seg.blendIn = k > 0;
        path.segments.push_back(seg);
    }
    planning::PlanOptions po = plan;
    po.ignoreProgramFeed = false;
    const auto planned = planning::planPath(path, machine, po, nullptr, nullptr);
    return planned ? planned->time : std::numeric_limits<double>::infinity();
}

} // namespace


RepresentationStats chooseRepresentation(const gcode::Program& program, fitting::FittedPath& path,
                                         const machine::MachineProfile& machine,
                                         const RepresentationOptions& options)
{
    RepresentationStats stats;
    const exporting::Dialect& dialect = exporting::dialect(options.dialect);
    exporting::GcodeWriteOptions go;
    go.dialect = options.dialect;
    go.dialectOptions = options.dialectOptions;
    go.precision = options.precision;
    go.tolerance = options.tolerance;
    go.countOnly = true;
    const exporting::GcodeWriteResult fitted = exporting::writeGcode(program, path, go);
    const std::vector<std::size_t>& fitCost = fitted.blocksOfRun;
    std::vector<std::uint8_t> replacedRun(fitCost.size(), 0);
    const int own = options.precision < 0 && !dialect.atIncrement ? exporting::ownDecimals(program) : 0;
    // On LinuxCNC: what its least move times add to each run as fitted, against what they add
    // to the polyline (both move along about the same length at the same feed, and where
    // neither is held back the fit, smoother, stays).
    const bool linuxCnc = dialect.curvePeriods > 0.0;
    const std::vector<LinuxCncRun> onLinuxCnc = linuxCnc ? linuxCncFitRuns(path, machine, options) : std::vector<LinuxCncRun>{};
    // What LinuxCNC's time resolves: each of its moves lasts whole servo periods, at least
    // kLinuxCncMovePeriods of them, so a difference of fewer planned periods than that between
    // two forms of a run says nothing about which LinuxCNC runs faster.
    const double resolution = dialect.movePeriods * machine.period;
    stats.runsAsPolyline = replaceRunsByLines(program, path, true, [&](std::int32_t run, const RunPoints& rp) {
        const std::vector<Vec3>& pts = rp.points;
        ++stats.runs;
        const std::size_t r = static_cast<std::size_t>(run);
        const std::size_t fit = r < fitCost.size() ? fitCost[r] : 0;
        std::vector<std::size_t> keep =
            pts.size() >= 2 ? polylineOf(path, run, pts, options.tolerance) : std::vector<std::size_t>{};
        const std::size_t poly = keep.empty() ? fit : keep.size() - 1;
        stats.fitBlocks += fit;
        stats.polylineBlocks += poly;
        // LinuxCNC's own merge of the run, within the tolerance as written: each point moves by
        // its rounding where the writer rounds it, at the block of the motion that ends there.
        auto linuxCncMerge = [&]() {
            std::vector<double> rounding(pts.size());
            for (std::size_t i = 0; i < pts.size(); ++i)
                rounding[i] = (exporting::asWritten(program, program.motions[rp.motion[i]].block, pts[i], dialect,
                                                    options.dialectOptions, options.precision, own) - pts[i]).norm();
            return linuxCncMergedPolyline(pts, options.fullTolerance, &rounding);
        };
        bool slowerOnLinuxCnc = false, merged = false;
        if (program.blocks[program.motions[rp.motion.front()].block].modal.noCurves) {
            // Under compensation or inverse time the writer keeps the program's blocks.
            keep.clear();
        } else if (options.optimize == Optimize::Blocks && !keep.empty()) {
            // Of the two polylines the one with fewer lines (ties: Douglas–Peucker's).
            std::vector<std::size_t> lc = linuxCncMerge();
            if (lc.size() < keep.size()) {
                keep = std::move(lc);
                merged = true;
            }
        } else if (r < onLinuxCnc.size() && !keep.empty()) {
            // LinuxCNC runs its own merge of the original exactly as it runs the original under
            // G64 P Q; Douglas–Peucker's polyline may run faster or slower than that (measured:
            // faster on the bear relief, slower on evenly sampled outlines). The planner, blending
            // the joins as LinuxCNC's G64 P does, ranks them as LinuxCNC does where they differ by
            // more than LinuxCNC resolves; within that the merge, the original's own motion, is
            // written (on the corpus the planner ranked Douglas–Peucker up to 1.03 ms faster on
            // runs of LHchips4 and vcarve that LinuxCNC ran more slowly: docs/linuxcnc.md).
            const double f = onLinuxCnc[r].feed;
            std::vector<std::size_t> lc = linuxCncMerge();
            if (lc != keep &&
                polylinePlanSeconds(pts, lc, f, machine, options.plan) < polylinePlanSeconds(pts, keep, f, machine, options.plan) + resolution) {
                keep = std::move(lc);
                merged = true;
            }
        }
        if (r < onLinuxCnc.size() && !keep.empty()) {
            // Where LinuxCNC's least times hold the fit's moves back by more than it resolves
            // over the polyline's, the polyline is written: in Optimize::Blocks too, because at
            // a high feed on short spans LinuxCNC 2.9 would run the fewest blocks more slowly
            // than the original program (24 servo periods per G5.1 whatever its length).
            const double f = onLinuxCnc[r].feed;
            double polyPenalty = 0.0;
            for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
                const double l = (pts[keep[k + 1]] - pts[keep[k]]).norm();
                polyPenalty += linuxCncSeconds(l, false, f, machine.period) - l / f;
            }
            slowerOnLinuxCnc = options.optimize == Optimize::Blocks ? polyPenalty + resolution < onLinuxCnc[r].penalty
                                                                   : polyPenalty < onLinuxCnc[r].penalty;
        }
        const std::size_t lines = keep.empty() ? fit : keep.size() - 1;
        const bool polyline = !keep.empty() && ((options.optimize == Optimize::Blocks && lines < fit) || slowerOnLinuxCnc);
        stats.chosenBlocks += polyline ? lines : fit;
        stats.runsAsLinuxCncMerge += polyline && merged ? 1 : 0;
        if (!polyline)
            keep.clear();
        else if (r < replacedRun.size())
            replacedRun[r] = 1;
        return keep;
    });
    planAsWritten(program, path, fitted.fittedAsProgram, replacedRun);
    return stats;
}

fitting::FittedPath originalPath(const gcode::Program& program, const fitting::FittedPath& path, bool blendJoins)
{
    fitting::FittedPath original = path;
    replaceRunsByLines(program, original, blendJoins, [](std::int32_t, const RunPoints& rp) {
        std::vector<std::size_t> all(rp.points.size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = i;
        return all;
    });
    return original;
}

} // namespace sp::pipeline
