#include "core/gcode/reader.h"
#include "core/gcode/siemens_poly.h"

#include "core/gcode/code_table.h"

#include "core/gcode/control_flow.h"
#include "core/gcode/line_parser.h"
#include "core/geometry/nurbs.h"
#include "core/util/file_io.h"
#include "core/util/number_text.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>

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
constexpr double kMaxSpindleRpm = 1e6;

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

// The line of `text` that starts at `pos`: its length without the terminator (\n or \r\n) and
// where the next line starts.
struct LineSpan {
    std::size_t length, next;
};
LineSpan lineAt(const std::string& text, std::size_t pos)
{
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos)
        eol = text.size();
    std::size_t len = eol - pos;
    if (len > 0 && text[pos + len - 1] == '\r')
        --len;
    return {len, eol + 1};
}

struct ModalState {
    int motion = -1; ///< G code × 10 of the active motion mode, −1 none yet
    Plane plane = Plane::XY;
    bool inch = false;
    bool absolute = true;
    bool arcAbsolute = false; ///< G90.1
    /// A printer's E: relative (M83, or G91 as Marlin takes it) or absolute (M82, G90), and the
    /// E position the program has reached (G92 E sets it) [the program's units].
    bool eRelative = false;
    double ePosition = 0.0;
    bool inverseTime = false; ///< G93: F is the inverse of each move's duration [1/min]
    bool feedPerRev = false;  ///< G95: F is per revolution of the spindle
    // Canned cycles (G73, G74, G81–G86, G89), as LinuxCNC keeps them between blocks.
    bool retractToR = true;   ///< G99 (LinuxCNC's rs274 starts so), else G98: back to the start level
    double cycleZ = 0.0, cycleR = 0.0, cycleP = 0.0, cycleQ = 0.0; ///< the last given [program units]
    double cycleI = 0.0, cycleJ = 0.0, cycleK = 0.0; ///< G87's offsets and top, the last given
    bool cycleLevelSet = false;
    double cycleLevel = 0.0;  ///< Z where the cycles began [mm, start frame]
    double feedRaw = 0.0;     ///< F as written, in units per minute
    bool feedSet = false;
    double spindleRpm = 0.0;  ///< S as written [rev/min]
    bool spindleTurning = false; ///< M3 or M4 in effect (not M5)
    bool cutterComp = false;  ///< G41/G42 (or .1) in effect, until G40
    Vec3 position = Vec3::Zero(); ///< [mm], start frame
    Vec3 offset = Vec3::Zero();   ///< G92 offset [mm]: program coordinate = position − offset
    /// The axes whose position the program has set (Motion::known): none at the start, since
    /// the tool may be anywhere there.
    std::uint8_t known = 0;
    /// Axes a G92 made known where the position was not: G92.1 and G92.2 make them unknown again.
    std::uint8_t knownByOffset = 0;
};

/// LinuxCNC's read-only named parameters the reader answers (interp_namedparams.cc), by name.
enum class LiveName { X, Y, Z, Metric, Imperial, Absolute, Incremental, InverseTime, UnitsPerMinute,
                      UnitsPerRev, Feed, Rpm, SpindleOn, CallLevel, Plane, MotionMode, RetractRPlane,
                      RetractOldZ, IjkAbsolute, LatheRadius, LatheDiameter };

const std::unordered_map<std::string, LiveName>& liveNames()
{
    static const std::unordered_map<std::string, LiveName> names = {
        {"_X", LiveName::X}, {"_Y", LiveName::Y}, {"_Z", LiveName::Z}, {"_METRIC", LiveName::Metric},
        {"_IMPERIAL", LiveName::Imperial}, {"_ABSOLUTE", LiveName::Absolute},
        {"_INCREMENTAL", LiveName::Incremental}, {"_INVERSE_TIME", LiveName::InverseTime},
        {"_UNITS_PER_MINUTE", LiveName::UnitsPerMinute}, {"_UNITS_PER_REV", LiveName::UnitsPerRev},
        {"_FEED", LiveName::Feed}, {"_RPM", LiveName::Rpm}, {"_SPINDLE_ON", LiveName::SpindleOn},
        {"_CALL_LEVEL", LiveName::CallLevel}, {"_PLANE", LiveName::Plane},
        {"_MOTION_MODE", LiveName::MotionMode}, {"_RETRACT_R_PLANE", LiveName::RetractRPlane},
        {"_RETRACT_OLD_Z", LiveName::RetractOldZ}, {"_IJK_ABSOLUTE_MODE", LiveName::IjkAbsolute},
        {"_LATHE_RADIUS_MODE", LiveName::LatheRadius}, {"_LATHE_DIAMETER_MODE", LiveName::LatheDiameter},
    };
    return names;
}

class Reader : private LiveParameters {
public:
    Reader(Program& program, const ReadOptions& options)
        : m_program(program), m_options(options), m_parser(m_params)
    {
        m_state.position = options.initialPosition;
        m_program.start = options.initialPosition;
        m_params.setLive(this);
    }

