// The reader's moves: the target of a line's axis words, the motions it adds (rapids, lines,
// arcs), the axes a program has set, and the feed a move needs.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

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
    if (m_words.hasPolarDistance || m_words.hasPolarAngle) {
        // LinuxCNC's polar coordinates, about the origin of the XY plane: absolute, the
        // distance and angle given replace the current point's; incremental, they add to them.
        constexpr double kDeg = 3.14159265358979323846 / 180.0;
        const double px = m_state.position.x() - m_state.offset.x(), py = m_state.position.y() - m_state.offset.y();
        double r = std::hypot(px, py), th = std::atan2(py, px);
        const double dr = m_words.polarDistance * u, dth = m_words.polarAngle * kDeg;
        if (absolute) {
            if (m_words.hasPolarDistance)
                r = dr;
            if (m_words.hasPolarAngle)
                th = dth;
        } else {
            r += m_words.hasPolarDistance ? dr : 0.0;
            th += m_words.hasPolarAngle ? dth : 0.0;
        }
        target.x() = r * std::cos(th) + m_state.offset.x();
        target.y() = r * std::sin(th) + m_state.offset.y();
    }
    return target;
}

bool Reader::addMotion(Block& block, MotionType type, const Vec3& end, std::int32_t arc, std::uint8_t curveAxes)
{
    // A block may make two motions (G28 via an intermediate point): it points at its first;
    // both point back at the block.
    if (block.motion < 0)
        block.motion = static_cast<std::int32_t>(m_program.motions.size());
    block.kind = BlockKind::Motion;
    if (type == MotionType::Rapid || type == MotionType::Linear)
        m_comp.arcNotAllowed = false;
    Motion m;
    m.end = end;
    m.type = type;
    m.arc = arc;
    m.block = static_cast<std::uint32_t>(m_program.blocks.size());
    m.feed = m_state.feedSet ? m_state.feedRaw * unit() / util::kSecondsPerMinute : 0.0;
    if (m_syncPitch > 0.0 && type != MotionType::Rapid) {
        // Spindle-synchronised: one pitch per revolution, whatever F and G93 say.
        m.feed = m_syncPitch * m_state.spindleRpm / util::kSecondsPerMinute;
    } else if (m_state.feedPerRev && type != MotionType::Rapid) {
        // G95: F per revolution at S revolutions per minute.
        if (!(m_state.spindleRpm > 0.0)) {
            error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
                  "feed per revolution (G95) needs a spindle speed S");
            return false;
        }
        m.feed = m_state.feedRaw * unit() * m_state.spindleRpm / util::kSecondsPerMinute;
    } else if (m_state.inverseTime && type != MotionType::Rapid) {
        // G93: the move lasts 1/F minutes, so its feed is its length times F.
        if (!m_words.has('F')) {
            error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
                  "inverse-time feed (G93): every feed move needs its own F word");
            return false;
        }
        double length = (end - m_state.position).norm();
        if (arc >= 0 && (type == MotionType::ArcCW || type == MotionType::ArcCCW)) {
            const ArcData& a = m_program.arcs[static_cast<std::size_t>(arc)];
            const ArcGeometry g = arcGeometry(a, m_state.position, end, type == MotionType::ArcCW);
            length = std::hypot(0.5 * (g.r0 + g.r1) * std::abs(g.sweep), end[g.an] - m_state.position[g.an]);
        }
        m.feed = m_words.get('F') * length / util::kSecondsPerMinute;
    }
    if (m_state.cutterComp) {
        // The controller offsets these moves by the tool radius: they are written as they came.
        block.flags |= kExtraWords;
        ++m_program.compensatedMoves;
    }
    m.axisWords = m_words.has('X') || m_words.has('Y') || m_words.has('Z') || m_words.hasPolarDistance ||
                  m_words.hasPolarAngle;
    m.knownBefore = m_state.known;
    m_state.known |= static_cast<std::uint8_t>(axesSetByWords(m_state.absolute) | curveAxes);
    m.known = m_state.known;
    m_program.motions.push_back(m);
    if (type != MotionType::Rapid && !m_program.onKnownAxes(m_program.motions.size() - 1))
        unknownStart(m);
    m_state.position = end;
    return true;
}

// A feed move from a position the program has not set: counted, and named once.
void Reader::unknownStart(const Motion& m)
{
    ++m_program.unknownStartMoves;
    if (m_warnedUnknownStart)
        return;
    std::string axes;
    for (int a = 0; a < 3; ++a)
        if (!(m.knownBefore & (1u << a)))
            axes += std::string(axes.empty() ? "" : ", ") + "XYZ"[a];
    warnOnce(m_warnedUnknownStart, m_words.gCount > 0 ? m_words.gColumns[0] : 1,
             "feed move from a position the program has not set (" + axes +
                 " not known): such moves are written as they are and not fitted");
}

// The axes the block's words put at a position of the program's frame: those written in
// absolute mode, and X and Y of a polar point given by both its distance and angle.
std::uint8_t Reader::axesSetByWords(bool absolute) const
{
    if (!absolute)
        return 0;
    std::uint8_t set = 0;
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a)
        if (m_words.has(axes[a]))
            set |= static_cast<std::uint8_t>(1u << a);
    if (m_words.hasPolarDistance && m_words.hasPolarAngle)
        set |= kKnownX | kKnownY;
    return set;
}

