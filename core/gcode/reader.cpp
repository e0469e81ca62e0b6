#include "core/gcode/reader.h"

#include "core/gcode/line_parser.h"
#include "core/geometry/nurbs.h"
#include "core/util/file_io.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace sp::gcode {

using util::Diagnostic;
using util::ErrorCode;

namespace {


// Letters a motion block may carry without being "extra": the motion code itself (G), N, the
// axes, the arc words and F. Everything else makes the block one that fitting keeps as it is.
constexpr std::uint32_t letterBit(char c) { return 1u << (c - 'A'); }
constexpr std::uint32_t kPlainMotionLetters = letterBit('N') | letterBit('X') | letterBit('Y') |
                                              letterBit('Z') | letterBit('I') | letterBit('J') |
                                              letterBit('K') | letterBit('R') | letterBit('F') |
                                              letterBit('P');
constexpr std::uint32_t kExtraAxisLetters = letterBit('A') | letterBit('B') | letterBit('C') |
                                            letterBit('U') | letterBit('V') | letterBit('W');

// 3D-printer firmware M codes (Marlin, RepRap, Prusa: M17, M18, M84 and M100 up, e.g.
// `M201 X500 Y500`, `M84 X Y E`) take axis letters as their own parameters, some without a
// value. A line that starts with one (after an optional N) is read that way and passed through.
bool isFirmwareMCode(const std::string& chars, std::size_t i)
{
    auto digit = [&](std::size_t k) { return k < chars.size() && chars[k] >= '0' && chars[k] <= '9'; };
    if (i < chars.size() && chars[i] == 'N') {
        ++i;
        while (digit(i))
            ++i;
    }
    if (i >= chars.size() || chars[i] != 'M' || !digit(i + 1))
        return false;
    int code = 0;
    for (++i; digit(i) && code < 100000; ++i)
        code = code * 10 + (chars[i] - '0');
    return code == 17 || code == 18 || code == 84 || code >= 100;
}

struct ModalState {
    int motion = -1; ///< G code × 10 of the active motion mode, −1 none yet
    Plane plane = Plane::XY;
    bool inch = false;
    bool absolute = true;
    bool arcAbsolute = false; ///< G90.1
    double feedRaw = 0.0;     ///< F as written, in units per minute
    bool feedSet = false;
    Vec3 position = Vec3::Zero(); ///< [mm], start frame
    Vec3 offset = Vec3::Zero();   ///< G92 offset [mm]: program coordinate = position − offset
};

class Reader {
public:
    Reader(Program& program, const ReadOptions& options)
        : m_program(program), m_options(options), m_parser(m_params)
    {
        m_state.position = options.initialPosition;
        m_program.start = options.initialPosition;
    }

    bool run(const util::ProgressSink* progress, const util::CancelToken* cancel);
    std::vector<Diagnostic>& errors() { return m_errors; }
    bool cancelled() const { return m_cancelled; }

private:
    void error(std::uint32_t column, std::string message)
    {
        m_errors.push_back(Diagnostic{Diagnostic::Severity::Error, m_options.fileName, m_line,
                                      column, std::move(message)});
    }
    void warning(std::uint32_t column, std::string message)
    {
        ++m_program.warningCount;
        if (m_program.warnings.size() < m_options.maxWarnings)
            m_program.warnings.push_back(Diagnostic{Diagnostic::Severity::Warning,
                                                    m_options.fileName, m_line, column,
                                                    std::move(message)});
    }
    void warnOnce(bool& flag, std::uint32_t column, std::string message)
    {
        if (!flag)
            warning(column, std::move(message));
        flag = true;
    }
    double unit() const { return m_state.inch ? util::kMmPerInch : 1.0; }
    void setUnits(bool inch)
    {
        if (!m_unitsSeen)
            m_program.units = inch ? Units::Inch : Units::Millimetre;
        else if ((m_program.units == Units::Inch) != inch)
            m_program.unitsChanged = true;
        m_unitsSeen = true;
        m_state.inch = inch;
    }
    bool executeLine(Block& block);
    bool addMotion(Block& block, MotionType type, const Vec3& end, std::int32_t arc);
    bool arcMotion(Block& block, int code, const Vec3& target);
    bool quadraticBlock(Block& block, const Vec3& target);
    bool nurbsBlock(Block& block, bool first);
    bool linuxNurbsBlock(Block& block, int code, std::uint32_t column);
    bool addSplineCurve(Block& block, const geometry::NurbsCurve& curve, const char* code,
                        std::uint32_t column);
    struct NurbsInProgress {
        bool active = false;
        int order = 0;
        std::vector<double> knots;
        std::vector<Vec3> cps;
        std::vector<double> weights;
        std::uint32_t firstBlock = 0;
        std::uint32_t startLine = 0;
        std::size_t closing = 0; ///< knot-only blocks seen
    } m_nurbs;
    struct LinuxNurbsInProgress {
        bool active = false;
        int order = 3;
        std::vector<Vec3> cps;
        std::vector<double> weights;
        std::uint32_t startLine = 0;
    } m_g52;
    Vec3 axisTarget(bool absolute) const;