    bool run(const util::ProgressSink* progress, const util::CancelToken* cancel);
    std::vector<Diagnostic>& errors() { return m_errors; }
    bool cancelled() const { return m_cancelled; }

private:
    double position(int axis) const override
    {
        return (m_state.position[axis] - m_state.offset[axis]) / unit();
    }
    bool value(const std::string& name, double& out) const override
    {
        const auto& names = liveNames();
        const auto it = names.find(name);
        if (it == names.end())
            return false;
        const ModalState& s = m_state;
        switch (it->second) {
        case LiveName::X: out = position(0); break;
        case LiveName::Y: out = position(1); break;
        case LiveName::Z: out = position(2); break;
        case LiveName::Metric: out = s.inch ? 0.0 : 1.0; break;
        case LiveName::Imperial: out = s.inch ? 1.0 : 0.0; break;
        case LiveName::Absolute: out = s.absolute ? 1.0 : 0.0; break;
        case LiveName::Incremental: out = s.absolute ? 0.0 : 1.0; break;
        case LiveName::InverseTime: out = s.inverseTime ? 1.0 : 0.0; break;
        case LiveName::UnitsPerMinute: out = s.inverseTime || s.feedPerRev ? 0.0 : 1.0; break;
        case LiveName::UnitsPerRev: out = s.feedPerRev ? 1.0 : 0.0; break;
        case LiveName::Feed: out = s.feedRaw; break;
        case LiveName::Rpm: out = s.spindleRpm; break;
        case LiveName::SpindleOn: out = s.spindleTurning ? 1.0 : 0.0; break;
        case LiveName::CallLevel: out = static_cast<double>(m_params.callDepth()); break;
        case LiveName::Plane: out = s.plane == Plane::XY ? 170.0 : s.plane == Plane::ZX ? 180.0 : 190.0; break;
        case LiveName::MotionMode: out = s.motion < 0 ? 800.0 : s.motion; break;
        case LiveName::RetractRPlane: out = s.retractToR ? 1.0 : 0.0; break;
        case LiveName::RetractOldZ: out = s.retractToR ? 0.0 : 1.0; break;
        case LiveName::IjkAbsolute: out = s.arcAbsolute ? 1.0 : 0.0; break;
        case LiveName::LatheRadius: out = 1.0; break; // G7 is refused
        case LiveName::LatheDiameter: out = 0.0; break;
        }
        return true;
    }
    void error(std::uint32_t column, std::string message)
    {
        m_errors.push_back(Diagnostic{Diagnostic::Severity::Error, *m_fileName, m_line,
                                      column, std::move(message)});
    }
    void warning(std::uint32_t column, std::string message)
    {
        ++m_program.warningCount;
        if (m_program.warnings.size() < m_options.maxWarnings)
            m_program.warnings.push_back(Diagnostic{Diagnostic::Severity::Warning,
                                                    *m_fileName, m_line, column,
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
    /// The codes of one line, as classifyCodes() found them.
    struct LineCodes {
        int motion = -1; ///< the motion code (group 1), or −1
        std::uint32_t motionColumn = 0;
        int nonModal = -1; ///< the non-modal code (group 0), or −1
        std::uint32_t nonModalColumn = 0;
        bool otherCodes = false; ///< modal settings besides the motion (the block is kept as written)
        bool compActive = false; ///< cutter compensation starts here
    };
    bool executeLine(Block& block);
    bool classifyCodes(Block& block, LineCodes& codes);
    bool isSmoothingModeWord(int g) const;
    bool polyBlock(Block& block, std::size_t start);
    void noteExtrusion(const Block& block);
    void applySetting(Block& block, int g, LineCodes& codes);
    bool feedAndSpindle();
    bool nonModalBlock(Block& block, const LineCodes& codes, bool hasAxes, bool& ok);
    void offsetBlock(int code);
    bool motionWithoutAxes(Block& block, const LineCodes& codes, bool extraWords, bool modeChanged);
    bool motionToTarget(Block& block, bool modeChanged);
    void readLine(std::uint64_t offset, std::uint32_t length);
    std::string evaluatedText(std::string_view line) const;
    void keepUnread(std::size_t pos);
    void finishBlock(Block& block);
    static bool mayHaveControlFlow(std::string_view text);
    bool indexLines(std::uint64_t from, std::uint32_t file);
    void setLine(std::uint32_t li);
    std::size_t fileOf(std::uint32_t li) const;
    bool statementValues(const OStatement& st, std::vector<double>& values, bool one);
    std::int32_t findSub(const std::string& label);
    std::int64_t runStatement(std::uint32_t li, std::int32_t k);
    std::int64_t subroutineStatement(const OStatement& st, std::uint32_t li);
    std::int64_t loopStatement(const OStatement& st, std::uint32_t li, std::int32_t k);
    /// Adds a motion; `curveAxes`: the axes a spline's control-point blocks set.
    bool addMotion(Block& block, MotionType type, const Vec3& end, std::int32_t arc, std::uint8_t curveAxes = 0);
    std::uint8_t axesSetByWords(bool absolute) const;
    bool hasFeed(int mode, std::uint32_t column);
    void unknownStart(const Motion& m);
    void forgetMovedAxes(std::size_t firstMotion);
    bool arcMotion(Block& block, int code, const Vec3& target);
    /// The levels of a canned cycle's holes [mm, start frame].
    struct CycleLevels {
        double r = 0.0, bottom = 0.0, clear = 0.0; ///< R, Z, and where each hole ends
        double middle = 0.0;                       ///< G87: the top of the counterbore (K)
        double offsetX = 0.0, offsetY = 0.0;       ///< G87: I, J
        double peck = 0.0, peckClearance = 0.0;    ///< G73/G83: Q, and how far above the last depth
    };
    bool cycleMotion(Block& block, int code, bool modeChanged);
    bool cycleWords(int code, bool modeChanged, int& repeats);
    bool cycleHole(Block& block, int code, double x, double y, const CycleLevels& h);
    bool syncedMotion(Block& block, int code, const Vec3& target);
    bool threadingCycle(Block& block, const Vec3& target);
    struct ThreadWords {
        double i = 0.0, j = 0.0, k = 0.0, pitch = 0.0; ///< [mm]
        int springs = 0;
    };
    bool threadingWords(ThreadWords& t);
    bool quadraticBlock(Block& block, const Vec3& target);
    bool nurbsBlock(Block& block, bool first);
    bool linuxNurbsBlock(Block& block, int code, std::uint32_t column);
    bool addSplineCurve(Block& block, const geometry::NurbsCurve& curve, std::uint8_t axes, const char* code,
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
        std::uint8_t axes = 0;   ///< the axes its control points set (Motion::known)
    } m_nurbs;
    struct LinuxNurbsInProgress {
        bool active = false;
        int order = 3;
        std::vector<Vec3> cps;
        std::vector<double> weights;
        std::uint32_t startLine = 0;
        std::uint8_t axes = 0; ///< the axes its control points set (Motion::known)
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
    double m_syncPitch = 0.0; ///< > 0 while a spindle-synchronised move is added [mm/rev]
    bool m_unitsSeen = false;
    bool m_warnedHome = false, m_warnedMachine = false,
         m_warnedExtraAxes = false, m_warnedComp = false, m_warnedSplineApprox = false,
         m_warnedUnknownStart = false, m_warnedPrinterCode = false;

    // O-word control flow (only where the program has statements; control_flow.h).
    struct SourceFile {
        std::string name;
        std::uint32_t firstLine = 0, endLine = 0; ///< into m_lines
    };
    static constexpr std::size_t kMaxCallDepth = 10; ///< LinuxCNC's INTERP_SUB_ROUTINE_LEVELS
    static constexpr std::uint32_t kNoLine = 0xffffffffu;
    bool m_controlFlow = false;
    bool m_programEnd = false; ///< M2, M30 or the closing % ran: nothing after it runs
    bool m_contentSeen = false; ///< a line other than a blank one was read
    bool m_openedWithPercent = false; ///< the first such line was %
    const std::string* m_fileName = nullptr; ///< for diagnostics: the file of the line running
    std::vector<std::pair<std::uint64_t, std::uint32_t>> m_lines; ///< offset and length of every line
    std::vector<SourceFile> m_files; ///< the program, then subroutine files as they are called
    std::vector<std::int32_t> m_controlAt; ///< per line: its statement, or −1
    std::vector<OStatement> m_statements;
    std::unordered_map<std::string, std::int32_t> m_subs; ///< label → Sub statement
    std::vector<std::uint32_t> m_calls; ///< lines of the calls in progress
    std::unordered_map<std::int32_t, long> m_repeats; ///< repeat statement → passes left
    bool m_loopBack = false;             ///< the next repeat is reached from its endrepeat
    // LinuxCNC's doing_break and doing_continue (interp_o_word.cc): set by break and continue,
    // and cleared only where its interpreter clears them, so that they outlive their loop as
    // there: after a break out of a while, the next do-while ends without looping back once;
    // after a continue in a do-while, the next break out of a while loops back to its test.
    bool m_doingBreak = false;
    bool m_doingContinue = false;
    std::uint32_t m_conditionAt = kNoLine; ///< an elseif reached by the false branch before it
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

// The cycle's words: the plane, those needed where the cycle starts, the sticky values, and
// the repeats L. False after an error.
bool Reader::cycleWords(int code, bool modeChanged, int& repeats)
{
    ModalState& s = m_state;
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    auto fail = [&](const char* message) {
        error(col, message);
        return false;
    };
    if (s.plane != Plane::XY)
        return fail("canned cycles in the XZ or YZ plane are not supported");
    if (modeChanged && !m_words.has('Z'))
        return fail("a canned cycle needs Z the first time");
    if (modeChanged && !m_words.has('R'))
        return fail("a canned cycle needs R the first time");
    if (code == 870) {
        if (modeChanged && !(m_words.has('I') && m_words.has('J') && m_words.has('K')))
            return fail("the back-boring cycle G87 needs I, J and K the first time");
        if (!s.spindleTurning)
            return fail("spindle not turning in G87 (it needs M3 or M4)");
    }
    if ((code == 820 || code == 860 || code == 890) && modeChanged && !m_words.has('P'))
        return fail("this canned cycle needs its dwell P");
    if ((code == 730 || code == 830) && modeChanged && !m_words.has('Q'))
        return fail("a peck-drilling cycle needs its peck depth Q");
    const std::pair<char, double*> sticky[] = {{'Z', &s.cycleZ}, {'R', &s.cycleR}, {'P', &s.cycleP},
                                               {'Q', &s.cycleQ}, {'I', &s.cycleI}, {'J', &s.cycleJ},
                                               {'K', &s.cycleK}};
    for (const auto& [letter, value] : sticky)
        if (m_words.has(letter) && (code == 870 || (letter != 'I' && letter != 'J' && letter != 'K')))
            *value = m_words.get(letter);
    repeats = 1;
    if (m_words.has('L')) {
        const double l = m_words.get('L');
        if (!(l >= 1.0 && l <= 100000.0) || std::abs(l - std::round(l)) > 1e-9) {
            error(m_words.col('L'), "canned cycle repeat L must be a whole number from 1 to 100000");
            return false;
        }
        repeats = static_cast<int>(std::lround(l));
    }
    return true;
}

// One hole of a cycle at (x, y), from R down and back to the clearance height.
bool Reader::cycleHole(Block& block, int code, double x, double y, const CycleLevels& h)
{
    auto traverse = [&](double z) { return addMotion(block, MotionType::Rapid, Vec3(x, y, z), -1); };
    auto offsetTraverse = [&](double z) {
        return addMotion(block, MotionType::Rapid, Vec3(x + h.offsetX, y + h.offsetY, z), -1);
    };
    auto feed = [&](double z) { return addMotion(block, MotionType::Linear, Vec3(x, y, z), -1); };
    auto dwell = [&](double seconds) {
        if (seconds > 0.0)
            m_program.dwells.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), seconds});
        return true;
    };
    const double p = m_state.cycleP;
    switch (code) {
    case 810: return feed(h.bottom) && traverse(h.clear);
    case 820: return feed(h.bottom) && dwell(p) && traverse(h.clear);
    case 730: case 830: {
        bool ok = true;
        for (double depth = h.r - h.peck; ok && depth > h.bottom; depth -= h.peck)
            ok = feed(depth) && (code == 730 || traverse(h.r)) && traverse(depth + h.peckClearance);
        return ok && feed(h.bottom) && traverse(h.clear);
    }
    case 740: case 840: return feed(h.bottom) && dwell(p) && feed(h.clear);
    case 850: return feed(h.bottom) && feed(h.r) && traverse(h.clear);
    case 860: return feed(h.bottom) && dwell(p) && traverse(h.clear);
    case 870: // back boring: in beside the hole, under it, up to K and back, out the same way
        return offsetTraverse(h.r) && offsetTraverse(h.bottom) && traverse(h.bottom) && feed(h.middle) &&
               feed(h.bottom) && offsetTraverse(h.bottom) && offsetTraverse(h.clear) && traverse(h.clear);
    default: return feed(h.bottom) && dwell(p) && feed(h.clear); // 890
    }
}

// A canned cycle at the position the block gives, as LinuxCNC's interpreter runs it
// (interp_cycles.cc): from below the R level, up to it first; then for each of the L repeats
// (incremental X, Y and polar words add up), across (the first time at the tool's height if that
// is above R, else at the clearance height), down to R, the cycle's own moves, and back to the
// clearance height: R (G99) or where the cycles began (G98). In G91, R is from
// that start level and Z from R. The moves are the block's; the export writes the block as it is.
// Z, R and the cycle's own words (P, Q; G87's I J K) are needed where the cycle starts (the
// motion mode was another); after that each may be left out and keeps its last value.
bool Reader::cycleMotion(Block& block, int code, bool modeChanged)
{
    int repeats = 1;
    if (!cycleWords(code, modeChanged, repeats))
        return false;
    if (!hasFeed(code, m_words.gCount > 0 ? m_words.gColumns[0] : 1))
        return false;
    ModalState& s = m_state;
    const double u = unit();
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    block.flags |= kExtraWords;
    const double oz = s.offset.z();
    if (!s.cycleLevelSet) {
        s.cycleLevel = s.position.z();
        s.cycleLevelSet = true;
    }
    double oldZ = s.cycleLevel;
    CycleLevels h;
    double x = s.position.x(), y = s.position.y(), dx = 0.0, dy = 0.0, dr = 0.0, dth = 0.0;
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    if (s.absolute) {
        h.r = s.cycleR * u + oz;
        h.bottom = s.cycleZ * u + oz;
        const Vec3 t = axisTarget(true);
        x = t.x();
        y = t.y();
    } else {
        dx = m_words.has('X') ? m_words.get('X') * u : 0.0;
        dy = m_words.has('Y') ? m_words.get('Y') * u : 0.0;
        dr = m_words.hasPolarDistance ? m_words.polarDistance * u : 0.0;
        dth = m_words.hasPolarAngle ? m_words.polarAngle * kDeg : 0.0;
        h.r = s.cycleR * u + oldZ;
        h.bottom = h.r + s.cycleZ * u;
    }
    if (h.r < h.bottom) {
        error(m_words.has('R') ? m_words.col('R') : col, "canned cycle with R below Z");
        return false;
    }
    // G87: I and J are always offsets from the hole; K is the top of the counterbore, absolute,
    // or from the bottom in G91.
    h.middle = s.absolute ? s.cycleK * u + oz : h.bottom + s.cycleK * u;
    h.offsetX = s.cycleI * u;
    h.offsetY = s.cycleJ * u;
    double currentZ = s.position.z();
    if (oldZ < h.r) {
        if (!addMotion(block, MotionType::Rapid, Vec3(s.position.x(), s.position.y(), h.r), -1))
            return false;
        oldZ = h.r;
        currentZ = h.r;
    }
    h.clear = s.retractToR ? h.r : oldZ;
    h.peck = s.cycleQ * u;
    if ((code == 730 || code == 830) && !(h.peck > 0.0)) {
        error(m_words.has('Q') ? m_words.col('Q') : col, "peck depth Q must be positive");
        return false;
    }
    // A peck depth far below the hole's depth would make the cycle's moves without end (and a
    // depth below the rounding of Z, a loop that never moves): bounded like G76's passes.
    constexpr double kMaxPecks = 1e6;
    if ((code == 730 || code == 830) && (h.r - h.bottom) / h.peck * repeats > kMaxPecks) {
        error(m_words.has('Q') ? m_words.col('Q') : col, "peck depth Q would make more than 1000000 pecks");
        return false;
    }
    const double peckClearance = 0.010 * util::kMmPerInch; // LinuxCNC's, in either unit [mm]
    h.peckClearance = m_words.has('P') && (code == 730 || code == 830) ? m_words.get('P') * u : peckClearance;
    for (int k = 0; k < repeats; ++k) {
        if (!s.absolute) {
            x += dx;
            y += dy;
            if (dr != 0.0 || dth != 0.0) {
                const double px = x - s.offset.x(), py = y - s.offset.y();
                const double rad = std::hypot(px, py) + dr, th = std::atan2(py, px) + dth;
                x = rad * std::cos(th) + s.offset.x();
                y = rad * std::sin(th) + s.offset.y();
            }
        }
        // The first repeat goes across at the height the tool is at when that is above R, the
        // others (and the first from at or below R) at the clearance height.
        const double across = k == 0 && currentZ > h.r ? currentZ : h.clear;
        if (!addMotion(block, MotionType::Rapid, Vec3(x, y, across), -1) ||
            (across > h.r && !addMotion(block, MotionType::Rapid, Vec3(x, y, h.r), -1)))
            return false;
        if (!cycleHole(block, code, x, y, h))
            return false;
    }
    return true;
}

// G33 (a straight move at one pitch K per spindle revolution) and G33.1 (rigid tapping: down to
// the target and back out, the spindle reversing at the bottom), as LinuxCNC's interpreter
// makes them (convert_straight: STRAIGHT_FEED or RIGID_TAP under START_SPEED_FEED_SYNCH). The
// feed is K·S; the blocks are kept as they are, never fitted.
bool Reader::syncedMotion(Block& block, int code, const Vec3& target)
{
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    const char* name = code == 330 ? "G33" : "G33.1";
    if (!m_state.spindleTurning) {
        error(col, std::string("spindle not turning in ") + name + " (it needs M3 or M4)");
        return false;
    }
    if (!m_words.has('K') || !(m_words.get('K') > 0.0)) {
        error(m_words.has('K') ? m_words.col('K') : col, std::string(name) + " needs a positive pitch K");
        return false;
    }
    if (!(m_state.spindleRpm > 0.0)) {
        error(col, std::string(name) + " needs a spindle speed S: its feed is K per revolution");
        return false;
    }
    block.flags |= kExtraWords;
    const Vec3 start = m_state.position;
    m_syncPitch = m_words.get('K') * unit();
    bool ok = addMotion(block, MotionType::Linear, target, -1);
    if (ok && code == 331)
        ok = addMotion(block, MotionType::Linear, start, -1);
    m_syncPitch = 0.0;
    return ok;
}

// G76's words, checked: I, J, K and the pitch P in mm, the spring passes H.
bool Reader::threadingWords(ThreadWords& t)
{
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    const double u = unit();
    if (m_state.plane != Plane::ZX) {
        error(col, "G76 threads along Z in the XZ plane (G18)");
        return false;
    }
    if (!m_state.spindleTurning) {
        error(col, "spindle not turning in G76 (it needs M3 or M4)");
        return false;
    }
    for (char w : {'P', 'I', 'J', 'K'})
        if (!m_words.has(w)) {
            error(col, std::string("G76 needs its ") + w + " word");
            return false;
        }
    t.i = m_words.get('I') * u;
    t.j = m_words.get('J') * u;
    t.k = m_words.get('K') * u;
    t.pitch = m_words.get('P') * u;
    const std::pair<char, const char*> problems[] = {
        {'I', t.i == 0.0 ? "in G76, I must not be 0" : nullptr},
        {'J', !(t.j > 0.0) ? "in G76, J must be greater than 0" : nullptr},
        {'K', !(t.k > t.j) ? "in G76, K must be greater than J" : nullptr},
        {'P', !(t.pitch > 0.0) ? "in G76, the pitch P must be positive" : nullptr},
    };
    for (const auto& [word, problem] : problems)
        if (problem) {
            error(m_words.col(word), problem);
            return false;
        }
    if (!(m_state.spindleRpm > 0.0)) {
        error(col, "G76 needs a spindle speed S: its feed is P per revolution");
        return false;
    }
    t.springs = 0;
    if (m_words.has('H')) {
        const double h = m_words.get('H');
        if (!(h >= 0.0 && h <= 1000.0)) {
            error(m_words.col('H'), "in G76, the spring passes H must be from 0 to 1000");
            return false;
        }
        t.springs = static_cast<int>(h);
    }
    return true;
}

// LinuxCNC's G76 threading cycle in the XZ plane (interp_convert.cc, convert_threading_cycle
// and threading_pass), pass by pass: the drive line is the start X; I is the thread's crest from
// it (negative outside, positive boring), J the first cut's depth, K the full depth; the n-th
// cut is at |I| + J·n^(1/R) until |I| + K, then H spring passes at full depth. Q is the compound
// slide angle (each pass starts that far along Z), E and L taper the entry and exit at
// P·√(E²+K²)/E per revolution. Each cutting move runs at P per revolution, the others rapid.
bool Reader::threadingCycle(Block& block, const Vec3& target)
{
    ThreadWords t;
    if (!threadingWords(t))
        return false;
    const std::uint32_t col = m_words.gCount > 0 ? m_words.gColumns[0] : 1;
    const double u = unit();
    const double i = t.i, j = t.j, k = t.k, pitch = t.pitch;
    const int springs = t.springs;
    block.flags |= kExtraWords;
    const Vec3 start = m_state.position;
    const bool boring = i > 0.0;
    const double crest = std::abs(i), firstCut = j, full = k, endDepth = full + crest;
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    double angle = m_words.has('Q') ? m_words.get('Q') * kDeg : 0.0;
    const bool towardsPlus = target.z() > start.z();
    if (towardsPlus)
        angle = -angle;
    double degression = m_words.has('R') ? m_words.get('R') : 1.0;
    if (!(degression >= 1.0))
        degression = 1.0;
    double taper = m_words.has('E') ? std::max(0.0, m_words.get('E') * u) : 0.0;
    const double taperPitch = taper > 0.0 ? pitch * std::hypot(taper, full) / taper : pitch;
    if (towardsPlus)
        taper = -taper;
    // L selects the tapered ends (1 entry, 2 exit, 3 both); clamped before the cast, which is
    // undefined for a value beyond int.
    const double ends = m_words.has('L') ? m_words.get('L') : 0.0;
    const int taperEnds = ends >= 1.0 ? static_cast<int>(std::min(ends, 3.0)) : 0;
    const bool entryTaper = taper != 0.0 && (taperEnds & 1), exitTaper = taper != 0.0 && (taperEnds & 2);
    const double endZ = target.z() + full * std::tan(angle);
    auto xAt = [&](double depth) { return boring ? start.x() + depth : start.x() - depth; };
    auto at = [&](double x, double z) { return Vec3(x, start.y(), z); };
    auto rapid = [&](const Vec3& p) { return addMotion(block, MotionType::Rapid, p, -1); };
    auto cut = [&](const Vec3& p, double perRev) {
        m_syncPitch = perRev;
        const bool ok = addMotion(block, MotionType::Linear, p, -1);
        m_syncPitch = 0.0;
        return ok;
    };
    auto pass = [&](double depth) {
        const double zoff = (depth - crest) * std::tan(angle);
        bool ok = rapid(at(xAt(depth - endDepth), start.z() - zoff)); // back
        if (entryTaper)
            ok = ok && cut(at(xAt(depth - full), start.z() - zoff), taperPitch) &&
                 cut(at(xAt(depth), start.z() - zoff - taper), taperPitch);
        else
            ok = ok && rapid(at(xAt(depth), start.z() - zoff)); // in
        if (exitTaper)
            ok = ok && cut(at(xAt(depth), endZ - zoff + taper), pitch) &&
                 cut(at(xAt(depth - full), endZ - zoff), taperPitch);
        else
            ok = ok && cut(at(xAt(depth), endZ - zoff), pitch); // over
        return ok && rapid(at(xAt(depth - endDepth), endZ - zoff)); // out
    };
    constexpr int kMaxPasses = 100000;
    int n = 1;
    for (double depth = crest + firstCut; depth < endDepth;
         depth = crest + firstCut * std::pow(static_cast<double>(++n), 1.0 / degression)) {
        if (n > kMaxPasses) {
            error(col, "G76 would make more than 100000 passes");
            return false;
        }
        if (!pass(depth))
            return false;
    }
    for (int s = 0; s <= springs; ++s)
        if (!pass(endDepth))
            return false;
    return rapid(target);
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

// Sinumerik POLY (siemens_poly.h): one quadratic span per block, read as the quadratic Bézier
// through its start, control point and end; a cubic coefficient is not read.
bool Reader::polyBlock(Block& block, std::size_t start)
{
    PolyWords pw;
    std::string why;
    std::uint32_t col = 1;
    bool comment = false;
    const std::string_view text(m_program.text.data() + block.textOffset, block.textLength);
    const bool ok = parsePolyBlock(text, pw, why, col, comment);
    block.flags = static_cast<std::uint8_t>(comment ? block.flags | kHasComment : block.flags & ~kHasComment);
    if (!ok) {
        error(col, why);
        return false;
    }
    col = m_normalized.columnAt(start);
    for (double a3 : pw.a3)
        if (a3 != 0.0) {
            error(col, "POLY with a cubic coefficient (a3) is not read");
            return false;
        }
    m_words.clear();
    const auto set = [&](char letter, double v, std::uint32_t at) {
        const std::size_t k = static_cast<std::size_t>(letter - 'A');
        m_words.present |= 1u << k;
        m_words.value[k] = v;
        m_words.column[k] = at;
    };
    if (pw.hasFeed)
        set('F', pw.feed, pw.feedColumn);
    if (!feedAndSpindle() || !hasFeed(10, col))
        return false;
    for (int a = 0; a < 3; ++a)
        if (pw.axis[a])
            set("XYZ"[a], pw.end[a], col);
    const Vec3 p0 = m_state.position;
    const Vec3 target = axisTarget(m_state.absolute);
    // x(p) = a0 + a1 p + a2 p² over p in [0, PL]: in t = p / PL the t² coefficient is a2 PL²,
    // and a Bézier's is p0 − 2 p1 + p2.
    Vec3 a2 = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
        a2[a] = pw.axis[a] ? pw.a2[a] * unit() * pw.pl * pw.pl : 0.0;
    const Vec3 ctrl = 0.5 * (p0 + target - a2);
    SplineData sd;
    const double len = (ctrl - p0).norm() + (target - ctrl).norm();
    sd.knots = {0.0, 0.0, 0.0, len, len, len};
    sd.controlPoints = {p0, ctrl, target};
    m_program.splines.push_back(std::move(sd));
    block.flags |= kExplicitMotion;
    m_state.motion = -1; // the next block names its motion (G1, POLY, …)
    return addMotion(block, MotionType::Quadratic, target, static_cast<std::int32_t>(m_program.splines.size() - 1));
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
        m_nurbs.axes |= axesSetByWords(true);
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
    return addSplineCurve(block, curve, m_nurbs.axes, "G06.2", m_words.col('K'));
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
        return addSplineCurve(block, curve, m_g52.axes, "G5.2", column);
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
        m_g52.axes |= axesSetByWords(m_state.absolute);
        m_g52.weights.push_back(w);
    } else if (hasP) {
        if (code != 52)
            return fail('P', "G5.2 weight P without a control point");
        m_g52.weights.front() = w;
    }
    return true;
}

bool Reader::addSplineCurve(Block& block, const geometry::NurbsCurve& curve, std::uint8_t axes, const char* code,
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
    return addMotion(block, MotionType::Nurbs, end, static_cast<std::int32_t>(m_program.splines.size() - 1), axes);
}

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
            const bool cancelBeside = info->group == 1 && (g == 800 || seen == 800);
            if (seen >= 0 && !cancelBeside) {
                error(col, info->group == 1 ? "two motion codes on one line (" + gCodeName(seen) + " and " +
                                                  gCodeName(g) + ")"
                                            : "two G codes of modal group " + std::to_string(info->group) +
                                                  " on one line (" + gCodeName(seen) + " and " + gCodeName(g) + ")");
                continue;
            }
            if (seen < 0 || seen == 800)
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
    return (g == 50 && only('P')) || (g == 51 && only('Q'));
}

// A printer's E word on a line that ran: the E position it reaches and, on a G1, G2 or G3 that
// made one motion, what it extrudes along it (Program::extrusions). G92 E is an offset.
void Reader::noteExtrusion(const Block& block)
{
    for (int g = 0; g < m_words.gCount; ++g)
        if (m_words.gCodes[static_cast<std::size_t>(g)] == 920)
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
        plainCodes = plainCodes && (c == 0 || c == 10 || c == 20 || c == 30);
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
    case 170: m_state.plane = Plane::XY; break;
    case 180: m_state.plane = Plane::ZX; break;
    case 190: m_state.plane = Plane::YZ; break;
    case 200: setUnits(true); break;
    case 210: setUnits(false); break;
    case 900: m_state.absolute = true; m_state.eRelative = false; break;
    case 910: m_state.absolute = false; m_state.eRelative = true; break;
    case 901: m_state.arcAbsolute = true; break;
    case 911: m_state.arcAbsolute = false; break;
    case 940: case 930: case 950:
        // The feed mode; a change of it clears F, as in LinuxCNC (the next feed move needs one).
        if (m_state.inverseTime != (g == 930) || m_state.feedPerRev != (g == 950)) {
            m_state.feedRaw = 0.0;
            m_state.feedSet = false;
        }
        m_state.inverseTime = g == 930;
        m_state.feedPerRev = g == 950;
        break;
    case 400: m_state.cutterComp = false; break;
    case 410: case 411: case 420: case 421:
        codes.compActive = true;
        m_state.cutterComp = true;
        break;
    case 610: case 611: case 640: block.flags |= kPathControl; break;
    case 290:
        // A printer's bed levelling: it probes, then moves to where it started; the program's
        // motion goes on from there.
        warnOnce(m_warnedPrinterCode, 1, "G29 (bed levelling) is a printer firmware code: passed through as written");
        break;
    case 800: m_state.motion = -1; break;
    case 980: m_state.retractToR = false; break;
    case 990: m_state.retractToR = true; break;
    default: break; // tool length, coordinate systems, spindle mode, G8: passed through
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
    case 40: {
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
    case 280: case 300:
    {
        warnOnce(m_warnedHome, column, "G28/G30: the home position is taken as the program origin");
        if (hasAxes)
            addMotion(block, MotionType::Rapid, axisTarget(m_state.absolute), -1);
        addMotion(block, MotionType::Rapid, Vec3::Zero(), -1);
        // The home position is the machine's: where the tool is in the program's frame after
        // it is not known.
        m_state.known = 0;
        m_program.motions.back().known = 0;
        block.flags |= kExtraWords;
        break;
    }
    case 530:
        warnOnce(m_warnedMachine, column, "G53: machine coordinates are read as program coordinates");
        if (hasAxes) {
            const int mode = codes.motion >= 0 ? codes.motion : m_state.motion;
            if (mode != 0 && mode != 10) {
                error(column, "G53 needs G0 or G1");
                ok = false;
                return true;
            }
            const std::size_t first = m_program.motions.size();
            addMotion(block, mode == 0 ? MotionType::Rapid : MotionType::Linear, axisTarget(true), -1);
            forgetMovedAxes(first);
            block.flags |= kExtraWords;
        }
        if (codes.motion >= 0)
            m_state.motion = codes.motion;
        break;
    case 920: case 921: case 922: offsetBlock(codes.nonModal); break;
    default: break; // G10, G92.3: passthrough
    }
    // A G4 P dwell takes no axis words: a motion on its line runs after it (LinuxCNC). In
    // Fanuc's G04 X form the X is the time.
    if (!(codes.nonModal == 40 && m_words.has('P') && (hasAxes || codes.motion >= 0)))
        return true;
    block.flags |= kExtraWords;
    return false;
}

// G92 sets the offset so that the tool is where the axis words say; G92.1 and G92.2 clear it.
void Reader::offsetBlock(int code)
{
    if (code == 920 && m_words.has('E'))
        m_state.ePosition = m_words.get('E'); // a printer's E position, which no offset holds
    if (code == 920) {
        const double u = unit();
        const char axes[3] = {'X', 'Y', 'Z'};
        bool any = false;
        for (int a = 0; a < 3; ++a)
            if (m_words.has(axes[a])) {
                m_state.offset[a] = m_state.position[a] - m_words.get(axes[a]) * u;
                any = true;
                // The program coordinate is the word's now, wherever the tool is.
                const auto bit = static_cast<std::uint8_t>(1u << a);
                if (!(m_state.known & bit))
                    m_state.knownByOffset |= bit;
                m_state.known |= bit;
            }
        if (!any)
            return;
    } else {
        m_state.offset.setZero();
        m_state.known &= static_cast<std::uint8_t>(~m_state.knownByOffset);
        m_state.knownByOffset = 0;
    }
    m_program.offsetChanges.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), m_state.offset});
}