// After a move whose end the program's frame does not tell (G28, G30 to the home position,
// G53 in machine coordinates): the axes it moved are not known any more.
void Reader::forgetMovedAxes(std::size_t firstMotion)
{
    const Vec3& before = m_program.motionStart(firstMotion);
    std::uint8_t moved = 0;
    for (std::size_t i = firstMotion; i < m_program.motions.size(); ++i)
        for (int a = 0; a < 3; ++a)
            if (m_program.motions[i].end[a] != before[a])
                moved |= static_cast<std::uint8_t>(1u << a);
    m_state.known &= static_cast<std::uint8_t>(~moved);
    m_program.motions.back().known = m_state.known;
}

// The centre of the line's arc from `start` to `target`, from its R or its centre words
// (LinuxCNC's arc_data_r and arc_data_ijk); false after an error.
bool Reader::arcCenter(int code, const Vec3& start, const Vec3& target, Vec3& center)
{
    // Plane axes (first, second) and the normal (helical) axis.
    int a0 = 0, a1 = 1, an = 2;
    planeAxes(m_state.plane, a0, a1, an);
    const char l0 = "IJK"[a0], l1 = "IJK"[a1]; // the center-offset letters of those axes
    const double u = unit();
    const bool ccw = code == G_3;
    center = start;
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
        const double spiral = (m_state.inch ? m_options.machine.arcSpiralToleranceInch : m_options.machine.arcSpiralToleranceMm) * u;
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
    return true;
}

bool Reader::arcMotion(Block& block, int code, const Vec3& target)
{
    if (m_comp.arcNotAllowed) {
        error(m_words.gCount > 0 ? m_words.gColumns[0] : 1,
              "The move just after exiting cutter compensation mode must be straight, not an arc");
        return false;
    }
    if (compensating())
        return compArc(block, code, target);
    Vec3 center;
    if (!arcCenter(code, m_state.position, target, center))
        return false;
    const bool ccw = code == G_3;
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

// A line with a motion code but no axis words: a full circle, a cycle where the tool is, a
// move of no length, or nothing but words passed through.
bool Reader::motionWithoutAxes(Block& block, const LineCodes& codes, bool extraWords, bool modeChanged)
{
    const int code = codes.motion;
    // A centre-format arc without axis words ends where it starts: a full circle (P turns),
    // as LinuxCNC reads `G2 I.5 J.5`. With R there is no centre to find.
    if ((code == G_2 || code == G_3) && !m_words.has('R') &&
        (m_words.has('I') || m_words.has('J') || m_words.has('K'))) {
        if (extraWords)
            block.flags |= kExtraWords;
        return hasFeed(code, codes.motionColumn) && arcMotion(block, code, m_state.position);
    }
    if (code == G_2 || code == G_3) {
        error(codes.motionColumn, "arc without end point (X, Y or Z)");
        return false;
    }
    if (isCannedCycle(code))
        return cycleMotion(block, code, modeChanged); // at the current position
    // `G0` or `G1` alone (as in `G1 F100`) is a move to where the tool is: LinuxCNC makes
    // it one (of no length), and so does the reading.
    if (code == G_0 || code == G_1) {
        if (extraWords)
            block.flags |= kExtraWords;
        if (code == G_1 && !hasFeed(code, codes.motionColumn))
            return false;
        if (compensating())
            return compStraight(block, code == G_0, compensatedTarget());
        return addMotion(block, code == G_0 ? MotionType::Rapid : MotionType::Linear, m_state.position, -1);
    }
    block.kind = BlockKind::Other;
    if ((m_words.has('I') || m_words.has('J') || m_words.has('K') || m_words.has('R')) && m_state.motion < 20)
        warning(m_words.col(m_words.has('I') ? 'I' : m_words.has('J') ? 'J' : m_words.has('K') ? 'K' : 'R'),
                "arc word without an arc: passed through");
    return true;
}

// The motion of the line in the motion mode now in force, to the axis words' target.
bool Reader::motionToTarget(Block& block, bool modeChanged)
{
    const Vec3 target = axisTarget(m_state.absolute);
    const char axis = m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z';
    const int mode = m_state.motion;
    if (isCannedCycle(mode))
        return cycleMotion(block, mode, modeChanged);
    switch (mode) {
    case G_33: case G_33_1: return syncedMotion(block, mode, target);
    case G_76: return threadingCycle(block, target);
    case G_5_1: return quadraticBlock(block, target);
    case G_0:
        return compensating() ? compStraight(block, true, compensatedTarget()) : addMotion(block, MotionType::Rapid, target, -1);
    case G_1:
        if (!hasFeed(mode, m_words.col(axis)))
            return false;
        return compensating() ? compStraight(block, false, compensatedTarget())
                              : addMotion(block, MotionType::Linear, target, -1);
    default: return hasFeed(mode, m_words.col(axis)) && arcMotion(block, mode, target);
    }
}

// A feed move (G1, an arc, a canned cycle: `mode`, its G code × 10) needs a feed rate other
// than 0, as LinuxCNC's interpreter says (with its words); an F0 is named at its word, a feed
// never set at `column`.
bool Reader::hasFeed(int mode, std::uint32_t column)
{
    if (m_state.feedSet || m_state.inverseTime)
        return true;
    error(m_words.has('F') ? m_words.col('F') : column,
          mode == G_1                ? "Cannot do g1 with zero feed rate"
          : mode == G_2 || mode == G_3 ? "Cannot make arc with zero feed rate"
                                     : "Cannot feed with zero feed rate");
    return false;
}

} // namespace sp::gcode::detail