    Program& m_program;
    const ReadOptions& m_options;
    ParameterStore m_params;
    LineParser m_parser;
    NormalizedLine m_normalized;
    Words m_words;
    ModalState m_state;
    std::vector<Diagnostic> m_errors;
    std::uint32_t m_line = 0;
    bool m_cancelled = false;
    bool m_unitsSeen = false;
    bool m_warnedNoFeed = false, m_warnedHome = false, m_warnedMachine = false,
         m_warnedExtraAxes = false, m_warnedComp = false, m_warnedSplineApprox = false;
};

Vec3 Reader::axisTarget(bool absolute) const
{
    const double u = unit();
    Vec3 target = m_state.position;
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a) {
        if (!m_words.has(axes[a]))
            continue;
        const double v = m_words.get(axes[a]) * u;
        target[a] = absolute ? v + m_state.offset[a] : m_state.position[a] + v;
    }
    return target;
}

bool Reader::addMotion(Block& block, MotionType type, const Vec3& end, std::int32_t arc)
{
    // A block may make two motions (G28 via an intermediate point): it points at its first;
    // both point back at the block.
    if (block.motion < 0)
        block.motion = static_cast<std::int32_t>(m_program.motions.size());
    block.kind = BlockKind::Motion;
    Motion m;
    m.end = end;
    m.type = type;
    m.arc = arc;
    m.block = static_cast<std::uint32_t>(m_program.blocks.size());
    m.feed = m_state.feedSet ? m_state.feedRaw * unit() / util::kSecondsPerMinute : 0.0;
    m_program.motions.push_back(m);
    m_state.position = end;
    return true;
}

bool Reader::arcMotion(Block& block, int code, const Vec3& target)
{
    // Plane axes (first, second) and the normal (helical) axis.
    int a0 = 0, a1 = 1, an = 2;
    planeAxes(m_state.plane, a0, a1, an);
    const char l0 = "IJK"[a0], l1 = "IJK"[a1]; // the center-offset letters of those axes
    const Vec3& start = m_state.position;
    const double u = unit();
    const bool ccw = code == 30;
    Vec3 center = start;
    const double s0 = start[a0], s1 = start[a1];
    const double e0 = target[a0], e1 = target[a1];
    if (m_words.has('R')) {
        if (m_words.has(l0) || m_words.has(l1)) {
            error(m_words.col('R'), "arc with both R and center offsets");
            return false;
        }
        // LinuxCNC's arc_data_r: the centre on the perpendicular bisector of start and end;
        // a half chord longer than |R| by less than the reach tolerance is taken as |R| (a
        // semicircle); negative R is the longer arc.
        const double r = m_words.get('R') * u;
        const double d0 = e0 - s0, d1 = e1 - s1;
        const double chord = std::hypot(d0, d1);
        if (chord == 0.0) {
            error(m_words.col('R'), "R-format arc with end point equal to start point (a full circle needs I, J or K)");
            return false;
        }
        const double half = chord / 2.0;
        const double absR = std::abs(r);
        const double reach = (m_state.inch ? util::kArcReachToleranceInch : util::kArcReachToleranceMm) * u;
        if (half - absR > reach) {
            error(m_words.col('R'), "arc radius R is too small to reach the end point");
            return false;
        }
        const double h = std::sqrt(std::max(0.0, absR * absR - half * half));
        // Center to the left of start→end for a short CCW arc (or long CW), right otherwise.
        const double sign = (ccw == (r > 0.0)) ? 1.0 : -1.0;
        const double m0 = s0 + d0 / 2.0, m1 = s1 + d1 / 2.0;
        center[a0] = m0 - sign * h * d1 / chord;
        center[a1] = m1 + sign * h * d0 / chord;
    } else {
        if (!m_words.has(l0) && !m_words.has(l1)) {
            error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
                  std::string("arc needs ") + l0 + "/" + l1 + " center offsets or R");
            return false;
        }
        const double o0 = m_words.has(l0) ? m_words.get(l0) * u : 0.0;
        const double o1 = m_words.has(l1) ? m_words.get(l1) * u : 0.0;
        if (m_state.arcAbsolute) {
            center[a0] = m_words.has(l0) ? o0 + m_state.offset[a0] : s0;
            center[a1] = m_words.has(l1) ? o1 + m_state.offset[a1] : s1;
        } else {
            center[a0] = s0 + o0;
            center[a1] = s1 + o1;
        }
        const double r0 = std::hypot(s0 - center[a0], s1 - center[a1]);
        const double r1 = std::hypot(e0 - center[a0], e1 - center[a1]);
        const std::uint32_t at = m_words.col(m_words.has(l0) ? l0 : l1);
        if (r0 < util::kArcZeroRadiusMm || r1 < util::kArcZeroRadiusMm) {
            error(at, "zero-radius arc");
            return false;
        }
        // LinuxCNC's arc_data_ijk: a difference within its tolerances makes the arc a spiral
        // (read so: the radius changes linearly with the angle, arcGeometry()).
        const double spiral = (m_state.inch ? m_options.arcSpiralToleranceInch : m_options.arcSpiralToleranceMm) * u;
        const double diff = std::abs(r1 - r0);
        if (diff > 100.0 * spiral || (diff > util::kArcSpiralRelative * std::max(r0, r1) && diff > spiral)) {
            char msg[200];
            std::snprintf(msg, sizeof msg,
                          "radius to end of arc differs from radius to start: r1=%.4f r2=%.4f, by %.4g %s "
                          "(LinuxCNC's spiral tolerance %.4g %s)",
                          r0 / u, r1 / u, diff / u, m_state.inch ? "in" : "mm", spiral / u, m_state.inch ? "in" : "mm");
            error(at, msg);
            return false;
        }
    }
    center[an] = start[an];
    ArcData arc;
    arc.center = center;
    arc.plane = m_state.plane;
    if (m_words.has('P')) {
        const double p = m_words.get('P');
        if (p < 1.0 || p > 1e6 || std::abs(p - std::round(p)) > 1e-9) {
            error(m_words.col('P'), "arc turn count P must be an integer from 1 to 1000000");
            return false;
        }
        arc.extraTurns = static_cast<std::uint32_t>(std::round(p)) - 1;
    }
    m_program.arcs.push_back(arc);
    return addMotion(block, ccw ? MotionType::ArcCCW : MotionType::ArcCW, target,
                     static_cast<std::int32_t>(m_program.arcs.size() - 1));
}