// A line with a motion code but no axis words: a full circle, a cycle where the tool is, a
// move of no length, or nothing but words passed through.
bool Reader::motionWithoutAxes(Block& block, const LineCodes& codes, bool extraWords, bool modeChanged)
{
    const int code = codes.motion;
    // A centre-format arc without axis words ends where it starts: a full circle (P turns),
    // as LinuxCNC reads `G2 I.5 J.5`. With R there is no centre to find.
    if ((code == 20 || code == 30) && !m_words.has('R') &&
        (m_words.has('I') || m_words.has('J') || m_words.has('K'))) {
        if (extraWords)
            block.flags |= kExtraWords;
        return hasFeed(code, codes.motionColumn) && arcMotion(block, code, m_state.position);
    }
    if (code == 20 || code == 30) {
        error(codes.motionColumn, "arc without end point (X, Y or Z)");
        return false;
    }
    if (isCannedCycle(code))
        return cycleMotion(block, code, modeChanged); // at the current position
    // `G0` or `G1` alone (as in `G1 F100`) is a move to where the tool is: LinuxCNC makes
    // it one (of no length), and so does the reading.
    if (code == 0 || code == 10) {
        if (extraWords)
            block.flags |= kExtraWords;
        if (code == 10 && !hasFeed(code, codes.motionColumn))
            return false;
        return addMotion(block, code == 0 ? MotionType::Rapid : MotionType::Linear, m_state.position, -1);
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
    case 330: case 331: return syncedMotion(block, mode, target);
    case 760: return threadingCycle(block, target);
    case 51: return quadraticBlock(block, target);
    case 0: return addMotion(block, MotionType::Rapid, target, -1);
    case 10: return hasFeed(mode, m_words.col(axis)) && addMotion(block, MotionType::Linear, target, -1);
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
          mode == 10                ? "Cannot do g1 with zero feed rate"
          : mode == 20 || mode == 30 ? "Cannot make arc with zero feed rate"
                                     : "Cannot feed with zero feed rate");
    return false;
}

