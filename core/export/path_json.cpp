#include "core/export/path_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace sp::exporting {

using nlohmann::json;
using geometry::Vec3;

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
                       double toleranceMm, const planning::Plan* plan)
{
    // The planned speed at the ends of the profile's stretches, grouped by segment.
    std::vector<json> profiles(path.segments.size());
    std::vector<std::pair<double, double>> times(path.segments.size(), {-1.0, -1.0});
    if (plan != nullptr) {
        for (const planning::ProfileArc& arc : plan->arcs) {
            const planning::PathPiece& piece = plan->pieces[arc.piece];
            const std::size_t seg = piece.segment;
            auto speed = [&](double u) {
                Vec3 d1, d2;
                piece.derivatives(u, d1, d2);
                return d1.norm() * std::sqrt(std::max(0.0, planning::arcX(*plan, arc, u)));
            };
            if (profiles[seg].is_null()) {
                profiles[seg] = json::array();
                profiles[seg].push_back(json::array({arc.t0, speed(arc.u0)}));
                times[seg].first = arc.t0;
            }
            profiles[seg].push_back(json::array({arc.t1, speed(arc.u1)}));
            times[seg].second = arc.t1;
        }
    }
    json segments = json::array();
    for (std::size_t si = 0; si < path.segments.size(); ++si) {
        const fitting::PathSegment& s = path.segments[si];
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
        if (plan != nullptr && !profiles[si].is_null())
            j["plan"] = {{"t", json::array({times[si].first, times[si].second})},
                         {"v", std::move(profiles[si])}};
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