bool Reader::quadraticBlock(Block& block, const Vec3& target)
{
    // G5.1 X Y I J: one quadratic Bézier in XY; I, J are the offset from the start to the
    // control point (LinuxCNC). No Z motion (LinuxCNC 2.9 rejects it too).
    if (m_words.has('Z')) {
        error(m_words.col('Z'), "G5.1 has no Z motion");
        return false;
    }
    if (!m_words.has('I') || !m_words.has('J')) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1, "G5.1 needs both I and J");
        return false;
    }
    if (m_state.plane != Plane::XY) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1, "G5.1 needs the XY plane (G17)");
        return false;
    }
    const Vec3& start = m_state.position;
    const Vec3 ctrl = start + Vec3(m_words.get('I'), m_words.get('J'), 0.0) * unit();
    SplineData sd;
    const double len = (ctrl - start).norm() + (target - ctrl).norm();
    sd.knots = {0.0, 0.0, 0.0, len, len, len};
    sd.controlPoints = {start, ctrl, target};
    m_program.splines.push_back(std::move(sd));
    return addMotion(block, MotionType::Quadratic, target,
                     static_cast<std::int32_t>(m_program.splines.size() - 1));
}

bool Reader::nurbsBlock(Block& block, bool first)
{
    // Fanuc G06.2: the first block carries P (order, default 4), a knot and the first control
    // point, which must be the current position; each further block a knot and a control
    // point; P knot-only blocks close the curve. R is a control point's weight (default 1).
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    if (first) {
        if (m_nurbs.active) {
            error(col, "G06.2 started inside an unfinished G06.2 curve");
            return false;
        }
        m_nurbs = NurbsInProgress{};
        m_nurbs.active = true;
        const double order = m_words.has('P') ? m_words.get('P') : 4.0;
        m_nurbs.order = std::abs(order) < 100.0 && std::abs(order - std::round(order)) < 1e-9
                            ? static_cast<int>(std::lround(order))
                            : -1;
        m_nurbs.firstBlock = static_cast<std::uint32_t>(m_program.blocks.size());
        m_nurbs.startLine = m_line;
        if (m_nurbs.order < 2 || m_nurbs.order > 10) {
            error(m_words.has('P') ? m_words.col('P') : col,
                  "G06.2 order P must be an integer from 2 to 10");
            m_nurbs.active = false;
            return false;
        }
    } else if (!m_nurbs.active) {
        error(col, "G06.2 block outside a curve");
        return false;
    }
    if (!m_words.has('K')) {
        error(col, "G06.2 block without a knot K");
        m_nurbs.active = false;
        return false;
    }
    const double k = m_words.get('K') * unit();
    if (!m_nurbs.knots.empty() && k < m_nurbs.knots.back()) {
        error(m_words.col('K'), "G06.2 knots must not decrease");
        m_nurbs.active = false;
        return false;
    }
    m_nurbs.knots.push_back(k);
    const bool hasAxes = m_words.has('X') || m_words.has('Y') || m_words.has('Z');
    block.kind = BlockKind::Motion;
    if (hasAxes) {
        if (m_nurbs.closing > 0) {
            error(m_words.col('K'), "G06.2 control point after the closing knots");
            m_nurbs.active = false;
            return false;
        }
        const double w = m_words.has('R') ? m_words.get('R') : 1.0;
        if (!(w > 0.0) || w > 1e6) {
            error(m_words.col('R'), "G06.2 weight R must be positive (up to 1000000)");
            m_nurbs.active = false;
            return false;
        }
        const Vec3 p = axisTarget(true);
        if (first && (p - m_state.position).norm() > 1e-3) {
            error(m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
                  "the first G06.2 control point must be the current position");
            m_nurbs.active = false;
            return false;
        }
        m_nurbs.cps.push_back(first ? m_state.position : p);
        m_nurbs.weights.push_back(w);
        // Control points are not positions the tool passes through; the motion is recorded
        // when the curve closes.
        return true;
    }
    if (first) {
        error(col, "the G06.2 block needs the first control point (the current position)");
        m_nurbs.active = false;
        return false;
    }
    ++m_nurbs.closing;
    if (m_nurbs.closing < static_cast<std::size_t>(m_nurbs.order))
        return true;
    // Closed: check and record.
    m_nurbs.active = false;
    geometry::NurbsCurve curve;
    curve.order = m_nurbs.order;
    curve.knots = std::move(m_nurbs.knots);
    curve.controlPoints = std::move(m_nurbs.cps);
    curve.weights = std::move(m_nurbs.weights);
    return addSplineCurve(block, curve, "G06.2", m_words.col('K'));
}

