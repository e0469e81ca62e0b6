// Cutter radius compensation as LinuxCNC 2.9 computes it in its interpreter (interp_convert.cc's
// convert_*_comp1/comp2, interp_queue.cc): the tool's centre runs one tool radius to the left
// (G41) or right (G42) of the programmed path. The entry move ends tangent to the next
// programmed element; an outside corner gets an arc about the programmed corner point; at an
// inside corner the move before it is cut short where the two offset elements meet, which is
// why a move stays queued (its end may still move) until the next one is known. The same
// refusals, with LinuxCNC's messages. Worked in the plane's coordinates (planeAxes()).
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2.0;
/// LinuxCNC's TOLERANCE_CONCAVE_CORNER: the turn [rad] below which a corner is straight.
constexpr double kConcaveCorner = 0.05;
/// LinuxCNC's TOLERANCE_EQUAL.
constexpr double kEqual = 0.0001;
/// The largest tool diameter taken (G41.1 D, in program units): beyond, the offsets are no
/// longer numbers a machine moves to.
constexpr double kMaxToolDiameter = 1e6;

// LinuxCNC's find_turn: the signed sweep from (x1, y1) to (x2, y2) about the centre, `turn`
// turns counter-clockwise (negative: clockwise).
double findTurn(double x1, double y1, double cx, double cy, int turn, double x2, double y2)
{
    if (turn == 0)
        return 0.0;
    double alpha = std::atan2(y1 - cy, x1 - cx);
    double beta = std::atan2(y2 - cy, x2 - cx);
    if (turn > 0) {
        if (beta <= alpha)
            beta += 2.0 * kPi;
        return beta - alpha + (turn - 1) * 2.0 * kPi;
    }
    if (alpha <= beta)
        alpha += 2.0 * kPi;
    return beta - alpha + (turn + 1) * 2.0 * kPi;
}

// Whether the tool runs inside an arc turning `turn` on `side` (LinuxCNC's TOOL_INSIDE_ARC).
bool insideArc(int side, int turn, int left) { return (side == left && turn > 0) || (side != left && turn < 0); }

} // namespace

// G40, G41, G42, G41.1 and G42.1 (LinuxCNC's convert_cutter_compensation_on and _off).
bool Reader::compensationCode(const LineCodes& codes)
{
    if (codes.compCode < 0)
        return true;
    const std::uint32_t column = codes.compColumn;
    if (codes.compCode == G_40)
        return compensationOff();
    if (m_state.cutterComp || m_comp.side != 0) {
        error(column, "Cannot turn cutter radius comp on when on");
        return false;
    }
    if (m_state.plane == Plane::YZ) {
        error(column, "Cutter radius compensation allowed only in XY, XZ planes");
        return false;
    }
    const bool dynamic = codes.compCode == G_41_1 || codes.compCode == G_42_1;
    const int g = codes.compCode / 10;
    int side = codes.compCode == G_41 || codes.compCode == G_41_1 ? kLeft : kRight;
    double radius = 0.0;
    if (m_options.keepCompensation || (!dynamic && m_tools.empty())) {
        // The controller compensates: the moves are read as programmed, written as read.
        m_state.cutterComp = true;
        if (!m_options.keepCompensation)
            warnOnce(m_warnedNoTools, column,
                     "cutter radius compensation without a tool table (--tool-table): positions are read "
                     "as programmed and written with their G41/G42, for the controller to offset");
        return true;
    }
    if (dynamic) {
        if (!m_words.has('D')) {
            error(column, "G" + std::to_string(g) + ".1 with no D word");
            return false;
        }
        if (!(std::abs(m_words.get('D')) <= kMaxToolDiameter)) {
            error(m_words.col('D'), "G" + std::to_string(g) + ".1 D (the tool's diameter) must be within ±1000000");
            return false;
        }
        radius = m_words.get('D') * unit() / 2.0;
    } else {
        int tool = m_state.toolInSpindle;
        if (m_words.has('D')) {
            const double d = m_words.get('D');
            if (!(std::abs(d) < 1e9)) {
                error(m_words.col('D'), "G" + std::to_string(g) + " requires D word to be a whole number");
                return false;
            }
            tool = static_cast<int>(std::floor(d + 0.5));
            if (!(std::abs(tool - d) < 0.0001)) {
                error(m_words.col('D'), "G" + std::to_string(g) + " requires D word to be a whole number");
                return false;
            }
            if (tool < 0) {
                error(m_words.col('D'), "Negative D word tool radius index used");
                return false;
            }
        }
        const auto it = m_tools.diameters.find(tool);
        if (tool != 0 && it == m_tools.diameters.end()) {
            error(m_words.has('D') ? m_words.col('D') : column,
                  "Requested tool " + std::to_string(tool) + " not found in the tool table");
            return false;
        }
        radius = it == m_tools.diameters.end() ? 0.0 : it->second / 2.0;
    }
    if (radius < 0.0) { // a negative diameter offsets to the other side
        radius = -radius;
        side = side == kLeft ? kRight : kLeft;
    }
    m_comp.side = side;
    m_comp.radius = radius;
    m_comp.firstMove = true;
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "cutter radius compensation (tool radius %.4g mm): the path is the compensated one, "
                  "written without G41/G42 (--keep-compensation leaves it to the controller)",
                  radius);
    warnOnce(m_warnedComp, column, msg);
    return true;
}

