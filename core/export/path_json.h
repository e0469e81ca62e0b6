#pragma once
/// @file The path JSON format "splinepost-path", version 1 (documented in docs/formats.md).

#include "core/fitting/fitted_path.h"
#include "core/gcode/program.h"
#include "core/planning/planner.h"

#include "core/util/expected.h"

#include <string>
#include <vector>

namespace sp::exporting {

/// The whole tool motion as path JSON: segments in program order, chained end to start.
/// With `plan`, each segment also carries its planned motion: "plan": {"t": [t0, t1], "v":
/// [[t, v], ...]}, the speed at the ends of every closed-form stretch of the profile.
std::string pathToJson(const gcode::Program& program, const fitting::FittedPath& path,
                       double toleranceMm, const planning::Plan* plan = nullptr);

/// A path JSON document as read back.
struct PathDocument {
    std::string source;
    double toleranceMm = 0.0;
    /// type Line, BSpline or Arc; for arcs `arc` holds the plane, centre and turns (as
    /// Program::arcs does) and `clockwise` the direction.
    struct Segment {
        fitting::SegmentType type = fitting::SegmentType::Line;
        bool rapid = false;
        geometry::Vec3 start = geometry::Vec3::Zero(), end = geometry::Vec3::Zero();
        double feed = 0.0;
        std::uint32_t firstLine = 0, lastLine = 0;
        geometry::QuadraticBSpline spline; ///< BSpline
        gcode::ArcData arc;                ///< Arc
        bool clockwise = false;            ///< Arc
    };
    std::vector<Segment> segments;
};

/// Reads path JSON (format "splinepost-path", version 1). Errors: BadInput, with the line and
/// column of a JSON syntax error, or the segment and field at fault (a B-spline whose knots do
/// not match its control points, a segment that does not start where the previous one ended,
/// a non-finite number, an unknown type).
util::Expected<PathDocument> readPathJson(const std::string& text, const std::string& fileName);

} // namespace sp::exporting