bool Reader::linuxNurbsBlock(Block& block, int code, std::uint32_t column)
{
    // LinuxCNC G5.2 … G5.3: the current position is the first control point (weight 1, or the
    // P of a G5.2 line without axes); each line adds a control point X Y with its weight P; L
    // sets the order (default 3). The knots are LinuxCNC's own: uniform and clamped. What the
    // interpreter of LinuxCNC 2.9 does and is followed here: L changes the order only above 3,
    // every added control point needs P, the current position moves only at G5.3 (so G91
    // control points are offsets from where the curve starts), and G5.3 ends the motion mode.
    block.kind = BlockKind::Motion;
    if (code == 53) {
        if (!m_g52.active) {
            error(column, "G5.3 without a G5.2 curve to close");
            return false;
        }
        m_g52.active = false;
        if (m_words.has('X') || m_words.has('Y') || m_words.has('Z')) {
            error(m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
                  "G5.3 takes no axis words");
            return false;
        }
        geometry::NurbsCurve curve;
        curve.order = m_g52.order;
        curve.knots = geometry::uniformClampedKnots(m_g52.cps.size(), m_g52.order);
        curve.controlPoints = std::move(m_g52.cps);
        curve.weights = std::move(m_g52.weights);
        return addSplineCurve(block, curve, "G5.2", column);
    }
    const std::uint32_t col = column > 0 ? column : 1;
    if (code == 52) {
        if (m_g52.active) {
            error(column, "G5.2 inside an unfinished G5.2 curve (close it with G5.3 first)");
            m_g52.active = false;
            return false;
        }
        if (m_state.plane != Plane::XY) {
            error(column, "G5.2 needs the XY plane (G17)");
            return false;
        }
        m_g52 = LinuxNurbsInProgress{};
        m_g52.active = true;
        m_g52.startLine = m_line;
        m_g52.cps.push_back(m_state.position);
        m_g52.weights.push_back(1.0);
    }
    auto fail = [&](char word, const std::string& message) {
        error(m_words.has(word) ? m_words.col(word) : col, message);
        m_g52.active = false;
        return false;
    };
    if (m_words.has('Z'))
        return fail('Z', "G5.2 has no Z motion");
    if (m_words.has('L')) {
        const double l = m_words.get('L');
        if (!(l >= 1.0 && l <= 10.0) || std::abs(l - std::round(l)) > 1e-9)
            return fail('L', "G5.2 order L must be an integer from 1 to 10");
        m_g52.order = std::max(3, static_cast<int>(std::lround(l)));
    }
    const bool hasP = m_words.has('P');
    const double w = hasP ? m_words.get('P') : 1.0;
    if (hasP && (!(w > 0.0) || w > 1e6))
        return fail('P', "G5.2 weight P must be positive (up to 1000000)");
    if (m_words.has('X') || m_words.has('Y')) {
        if (!m_words.has('X') || !m_words.has('Y'))
            return fail(m_words.has('X') ? 'X' : 'Y', "a G5.2 control point needs both X and Y");
        if (code != 52 && !hasP)
            return fail('X', "a G5.2 control point needs its weight P");
        m_g52.cps.push_back(axisTarget(m_state.absolute));
        m_g52.weights.push_back(w);
    } else if (hasP) {
        if (code != 52)
            return fail('P', "G5.2 weight P without a control point");
        m_g52.weights.front() = w;
    }
    return true;
}