// G10 L1, L10 and L11 with R: the tool's radius from here on, as compensation takes it (a tool
// of the table only, as LinuxCNC sets only those). Without a table the data is the controller's.
bool Reader::toolDataBlock(std::uint32_t column)
{
    if (m_tools.empty() || !m_words.has('R'))
        return true;
    const double p = m_words.has('P') ? m_words.get('P') : -1.0;
    const double r = m_words.get('R');
    if (!(p >= 0.0 && p < 1e9) || p != std::floor(p)) {
        error(m_words.has('P') ? m_words.col('P') : column, "G10 L1, L10 and L11 need P, a tool number");
        return false;
    }
    const int tool = static_cast<int>(p);
    if (!m_tools.diameters.count(tool)) {
        error(m_words.col('P'), "Requested tool " + std::to_string(tool) + " not found in the tool table");
        return false;
    }
    if (!(std::abs(2.0 * r) <= kMaxToolDiameter)) {
        error(m_words.col('R'), "G10 R (the tool's radius) must be within ±500000");
        return false;
    }
    m_tools.diameters[tool] = 2.0 * r * unit();
    return true;
}

// G40: the queued move ends where it is, and LinuxCNC's current point is the programmed one
// again (the next move runs from the tool's place to its programmed end).
bool Reader::compensationOff()
{
    if (m_state.cutterComp) {
        m_state.cutterComp = false;
        return true;
    }
    if (compensating() && !m_comp.firstMove) {
        int a0, a1, an;
        planeAxes(m_state.plane, a0, a1, an);
        if (!compMoveEndpoint(m_state.position[a0], m_state.position[a1]))
            return false;
        compDequeue(); // and where the next moves start is not known (no gouge check at its entry)
        m_state.position = m_comp.programmed;
        m_comp.arcNotAllowed = true;
        m_comp.afterOff = true;
    }
    m_comp.side = 0;
    m_comp.radius = 0.0;
    m_comp.firstMove = true;
    return true;
}

