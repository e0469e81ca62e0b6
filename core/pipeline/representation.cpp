#include "core/pipeline/representation.h"

#include "core/geometry/douglas_peucker.h"
#include "core/util/tolerances.h"

#include <algorithm>

namespace sp::pipeline {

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

} // namespace

RepresentationStats chooseRepresentation(const gcode::Program& program, fitting::FittedPath& path,
                                         const RepresentationOptions& options)
{
    RepresentationStats stats;
    exporting::GcodeWriteOptions go;
    go.dialect = options.dialect;
    go.precision = options.precision;
    go.tolerance = options.tolerance;
    const std::vector<std::size_t> fitCost = exporting::writeGcode(program, path, go).blocksOfRun;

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
    stats.runs = runs.size();

    std::vector<PathSegment> out;
    out.reserve(path.segments.size());
    std::size_t copied = 0; // segments before this are in `out`
    std::vector<Vec3> pts;
    std::vector<std::uint32_t> ptMotion;
    for (const RunRange& rr : runs) {
        const PathSegment& head = path.segments[rr.first];
        const PathSegment& tail = path.segments[rr.last];
        const std::uint32_t m0 = head.firstMotion, m1 = tail.lastMotion;
        // The run's points, as the fitter took them.
        pts.clear();
        ptMotion.clear();
        pts.push_back(program.motionStart(m0));
        ptMotion.push_back(m0);
        for (std::uint32_t mi = m0; mi <= m1; ++mi)
            if ((program.motions[mi].end - pts.back()).norm() > util::kSamePointMm) {
                pts.push_back(program.motions[mi].end);
                ptMotion.push_back(mi);
            }
        const std::size_t fit = static_cast<std::size_t>(head.run) < fitCost.size() ? fitCost[static_cast<std::size_t>(head.run)] : 0;
        const std::vector<std::size_t> keep = pts.size() >= 2 ? runPolyline(pts, options.tolerance)
                                                              : std::vector<std::size_t>{};
        const std::size_t poly = keep.empty() ? fit : keep.size() - 1;
        stats.fitBlocks += fit;
        stats.polylineBlocks += poly;
        const bool polyline = options.optimize == Optimize::Blocks && !keep.empty() && poly < fit;
        stats.chosenBlocks += polyline ? poly : fit;
        if (!polyline)
            continue;
        ++stats.runsAsPolyline;
        out.insert(out.end(), path.segments.begin() + static_cast<std::ptrdiff_t>(copied),
                   path.segments.begin() + static_cast<std::ptrdiff_t>(rr.first));
        for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
            PathSegment seg;
            seg.type = SegmentType::Line;
            seg.start = pts[keep[k]];
            seg.end = pts[keep[k + 1]];
            seg.feed = head.feed;
            seg.run = head.run;
            seg.firstMotion = k == 0 ? m0 : ptMotion[keep[k]] + 1;
            seg.lastMotion = k + 2 == keep.size() ? m1 : ptMotion[keep[k + 1]];
            seg.firstLine = program.motionLine(seg.firstMotion);
            seg.lastLine = program.motionLine(seg.lastMotion);
            seg.blendIn = k > 0;
            out.push_back(seg);
        }
        copied = rr.last + 1;
    }
    if (stats.runsAsPolyline > 0) {
        out.insert(out.end(), path.segments.begin() + static_cast<std::ptrdiff_t>(copied), path.segments.end());
        path.segments = std::move(out);
    }
    return stats;
}

} // namespace sp::pipeline
