// The reader's codes of one line: which are motion, non-modal and settings, each setting
// applied, the non-modal codes (dwell, offsets, homes) and the order LinuxCNC executes them in.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

// The G codes of the line, from the code table: unknown and refused codes and two codes of
// one modal group are errors (G80 beside a motion code is ignored, as LinuxCNC does); modal
// settings take effect here; the motion and the non-modal code are kept for later.
bool Reader::classifyCodes(Block& block, LineCodes& codes)
{
    const std::size_t errorsBefore = m_errors.size();
    int groupCode[16];
    std::fill(std::begin(groupCode), std::end(groupCode), -1);
    for (int i = 0; i < m_words.gCount; ++i) {
        const int g = m_words.gCodes[static_cast<std::size_t>(i)];
        const std::uint32_t col = m_words.gColumns[static_cast<std::size_t>(i)];
        const GCodeInfo* info = findGCode(g);
        if (!info) {
            error(col, "unknown G code " + gCodeName(g));
            continue;
        }
        if (isSmoothingModeWord(g)) {
            codes.otherCodes = true; // Fanuc's G05 P10000 / G05.1 Q1: passed through
            continue;
        }
        if (info->role == GRole::Refused) {
            error(col, gCodeName(g) + " (" + info->what + ") is not supported");
            continue;
        }
        if (info->group >= 0) {
            int& seen = groupCode[info->group];
            const bool cancelBeside = info->group == 1 && (g == G_80 || seen == G_80);
            if (seen >= 0 && !cancelBeside) {
                error(col, info->group == 1 ? "two motion codes on one line (" + gCodeName(seen) + " and " +
                                                  gCodeName(g) + ")"
                                            : "two G codes of modal group " + std::to_string(info->group) +
                                                  " on one line (" + gCodeName(seen) + " and " + gCodeName(g) + ")");
                continue;
            }
            if (seen < 0 || seen == G_80)
                seen = g; // G80 gives way to the motion code beside it
        }
        if (info->role == GRole::Motion) {
            codes.motion = g;
            codes.motionColumn = col;
        } else if (info->role == GRole::NonModal) {
            codes.nonModal = g;
            codes.nonModalColumn = col;
        } else {
            applySetting(block, g, codes);
            if (codes.compCode == g)
                codes.compColumn = col;
        }
    }
    return m_errors.size() == errorsBefore;
}

// Fanuc's and Mitsubishi's smoothing-mode words, which the export writes around its G06.2
// curves: G05 P10000 / G05 P0 (high-precision contour control), G05.1 Q1 / Q0 (AI contour
// control). A line with G5 and P alone, or G5.1 and Q alone, moves nothing: LinuxCNC's G5
// and G5.1 need I J (and P Q) and an end point.
bool Reader::isSmoothingModeWord(int g) const
{
    const auto only = [&](char letter) {
        for (char c = 'A'; c <= 'Z'; ++c)
            if (c != letter && c != 'G' && c != 'N' && m_words.has(c))
                return false;
        return m_words.has(letter);
    };
    return (g == G_5 && only('P')) || (g == G_5_1 && only('Q'));
}

// A printer's E word on a line that ran: the E position it reaches and, on a G1, G2 or G3 that
// made one motion, what it extrudes along it (Program::extrusions). G92 E is an offset.
void Reader::noteExtrusion(const Block& block)
{
    for (int g = 0; g < m_words.gCount; ++g)
        if (m_words.gCodes[static_cast<std::size_t>(g)] == G_92)
            return;
    const double e = m_words.get('E');
    const double delta = m_state.eRelative ? e : e - m_state.ePosition;
    m_state.ePosition = m_state.eRelative ? m_state.ePosition + e : e;
    int decimals = 0;
    while (decimals < 6 && std::abs(std::round(e * std::pow(10.0, decimals)) / std::pow(10.0, decimals) - e) > 1e-9)
        ++decimals;
    m_program.extrusionDecimals = std::max(m_program.extrusionDecimals, decimals);
    const std::size_t mi = m_program.motions.size() - 1;
    if (block.motion < 0 || static_cast<std::size_t>(block.motion) != mi)
        return; // no motion, or several (a cycle): its E is the position's only
    const MotionType type = m_program.motions[mi].type;
    if (type != MotionType::Linear && type != MotionType::ArcCW && type != MotionType::ArcCCW)
        return;
    bool plainCodes = true;
    for (int g = 0; g < m_words.gCount; ++g) {
        const int c = m_words.gCodes[static_cast<std::size_t>(g)];
        plainCodes = plainCodes && (c == G_0 || c == G_1 || c == G_2 || c == G_3);
    }
    Extrusion x;
    x.hasE = true;
    x.onlyE = type == MotionType::Linear && plainCodes && m_words.mCount == 0 &&
              (m_words.present & ~(kPlainMotionLetters | letterBit('E'))) == 0 && !(block.flags & kBlockDelete) &&
              !m_normalized.executedComment;
    x.relative = m_state.eRelative;
    x.word = e;
    x.delta = delta;
    if (m_program.extrusions.size() <= mi)
        m_program.extrusions.resize(mi + 1);
    m_program.extrusions[mi] = x;
}

