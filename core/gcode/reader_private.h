#pragma once
/// @file The reader's interpreter, private to core/gcode: its modal state and the one class that
/// executes a program line by line, as LinuxCNC's Interp does. Its members are defined by phase,
/// as LinuxCNC splits Interp over files: reader_lines.cpp (the lines and the run),
/// reader_codes.cpp (a line's codes, settings and non-modal codes), reader_motion.cpp (moves,
/// arcs), reader_cycles.cpp (canned cycles, threading, synchronised moves), reader_splines.cpp
/// (G5.x, Fanuc's NURBS, Sinumerik's POLY), reader_subroutines.cpp (O-word flow and subroutine
/// files). reader.cpp holds the public entry points.

#include "core/gcode/code_table.h"
#include "core/gcode/control_flow.h"
#include "core/gcode/line_parser.h"
#include "core/gcode/reader.h"
#include "core/gcode/siemens_poly.h"
#include "core/geometry/nurbs.h"
#include "core/util/file_io.h"
#include "core/util/number_text.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>

namespace sp::gcode::detail {

using util::Diagnostic;
using util::ErrorCode;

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

inline bool isFirmwareMCode(const std::string& chars, std::size_t i)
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
inline LineSpan lineAt(const std::string& text, std::size_t pos)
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
    /// G41/G42 (or .1) in effect, until G40, and left to the controller: read as programmed
    /// (ReadOptions::keepCompensation, or no tool table to take the radius from).
    bool cutterComp = false;
    int toolSelected = 0;  ///< the last T word
    int toolInSpindle = 0; ///< after M6 (or M61 Q): what a G41 without D takes its radius from
    Vec3 position = Vec3::Zero(); ///< [mm], start frame
    /// The offsets in force [mm]: program coordinate = position − offset, offset the active
    /// system's (G54 … G59.3) plus the local one (G52, G92). Positions are the machine's.
    Vec3 offset = Vec3::Zero();
    Vec3 workOffset = Vec3::Zero();
    Vec3 localOffset = Vec3::Zero();
    int system = 1; ///< G54 … G59.3: 1 … 9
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

inline const std::unordered_map<std::string, LiveName>& liveNames()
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

/// LinuxCNC's parameter of the active coordinate system: 1 (G54) … 9 (G59.3).
constexpr int kSystemParameter = 5220;

class Reader : private LiveParameters {
public:
    Reader(Program& program, const ReadOptions& options)
        : m_tools(options.tools), m_program(program), m_options(options), m_parser(m_params)
    {
        m_state.position = options.initialPosition;
        m_program.start = options.initialPosition;
        m_params.setLive(this);
        m_params.setNumbered(kSystemParameter, 1.0); // G54, the system LinuxCNC starts in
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
        int compCode = -1; ///< G40, G41, G41.1, G42 or G42.1 on the line, or −1
        std::uint32_t compColumn = 0;
    };
    bool executeLine(Block& block);
    bool classifyCodes(Block& block, LineCodes& codes);
    bool isSmoothingModeWord(int g) const;
    bool polyBlock(Block& block, std::size_t start);
    void noteExtrusion(const Block& block);
    void applySetting(Block& block, int g, LineCodes& codes);
    bool feedAndSpindle();
    bool nonModalBlock(Block& block, const LineCodes& codes, bool hasAxes, bool& ok);
    bool machineMove(Block& block, const LineCodes& codes);
    // Cutter radius compensation, as LinuxCNC computes it (reader_compensation.cpp).
    bool compensationCode(const LineCodes& codes);
    bool compensationAllows();
    bool toolDataBlock(std::uint32_t column);
    bool compensating() const { return m_comp.side != 0 && m_comp.radius > 0.0; }
    Vec3 compensatedTarget() const;
    bool compStraight(Block& block, bool rapid, const Vec3& target);
    bool compEntryStraight(Block& block, bool rapid, const Vec3& target);
    bool compArc(Block& block, int code, const Vec3& target);
    bool compEntryArc(Block& block, int code, const Vec3& target, const Vec3& center);
    bool compArcAfter(Block& block, int code, const Vec3& target, const Vec3& center);
    bool compConcaveAfterArc(double px, double py, double opx, double opy, double& midX, double& midY);
    bool compConcaveBeforeArc(double cx, double cy, double arcRadius, double beta, double theta, int turn,
                              double& midX, double& midY);
    bool compEnqueue(Block& block, MotionType type, double x, double y, double z, std::int32_t arc,
                            double d0, double d1, double turns, int turn);
    std::int32_t compArcData(double cx, double cy);
    bool compMoveEndpoint(double x, double y);
    void compDequeue() { m_comp.queue.clear(); m_comp.endpointValid = false; }
    void compSetEndpoint(double x, double y) { m_comp.endpoint[0] = x; m_comp.endpoint[1] = y; m_comp.endpointValid = true; }
    bool compensationOff();
    void writeCompensatedBlocks();
    std::string compensatedMotionText(std::size_t mi, bool machine) const;
    // Coordinate systems, local offsets, machine coordinates and homes (reader_offsets.cpp).
    Vec3 parameterPoint(int first) const;
    void setParameterPoint(int first, const Vec3& p);
    void offsetsChanged();
    void selectSystem(int g);
    bool offsetDataBlock(std::uint32_t column);
    bool localOffsetBlock(int code, std::uint32_t column);
    bool homeBlock(Block& block, int code, bool hasAxes, std::uint32_t column);
    bool motionWithoutAxes(Block& block, const LineCodes& codes, bool extraWords, bool modeChanged);
    bool motionToTarget(Block& block, bool modeChanged);
    void readLine(std::uint64_t offset, std::uint32_t length);
    std::string evaluatedText(std::string_view line, bool compensated = false) const;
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
    std::int64_t subprogramStatement(const OStatement& st, std::uint32_t li);
    /// Adds a motion; `curveAxes`: the axes a spline's control-point blocks set.
    bool addMotion(Block& block, MotionType type, const Vec3& end, std::int32_t arc, std::uint8_t curveAxes = 0);
    std::uint8_t axesSetByWords(bool absolute) const;
    bool hasFeed(int mode, std::uint32_t column);
    void unknownStart(const Motion& m);
    void forgetMovedAxes(std::size_t firstMotion);
    bool arcMotion(Block& block, int code, const Vec3& target);
    bool arcCenter(int code, const Vec3& start, const Vec3& target, Vec3& center);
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
    Vec3 inPlane(double x, double y, double z) const;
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
    /// LinuxCNC's cutter radius compensation state (interp_convert.cc's cutter_comp_* settings
    /// and interp_queue.cc's queue), in the plane's coordinates: first and second axis of the
    /// plane (planeAxes()), the third along its normal.
    struct CutterComp {
        int side = 0;            ///< 0 off, kLeft, kRight
        double radius = 0.0;     ///< the tool's [mm]; 0 offsets nothing
        bool firstMove = true;   ///< the next move is the entry move
        bool arcNotAllowed = false; ///< the move after G40 must be straight
        /// G40 has run and no move since: the next runs from the tool's place to its programmed
        /// end, its missing axes the programmed point's, so the export writes it anew too.
        bool afterOff = false;
        Vec3 programmed = Vec3::Zero(); ///< the programmed point (program_x …) [mm, machine frame]
        /// A move whose end may still move to the corner the next move makes: its motion, the
        /// programmed direction (a line's), the sweep it was given and its turn (an arc's).
        struct Queued {
            std::size_t motion = 0;
            double d0 = 0.0, d1 = 0.0;
            double turns = 0.0;
            int turn = 0;
            bool arc = false;
        };
        std::vector<Queued> queue;
        double endpoint[2] = {0.0, 0.0}; ///< where the queued moves start
        bool endpointValid = false;
        /// Blocks the export writes anew, with the words they keep (without G40–G42, D and the
        /// motion's own words): their motions are the compensated path.
        struct Rewritten {
            std::uint32_t block = 0;
            std::string words;      ///< evaluatedText(…, true)
            bool wordsAfter = false; ///< an M0, M1, M2, M30 or M60: after the motions
            bool machine = false;    ///< G53: the motions in machine coordinates
        };
        std::vector<Rewritten> blocks;
    } m_comp;
    static constexpr int kLeft = 1, kRight = 2;
    gcode::ToolTable m_tools; ///< ReadOptions::tools, as G10 L1/L10/L11 R change them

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
    bool m_warnedExtraAxes = false, m_warnedComp = false, m_warnedSplineApprox = false,
         m_warnedUnknownStart = false, m_warnedPrinterCode = false, m_warnedNoTools = false;

    // O-word control flow (only where the program has statements; control_flow.h).
    struct SourceFile {
        std::string name;
        std::uint32_t firstLine = 0, endLine = 0; ///< into m_lines
    };
    static constexpr std::size_t kMaxCallDepth = 10; ///< LinuxCNC's INTERP_SUB_ROUTINE_LEVELS
    static constexpr std::uint32_t kNoLine = 0xffffffffu;
    bool m_controlFlow = false;
    bool m_compBlock = false; ///< the line just run is one the export writes compensated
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
    /// Per call in progress: an M98's passes left after this one, −1 for an O-word call.
    std::vector<long> m_callRepeats;
    std::unordered_map<std::string, std::int32_t> m_programNumbers; ///< M98 P label → its O line's statement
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

} // namespace sp::gcode::detail