// One line, in RS274/NGC's order: codes and modal settings, feed and spindle, the non-modal
// code, then the motion.
bool Reader::executeLine(Block& block)
{
    LineCodes codes;
    if (!classifyCodes(block, codes))
        return false;
    if (codes.compActive)
        warnOnce(m_warnedComp, m_words.gColumns[0],
                 "cutter radius compensation: positions are read as programmed (the "
                 "compensated path is the controller's)");
    if (!feedAndSpindle())
        return false;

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
    if (m_nurbs.active && motionCode >= 0 && motionCode != 62) {
        error(codes.motionColumn, "motion code inside an unfinished G06.2 curve (it needs its closing knots)");
        m_nurbs.active = false;
        return false;
    }
    if (m_g52.active || motionCode == 52 || motionCode == 53) {
        if (m_g52.active && motionCode >= 0 && motionCode != 53) {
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
    if (m_state.motion == 62 && (hasAxes || m_words.has('K')))
        return nurbsBlock(block, motionCode == 62);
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

// One source line read and executed as one block (appended to the program).
void Reader::readLine(std::uint64_t offset, std::uint32_t length)
{
    const std::string& text = m_program.text;
    Block block;
    block.textOffset = offset;
    block.textLength = length;
    block.line = m_line;
    const std::string_view line(text.data() + offset, length);
    m_normalized.normalize(line);
    if (m_normalized.hasComment)
        block.flags |= kHasComment;
    if (m_normalized.unclosedCommentColumn != 0) {
        error(m_normalized.unclosedCommentColumn, "comment '(' is not closed on this line");
    } else if (m_normalized.chars.empty()) {
        block.kind = m_normalized.hasComment ? BlockKind::Comment : BlockKind::Empty;
    } else if (m_normalized.chars == "%") {
        // A program that opens with % ends at the next one (RS274/NGC, LinuxCNC).
        block.kind = BlockKind::Other;
        if (m_contentSeen)
            m_programEnd = m_programEnd || m_openedWithPercent;
        else
            m_openedWithPercent = true;
    } else {
        std::size_t start = 0;
        if (m_normalized.chars[0] == '/') {
            block.flags |= kBlockDelete;
            start = 1;
        }
        const bool firmware = isFirmwareMCode(m_normalized.chars, start);
        if (isPolyBlock(m_normalized, start)) {
            if (!polyBlock(block, start))
                m_params.discardPending();
        } else if (!m_parser.parse(m_normalized, start, m_words, firmware)) {
            error(m_parser.errorColumn(), m_parser.errorMessage());
            m_params.discardPending();
        } else {
            if (m_words.programNumber || (firmware && m_words.gCount == 0))
                block.kind = BlockKind::Other; // its words are the M code's parameters
            else if (!executeLine(block))
                m_params.discardPending();
            else if (m_words.has('E'))
                noteExtrusion(block);
            m_params.commit();
            for (int m = 0; m < m_words.mCount; ++m)
                if (m_words.mCodes[static_cast<std::size_t>(m)] == 2 || m_words.mCodes[static_cast<std::size_t>(m)] == 30)
                    m_programEnd = true;
            for (int g = 0; g < m_words.gCount; ++g) {
                const int code = m_words.gCodes[static_cast<std::size_t>(g)];
                if (code == 0 || code == 10 || code == 20 || code == 30 || code == 51 || code == 62)
                    block.flags |= kExplicitMotion;
            }
            // In a program with subroutines or loops the export writes the lines that ran, in
            // the order they ran: a line whose words depend on parameters is written with the
            // values it had then (a parameter's value differs from one call or pass to the next).
            if (m_controlFlow && block.kind != BlockKind::Empty && line.find_first_of("#[") != std::string_view::npos)
                m_program.evaluatedBlocks.push_back(
                    {static_cast<std::uint32_t>(m_program.blocks.size()), evaluatedText(line)});
        }
    }
    m_contentSeen = m_contentSeen || block.kind != BlockKind::Empty;
    finishBlock(block);
}

// The lines after the program's end (M2, M30, the closing %) from `pos` on: not read, as
// LinuxCNC reads none of them; kept as blocks of their own, written unchanged.
void Reader::keepUnread(std::size_t pos)
{
    const std::string& text = m_program.text;
    const std::uint32_t endLine = m_line;
    std::size_t kept = 0;
    while (pos < text.size()) {
        const LineSpan l = lineAt(text, pos);
        Block block;
        block.textOffset = pos;
        block.textLength = static_cast<std::uint32_t>(l.length);
        block.line = ++m_line;
        m_normalized.normalize(std::string_view(text).substr(pos, l.length));
        const bool words = !m_normalized.chars.empty();
        block.kind = words ? BlockKind::Other : m_normalized.hasComment ? BlockKind::Comment : BlockKind::Empty;
        // Comments and the % that ends the tape after M2 or M30 are no unread lines.
        kept += words && m_normalized.chars != "%" ? 1 : 0;
        m_program.blocks.push_back(block);
        pos = l.next;
    }
    if (kept > 0) {
        m_line = endLine + 1;
        warning(1, std::to_string(kept) + (kept == 1 ? " line" : " lines") + " after the program's end at line " +
                       std::to_string(endLine) + " not read (LinuxCNC runs none of them): written unchanged");
    }
}

// The words of the line just parsed, with their values, and its comments: what the line does,
// without the parameters and expressions it was written with.
std::string Reader::evaluatedText(std::string_view line) const
{
    std::string out;
    auto number = [](double v) { return util::fixedDecimals(v, 6, false); };
    auto code = [&](char letter, int c) {
        out += letter;
        out += std::to_string(c / 10);
        if (c % 10)
            out += "." + std::to_string(c % 10);
        out += ' ';
    };
    if (m_words.has('N'))
        out += "N" + number(m_words.get('N')) + " ";
    for (int g = 0; g < m_words.gCount; ++g)
        code('G', m_words.gCodes[static_cast<std::size_t>(g)]);
    static const char kOrder[] = "XYZABCUVWIJKRPQLDHETSF";
    for (const char* c = kOrder; *c; ++c)
        if (m_words.has(*c))
            out += std::string(1, *c) + number(m_words.get(*c)) + " ";
    for (int m = 0; m < m_words.mCount; ++m)
        code('M', m_words.mCodes[static_cast<std::size_t>(m)] * 10);
    // The comments, as written.
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '(') {
            const std::size_t e = line.find(')', i);
            if (e == std::string_view::npos)
                break;
            out += std::string(line.substr(i, e - i + 1)) + " ";
            i = e;
        } else if (line[i] == ';') {
            out += std::string(line.substr(i));
            break;
        }
    }
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out;
}

void Reader::finishBlock(Block& block)
{
    if (m_state.inch)
        block.flags |= kInchUnits;
    if (!m_state.absolute)
        block.flags |= kIncremental;
    if (m_state.arcAbsolute)
        block.flags |= kArcCentersAbsolute;
    block.modal.plane = static_cast<std::uint8_t>(m_state.plane);
    block.modal.motion = static_cast<std::uint8_t>(m_state.motion < 0 ? 0 : m_state.motion / 10 + 1);
    block.modal.noCurves = (m_state.cutterComp || m_state.inverseTime || m_state.feedPerRev) ? 1 : 0;
    m_program.blocks.push_back(block);
}

// Whether the text has a line that may be an O-word statement (its first word, after an
// optional N number or block delete, is an O followed by a label that is not alone on the line).
bool Reader::mayHaveControlFlow(std::string_view text)
{
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t i = pos;
        auto skipBlank = [&] {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
                ++i;
        };
        skipBlank();
        if (i < text.size() && text[i] == '/') {
            ++i;
            skipBlank();
        }
        if (i < text.size() && (text[i] == 'N' || text[i] == 'n')) {
            ++i;
            while (i < text.size() && ((text[i] >= '0' && text[i] <= '9') || text[i] == ' ' || text[i] == '\t'))
                ++i;
        }
        if (i < text.size() && (text[i] == 'O' || text[i] == 'o'))
            return true; // the pre-scan decides (a program number is no statement)
        const std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos)
            break;
        pos = eol + 1;
    }
    return false;
}

