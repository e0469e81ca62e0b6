#include "core/export/path_json.h"

#include <nlohmann/json.hpp>

namespace sp::exporting {

using nlohmann::json;

namespace {
json point(const geometry::Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

const char* planeName(gcode::Plane p)
{
    switch (p) {
    case gcode::Plane::XY: return "XY";
    case gcode::Plane::ZX: return "ZX";
    default: return "YZ";
    }
}
} // namespace

std::string pathToJson(const gcode::Program& program, const fitting::FittedPath& path,
                       double toleranceMm)
{
    json segments = json::array();
    for (const fitting::PathSegment& s : path.segments) {
        json j;
        switch (s.type) {
        case fitting::SegmentType::Line:
            j["type"] = "line";
            j["start"] = point(s.start);
            j["end"] = point(s.end);
            if (s.rapid)
                j["rapid"] = true;
            break;
        case fitting::SegmentType::BSpline: {
            const auto& sp = path.splines[static_cast<std::size_t>(s.spline)];
            j["type"] = "bspline";
            j["degree"] = 2;
            j["knots"] = sp.knots;
            json cps = json::array();
            for (const auto& q : sp.controlPoints)
                cps.push_back(point(q));
            j["control_points"] = std::move(cps);
            break;
        }
        case fitting::SegmentType::Arc: {
            const auto& arc = program.arcs[static_cast<std::size_t>(s.arc)];
            j["type"] = "arc";
            j["start"] = point(s.start);
            j["end"] = point(s.end);
            j["center"] = point(arc.center);
            j["plane"] = planeName(arc.plane);
            j["direction"] = s.clockwise ? "cw" : "ccw";
            if (arc.extraTurns > 0)
                j["turns"] = arc.extraTurns + 1;
            break;
        }
        }
        j["feed"] = s.feed;
        j["source_lines"] = json::array({s.firstLine, s.lastLine});
        segments.push_back(std::move(j));
    }
    json doc;
    doc["format"] = "splinepost-path";
    doc["version"] = 1;
    doc["units"] = "mm";
    doc["source"] = program.path;
    doc["tolerance_mm"] = toleranceMm;
    doc["segments"] = std::move(segments);
    return doc.dump() + "\n";
}

} // namespace sp::exporting