bool Reader::addSplineCurve(Block& block, const geometry::NurbsCurve& curve, const char* code,
                            std::uint32_t column)
{
    const std::string problem = curve.problem();
    if (!problem.empty()) {
        error(column, std::string(code) + " curve: " + problem);
        return false;
    }
    geometry::QuadraticApproximation q = geometry::toQuadratic(curve, util::kSplineReadApproxMm);
    if (!q.complete) {
        error(column, std::string(code) + " curve needs more than 256 quadratic spans (128 pairs) per "
                                          "control point within 0.00002 mm; not read");
        return false;
    }
    if (!q.exact)
        warnOnce(m_warnedSplineApprox, column,
                 std::string(code) + " curves of order other than 3 or with weights are read as "
                 "quadratic B-splines within 0.00002 mm of the programmed curve");
    const Vec3 end = curve.controlPoints.back();
    m_program.splines.push_back(std::move(q.spline));
    m_state.motion = -1; // after the curve, axis words need a motion code again
    return addMotion(block, MotionType::Nurbs, end,
                     static_cast<std::int32_t>(m_program.splines.size() - 1));
}

bool Reader::executeLine(Block& block)
{
    const std::size_t errorsBefore = m_errors.size();
    int motionCode = -1;
    std::uint32_t motionColumn = 0;
    int nonModal = -1; // group 0: G4 G10 G28 G30 G53 G92 ...
    std::uint32_t nonModalColumn = 0;
    bool otherCodes = false; // G codes besides the motion code (modal settings and the like)
    bool compActive = false;

    for (int i = 0; i < m_words.gCount; ++i) {
        const int g = m_words.gCodes[static_cast<std::size_t>(i)];
        const std::uint32_t col = m_words.gColumns[static_cast<std::size_t>(i)];
        auto unsupported = [&](const char* what) {
            error(col, "G" + std::to_string(g / 10) + (g % 10 ? "." + std::to_string(g % 10) : "") +
                           " (" + what + ") is not supported");
        };
        switch (g) {
        case 0: case 10: case 20: case 30: case 51: case 52: case 53: case 62: // G0-G3, G5.1-G5.3, G06.2
            if (motionCode >= 0) {
                error(col, "two motion codes on one line");
                break;
            }
            motionCode = g;
            motionColumn = col;
            break;
        case 40: case 100: case 280: case 281: case 300: case 301: case 530: case 920:
        case 921: case 922: case 923:
            if (nonModal >= 0) {
                error(col, "two non-modal codes (group 0) on one line");
                break;
            }
            nonModal = g;
            nonModalColumn = col;
            break;
        case 170: m_state.plane = Plane::XY; otherCodes = true; break;
        case 180: m_state.plane = Plane::ZX; otherCodes = true; break;
        case 190: m_state.plane = Plane::YZ; otherCodes = true; break;
        case 200: setUnits(true); otherCodes = true; break;
        case 210: setUnits(false); otherCodes = true; break;
        case 900: m_state.absolute = true; otherCodes = true; break;
        case 910: m_state.absolute = false; otherCodes = true; break;
        case 901: m_state.arcAbsolute = true; otherCodes = true; break;
        case 911: m_state.arcAbsolute = false; otherCodes = true; break;
        case 940: otherCodes = true; break;
        case 930: unsupported("inverse-time feed"); break;
        case 950: unsupported("feed per revolution"); break;
        case 400: otherCodes = true; break;
        case 410: case 411: case 420: case 421:
            compActive = true;
            otherCodes = true;
            break;
        case 430: case 431: case 432: case 490: otherCodes = true; break;
        case 540: case 550: case 560: case 570: case 580: case 590: case 591: case 592:
        case 593: otherCodes = true; break;
        case 610: case 611: case 640:
            otherCodes = true;
            block.flags |= kPathControl;
            break;
        case 800: m_state.motion = -1; otherCodes = true; break;
        case 960: case 970: case 980: case 990: otherCodes = true; break;
        case 50: unsupported("cubic spline G5"); break;
        case 330: case 331: case 760: unsupported("spindle-synchronised motion"); break;
        case 382: case 383: case 384: case 385: unsupported("probing"); break;
        case 730: case 810: case 820: case 830: case 840: case 850: case 860: case 870:
        case 880: case 890:
            unsupported("canned cycle");
            break;
        case 70: case 80: case 150: case 160: case 680: case 690: unsupported("mode"); break;
        default:
            error(col, "unknown G code G" + std::to_string(g / 10) +
                           (g % 10 ? "." + std::to_string(g % 10) : ""));
            break;
        }
    }
    if (m_errors.size() != errorsBefore)
        return false;
    if (compActive)
        warnOnce(m_warnedComp, m_words.gColumns[0],
                 "cutter radius compensation: positions are read as programmed (the "
                 "compensated path is the controller's)");

    if (m_words.has('F')) {
        const double f = m_words.get('F');
        if (f < 0.0) {
            error(m_words.col('F'), "negative feed rate");
            return false;
        }
        m_state.feedRaw = f;
        m_state.feedSet = f > 0.0;
    }

    const bool hasAxes = m_words.has('X') || m_words.has('Y') || m_words.has('Z');
    const bool extraAxes = (m_words.present & kExtraAxisLetters) != 0;
    const bool extraWords = (m_words.present & ~kPlainMotionLetters) != 0 || m_words.mCount > 0 ||
                            otherCodes || (block.flags & kBlockDelete);
    if (extraAxes)
        warnOnce(m_warnedExtraAxes, m_words.col(m_words.has('A') ? 'A' : m_words.has('B') ? 'B' : 'C'),
                 "rotary or extra axis words (A B C U V W) are passed through; such blocks are "
                 "kept as they are and their XYZ motion is read as linear");

    // Non-modal commands take the axis words for themselves.
    if (nonModal >= 0) {
        block.kind = BlockKind::Other;
        switch (nonModal) {
        case 40: {
            // RS274/NGC and LinuxCNC: P in seconds; Fanuc's G04 X and printer firmware's S are
            // seconds too. (Fanuc's G04 P counts milliseconds: such programs should use X.)
            const char word = m_words.has('P') ? 'P' : m_words.has('X') ? 'X' : m_words.has('S') ? 'S' : 0;
            if (word == 0) {
                warning(nonModalColumn, "G4 dwell without P");
            } else {
                const double s = m_words.get(word);
                if (!(s >= 0.0) || s > 1e6)
                    error(m_words.col(word), "dwell time must be from 0 to 1000000 s");
                else
                    m_program.dwells.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), s});
            }
            break;
        }
        case 280: case 300: {
            warnOnce(m_warnedHome, nonModalColumn,
                     "G28/G30: the home position is taken as the program origin");
            if (hasAxes)
                addMotion(block, MotionType::Rapid, axisTarget(m_state.absolute), -1);
            addMotion(block, MotionType::Rapid, Vec3::Zero(), -1);
            block.flags |= kExtraWords;
            break;
        }
        case 530:
            warnOnce(m_warnedMachine, nonModalColumn,
                     "G53: machine coordinates are read as program coordinates");
            if (hasAxes) {
                const int mode = motionCode >= 0 ? motionCode : m_state.motion;
                if (mode != 0 && mode != 10) {
                    error(nonModalColumn, "G53 needs G0 or G1");
                    return false;
                }
                addMotion(block, mode == 0 ? MotionType::Rapid : MotionType::Linear,
                          axisTarget(true), -1);
                block.flags |= kExtraWords;
            }
            if (motionCode >= 0)
                m_state.motion = motionCode;
            break;
        case 920: {
            const double u = unit();
            const char axes[3] = {'X', 'Y', 'Z'};
            bool any = false;
            for (int a = 0; a < 3; ++a)
                if (m_words.has(axes[a])) {
                    m_state.offset[a] = m_state.position[a] - m_words.get(axes[a]) * u;
                    any = true;
                }
            if (any)
                m_program.offsetChanges.push_back(
                    {static_cast<std::uint32_t>(m_program.blocks.size()), m_state.offset});
            break;
        }
        case 921: case 922:
            m_state.offset.setZero();
            m_program.offsetChanges.push_back(
                {static_cast<std::uint32_t>(m_program.blocks.size()), m_state.offset});
            break;
        default: break; // G10, G92.3: passthrough
        }
        return true;
    }

    if (m_nurbs.active && motionCode >= 0 && motionCode != 62) {
        error(motionColumn, "motion code inside an unfinished G06.2 curve (it needs its closing knots)");
        m_nurbs.active = false;
        return false;
    }
    if (m_g52.active || motionCode == 52 || motionCode == 53) {
        if (m_g52.active && motionCode >= 0 && motionCode != 53) {
            error(motionColumn, "motion inside a G5.2 curve (close the curve with G5.3 first)");
            m_g52.active = false;
            return false;
        }
        if (motionCode >= 0 || hasAxes || m_words.has('P') || m_words.has('L'))
            return linuxNurbsBlock(block, motionCode, motionColumn);
    }
    if (motionCode >= 0)
        m_state.motion = motionCode;
    if (m_state.motion == 62 && (hasAxes || m_words.has('K')))
        return nurbsBlock(block, motionCode == 62);

    if (!hasAxes) {
        // A centre-format arc without axis words ends where it starts: a full circle (P turns),
        // as LinuxCNC reads `G2 I.5 J.5`. With R there is no centre to find.
        if ((motionCode == 20 || motionCode == 30) && !m_words.has('R') &&
            (m_words.has('I') || m_words.has('J') || m_words.has('K'))) {
            if (extraWords)
                block.flags |= kExtraWords;
            return arcMotion(block, motionCode, m_state.position);
        }
        if (motionCode >= 20) {
            error(motionColumn, "arc without end point (X, Y or Z)");
            return false;
        }
        block.kind = BlockKind::Other;
        if (m_words.has('I') || m_words.has('J') || m_words.has('K') || m_words.has('R')) {
            if (m_state.motion < 20)
                warning(m_words.col(m_words.has('I') ? 'I' : m_words.has('J') ? 'J' : m_words.has('K') ? 'K' : 'R'),
                        "arc word without an arc: passed through");
        }
        return true;
    }
    if (m_state.motion < 0) {
        error(m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
              "axis words without a motion mode (G0, G1, G2 or G3)");
        return false;
    }
    if (extraWords)
        block.flags |= kExtraWords;
    const Vec3 target = axisTarget(m_state.absolute);
    switch (m_state.motion) {
    case 51: return quadraticBlock(block, target);
    case 0: return addMotion(block, MotionType::Rapid, target, -1);
    case 10:
        if (!m_state.feedSet)
            warnOnce(m_warnedNoFeed, m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
                     "G1 without a feed rate: the machine's maximum feed applies");
        return addMotion(block, MotionType::Linear, target, -1);
    default:
        if (!m_state.feedSet)
            warnOnce(m_warnedNoFeed, m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
                     "arc without a feed rate: the machine's maximum feed applies");
        return arcMotion(block, m_state.motion, target);
    }
}