// What LinuxCNC refuses while compensation is on, with its messages, checked before the line
// runs: M6 and a change of plane are done before a G40 on the line would end compensation, the
// rest after it (LinuxCNC's order of execution).
bool Reader::compensationAllows()
{
    if (m_comp.side == 0 && !m_state.cutterComp)
        return true;
    bool offHere = false;
    int motion = -1;
    std::uint32_t motionColumn = 1;
    for (int i = 0; i < m_words.gCount; ++i) {
        const int g = m_words.gCodes[static_cast<std::size_t>(i)];
        offHere = offHere || g == G_40;
        if (const GCodeInfo* info = findGCode(g); info != nullptr && info->role == GRole::Motion) {
            motion = g;
            motionColumn = m_words.gColumns[static_cast<std::size_t>(i)];
        }
    }
    const bool hasAxes = m_words.has('X') || m_words.has('Y') || m_words.has('Z');
    const char* refused = nullptr;
    std::uint32_t column = 1;
    for (int i = 0; i < m_words.mCount && refused == nullptr; ++i)
        if (m_words.mCodes[static_cast<std::size_t>(i)] == 6) {
            refused = "Cannot change tools with cutter radius compensation on";
            column = m_words.mColumns[static_cast<std::size_t>(i)];
        }
    for (int i = 0; i < m_words.gCount && refused == nullptr; ++i) {
        const int g = m_words.gCodes[static_cast<std::size_t>(i)];
        column = m_words.gColumns[static_cast<std::size_t>(i)];
        if ((g == G_17 && m_state.plane != Plane::XY) || (g == G_18 && m_state.plane != Plane::ZX) ||
            (g == G_19 && m_state.plane != Plane::YZ))
            refused = "Cannot change planes with cutter radius compensation on";
        else if (offHere)
            continue;
        else if (g == G_53 && hasAxes)
            refused = "Cannot use g53 with cutter radius comp";
        else if (g >= G_54 && g <= G_59_3)
            refused = "Cannot change coordinate systems with cutter radius compensation on";
        else if (g == G_52 || g == G_92 || g == G_92_1 || g == G_92_2 || g == G_92_3)
            refused = "Cannot change axis offsets with cutter radius comp";
        else if (g == G_43 || g == G_43_1 || g == G_43_2 || g == G_49)
            refused = "Cannot change tool offset with cutter radius compensation on";
        else if (g == G_61 || g == G_61_1 || g == G_64)
            refused = "Cannot change control mode with cutter radius compensation on";
        else if (g == G_28 || g == G_30)
            refused = "Cannot use g28 or g30 with cutter radius comp";
        else if (g == G_10 && m_words.has('L') && m_words.has('P') &&
                 (m_words.get('L') == 2.0 || m_words.get('L') == 20.0) &&
                 (m_words.get('P') == 0.0 || m_words.get('P') == static_cast<double>(m_state.system)))
            refused = "Cannot change the active coordinate system with cutter radius compensation on";
        else if (g == G_5 || g == G_5_1)
            refused = "Cannot convert spline with cutter radius compensation";
        else if (g == G_33 || g == G_33_1)
            refused = "Bug code not g0 or g1";
        else if (g == G_76)
            refused = "Cannot use G76 threading cycle with cutter radius compensation on";
    }
    const int mode = motion >= 0 ? motion : m_state.motion;
    if (refused == nullptr && !offHere && isCannedCycle(mode) && (motion >= 0 || hasAxes)) {
        refused = "Cannot use canned cycles with cutter compensation on";
        column = motionColumn;
    }
    if (refused == nullptr)
        return true;
    error(column, refused);
    return false;
}

// LinuxCNC's find_ends with compensation on: a coordinate not given, or given incrementally,
// is the programmed point's, not the tool's.
Vec3 Reader::compensatedTarget() const
{
    Vec3 t = axisTarget(m_state.absolute);
    if (m_comp.firstMove)
        return t;
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a)
        if (!m_words.has(axes[a]))
            t[a] = m_comp.programmed[a]; // exactly: a move along the normal alone is one
        else if (!m_state.absolute)
            t[a] = m_comp.programmed[a] + m_words.get(axes[a]) * unit();
    return t;
}

// An arc of the compensated path about (cx, cy), in the plane; its centre's normal coordinate
// is where it starts.
std::int32_t Reader::compArcData(double cx, double cy)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    ArcData arc;
    arc.center = m_state.position;
    arc.center[a0] = cx;
    arc.center[a1] = cy;
    arc.plane = m_state.plane;
    m_program.arcs.push_back(arc);
    return static_cast<std::int32_t>(m_program.arcs.size() - 1);
}

bool Reader::compEnqueue(Block& block, MotionType type, double x, double y, double z, std::int32_t arc,
                                double d0, double d1, double turns, int turn)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    Vec3 end;
    end[a0] = x;
    end[a1] = y;
    end[an] = z;
    if (!addMotion(block, type, end, arc))
        return false;
    ++m_program.compensatedMoves;
    CutterComp::Queued q;
    q.motion = m_program.motions.size() - 1;
    q.d0 = d0;
    q.d1 = d1;
    q.turns = turns;
    q.turn = turn;
    q.arc = arc >= 0;
    m_comp.queue.push_back(q);
    return true;
}