// The lines of text [from, end) appended to the line table, as file `file`; their O-word
// statements appended to the control structure, matched. Returns false with an error where the
// structure is broken.
bool Reader::indexLines(std::uint64_t from, std::uint32_t file)
{
    const std::string& text = m_program.text;
    const std::uint32_t firstLine = static_cast<std::uint32_t>(m_lines.size());
    m_files[file].firstLine = firstLine;
    std::uint64_t pos = from;
    while (pos < text.size()) {
        const LineSpan l = lineAt(text, pos);
        m_lines.push_back({pos, static_cast<std::uint32_t>(l.length)});
        pos = l.next;
    }
    m_files[file].endLine = static_cast<std::uint32_t>(m_lines.size());
    m_controlAt.resize(m_lines.size(), -1);
    ControlStructure cs;
    NormalizedLine nl;
    for (std::uint32_t li = firstLine; li < m_lines.size(); ++li) {
        const auto [off, len] = m_lines[li];
        const std::string_view line(text.data() + off, len);
        const std::size_t first = line.find_first_not_of(" \t/");
        if (first == std::string_view::npos)
            continue;
        const char c = line[first];
        if (c != 'O' && c != 'o' && c != 'N' && c != 'n')
            continue;
        nl.normalize(line);
        OStatement st;
        if (!parseOStatement(nl, st))
            continue;
        st.line = li;
        cs.statements.push_back(std::move(st));
    }
    matchControlFlow(cs);
    const std::int32_t base = static_cast<std::int32_t>(m_statements.size());
    for (OStatement& st : cs.statements) {
        if (st.partner >= 0)
            st.partner += base;
        if (st.end >= 0)
            st.end += base;
        m_controlAt[st.line] = static_cast<std::int32_t>(m_statements.size());
        m_statements.push_back(std::move(st));
    }
    for (const auto& [label, k] : cs.subs)
        if (!m_subs.count(label))
            m_subs[label] = k + base;
    if (!cs.problem.empty()) {
        const OStatement& at = m_statements[static_cast<std::size_t>(cs.problemAt + base)];
        setLine(at.line);
        error(at.column, cs.problem);
        return false;
    }
    return true;
}

