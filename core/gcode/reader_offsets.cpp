// The reader's coordinate systems, as LinuxCNC keeps them: the nine work offsets G54–G59.3 in
// parameters 5221… (G10 L2 sets one, G10 L20 sets one so that the tool is where the words say),
// the local offset of G52 and G92 in 5211–5213, machine coordinates (G53) and the two home
// positions (G28/G30, stored by G28.1/G30.1 in 5161… and 5181…). Positions are kept in one
// frame, the machine's; a program coordinate is the position less the work and local offsets
// (Program::offsetChanges), which the export writes back.
//
// The parameters hold millimetres, SplinePost's machine unit (LinuxCNC keeps them in its
// machine's units, rs274 alone in inches): a program that assigns them directly is read in mm.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

namespace {

constexpr int kLocalParameters = 5211; ///< G52/G92: X Y Z; 5210 is 1 while it is applied
constexpr int kHomeParameters = 5161;  ///< G28: X Y Z; G30's at 5181

// X of system n (1 … 9): 5221 for G54, 5241 for G55, … 5381 for G59.3.
constexpr int systemParameters(int n) { return 5201 + 20 * n; }

int systemOf(int g)
{
    switch (g) {
    case G_54: return 1;
    case G_55: return 2;
    case G_56: return 3;
    case G_57: return 4;
    case G_58: return 5;
    case G_59: return 6;
    case G_59_1: return 7;
    case G_59_2: return 8;
    case G_59_3: return 9;
    default: return 0;
    }
}

} // namespace

Vec3 Reader::parameterPoint(int first) const
{
    return {m_params.numbered(first), m_params.numbered(first + 1), m_params.numbered(first + 2)};
}

void Reader::setParameterPoint(int first, const Vec3& p)
{
    for (int a = 0; a < 3; ++a)
        m_params.setNumbered(first + a, p[a]);
}

void Reader::offsetsChanged()
{
    m_state.offset = m_state.workOffset + m_state.localOffset;
    m_program.offsetChanges.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), m_state.offset});
}

// G54 … G59.3: the system's offset from its parameters. Selecting the active one changes
// nothing (LinuxCNC: "continuing to use same coordinate system").
void Reader::selectSystem(int g)
{
    const int n = systemOf(g);
    if (n == m_state.system)
        return;
    m_state.system = n;
    m_params.setNumbered(kSystemParameter, n);
    m_state.workOffset = parameterPoint(systemParameters(n));
    offsetsChanged();
}

// G10 L2 and L20 set a system's offset (P0: the active one); L1, L10 and L11 set tool data, of
// which the reading keeps the radius (toolDataBlock(); tool lengths are the controller's).
bool Reader::offsetDataBlock(std::uint32_t column)
{
    if (!m_words.has('L') && !m_words.has('P')) {
        // Marlin's and RepRapFirmware's G10 without L: a firmware retraction, no motion of XYZ.
        warnOnce(m_warnedPrinterCode, column, "G10 without L (firmware retraction) is a printer firmware code: "
                                              "passed through as written");
        return true;
    }
    const int l = m_words.has('L') ? static_cast<int>(std::lround(m_words.get('L'))) : -1;
    if (l == 1 || l == 10 || l == 11)
        return toolDataBlock(column);
    if (l == 0)
        return true;
    if (l != 2 && l != 20) {
        error(column, "Line with G10 does not have L0, L1, L10, L11, L2, or L20");
        return false;
    }
    const char* form = l == 2 ? "G10 L2" : "G10 L20";
    const double p = m_words.has('P') ? m_words.get('P') : -1.0;
    if (!(p >= 0.0 && p <= 9.0) || p != std::round(p)) {
        error(m_words.has('P') ? m_words.col('P') : column, std::string("P value out of range (0-9) with ") + form);
        return false;
    }
    if (m_words.has('R') && m_words.get('R') != 0.0) {
        error(m_words.col('R'), std::string(form) + " R (a rotation of the XY plane) is not supported");
        return false;
    }
    const int n = p == 0.0 ? m_state.system : static_cast<int>(p);
    const int first = systemParameters(n);
    const double u = unit();
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a) {
        if (!m_words.has(axes[a]))
            continue;
        const double v = m_words.get(axes[a]) * u;
        // L20: the offset that puts the tool at v in that system, through the local offset.
        m_params.setNumbered(first + a, l == 2 ? v : m_state.position[a] - m_state.localOffset[a] - v);
        const auto bit = static_cast<std::uint8_t>(1u << a);
        if (l == 20 && n == m_state.system && !(m_state.known & bit)) {
            // The program coordinate is the word's now, wherever the tool is (as G92 makes it).
            m_state.knownByOffset |= bit;
            m_state.known |= bit;
        }
    }
    if (n == m_state.system) {
        m_state.workOffset = parameterPoint(first);
        offsetsChanged();
    }
    return true;
}