bool Reader::run(const util::ProgressSink* progress, const util::CancelToken* cancel)
{
    const std::string& text = m_program.text;
    const std::size_t n = text.size();
    util::ProgressThrottle throttle(progress, "read");
    std::size_t pos = 0;
    // Reserve once from the line count instead of growing (a regrowth copies and doubles the
    // peak memory of the largest arrays). Motions are at most one per line (two for G28 via).
    const std::size_t lineCount =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    m_program.blocks.reserve(lineCount);
    m_program.motions.reserve(lineCount);
    while (pos < n) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string::npos)
            eol = n;
        std::size_t len = eol - pos;
        if (len > 0 && text[pos + len - 1] == '\r')
            --len;
        ++m_line;
        if ((m_line & 0x3fffu) == 0) {
            if (cancel != nullptr && cancel->cancelled()) {
                m_cancelled = true;
                return false;
            }
            throttle.report(static_cast<double>(pos) / static_cast<double>(n));
        }
        Block block;
        block.textOffset = pos;
        block.textLength = static_cast<std::uint32_t>(len);
        block.line = m_line;
        const std::string_view line(text.data() + pos, len);
        pos = eol + 1;

        m_normalized.normalize(line);
        if (m_normalized.hasComment)
            block.flags |= kHasComment;
        if (m_normalized.unclosedCommentColumn != 0) {
            error(m_normalized.unclosedCommentColumn, "comment '(' is not closed on this line");
        } else if (m_normalized.chars.empty()) {
            block.kind = m_normalized.hasComment ? BlockKind::Comment : BlockKind::Empty;
        } else if (m_normalized.chars == "%") {
            block.kind = BlockKind::Other;
        } else {
            std::size_t start = 0;
            if (m_normalized.chars[0] == '/') {
                block.flags |= kBlockDelete;
                start = 1;
            }
            const bool firmware = isFirmwareMCode(m_normalized.chars, start);
            if (!m_parser.parse(m_normalized, start, m_words, firmware)) {
                error(m_parser.errorColumn(), m_parser.errorMessage());
                m_params.discardPending();
            } else {
                if (m_words.programNumber || (firmware && m_words.gCount == 0))
                    block.kind = BlockKind::Other; // its words are the M code's parameters
                else if (!executeLine(block))
                    m_params.discardPending();
                m_params.commit();
                for (int g = 0; g < m_words.gCount; ++g) {
                    const int code = m_words.gCodes[static_cast<std::size_t>(g)];
                    if (code == 0 || code == 10 || code == 20 || code == 30 || code == 51 || code == 62)
                        block.flags |= kExplicitMotion;
                }
            }
        }
        if (m_state.inch)
            block.flags |= kInchUnits;
        if (!m_state.absolute)
            block.flags |= kIncremental;
        if (m_state.arcAbsolute)
            block.flags |= kArcCentersAbsolute;
        block.modal.plane = static_cast<std::uint8_t>(m_state.plane);
        block.modal.motion = static_cast<std::uint8_t>(m_state.motion < 0 ? 0 : m_state.motion / 10 + 1);
        m_program.blocks.push_back(block);
        if (m_errors.size() >= m_options.maxErrors)
            return false;
    }
    // Reported at the line that opened the curve.
    if (m_nurbs.active) {
        m_line = m_nurbs.startLine;
        error(1, "the program ends inside this G06.2 curve (missing closing knots)");
    }
    if (m_g52.active) {
        m_line = m_g52.startLine;
        error(1, "the program ends inside this G5.2 curve (missing G5.3)");
    }
    throttle.report(1.0);
    return m_errors.empty();
}

} // namespace