// Diagnostics from here on name line `li` of the line table (its file, its line number there).
void Reader::setLine(std::uint32_t li)
{
    for (std::size_t f = m_files.size(); f-- > 0;)
        if (li >= m_files[f].firstLine && li < m_files[f].endLine) {
            m_fileName = f == 0 ? &m_options.fileName : &m_files[f].name;
            m_line = li - m_files[f].firstLine + 1;
            return;
        }
}

// Evaluates the bracketed values of a statement from `pos` (call arguments: as many as there
// are; a condition or a count: exactly one).
bool Reader::statementValues(const OStatement& st, std::vector<double>& values, bool one)
{
    std::size_t pos = st.argsAt;
    values.clear();
    while (pos < m_normalized.chars.size()) {
        if (m_normalized.chars[pos] != '[') {
            error(m_normalized.columnAt(pos), "o" + st.label + ": values are written in [ ]");
            return false;
        }
        double v = 0.0;
        if (!m_parser.evaluateAt(m_normalized, pos, v)) {
            error(m_parser.errorColumn(), m_parser.errorMessage());
            return false;
        }
        values.push_back(v);
    }
    if (one && values.size() != 1) {
        error(st.column, "o" + st.label + " needs one value in [ ]");
        return false;
    }
    return true;
}

// Finds subroutine `label` where LinuxCNC would: in the program, else in a file of its name
// next to the program (o<name> call → name.ngc; o123 call → 123.ngc). −1 when there is none.
std::int32_t Reader::findSub(const std::string& label)
{
    if (const auto it = m_subs.find(label); it != m_subs.end())
        return it->second;
    if (m_options.subroutineDir.empty())
        return -1;
    const std::string base = label[0] == '<' ? label.substr(1, label.size() - 2) : label;
    const std::string path = m_options.subroutineDir + "/" + base + ".ngc";
    auto text = util::readFile(path);
    if (!text)
        return -1;
    const std::uint64_t from = m_program.text.size() + 1;
    m_program.text += '\n';
    m_program.text += *text;
    m_files.push_back({path, 0, 0});
    if (!indexLines(from, static_cast<std::uint32_t>(m_files.size() - 1)))
        return -2;
    const auto it = m_subs.find(label);
    return it == m_subs.end() ? -1 : it->second;
}