// LinuxCNC's move_endpoint_and_flush: the queued moves end at (x, y) now; a line that would run
// backwards or an arc that would sweep further than programmed gouges.
bool Reader::compMoveEndpoint(double x, double y)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const std::uint32_t column = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    for (const CutterComp::Queued& q : m_comp.queue) {
        Motion& m = m_program.motions[q.motion];
        if (q.arc) {
            const ArcData& a = m_program.arcs[static_cast<std::size_t>(m.arc)];
            const double r1 = std::hypot(m.end[a0] - a.center[a0], m.end[a1] - a.center[a1]);
            const double r2 = std::hypot(x - a.center[a0], y - a.center[a1]);
            const double l2 = findTurn(m_comp.endpoint[0], m_comp.endpoint[1], a.center[a0], a.center[a1], q.turn, x, y);
            if (std::abs(r1 - r2) > 0.01 * unit()) {
                error(column, "BUG: cutter compensation has generated an invalid arc with mismatched radii");
                return false;
            }
            if (q.turns != 0.0 && m_comp.endpointValid && std::abs(l2) > std::abs(q.turns) + 0.001) {
                error(column, "Arc move in concave corner cannot be reached by the tool without gouging");
                return false;
            }
        } else {
            const double dot = q.d0 * (x - m_comp.endpoint[0]) + q.d1 * (y - m_comp.endpoint[1]);
            if (m_comp.endpointValid && dot < 0.0) {
                error(column, m.type == MotionType::Rapid
                                  ? "Straight traverse in concave corner cannot be reached by the tool without gouging"
                                  : "Straight feed in concave corner cannot be reached by the tool without gouging");
                return false;
            }
        }
        m.end[a0] = x;
        m.end[a1] = y;
    }
    if (!m_comp.queue.empty())
        m_state.position = m_program.motions[m_comp.queue.back().motion].end;
    compDequeue();
    compSetEndpoint(x, y);
    return true;
}

// A G0 or G1 with compensation on (LinuxCNC's convert_straight_comp1 and comp2).
bool Reader::compStraight(Block& block, bool rapid, const Vec3& target)
{
    if (m_comp.firstMove)
        return compEntryStraight(block, rapid, target);
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const MotionType type = rapid ? MotionType::Rapid : MotionType::Linear;
    const double cx = m_state.position[a0], cy = m_state.position[a1], cz = m_state.position[an];
    const double opx = m_comp.programmed[a0], opy = m_comp.programmed[a1];
    const double px = target[a0], py = target[a1], pz = target[an];
    m_comp.programmed = target;
    if (px == opx && py == opy) // no motion in the plane: the tool moves along the normal only
        return compEnqueue(block, type, cx, cy, pz, -1, 0.0, 0.0, 0.0, 0);
    const bool left = m_comp.side == kLeft;
    const double r = m_comp.radius;
    double theta = std::atan2(cy - opy, cx - opx); // the tool's side of the last move's end
    double alpha = std::atan2(py - opy, px - opx); // the new move's direction
    double beta = 0.0;
    if (left) {
        if (theta < alpha)
            theta += 2.0 * kPi;
        beta = theta - alpha - kHalfPi;
    } else {
        if (alpha < theta)
            alpha += 2.0 * kPi;
        beta = alpha - theta - kHalfPi;
    }
    const double gamma = left ? kHalfPi : -kHalfPi;
    const double endX = px + r * std::cos(alpha + gamma), endY = py + r * std::sin(alpha + gamma);
    double midX = opx + r * std::cos(alpha + gamma), midY = opy + r * std::sin(alpha + gamma);
    const bool frontArc = !m_comp.queue.empty() && m_comp.queue.front().arc;
    const int frontTurn = frontArc ? m_comp.queue.front().turn : 0;
    // Concave: the corner turns towards the tool; or, over the top of an arc the tool is outside
    // of into a line turning back (an "h" shape), LinuxCNC keeps the tool above and to the side.
    const bool concave = beta < -kConcaveCorner || beta > kPi + kConcaveCorner ||
                         (beta > kPi - kConcaveCorner && frontArc && ((!left && frontTurn > 0) || (left && frontTurn < 0)));
    if (!concave && beta > kConcaveCorner) {
        // An outside corner: an arc about the programmed corner (a rapid goes straight there).
        if (!compMoveEndpoint(cx, cy))
            return false;
        const bool ok = rapid ? compEnqueue(block, MotionType::Rapid, midX, midY, cz, -1, 0.0, 0.0, 0.0, 0)
                              : compEnqueue(block, left ? MotionType::ArcCW : MotionType::ArcCCW, midX, midY, cz,
                                            compArcData(opx, opy), 0.0, 0.0, 0.0, left ? -1 : 1);
        if (!ok)
            return false;
        compDequeue();
        compSetEndpoint(midX, midY);
    } else if (concave) {
        if (!frontArc) {
            // Line to line: the last move ends where the two offset lines meet.
            const double halfCorner = (beta + kPi) / 2.0;
            if (halfCorner == 0.0) {
                error(m_words.gCount > 0 ? m_words.gColumns[0] : 1, "Zero degree inside corner is invalid for cutter compensation");
                return false;
            }
            const double retreat = r / std::tan(halfCorner);
            midX = cx + retreat * std::cos(theta + gamma);
            midY = cy + retreat * std::sin(theta + gamma);
        } else if (!compConcaveAfterArc(px, py, opx, opy, midX, midY)) {
            return false;
        }
        if (!compMoveEndpoint(midX, midY))
            return false;
    } else {
        // Straight on, or off an arc along its tangent.
        compDequeue();
        compSetEndpoint(cx, cy);
    }
    return compEnqueue(block, type, endX, endY, pz, -1, px - opx, py - opy, 0.0, 0);
}