// A modal setting of the line (GRole::Setting).
void Reader::applySetting(Block& block, int g, LineCodes& codes)
{
    codes.otherCodes = true;
    switch (g) {
    case G_17: m_state.plane = Plane::XY; break;
    case G_18: m_state.plane = Plane::ZX; break;
    case G_19: m_state.plane = Plane::YZ; break;
    case G_20: setUnits(true); break;
    case G_21: setUnits(false); break;
    case G_90: m_state.absolute = true; m_state.eRelative = false; break;
    case G_91: m_state.absolute = false; m_state.eRelative = true; break;
    case G_90_1: m_state.arcAbsolute = true; break;
    case G_91_1: m_state.arcAbsolute = false; break;
    case G_94: case G_93: case G_95:
        // The feed mode; a change of it clears F, as in LinuxCNC (the next feed move needs one).
        if (m_state.inverseTime != (g == G_93) || m_state.feedPerRev != (g == G_95)) {
            m_state.feedRaw = 0.0;
            m_state.feedSet = false;
        }
        m_state.inverseTime = g == G_93;
        m_state.feedPerRev = g == G_95;
        break;
    case G_40: case G_41: case G_41_1: case G_42: case G_42_1: // after F, S and M (compensationCode())
        codes.compCode = g;
        break;
    case G_61: case G_61_1: case G_64: block.flags |= kPathControl; break;
    case G_11: // a printer's firmware unretraction: the extruder only
        warnOnce(m_warnedPrinterCode, 1, "G11 (firmware unretraction) is a printer firmware code: passed through as written");
        break;
    case G_29:
        // A printer's bed levelling: it probes, then moves to where it started; the program's
        // motion goes on from there.
        warnOnce(m_warnedPrinterCode, 1, "G29 (bed levelling) is a printer firmware code: passed through as written");
        break;
    case G_80: m_state.motion = -1; break;
    case G_98: m_state.retractToR = false; break;
    case G_99: m_state.retractToR = true; break;
    case G_54: case G_55: case G_56: case G_57: case G_58: case G_59: case G_59_1: case G_59_2: case G_59_3:
        selectSystem(g);
        break;
    default: break; // tool length, spindle mode, G8: passed through
    }
}

// F, S and the M codes of the line: the feed and spindle state its motion runs with.
bool Reader::feedAndSpindle()
{
    if (m_words.has('F') && !m_state.inverseTime) {
        const double f = m_words.get('F');
        if (f < 0.0) {
            error(m_words.col('F'), "negative feed rate");
            return false;
        }
        m_state.feedRaw = f;
        m_state.feedSet = f > 0.0;
    }
    if (m_words.has('S')) {
        const double rpm = m_words.get('S');
        if (!(rpm >= 0.0) || rpm > kMaxSpindleRpm) {
            error(m_words.col('S'), "spindle speed S must be from 0 to 1000000 rev/min");
            return false;
        }
        m_state.spindleRpm = rpm;
    }
    if (m_words.has('T') && m_words.get('T') >= 0.0 && m_words.get('T') < 1e9)
        m_state.toolSelected = static_cast<int>(m_words.get('T') + 0.5); // M6 puts it in the spindle
    int groupCode[11];
    std::fill(std::begin(groupCode), std::end(groupCode), -1);
    // The spindle starts and stops before the motion of its line (RS274/NGC's order of execution).
    for (int i = 0; i < m_words.mCount; ++i) {
        const int mc = m_words.mCodes[static_cast<std::size_t>(i)];
        if (const int group = mCodeGroup(mc); group >= 0) {
            if (groupCode[group] >= 0) {
                error(m_words.mColumns[static_cast<std::size_t>(i)],
                      "two M codes of one modal group on one line (M" + std::to_string(groupCode[group]) +
                          " and M" + std::to_string(mc) + ")");
                return false;
            }
            groupCode[group] = mc;
        }
        if (mc == 82 || mc == 83)
            m_state.eRelative = mc == 83; // a printer's E mode
        if (mc == 6)
            m_state.toolInSpindle = m_state.toolSelected;
        if (mc == 61 && m_words.has('Q') && m_words.get('Q') >= 0.0 && m_words.get('Q') < 1e9)
            m_state.toolInSpindle = static_cast<int>(m_words.get('Q') + 0.5);
        if (mc == 3 || mc == 4)
            m_state.spindleTurning = true;
        else if (mc == 5 || mc == 2 || mc == 30)
            m_state.spindleTurning = false;
    }
    return true;
}