// Executes the O-word statement on line table entry `li` (a block of its own, which the export
// leaves out); returns the line to run next, or −1 to stop (an error was reported).
// `endsub`, `return` and `call`: into and out of a subroutine.
std::int64_t Reader::subroutineStatement(const OStatement& st, std::uint32_t li)
{
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::EndSub: case OKind::Return: {
        if (m_calls.empty()) {
            error(st.column, "o" + st.label + (st.kind == OKind::Return ? " return" : " endsub") +
                                 " outside a subroutine call");
            return -1;
        }
        if (st.argsAt < m_normalized.chars.size()) { // `return [v]` or `endsub [v]`
            if (!statementValues(st, v, true))
                return -1;
        }
        const std::uint32_t back = m_calls.back();
        m_calls.pop_back();
        m_params.leaveCall();
        m_params.setNamed("_VALUE", v.empty() ? 0.0 : v[0]);
        m_params.setNamed("_VALUE_RETURNED", v.empty() ? 0.0 : 1.0);
        return back + 1;
    }
    case OKind::Call: {
        if (!statementValues(st, v, false))
            return -1;
        if (v.size() > static_cast<std::size_t>(ParameterStore::kSubroutineParameters)) {
            error(st.column, "o" + st.label + " call: more than 30 arguments");
            return -1;
        }
        const std::int32_t sub = findSub(st.label);
        if (sub == -2)
            return -1;
        if (sub < 0) {
            error(st.column, "subroutine o" + st.label + " is not defined" +
                                 (m_options.subroutineDir.empty() ? std::string() : " (nor found as a file next to the program)"));
            return -1;
        }
        if (m_calls.size() >= kMaxCallDepth) {
            error(st.column, "subroutines nested deeper than " + std::to_string(kMaxCallDepth) + " calls");
            return -1;
        }
        m_params.enterCall(v);
        m_calls.push_back(li);
        return stmt(sub).line + 1;
    }
    default: return li + 1;
    }
}

