#pragma once
// LinuxCNC's standalone interpreter as an oracle for the reader: run `rs274` on a program, parse
// its canonical motion, and compare it with SplinePost's reading of the same program.

#include "core/gcode/program.h"
#include "core/gcode/tool_table.h"
#include "core/util/tolerances.h"
#include "tests/core/temp_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sp::testing {

/// One canonical move, in program units (inch or mm, as the program is at that move).
struct CanonMove {
    enum Kind { Traverse, Feed, Arc, Spline } kind = Feed;
    std::array<double, 3> end{};    ///< X Y Z
    std::array<double, 2> center{}; ///< arc: first and second coordinate of the centre
    int rotation = 0;               ///< arc: turns, + counter-clockwise
    int plane = 0;                  ///< 0 XY, 1 XZ (first Z, second X), 2 YZ
    double feed = 0.0;              ///< feed moves: per minute, program units
    /// How far `feed` may be off from what rs274 printed: half its last decimal, times the
    /// spindle speed for a synchronised move (rs274 prints the pitch to 6 decimals).
    double feedTolerance = 0.5e-4;
    bool inch = false;
};

inline bool rs274Available() { return std::system("command -v rs274 >/dev/null 2>&1") == 0; }

/// A tool table with tools 1 to 99, of no diameter and no length: what the examples ask for.
/// With no radius, cutter compensation leaves the programmed path as it is, which is what the
/// reading keeps (the offset path is the controller's).
inline std::string writeToolTable(const std::string& path)
{
    std::ofstream o(path);
    for (int t = 1; t <= 99; ++t)
        o << "T" << t << " P" << t << " D0 Z0 ;tool " << t << "\n";
    return path;
}

/// Tools 1–3 with diameters for cutter compensation, as rs274 takes them (in inch: the
/// standalone interpreter's tool table is in its inch machine units) and as the reader takes them
/// (the same diameters in mm).
inline const std::array<double, 3>& compensationDiametersInch()
{
    static const std::array<double, 3> d = {0.05, 0.08, 0.125};
    return d;
}
inline std::string writeCompensationToolTable(const std::string& path)
{
    std::ofstream o(path);
    for (std::size_t t = 0; t < compensationDiametersInch().size(); ++t)
        o << "T" << t + 1 << " P" << t + 1 << " D" << compensationDiametersInch()[t] << " Z0 ;tool " << t + 1 << "\n";
    return path;
}
inline gcode::ToolTable compensationTools()
{
    gcode::ToolTable tools;
    for (std::size_t t = 0; t < compensationDiametersInch().size(); ++t)
        tools.diameters[static_cast<int>(t + 1)] = compensationDiametersInch()[t] * util::kMmPerInch;
    return tools;
}

struct Rs274Result {
    bool ok = false;
    std::string error; ///< rs274's message where it refused the program
    std::vector<CanonMove> moves;
};