// The entry move: it ends one radius to the side of its programmed end, perpendicular to it.
bool Reader::compEntryStraight(Block& block, bool rapid, const Vec3& target)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const double cx = m_state.position[a0], cy = m_state.position[a1];
    const double px = target[a0], py = target[a1];
    const double r = m_comp.radius;
    if (std::hypot(px - cx, py - cy) <= r) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
              "Length of cutter compensation entry move is not greater than the tool radius");
        return false;
    }
    const double alpha = std::atan2(py - cy, px - cx) + (m_comp.side == kLeft ? kHalfPi : -kHalfPi);
    compSetEndpoint(cx, cy);
    m_comp.firstMove = false;
    m_comp.programmed = target;
    return compEnqueue(block, rapid ? MotionType::Rapid : MotionType::Linear, px + r * std::cos(alpha),
                       py + r * std::sin(alpha), target[an], -1, std::cos(alpha), std::sin(alpha), 0.0, 0);
}

// An inside corner from the queued (compensated) arc into a line towards (px, py): where the
// arc, one radius off the line, ends.
bool Reader::compConcaveAfterArc(double px, double py, double opx, double opy, double& midX, double& midY)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const CutterComp::Queued& prev = m_comp.queue.front();
    const Motion& pm = m_program.motions[prev.motion];
    const ArcData& pa = m_program.arcs[static_cast<std::size_t>(pm.arc)];
    const double c1 = pa.center[a0], c2 = pa.center[a1];
    const double oldRadius = std::hypot(c2 - pm.end[a1], c1 - pm.end[a0]);
    const double r = m_comp.radius;
    const bool inside = insideArc(m_comp.side, prev.turn, kLeft);
    const double baseDir = std::atan2(py - opy, px - opx);
    const double theta = prev.turn > 0 ? baseDir + kHalfPi : baseDir - kHalfPi;
    const double phi = std::atan2(c2 - opy, c1 - opx);
    const double programmedRadius = inside ? oldRadius + r : oldRadius - r;
    // The old centre's distance from the new line, and from the tool's path beside it.
    const double d = programmedRadius * std::cos(theta - phi);
    const double l = (inside ? d - r : d + r) / oldRadius;
    if (l > 1.0 || l < -1.0) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
              "Arc to straight motion makes a corner the compensated tool can't fit in without gouging");
        return false;
    }
    const bool plus = inside ? prev.turn < 0 : prev.turn > 0;
    const double angle = (plus ? std::acos(l) : -std::acos(l)) + theta + kPi;
    midX = c1 + oldRadius * std::cos(angle);
    midY = c2 + oldRadius * std::sin(angle);
    return true;
}

// A G2 or G3 with compensation on (LinuxCNC's convert_arc_comp1 and comp2): the centre from
// the tool's place for the entry arc, from the programmed point after it.
bool Reader::compArc(Block& block, int code, const Vec3&)
{
    const Vec3 target = compensatedTarget();
    const Vec3 from = m_comp.firstMove ? m_state.position : m_comp.programmed;
    Vec3 center;
    if (!arcCenter(code, from, target, center))
        return false;
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const int turn = code == G_2 ? -1 : 1;
    const double arcRadius = m_comp.firstMove ? std::hypot(center[a0] - from[a0], center[a1] - from[a1])
                                              : std::hypot(center[a0] - target[a0], center[a1] - target[a1]);
    if (arcRadius <= m_comp.radius && insideArc(m_comp.side, turn, kLeft)) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1, "Tool radius not less than arc radius with comp");
        return false;
    }
    return m_comp.firstMove ? compEntryArc(block, code, target, center) : compArcAfter(block, code, target, center);
}