// `repeat`, `endrepeat`, `break` and `continue`, with LinuxCNC's flags for the last two.
std::int64_t Reader::loopStatement(const OStatement& st, std::uint32_t li, std::int32_t k)
{
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::Repeat: {
        auto& count = m_repeats[k];
        if (!m_loopBack) {
            if (!statementValues(st, v, true))
                return -1;
            count = static_cast<long>(std::lround(v[0]));
        }
        m_loopBack = false;
        if (count > 0) {
            --count;
            return li + 1;
        }
        return stmt(st.partner).line + 1;
    }
    case OKind::EndRepeat:
        m_loopBack = true;
        return stmt(st.partner).line;
    case OKind::Break: case OKind::Continue: {
        const OStatement& loop = stmt(st.partner);
        if (loop.kind == OKind::Repeat) {
            error(st.column, "o" + st.label + (st.kind == OKind::Break ? " break" : " continue") +
                                 " needs a while or do loop (LinuxCNC has none for repeat)");
            return -1;
        }
        if (st.kind == OKind::Continue) {
            if (loop.kind == OKind::While)
                return loop.line; // its condition again
            m_doingContinue = true; // a do loop: its closing while tests, and the flag stays
            return stmt(loop.partner).line;
        }
        if (loop.kind == OKind::Do)
            return stmt(loop.partner).line + 1; // its closing while, reached by skipping, clears it
        m_doingBreak = true;
        if (m_doingContinue) { // LinuxCNC's endwhile, reached by skipping, loops back instead
            m_doingContinue = false;
            return loop.line;
        }
        return stmt(loop.partner).line + 1;
    }
    default: return li + 1;
    }
}

std::int64_t Reader::runStatement(std::uint32_t li, std::int32_t k)
{
    const OStatement st = m_statements[static_cast<std::size_t>(k)]; // copy: findSub may grow the table
    const auto [off, len] = m_lines[li];
    const std::string_view line(m_program.text.data() + off, len);
    m_normalized.normalize(line);
    Block block;
    block.textOffset = off;
    block.textLength = len;
    block.line = m_line;
    block.kind = BlockKind::Control;
    if (m_normalized.hasComment)
        block.flags |= kHasComment;
    finishBlock(block);
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::EndSub: case OKind::Return: case OKind::Call:
        return subroutineStatement(st, li);
    case OKind::Repeat: case OKind::EndRepeat: case OKind::Break: case OKind::Continue:
        return loopStatement(st, li, k);
    case OKind::Sub:
        // A definition met in the flow is skipped; calls enter below it.
        return stmt(st.partner).line + 1;
    case OKind::If: case OKind::ElseIf: {
        // An elseif reached from the branch before it (not by that branch's false condition):
        // that branch ran.
        if (st.kind == OKind::ElseIf && m_conditionAt != li)
            return stmt(st.end).line + 1;
        m_conditionAt = kNoLine;
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0)
            return li + 1;
        const OStatement& next = stmt(st.partner);
        if (next.kind == OKind::ElseIf) {
            m_conditionAt = next.line; // its condition decides
            return next.line;
        }
        return next.line + 1; // into the else branch, or past the endif
    }
    case OKind::Else:
        // Reached from the branch before it: that branch ran.
        return stmt(st.end).line + 1;
    case OKind::EndIf:
        return li + 1;
    case OKind::While: {
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0)
            return li + 1;
        m_doingContinue = false; // the endwhile reached by skipping clears it (the test is false again)
        return stmt(st.partner).line + 1;
    }
    case OKind::EndWhile:
        return stmt(st.partner).line;
    case OKind::Do:
        return li + 1;
    case OKind::DoWhile: {
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0 && !m_doingBreak)
            return stmt(st.partner).line + 1;
        m_doingBreak = false;
        return li + 1;
    }
    }
    return li + 1;
}

std::size_t Reader::fileOf(std::uint32_t li) const
{
    for (std::size_t f = m_files.size(); f-- > 0;)
        if (li >= m_files[f].firstLine && li < m_files[f].endLine)
            return f;
    return 0;
}

bool Reader::run(const util::ProgressSink* progress, const util::CancelToken* cancel)
{
    const std::string& text = m_program.text;
    const std::size_t n = text.size();
    util::ProgressThrottle throttle(progress, "read");
    // Reserve once from the line count instead of growing (a regrowth copies and doubles the
    // peak memory of the largest arrays). Motions are at most one per line (two for G28 via).
    const std::size_t lineCount =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    m_files.push_back({m_options.fileName, 0, 0});
    m_fileName = &m_options.fileName;
    if (mayHaveControlFlow(text)) {
        if (!indexLines(0, 0))
            return false;
        m_controlFlow = !m_statements.empty();
    }
    if (!m_controlFlow) {
        // A program without O-word statements: each line once, in order (no line table).
        m_program.blocks.reserve(lineCount);
        m_program.motions.reserve(lineCount);
        std::size_t pos = 0;
        while (pos < n) {
            const LineSpan l = lineAt(text, pos);
            ++m_line;
            if ((m_line & 0x3fffu) == 0) {
                if (cancel != nullptr && cancel->cancelled()) {
                    m_cancelled = true;
                    return false;
                }
                throttle.report(static_cast<double>(pos) / static_cast<double>(n));
            }
            readLine(pos, static_cast<std::uint32_t>(l.length));
            pos = l.next;
            if (m_errors.size() >= m_options.maxErrors)
                return false;
            if (m_programEnd) {
                keepUnread(pos);
                break;
            }
        }
    } else {
        // Subroutines and control flow: the lines run in the order the statements say, each
        // run a block of its own (a loop's body as often as it runs), up to a budget.
        m_program.flattened = true;
        std::int64_t li = 0;
        std::size_t executed = 0;
        while (li >= 0 && static_cast<std::size_t>(li) < m_lines.size()) {
            const std::uint32_t l = static_cast<std::uint32_t>(li);
            const std::size_t file = fileOf(l);
            setLine(l);
            if (++executed > m_options.maxExecutedLines) {
                error(1, "more than " + std::to_string(m_options.maxExecutedLines) +
                             " lines run: an endless loop? (the budget is ReadOptions::maxExecutedLines)");
                return false;
            }
            if ((executed & 0x3fffu) == 0) {
                if (cancel != nullptr && cancel->cancelled()) {
                    m_cancelled = true;
                    return false;
                }
                throttle.report(std::min(0.99, static_cast<double>(l) / static_cast<double>(m_files[0].endLine)));
            }
            if (m_controlAt[l] >= 0) {
                li = runStatement(l, m_controlAt[l]);
            } else {
                readLine(m_lines[l].first, m_lines[l].second);
                li = l + 1;
                if (m_programEnd)
                    break; // M2, M30: LinuxCNC runs nothing after them
            }
            if (m_errors.size() >= m_options.maxErrors)
                return false;
            // Running off the end of the file the flow is in ends the program (in a subroutine
            // file without endsub it leaves the call unfinished: reported below).
            if (li == static_cast<std::int64_t>(m_files[file].endLine))
                break;
        }
        if (!m_calls.empty() && m_errors.empty()) {
            setLine(m_calls.back());
            error(1, "the program ends inside this subroutine call");
        }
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
    s.compensatedMoves = program.compensatedMoves;
    s.unknownStartMoves = program.unknownStartMoves;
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
    // A UTF-8 byte order mark, as some Windows editors write one: not part of the program.
    if (program.text.rfind("\xEF\xBB\xBF", 0) == 0)
        program.text.erase(0, 3);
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
    if (options.subroutineDir.empty()) {
        const std::size_t slash = path.find_last_of('/');
        options.subroutineDir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
    }
    return readProgram(std::move(text).value(), options, progress, cancel);
}

} // namespace sp::gcode