/// Runs `rs274 -g` on `path` in the program's folder (where LinuxCNC finds subroutine files).
inline Rs274Result runRs274(const std::string& path, const std::string& toolTable)
{
    namespace fs = std::filesystem;
    Rs274Result r;
    const fs::path p = fs::absolute(path);
    const std::string out = processTempPath(p.filename().string() + ".canon").string();
    struct Removed { // rs274's output, once read
        std::string path;
        ~Removed()
        {
            std::error_code ec;
            fs::remove(path, ec);
            fs::remove(path + ".err", ec);
        }
    } removed{out};
    const std::string cmd = "cd '" + p.parent_path().string() + "' && timeout 60 rs274 -t '" + toolTable +
                            "' -g '" + p.string() + "' > '" + out + "' 2> '" + out + ".err'";
    const int rc = std::system(cmd.c_str());
    std::ifstream err(out + ".err");
    std::string line;
    while (std::getline(err, line))
        if (line != "executing" && r.error.empty())
            r.error = line;
    if (rc != 0 || !r.error.empty()) {
        if (r.error.empty())
            r.error = "exit " + std::to_string(rc);
        return r;
    }
    r.ok = true;
    std::ifstream in(out);
    bool inch = false;
    int plane = 0;
    double feed = 0.0;
    double spindle = 0.0, syncPitch = 0.0; // rev/min; units per revolution while synchronised
    bool perRevolution = false;            // G95: the feed rate is per revolution
    std::array<double, 3> at{0.0, 0.0, 0.0};
    auto args = [](const std::string& l) {
        std::vector<double> v;
        const std::size_t open = l.find('('), close = l.rfind(')');
        std::string inner = l.substr(open + 1, close - open - 1);
        std::replace(inner.begin(), inner.end(), ',', ' ');
        std::istringstream is(inner);
        double x;
        while (is >> x)
            v.push_back(x);
        return v;
    };
    while (std::getline(in, line)) {
        const std::size_t open = line.find('(');
        if (open == std::string::npos)
            continue;
        std::size_t nameStart = line.rfind(' ', open);
        const std::string name = line.substr(nameStart + 1, open - nameStart - 1);
        if (name == "USE_LENGTH_UNITS") {
            inch = line.find("INCHES") != std::string::npos;
        } else if (name == "SELECT_PLANE") {
            plane = line.find("XZ") != std::string::npos ? 1 : line.find("YZ") != std::string::npos ? 2 : 0;
        } else if (name == "SET_FEED_RATE") {
            feed = args(line).at(0);
        } else if (name == "SET_FEED_MODE") {
            perRevolution = args(line).at(1) == 1.0; // (spindle, mode): 1 is units per revolution
        } else if (name == "SET_SPINDLE_SPEED") {
            spindle = args(line).at(1);
        } else if (name == "START_SPEED_FEED_SYNC" || name == "START_SPEED_FEED_SYNCH") {
            syncPitch = args(line).at(0);
        } else if (name == "STOP_SPEED_FEED_SYNCH") {
            syncPitch = 0.0;
        } else if (name == "STRAIGHT_TRAVERSE" || name == "STRAIGHT_FEED" || name == "RIGID_TAP") {
            const auto v = args(line);
            CanonMove m;
            m.kind = name == "STRAIGHT_TRAVERSE" ? CanonMove::Traverse : CanonMove::Feed;
            m.end = {v.at(0), v.at(1), v.at(2)};
            // A synchronised move runs at one pitch per revolution of the spindle.
            m.feed = syncPitch > 0.0 ? syncPitch * spindle : perRevolution ? feed * spindle : feed;
            m.feedTolerance = syncPitch > 0.0 ? 0.5e-6 * spindle + 0.5e-4 : 0.5e-4;
            m.inch = inch;
            r.moves.push_back(m);
            if (name == "RIGID_TAP") { // down to the point and back out to where it began
                m.end = at;
                r.moves.push_back(m);
            } else {
                at = m.end;
            }
        } else if (name == "ARC_FEED") {
            const auto v = args(line);
            CanonMove m;
            m.kind = CanonMove::Arc;
            m.plane = plane;
            // first, second end; first, second centre; rotation; end on the plane's normal
            const int a0 = plane == 0 ? 0 : plane == 1 ? 2 : 1, a1 = plane == 0 ? 1 : plane == 1 ? 0 : 2;
            const int an = 3 - a0 - a1;
            m.end[static_cast<std::size_t>(a0)] = v.at(0);
            m.end[static_cast<std::size_t>(a1)] = v.at(1);
            m.end[static_cast<std::size_t>(an)] = v.at(5);
            m.center = {v.at(2), v.at(3)};
            m.rotation = static_cast<int>(std::lround(v.at(4)));
            m.feed = perRevolution ? feed * spindle : feed;
            m.inch = inch;
            r.moves.push_back(m);
            at = m.end;
        } else if (name == "NURBS_FEED" || name == "SPLINE_FEED") {
            CanonMove m;
            m.kind = CanonMove::Spline;
            m.inch = inch;
            r.moves.push_back(m);
        }
    }
    return r;
}

