#include "core/export/path_json.h"

#include "core/util/json_text.h"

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
        for (std::size_t ai = 0; ai < plan->arcs.size(); ++ai) {
            const planning::ProfileArc& arc = plan->arcs[ai];
            const double t1 = planning::arcEndTime(*plan, ai);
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
            profiles[seg].push_back(json::array({t1, speed(arc.u1)}));
            times[seg].second = t1;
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
            const auto& arc = path.arcs[static_cast<std::size_t>(s.arc)];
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

namespace {

// The readers of the document's parts throw std::runtime_error with what is wrong;
// readPathJson() turns that into a diagnostic naming the segment.
const json& need(const json& j, const char* key)
{
    if (!j.is_object() || !j.contains(key))
        throw std::runtime_error(std::string("missing '") + key + "'");
    return j.at(key);
}

double number(const json& v, const char* what)
{
    if (!v.is_number())
        throw std::runtime_error(std::string("'") + what + "' must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d))
        throw std::runtime_error(std::string("'") + what + "' is not finite");
    return d;
}

Vec3 vec(const json& v, const char* what)
{
    if (!v.is_array() || v.size() != 3)
        throw std::runtime_error(std::string("'") + what + "' must be [x, y, z]");
    return Vec3(number(v[0], what), number(v[1], what), number(v[2], what));
}

void readBspline(const json& j, PathDocument::Segment& s)
{
    s.type = fitting::SegmentType::BSpline;
    if (need(j, "degree") != 2)
        throw std::runtime_error("only 'degree' 2 is supported");
    const json& knots = need(j, "knots");
    const json& cps = need(j, "control_points");
    if (!knots.is_array() || !cps.is_array())
        throw std::runtime_error("'knots' and 'control_points' must be arrays");
    for (const json& k : knots)
        s.spline.knots.push_back(number(k, "knots"));
    for (const json& q : cps)
        s.spline.controlPoints.push_back(vec(q, "control_points"));
    if (!s.spline.valid())
        throw std::runtime_error("not a clamped quadratic B-spline (knots must be control "
                                 "points + 3, non-decreasing, clamped; at least 3 control points)");
    s.start = s.spline.controlPoints.front();
    s.end = s.spline.controlPoints.back();
}

void readArc(const json& j, PathDocument::Segment& s)
{
    s.type = fitting::SegmentType::Arc;
    s.start = vec(need(j, "start"), "start");
    s.end = vec(need(j, "end"), "end");
    s.arc.center = vec(need(j, "center"), "center");
    const json& plane = need(j, "plane");
    if (plane == "XY")
        s.arc.plane = gcode::Plane::XY;
    else if (plane == "ZX")
        s.arc.plane = gcode::Plane::ZX;
    else if (plane == "YZ")
        s.arc.plane = gcode::Plane::YZ;
    else
        throw std::runtime_error("'plane' must be XY, ZX or YZ");
    const json& dir = need(j, "direction");
    if (dir != "cw" && dir != "ccw")
        throw std::runtime_error("'direction' must be cw or ccw");
    s.clockwise = dir == "cw";
    if (j.contains("turns")) {
        const double t = number(j["turns"], "turns");
        if (!(t >= 1.0 && t <= 1e6) || std::floor(t) != t)
            throw std::runtime_error("'turns' must be a whole number from 1");
        s.arc.extraTurns = static_cast<std::uint32_t>(t) - 1;
    }
}

PathDocument::Segment readSegment(const json& j)
{
    PathDocument::Segment s;
    const json& type = need(j, "type");
    if (type == "line") {
        s.type = fitting::SegmentType::Line;
        s.start = vec(need(j, "start"), "start");
        s.end = vec(need(j, "end"), "end");
        s.rapid = j.contains("rapid") && j["rapid"] == true;
    } else if (type == "bspline") {
        readBspline(j, s);
    } else if (type == "arc") {
        readArc(j, s);
    } else {
        throw std::runtime_error("unknown 'type' (line, bspline or arc)");
    }
    if (j.contains("feed"))
        s.feed = number(j["feed"], "feed");
    if (j.contains("source_lines")) {
        const json& l = j["source_lines"];
        if (!l.is_array() || l.size() != 2 || !l[0].is_number_unsigned() || !l[1].is_number_unsigned())
            throw std::runtime_error("'source_lines' must be [first, last]");
        s.firstLine = l[0].get<std::uint32_t>();
        s.lastLine = l[1].get<std::uint32_t>();
    }
    return s;
}

} // namespace

util::Expected<PathDocument> readPathJson(const std::string& text, const std::string& fileName)
{
    using util::Diagnostic;
    auto fail = [&](std::size_t at, const std::string& msg) {
        Diagnostic d{Diagnostic::Severity::Error, fileName, 0, 0, msg};
        if (at != std::string::npos)
            util::locateOffset(text, at, d.line, d.column);
        return util::makeError(util::ErrorCode::BadInput, d.format(), {d});
    };
    auto parsed = util::parseJsonText(text, fileName);
    if (!parsed)
        return parsed.takeError();
    const json doc = std::move(parsed).value();
    if (!doc.is_object())
        return fail(std::string::npos, "path JSON is an object");
    PathDocument out;
    std::size_t index = 0;
    try {
        if (need(doc, "format") != "splinepost-path")
            throw std::runtime_error("'format' must be \"splinepost-path\"");
        if (need(doc, "version") != 1)
            throw std::runtime_error("unsupported 'version' (this build reads 1)");
        if (doc.contains("units") && doc["units"] != "mm")
            throw std::runtime_error("'units' must be \"mm\"");
        if (doc.contains("source") && doc["source"].is_string())
            out.source = doc["source"].get<std::string>();
        if (doc.contains("tolerance_mm"))
            out.toleranceMm = number(doc["tolerance_mm"], "tolerance_mm");
        const json& segs = need(doc, "segments");
        if (!segs.is_array())
            throw std::runtime_error("'segments' must be an array");
        for (const json& j : segs) {
            ++index;
            PathDocument::Segment s = readSegment(j);
            if (!out.segments.empty()) {
                const Vec3& prev = out.segments.back().end;
                if ((s.start - prev).norm() > 1e-6 * (1.0 + prev.norm()))
                    throw std::runtime_error("does not start where the previous segment ends");
            }
            out.segments.push_back(std::move(s));
        }
    } catch (const std::exception& e) {
        // nlohmann's type errors and ours: name the segment (1-based) when inside one.
        std::string msg = e.what();
        if (index > 0)
            msg = "segment " + std::to_string(index) + ": " + msg;
        return fail(std::string::npos, msg);
    }
    return out;
}

} // namespace sp::exporting