void planeAxes(Plane plane, int& a0, int& a1, int& an)
{
    a0 = 0; a1 = 1; an = 2;
    if (plane == Plane::ZX) {
        a0 = 2; a1 = 0; an = 1;
    } else if (plane == Plane::YZ) {
        a0 = 1; a1 = 2; an = 0;
    }
}

ArcGeometry arcGeometry(const ArcData& arc, const Vec3& start, const Vec3& end, bool clockwise)
{
    constexpr double kTwoPi = 6.283185307179586476925;
    ArcGeometry g;
    planeAxes(arc.plane, g.a0, g.a1, g.an);
    const double s0 = start[g.a0] - arc.center[g.a0], s1 = start[g.a1] - arc.center[g.a1];
    const double t0 = end[g.a0] - arc.center[g.a0], t1 = end[g.a1] - arc.center[g.a1];
    g.r0 = std::hypot(s0, s1);
    g.r1 = std::hypot(t0, t1);
    g.theta0 = std::atan2(s1, s0);
    double sweep = std::atan2(t1, t0) - g.theta0;
    if (clockwise) {
        while (sweep >= 0.0)
            sweep -= kTwoPi;
    } else {
        while (sweep <= 0.0)
            sweep += kTwoPi;
    }
    g.sweep = sweep + (clockwise ? -kTwoPi : kTwoPi) * arc.extraTurns;
    return g;
}