/// The moves of a program as SplinePost read it, as rs274 would print them.
inline std::vector<CanonMove> canonicalMoves(const gcode::Program& p)
{
    std::vector<CanonMove> out;
    std::size_t oc = 0;
    geometry::Vec3 offset = geometry::Vec3::Zero();
    for (std::size_t i = 0; i < p.motions.size(); ++i) {
        const gcode::Motion& m = p.motions[i];
        while (oc < p.offsetChanges.size() && p.offsetChanges[oc].block <= m.block)
            offset = p.offsetChanges[oc++].offset;
        const bool inch = p.blocks[m.block].flags & gcode::kInchUnits;
        const double u = inch ? util::kMmPerInch : 1.0;
        CanonMove c;
        c.inch = inch;
        const geometry::Vec3 e = (m.end - offset) / u;
        c.end = {e.x(), e.y(), e.z()};
        c.feed = m.feed * util::kSecondsPerMinute / u;
        switch (m.type) {
        case gcode::MotionType::Rapid: c.kind = CanonMove::Traverse; break;
        case gcode::MotionType::Linear: c.kind = CanonMove::Feed; break;
        case gcode::MotionType::Quadratic:
        case gcode::MotionType::Nurbs: c.kind = CanonMove::Spline; break;
        default: {
            c.kind = CanonMove::Arc;
            const gcode::ArcData& a = p.arcs[static_cast<std::size_t>(m.arc)];
            int a0 = 0, a1 = 1, an = 2;
            gcode::planeAxes(a.plane, a0, a1, an);
            c.plane = a.plane == gcode::Plane::XY ? 0 : a.plane == gcode::Plane::ZX ? 1 : 2;
            const geometry::Vec3 ctr = (a.center - offset) / u;
            c.center = {ctr[a0], ctr[a1]};
            const int turns = static_cast<int>(a.extraTurns) + 1;
            c.rotation = m.type == gcode::MotionType::ArcCCW ? turns : -turns;
            break;
        }
        }
        out.push_back(c);
    }
    return out;
}

/// Empty when the two sequences agree move for move, within the 4 decimals rs274 prints; else
/// where and how they differ first. `slack`: a further difference allowed in each position
/// and feed (a written program's own rounding), in program units.
inline std::string compareMoves(const std::vector<CanonMove>& theirs, const std::vector<CanonMove>& mine,
                                double slack = 0.0)
{
    auto close = [slack](double a, double b) {
        return std::abs(a - b) <= 0.5e-4 + slack + 1e-9 * std::max(1.0, std::abs(a));
    };
    static const char* kKinds[] = {"STRAIGHT_TRAVERSE", "STRAIGHT_FEED", "ARC_FEED", "NURBS_FEED"};
    const std::size_t n = std::min(theirs.size(), mine.size());
    for (std::size_t i = 0; i < n; ++i) {
        const CanonMove& t = theirs[i];
        const CanonMove& m = mine[i];
        char buf[400];
        if (t.kind != m.kind) {
            std::snprintf(buf, sizeof buf, "move %zu: rs274 %s, read as %s", i + 1, kKinds[t.kind], kKinds[m.kind]);
            return buf;
        }
        if (t.kind == CanonMove::Spline)
            continue; // rs274 prints no data for it; the moves after it check where it ended
        bool same = t.inch == m.inch;
        for (int a = 0; a < 3; ++a)
            same = same && close(t.end[static_cast<std::size_t>(a)], m.end[static_cast<std::size_t>(a)]);
        if (t.kind == CanonMove::Arc)
            same = same && t.plane == m.plane && t.rotation == m.rotation && close(t.center[0], m.center[0]) &&
                   close(t.center[1], m.center[1]);
        if (t.kind != CanonMove::Traverse)
            same = same && std::abs(t.feed - m.feed) <= t.feedTolerance + slack + 1e-9 * t.feed;
        if (!same) {
            std::snprintf(buf, sizeof buf,
                          "move %zu (%s): rs274 (%.4f, %.4f, %.4f) centre (%.4f, %.4f) turns %d plane %d F%.4f %s, "
                          "read (%.6f, %.6f, %.6f) centre (%.6f, %.6f) turns %d plane %d F%.4f %s",
                          i + 1, kKinds[t.kind], t.end[0], t.end[1], t.end[2], t.center[0], t.center[1], t.rotation,
                          t.plane, t.feed, t.inch ? "in" : "mm", m.end[0], m.end[1], m.end[2], m.center[0],
                          m.center[1], m.rotation, m.plane, m.feed, m.inch ? "in" : "mm");
            return buf;
        }
    }
    if (theirs.size() != mine.size())
        return "rs274 makes " + std::to_string(theirs.size()) + " moves, the reading " + std::to_string(mine.size());
    return {};
}

} // namespace sp::testing