// The entry arc: its end one radius off the programmed end, towards the centre or away from it,
// on an arc through the tool's place with its centre on the line from that end to the
// programmed centre.
bool Reader::compEntryArc(Block& block, int code, const Vec3& target, const Vec3& center)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const double cx = m_state.position[a0], cy = m_state.position[a1];
    double endX = target[a0], endY = target[a1];
    const double r = m_comp.radius;
    const std::uint32_t column = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    if (std::hypot(endX - cx, endY - cy) <= r) {
        error(column, "Radius of cutter compensation entry arc is not greater than the tool radius");
        return false;
    }
    const int turn = code == G_2 ? -1 : 1;
    const double gamma = insideArc(m_comp.side, turn, kLeft) ? std::atan2(center[a1] - endY, center[a0] - endX)
                                                             : std::atan2(endY - center[a1], endX - center[a0]);
    m_comp.firstMove = false;
    m_comp.programmed = target;
    endX += r * std::cos(gamma);
    endY += r * std::sin(gamma);
    // The new centre: on the line from the new end towards the programmed centre, as far from
    // the tool's place as from the new end.
    const double halfChord = std::hypot(cy - endY, cx - endX) / 2.0;
    const double towardCenter = std::atan2(center[a1] - endY, center[a0] - endX);
    const double cosA = std::cos(std::atan2(cy - endY, cx - endX) - towardCenter);
    if (std::abs(cosA) < kEqual) {
        error(column, "Tool radius not less than arc radius with comp");
        return false;
    }
    const double reach = halfChord / cosA;
    const double ncx = endX + reach * std::cos(towardCenter), ncy = endY + reach * std::sin(towardCenter);
    const double spiral = (m_state.inch ? m_options.machine.arcSpiralToleranceInch : m_options.machine.arcSpiralToleranceMm) * unit();
    if (std::abs(std::hypot(ncx - endX, ncy - endY) - std::hypot(ncx - cx, ncy - cy)) > spiral) {
        error(column, "Bug in tool radius comp");
        return false;
    }
    return compEnqueue(block, code == G_2 ? MotionType::ArcCW : MotionType::ArcCCW, endX, endY, target[an],
                       compArcData(ncx, ncy), 0.0, 0.0, findTurn(cx, cy, ncx, ncy, turn, endX, endY), turn);
}

// An arc after the entry move: the same centre, its radius one tool radius larger (tool
// outside) or smaller (inside); the corner before it as for a line.
bool Reader::compArcAfter(Block& block, int code, const Vec3& target, const Vec3& center)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const double cx = m_state.position[a0], cy = m_state.position[a1], cz = m_state.position[an];
    const double opx = m_comp.programmed[a0], opy = m_comp.programmed[a1];
    const double endX = target[a0], endY = target[a1];
    const double centerX = center[a0], centerY = center[a1];
    const bool left = m_comp.side == kLeft;
    const int turn = code == G_2 ? -1 : 1;
    const double r = m_comp.radius;
    const double arcRadius = std::hypot(centerX - endX, centerY - endY);
    double theta = std::atan2(cy - opy, cx - opx);
    theta = left ? theta - kHalfPi : theta + kHalfPi;  // the last move's direction at its end
    double delta = std::atan2(centerY - opy, centerX - opx);
    const double alpha = code == G_3 ? delta - kHalfPi : delta + kHalfPi; // the arc's at its start
    double beta = left ? theta - alpha : alpha - theta;
    beta = beta > 1.5 * kPi ? beta - 2.0 * kPi : beta < -kHalfPi ? beta + 2.0 * kPi : beta;
    const bool inside = insideArc(m_comp.side, turn, kLeft);
    const double gamma = inside ? std::atan2(centerY - endY, centerX - endX) : std::atan2(endY - centerY, endX - centerX);
    if (!inside)
        delta += kPi;
    const double newX = endX + r * std::cos(gamma), newY = endY + r * std::sin(gamma);
    const double sweep = findTurn(opx, opy, centerX, centerY, turn, endX, endY);
    const MotionType type = code == G_2 ? MotionType::ArcCW : MotionType::ArcCCW;
    m_comp.programmed = target;
    // Concave, and (LinuxCNC's special case) a tangent join over the top of an arc the tool is
    // outside of (the middle of an "m", the top of an "h").
    if (beta < -kConcaveCorner || beta > kPi + kConcaveCorner ||
        (std::abs(beta - kPi) < kConcaveCorner && !inside)) {
        double midX = 0.0, midY = 0.0;
        if (!compConcaveBeforeArc(centerX, centerY, arcRadius, beta, theta, turn, midX, midY) ||
            !compMoveEndpoint(midX, midY))
            return false;
    } else if (beta > kConcaveCorner) {
        // An outside corner: first an arc about the programmed corner.
        const double midX = opx + r * std::cos(delta), midY = opy + r * std::sin(delta);
        compDequeue();
        if (!compEnqueue(block, left ? MotionType::ArcCW : MotionType::ArcCCW, midX, midY, cz, compArcData(opx, opy),
                         0.0, 0.0, 0.0, left ? -1 : 1))
            return false;
        compDequeue();
        compSetEndpoint(midX, midY);
    } else {
        compDequeue();
        compSetEndpoint(cx, cy);
    }
    return compEnqueue(block, type, newX, newY, target[an], compArcData(centerX, centerY), 0.0, 0.0, sweep, turn);
}