// A non-modal code (group 0) takes the line's axis words for itself. Returns whether the line
// is done; `ok` is false after an error.
bool Reader::nonModalBlock(Block& block, const LineCodes& codes, bool hasAxes, bool& ok)
{
    block.kind = BlockKind::Other;
    const std::uint32_t column = codes.nonModalColumn;
    switch (codes.nonModal) {
    case G_4: {
        // RS274/NGC and LinuxCNC: P in seconds; Fanuc's G04 X and printer firmware's S are
        // seconds too. (Fanuc's G04 P counts milliseconds: such programs should use X.)
        const char word = m_words.has('P') ? 'P' : m_words.has('X') ? 'X' : m_words.has('S') ? 'S' : 0;
        if (word == 0) {
            warning(column, "G4 dwell without P");
        } else {
            const double s = m_words.get(word);
            if (!(s >= 0.0) || s > 1e6)
                error(m_words.col(word), "dwell time must be from 0 to 1000000 s");
            else
                m_program.dwells.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), s});
        }
        break;
    }
    case G_28: case G_30: case G_28_1: case G_30_1:
        ok = homeBlock(block, codes.nonModal, hasAxes, column);
        break;
    case G_53:
        if (hasAxes)
            ok = machineMove(block, codes);
        if (codes.motion >= 0)
            m_state.motion = codes.motion;
        break;
    case G_10: ok = offsetDataBlock(column); break;
    case G_52: case G_92: case G_92_1: case G_92_2: case G_92_3:
        ok = localOffsetBlock(codes.nonModal, column);
        break;
    default: break;
    }
    // A G4 P dwell takes no axis words: a motion on its line runs after it (LinuxCNC). In
    // Fanuc's G04 X form the X is the time.
    if (!(codes.nonModal == G_4 && m_words.has('P') && (hasAxes || codes.motion >= 0)))
        return true;
    block.flags |= kExtraWords;
    return false;
}

// One line, in RS274/NGC's order: codes and modal settings, feed and spindle, the non-modal
// code, then the motion.
bool Reader::executeLine(Block& block)
{
    LineCodes codes;
    if (!compensationAllows() || !classifyCodes(block, codes))
        return false;
    const bool compensatedBefore = compensating() || m_comp.side != 0;
    if (!feedAndSpindle() || !compensationCode(codes))
        return false;
    // A block the export writes anew: its G40–G42 dropped, its motions the compensated ones.
    m_compBlock = compensatedBefore || m_comp.side != 0;

    const bool extraAxes = (m_words.present & kExtraAxisLetters) != 0;
    const bool polar = m_words.hasPolarDistance || m_words.hasPolarAngle;
    if (polar && (m_words.has('X') || m_words.has('Y'))) {
        error(m_words.polarColumn, "polar coordinates and X or Y on one line");
        return false;
    }
    if (polar && m_state.plane != Plane::XY) {
        error(m_words.polarColumn, "polar coordinates need the XY plane (G17)");
        return false;
    }
    // A rotary or extra axis moves too (its XYZ stay); so does a polar word.
    const bool hasAxes = m_words.has('X') || m_words.has('Y') || m_words.has('Z') || extraAxes || polar;
    const bool extraWords = (m_words.present & ~kPlainMotionLetters) != 0 || m_words.mCount > 0 ||
                            codes.otherCodes || (block.flags & kBlockDelete) || m_normalized.executedComment;
    if (extraAxes)
        warnOnce(m_warnedExtraAxes, m_words.col(m_words.has('A') ? 'A' : m_words.has('B') ? 'B' : 'C'),
                 "rotary or extra axis words (A B C U V W) are passed through; such blocks are "
                 "kept as they are and their XYZ motion is read as linear");
    if (codes.nonModal >= 0) {
        bool ok = true;
        if (nonModalBlock(block, codes, hasAxes, ok))
            return ok;
    }

    const int motionCode = codes.motion;
    if (m_nurbs.active && motionCode >= 0 && motionCode != G_6_2) {
        error(codes.motionColumn, "motion code inside an unfinished G06.2 curve (it needs its closing knots)");
        m_nurbs.active = false;
        return false;
    }
    if (m_g52.active || motionCode == G_5_2 || motionCode == G_5_3) {
        if (m_g52.active && motionCode >= 0 && motionCode != G_5_3) {
            error(codes.motionColumn, "motion inside a G5.2 curve (close the curve with G5.3 first)");
            m_g52.active = false;
            return false;
        }
        if (motionCode >= 0 || hasAxes || m_words.has('P') || m_words.has('L'))
            return linuxNurbsBlock(block, motionCode, codes.motionColumn);
    }
    const int previousMotion = m_state.motion;
    if (motionCode >= 0)
        m_state.motion = motionCode;
    const bool modeChanged = m_state.motion != previousMotion;
    // The initial level of canned cycles (LinuxCNC's cycle_il) holds from the first cycle until a
    // motion mode that is not a cycle (G0–G3, G80, ...) is set: a G81 after a G83 keeps it.
    if (!isCannedCycle(m_state.motion))
        m_state.cycleLevelSet = false;
    if (m_state.motion == G_6_2 && (hasAxes || m_words.has('K')))
        return nurbsBlock(block, motionCode == G_6_2);
    if (!hasAxes)
        return motionWithoutAxes(block, codes, extraWords, modeChanged);
    if (m_state.motion < 0) {
        error(m_words.col(m_words.has('X') ? 'X' : m_words.has('Y') ? 'Y' : 'Z'),
              "axis words without a motion mode (G0, G1, G2 or G3)");
        return false;
    }
    if (extraWords)
        block.flags |= kExtraWords;
    return motionToTarget(block, modeChanged);
}

} // namespace sp::gcode::detail