Vec3 arcPoint(const ArcData& arc, const ArcGeometry& g, const Vec3& start, const Vec3& end, double t)
{
    const double th = g.theta0 + t * g.sweep;
    const double r = g.r0 + t * (g.r1 - g.r0);
    Vec3 p = start;
    p[g.a0] = arc.center[g.a0] + r * std::cos(th);
    p[g.a1] = arc.center[g.a1] + r * std::sin(th);
    p[g.an] = start[g.an] + t * (end[g.an] - start[g.an]);
    return p;
}

ProgramStats computeStats(const Program& program)
{
    ProgramStats s;
    s.lines = program.blocks.size();
    for (const Dwell& d : program.dwells)
        s.dwellSeconds += d.seconds;
    // Every block of a G06.2 or G5.2 curve but the closing one: a motion block of no motion.
    for (const Block& b : program.blocks)
        if (b.kind == BlockKind::Motion && b.motion < 0) {
            ++s.splineBlocks;
            ++s.motionBlocks;
        }
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const Motion& m = program.motions[i];
        const bool moves = (m.end - program.motionStart(i)).norm() > util::kSamePointMm;
        switch (m.type) {
        case MotionType::Rapid: ++s.rapids; break;
        case MotionType::Linear:
            if (moves) {
                ++s.g01Segments;
                ++s.motionBlocks;
            } else {
                ++s.zeroLengthG01;
            }
            break;
        case MotionType::Quadratic:
            ++s.splineBlocks;
            ++s.motionBlocks;
            break;
        case MotionType::Nurbs: // its closing block; the others below
            ++s.splineBlocks;
            ++s.motionBlocks;
            break;
        default:
            ++s.arcs;
            ++s.motionBlocks; // a full circle has start == end and still moves
            break;
        }
    }
    return s;
}

util::Expected<Program> readProgram(std::string text, const ReadOptions& options,
                                    const util::ProgressSink* progress,
                                    const util::CancelToken* cancel)
{
    Program program;
    program.path = options.fileName;
    program.text = std::move(text);
    if (program.text.find('\0') != std::string::npos) {
        const std::size_t at = program.text.find('\0');
        std::uint32_t line = 1, col = 1;
        for (std::size_t i = 0; i < at; ++i) {
            if (program.text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        return util::makeError(ErrorCode::BadInput, "not a text file (NUL byte)",
                               {Diagnostic{Diagnostic::Severity::Error, options.fileName, line, col,
                                           "NUL byte: this is not a G-code text file"}});
    }
    Reader reader(program, options);
    const bool ok = reader.run(progress, cancel);
    if (reader.cancelled())
        return util::makeError(ErrorCode::Cancelled, "reading cancelled");
    if (!ok) {
        auto& errors = reader.errors();
        std::string message = std::to_string(errors.size()) + " error" +
                              (errors.size() == 1 ? "" : "s") + " in " +
                              (options.fileName.empty() ? std::string("<input>") : options.fileName);
        if (errors.size() >= options.maxErrors)
            message += " (stopped after " + std::to_string(options.maxErrors) + ")";
        return util::makeError(ErrorCode::BadInput, std::move(message), std::move(errors));
    }
    return program;
}

util::Expected<Program> readProgramFile(const std::string& path, ReadOptions options,
                                        const util::ProgressSink* progress,
                                        const util::CancelToken* cancel)
{
    auto text = util::readFile(path);
    if (!text)
        return text.takeError();
    if (options.fileName.empty())
        options.fileName = path;
    return readProgram(std::move(text).value(), options, progress, cancel);
}

} // namespace sp::gcode