// An inside corner into an arc: where the queued move (a line, or an arc) meets the arc's
// offset path.
bool Reader::compConcaveBeforeArc(double centerX, double centerY, double arcRadius, double beta, double theta,
                                  int turn, double& midX, double& midY)
{
    int a0, a1, an;
    planeAxes(m_state.plane, a0, a1, an);
    const double r = m_comp.radius;
    const bool inside = insideArc(m_comp.side, turn, kLeft);
    const std::uint32_t column = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    const bool frontArc = !m_comp.queue.empty() && m_comp.queue.front().arc;
    if (!frontArc) {
        // Line to arc.
        const double along = arcRadius * std::sin(beta - kHalfPi);
        const double fromCenter = inside ? arcRadius - r : arcRadius + r;
        const double l = (inside ? along + r : along - r) / fromCenter;
        if (l > 1.0 || l < -1.0) {
            error(column, "Arc move in concave corner cannot be reached by the tool without gouging");
            return false;
        }
        const double angle = inside ? (turn > 0 ? theta + std::asin(l) : theta - std::asin(l))
                                    : (turn > 0 ? theta + kPi - std::asin(l) : theta + kPi + std::asin(l));
        midX = centerX + fromCenter * std::cos(angle);
        midY = centerY + fromCenter * std::sin(angle);
        return true;
    }
    // Arc to arc: where the two offset circles meet.
    const CutterComp::Queued& prev = m_comp.queue.front();
    const Motion& pm = m_program.motions[prev.motion];
    const ArcData& pa = m_program.arcs[static_cast<std::size_t>(pm.arc)];
    const double p1 = pa.center[a0], p2 = pa.center[a1];
    const double oldRadius = std::hypot(p2 - pm.end[a1], p1 - pm.end[a0]);
    const double newRadius = inside ? arcRadius - r : arcRadius + r;
    const double between = std::hypot(p2 - centerY, p1 - centerX);
    if (oldRadius == 0.0 || between == 0.0) {
        error(column, "Arc to arc motion is invalid because the arcs have the same center");
        return false;
    }
    const double a = (oldRadius * oldRadius + between * between - newRadius * newRadius) / (2.0 * oldRadius * between);
    if (a > 1.0 || a < -1.0) {
        error(column, "Arc to arc motion makes a corner the compensated tool can't fit in without gouging");
        return false;
    }
    const double pullback = std::acos(a);
    const double towards = std::atan2(centerY - p2, centerX - p1);
    const bool plus = insideArc(m_comp.side, prev.turn, kLeft) ? turn > 0 : turn < 0;
    const double dir = plus ? towards + pullback : towards - pullback;
    midX = p1 + oldRadius * std::cos(dir);
    midY = p2 + oldRadius * std::sin(dir);
    return true;
}

} // namespace sp::gcode::detail