// G52 sets the local offset to its words; G92 so that the tool is where its words say; G92.1
// clears it and its parameters, G92.2 clears it and keeps them, G92.3 applies them again.
bool Reader::localOffsetBlock(int code, std::uint32_t column)
{
    const double u = unit();
    const char axes[3] = {'X', 'Y', 'Z'};
    if (code == G_92 && m_words.has('E'))
        m_state.ePosition = m_words.get('E'); // a printer's E position, which no offset holds
    if (code == G_52 || code == G_92) {
        bool any = m_words.has('E');
        for (int a = 0; a < 3; ++a) {
            if (!m_words.has(axes[a]))
                continue;
            any = true;
            const double v = m_words.get(axes[a]) * u;
            m_state.localOffset[a] = code == G_52 ? v : m_state.position[a] - m_state.workOffset[a] - v;
            const auto bit = static_cast<std::uint8_t>(1u << a);
            if (code == G_92 && !(m_state.known & bit)) {
                // The program coordinate is the word's now, wherever the tool is.
                m_state.knownByOffset |= bit;
                m_state.known |= bit;
            }
        }
        if (!any) {
            error(column, "All axes missing with g52 or g92");
            return false;
        }
        if (m_words.has('X') || m_words.has('Y') || m_words.has('Z')) {
            setParameterPoint(kLocalParameters, m_state.localOffset);
            m_params.setNumbered(kLocalParameters - 1, 1.0);
            offsetsChanged();
        }
        return true;
    }
    if (code == G_92_3) {
        m_state.localOffset = parameterPoint(kLocalParameters);
        m_params.setNumbered(kLocalParameters - 1, 1.0);
    } else {
        m_state.localOffset.setZero();
        m_params.setNumbered(kLocalParameters - 1, 0.0);
        if (code == G_92_1)
            setParameterPoint(kLocalParameters, Vec3::Zero());
        m_state.known &= static_cast<std::uint8_t>(~m_state.knownByOffset);
        m_state.knownByOffset = 0;
    }
    offsetsChanged();
    return true;
}

// G28/G30: a rapid to the point of the axis words (if any), then those axes (all of them
// without words) to the home position of parameters 5161… or 5181…, in machine coordinates.
// G28.1/G30.1 store where the tool is there. The home position is the machine's: where the
// tool is after it in the program's frame is not known to the export.
bool Reader::homeBlock(Block& block, int code, bool hasAxes, std::uint32_t column)
{
    const int first = code == G_28 || code == G_28_1 ? kHomeParameters : kHomeParameters + 20;
    if (code == G_28_1 || code == G_30_1) {
        if (hasAxes) {
            error(column, "Cannot use axis values without a g code that uses them");
            return false;
        }
        setParameterPoint(first, m_state.position);
        return true;
    }
    const Vec3 via = axisTarget(m_state.absolute);
    const Vec3 home = parameterPoint(first);
    const char axes[3] = {'X', 'Y', 'Z'};
    Vec3 end = via;
    std::uint8_t homed = 0;
    for (int a = 0; a < 3; ++a)
        if (!hasAxes || m_words.has(axes[a])) {
            end[a] = home[a];
            homed |= static_cast<std::uint8_t>(1u << a);
        }
    if (!addMotion(block, MotionType::Rapid, via, -1) || !addMotion(block, MotionType::Rapid, end, -1))
        return false;
    m_state.known &= static_cast<std::uint8_t>(~homed);
    m_program.motions.back().known = m_state.known;
    block.flags |= kExtraWords;
    return true;
}

// G53 G0/G1: the axis words are machine coordinates, absolute. Where the tool is then in the
// program's frame depends on the controller's offsets: those axes are not known after it.
bool Reader::machineMove(Block& block, const LineCodes& codes)
{
    const std::uint32_t column = codes.nonModalColumn;
    const int mode = codes.motion >= 0 ? codes.motion : m_state.motion;
    if (mode != G_0 && mode != G_1) {
        error(column, "Must use g0 or g1 with g53");
        return false;
    }
    if (!m_state.absolute) {
        error(column, "Cannot use g53 incremental");
        return false;
    }
    const double u = unit();
    Vec3 target = m_state.position;
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a)
        if (m_words.has(axes[a]))
            target[a] = m_words.get(axes[a]) * u;
    const std::size_t first = m_program.motions.size();
    if (mode == G_1 && !hasFeed(mode, column))
        return false;
    if (!addMotion(block, mode == G_0 ? MotionType::Rapid : MotionType::Linear, target, -1))
        return false;
    forgetMovedAxes(first);
    block.flags |= kExtraWords;
    return true;
}

} // namespace sp::gcode::detail
