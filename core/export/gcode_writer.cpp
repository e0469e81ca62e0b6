#include "core/export/gcode_writer.h"
#include "core/util/defaults.h"

#include "core/util/number_text.h"
#include "core/util/tolerances.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <cstdio>
#include <vector>

namespace sp::exporting {

using geometry::Vec3;
using gcode::Block;
using gcode::BlockKind;
using gcode::MotionType;

namespace {

// A program coordinate [mm] written with `decimals` in inch or mm and read back [mm].
double writtenCoordinate(double mm, bool inch, int decimals)
{
    const double unit = inch ? util::kMmPerInch : 1.0;
    const double scale = util::powerOfTen(decimals);
    return std::round(mm / unit * scale) / scale * unit;
}

// The fewest decimals, from `from` to `upTo`, that write `v` [units] exactly (to 1e-10 of a
// unit: a number a program wrote, read back as a double), else `from`.
int exactDecimals(double v, int from, int upTo)
{
    for (int d = from; d <= upTo; ++d) {
        const double scale = util::powerOfTen(d);
        if (std::abs(std::round(v * scale) / scale - v) <= 1e-10)
            return d;
    }
    return from;
}

// A position coordinate [mm] as the writer writes it and it is read back: at `decimals`, or
// with its own decimals up to `own` (ownDecimals()) where it has them.
double writtenPosition(double mm, bool inch, int decimals, int own)
{
    const double unit = inch ? util::kMmPerInch : 1.0;
    return writtenCoordinate(mm, inch, exactDecimals(mm / unit, decimals, own));
}


// The comments of a block's text, as written ((…) and ; to the end of the line), joined by a
// space: what a block written anew for it keeps of it.
std::string commentsOf(std::string_view text)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        std::size_t end = i;
        if (text[i] == '(') {
            const std::size_t close = text.find(')', i);
            end = close == std::string_view::npos ? text.size() : close + 1;
        } else if (text[i] == ';') {
            end = text.size();
        } else {
            continue;
        }
        if (!out.empty())
            out += ' ';
        out.append(text.substr(i, end - i));
        i = end - 1;
    }
    return out;
}

// The least turn [rad] between the end tangents of a G5.1 as written for which LinuxCNC's biarc
// is well conditioned (its quadratic's leading coefficient is 2(cos θ − 1) ≈ −θ²; spans turning
// 1e-5 rad ran on LinuxCNC 2.9, parallel tangents did not).
constexpr double kMinG51Turn = 1e-4;

class Writer {
public:
    Writer(const gcode::Program& program, const fitting::FittedPath& path,
           const GcodeWriteOptions& options)
        : m_program(program), m_path(path), m_opt(options),
          m_ownDecimals(options.precision < 0 ? ownDecimals(program) : 0)
    {
    }

    /// Writes the program: a planning pass (planSegments: what each fitted run becomes) and an
    /// emit pass over the program's blocks.
    GcodeWriteResult run();

private:
    /// The blocks a fitted segment costs written as a curve in the dialect (Fanuc G06.2: its
    /// control points and three closing knots; LinuxCNC G5.1: one per span; an arc or a line:
    /// one), the G1 blocks it replaces, and whether the curve is written: in Fanuc only when it
    /// is shorter, in LinuxCNC when it is not longer. The one rule both passes use.
    struct SegmentCost {
        std::size_t curve = 0, lines = 0;
        bool curveWins = false;
    };
    SegmentCost segmentCost(const fitting::PathSegment& s) const;
    void planSegments();
    void planWholeRunCurves();
    bool writeFitted(std::size_t mi, std::uint32_t b);
    void keepComments(std::uint32_t first, std::uint32_t last, std::size_t at);
    bool writeSegment(const fitting::PathSegment& seg, std::uint32_t b);
    static constexpr std::size_t kEnd = static_cast<std::size_t>(-1);
    void header(std::size_t b); ///< the header comment, before block b (kEnd: at the end)
    // Decimals written in the program's units, and what their last digit is worth [mm].
    int decimals(bool inch) const { return m_opt.precision >= 0 ? m_opt.precision : util::defaultDecimals(inch); }
    double lastDigitMm(bool inch) const
    {
        return std::pow(10.0, -decimals(inch)) * (inch ? util::kMmPerInch : 1.0);
    }
    // A coordinate in the program's units at block b, as written [units].
    std::string number(double mm, bool inch) const
    {
        return util::fixedDecimals(inch ? mm / util::kMmPerInch : mm, decimals(inch), true);
    }
    // A position coordinate in the program's units, as written [units]: with its own decimals
    // where it has up to m_ownDecimals of them (exactDecimals(); 0 where a precision is asked for).
    std::string position(double mm, bool inch) const
    {
        const double v = inch ? mm / util::kMmPerInch : mm;
        return util::fixedDecimals(v, exactDecimals(v, decimals(inch), m_ownDecimals), true);
    }
    // The axis words of a position: only the axes the program has set there (m_known), so that
    // no axis whose position is not known is written.
    std::string axes(const Vec3& p, std::uint32_t block) const
    {
        const Block& b = m_program.blocks[block];
        const bool inch = b.flags & gcode::kInchUnits;
        const Vec3 q = p - offsetAt(block);
        std::string out;
        for (int a = 0; a < 3; ++a)
            if (m_known & (1u << a)) {
                if (!out.empty())
                    out += ' ';
                out += "XYZ"[a];
                out += position(q[a], inch);
            }
        return out;
    }
    // The axes known where motion mi runs (Motion::known): those a block written anew for it
    // names.
    void knownAt(std::size_t mi) { m_known = m_program.motions[mi].known; }
    // The F word of an inserted motion, or nothing where that feed is in force already.
    std::string feedWord(double mmPerSecond, std::uint32_t block)
    {
        if (!(mmPerSecond > 0.0))
            return {};
        const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
        if (m_modalFeed == mmPerSecond && m_modalFeedInch == inch)
            return {};
        m_modalFeed = mmPerSecond;
        m_modalFeedInch = inch;
        const double perMin = mmPerSecond * util::kSecondsPerMinute / (inch ? util::kMmPerInch : 1.0);
        return " F" + util::fixedDecimals(perMin, 3, false);
    }
    Vec3 offsetAt(std::uint32_t block) const { return m_program.offsetAt(block); }
    // LinuxCNC output sets its own path control (GcodeWriteOptions::cornerTolerance).
    bool controlsPath() const
    {
        return m_opt.dialect == GcodeDialect::LinuxCnc && (m_opt.cornerTolerance > 0.0 || m_opt.exactStop);
    }
    // Before the first motion, in the units in force there: G64 P<corner tolerance> Q0.
    void pathControl(std::size_t b)
    {
        if (m_pathControlDone || !controlsPath() || m_program.blocks[b].kind != BlockKind::Motion)
            return;
        m_pathControlDone = true;
        const bool inch = m_program.blocks[b].flags & gcode::kInchUnits;
        if (m_opt.exactStop) {
            line("G61");
            return;
        }
        line("G64 P" + util::fixedDecimals(m_opt.cornerTolerance / (inch ? util::kMmPerInch : 1.0),
                                           decimals(inch) + 1, false) +
             " Q0");
    }
    static std::string withoutPathControl(std::string_view text);
    void line(const std::string& s)
    {
        m_out.text += s;
        m_out.text += '\n';
    }
    // A block of a G06.2 or G5.2 curve: all but the closing one carry no motion of their own.
    bool curveBlock(const Block& blk) const
    {
        return blk.kind == BlockKind::Motion &&
               (blk.motion < 0 ||
                m_program.motions[static_cast<std::size_t>(blk.motion)].type == MotionType::Nurbs);
    }
    // A block of the program as it is written: its text, or in a flattened program (O-word
    // control flow) the words it ran with; statements are not written.
    std::string_view originalText(std::size_t b)
    {
        if (!m_program.flattened)
            return m_program.blockText(b);
        const auto& ev = m_program.evaluatedBlocks;
        while (m_nextEvaluated < ev.size() && ev[m_nextEvaluated].first < b)
            ++m_nextEvaluated;
        if (m_nextEvaluated < ev.size() && ev[m_nextEvaluated].first == b)
            return ev[m_nextEvaluated].second;
        return m_program.blockText(b);
    }
    void writeOriginal(std::size_t b)
    {
        const Block& blk = m_program.blocks[b];
        if (blk.kind == BlockKind::Control)
            return;
        if (blk.kind != BlockKind::Empty && blk.kind != BlockKind::Comment)
            releaseAbsolute(blk.flags & gcode::kIncremental);
        pathControl(b);
        std::string prefix;
        if (m_modalLost && blk.kind == BlockKind::Motion && !(blk.flags & gcode::kExplicitMotion) &&
            !curveBlock(blk)) {
            // A spline block changed the modal motion: restore the program's own before a
            // block that relies on it (modal.motion: 1 G0, 2 G1, 3 G2, 4 G3; a modal G5.1
            // line gets its code in front).
            static const char* kModes[] = {"", "G0", "G1", "G2", "G3"};
            if (blk.modal.motion >= 1 && blk.modal.motion <= 4)
                line(kModes[blk.modal.motion]);
            else if (m_program.motions[static_cast<std::size_t>(blk.motion)].type == MotionType::Quadratic)
                prefix = "G5.1 ";
        }
        if (blk.kind == BlockKind::Motion || (blk.flags & gcode::kExplicitMotion))
            m_modalLost = false;
        // The feed in force after a block of the program: its motion's, or not known (a block
        // without motion may set F, G20 or G21).
        if (blk.kind == BlockKind::Motion && blk.motion >= 0) {
            m_modalFeed = m_program.motions[static_cast<std::size_t>(blk.motion)].feed;
            m_modalFeedInch = blk.flags & gcode::kInchUnits;
        } else if (blk.kind != BlockKind::Empty && blk.kind != BlockKind::Comment) {
            m_modalFeed = -1.0;
        }
        const std::string_view text = originalText(b);
        if (m_program.flattened && text.empty())
            return; // a line of parameter assignments only: its values are in the words after it
        if (controlsPath() && (blk.flags & gcode::kPathControl)) {
            const std::string kept = withoutPathControl(text);
            if (kept.find_first_not_of(" \t") != std::string::npos)
                line(prefix + kept);
        } else {
            line(prefix + std::string(text));
        }
        if (blk.kind == BlockKind::Motion &&
            (blk.motion < 0 || movesAtFeed(static_cast<std::size_t>(blk.motion)))) {
            if (blk.motion >= 0)
                m_run = m_runOfMotion[static_cast<std::size_t>(blk.motion)];
            counted(m_out.blocksBy.passthrough);
        }
    }
    // The blocks of a curve before its closing block wait here until it is known whether the
    // curve is written anew (they are dropped, the comments among them kept) or as it was.
    void flushPending(bool keepCurve)
    {
        for (std::size_t b : m_pending)
            if (keepCurve || m_program.blocks[b].kind != BlockKind::Motion)
                writeOriginal(b);
        m_pending.clear();
    }
    void writeAsLines(const geometry::QuadraticBSpline& sp, double feed, std::uint32_t block);
    // A G1/G2/G3 that moves: what input.motion_blocks counts, so that the block ratio compares
    // like with like.
    bool movesAtFeed(std::size_t mi) const
    {
        const auto& m = m_program.motions[mi];
        if (m.type == MotionType::Rapid)
            return false;
        return m.type != MotionType::Linear ||
               (m.end - m_program.motionStart(mi)).norm() > util::kSamePointMm;
    }
    // The g01 format writes a G1 anew, with absolute words, where it moves on known axes and
    // carries no words of its own; a G1 without axis words (`G1 F600`) stays as it is written.
    bool normalisedG01(std::size_t mi) const
    {
        const auto& m = m_program.motions[mi];
        return m_opt.dialect == GcodeDialect::G01 && m.type == MotionType::Linear && m.axisWords &&
               !(m_program.blocks[m.block].flags & gcode::kExtraWords) && m_program.onKnownAxes(mi);
    }
    bool writeSpline(const fitting::PathSegment& seg, std::uint32_t block);
    // A coordinate as the controller reads it back: rounded to the written decimals [mm].
    double asWritten(double mm, bool inch) const { return writtenCoordinate(mm, inch, decimals(inch)); }
    double positionAsWritten(double mm, bool inch) const
    {
        return writtenPosition(mm, inch, decimals(inch), m_ownDecimals);
    }
    int g51Chords(const geometry::QuadraticBezier& bz, bool inch, const Vec3& off, double& reversal) const;
    bool writeNurbs(const geometry::QuadraticBSpline& sp, double feed, std::uint32_t block);
    geometry::QuadraticBSpline runCurve(std::size_t first, std::size_t last) const;
    // A fitted arc (XY plane): I J from the start as written, so that the controller's centre
    // has only the rounding of I J in it.
    void writeArc(const fitting::PathSegment& seg, std::uint32_t block)
    {
        const auto& arc = m_path.arcs[static_cast<std::size_t>(seg.arc)];
        const Block& b = m_program.blocks[block];
        const bool inch = b.flags & gcode::kInchUnits;
        enterAbsolute(block, true);
        if (b.flags & gcode::kArcCentersAbsolute) {
            line("G91.1");
            m_restore += "G90.1\n";
        }
        const Vec3 off = offsetAt(block);
        Vec3 start = seg.start - off;
        for (int a = 0; a < 3; ++a)
            start[a] = positionAsWritten(start[a], inch);
        const Vec3 ij = arc.center - off - start;
        line(std::string(seg.clockwise ? "G2 " : "G3 ") + axes(seg.end, block) + " I" + number(ij.x(), inch) +
             " J" + number(ij.y(), inch) + feedWord(seg.feed, block));
        counted(m_out.blocksBy.arc);
        leaveAbsolute();
        m_modalLost = true;
    }
    void writeLine(const fitting::PathSegment& seg, std::uint32_t block)
    {
        holdAbsolute(block);
        line("G1 " + axes(seg.end, block) + feedWord(seg.feed, block));
        counted(m_out.blocksBy.line);
        m_modalLost = false;
    }
    // Lines with absolute words inside incremental code (a fitted or polyline line, the g01
    // format's G1): one G90 before the first of consecutive such blocks (the blocks they stand
    // for carry no modal words of their own, kExtraWords), and the program's G91 again before
    // the next block written as it was that is read in it (a block in G90 after its own words
    // needs none).
    void holdAbsolute(std::uint32_t block)
    {
        if ((m_program.blocks[block].flags & gcode::kIncremental) && !m_absoluteHeld) {
            line("G90");
            m_absoluteHeld = true;
        }
    }
    void releaseAbsolute(bool incremental)
    {
        if (m_absoluteHeld && incremental)
            line("G91");
        m_absoluteHeld = false;
    }
    // Wrap an inserted block so it is read in absolute G17 coordinates, as written.
    void enterAbsolute(std::uint32_t block, bool needXY)
    {
        const Block& b = m_program.blocks[block];
        const bool held = m_absoluteHeld; // G90 in force already (holdAbsolute())
        m_absoluteHeld = false;
        m_restore.clear();
        if (b.flags & gcode::kIncremental) {
            if (!held)
                line("G90");
            m_restore += "G91\n";
        }
        if (needXY && b.modal.plane != static_cast<std::uint8_t>(gcode::Plane::XY)) {
            line("G17");
            static const char* kPlanes[] = {"G17", "G18", "G19"};
            m_restore += std::string(kPlanes[b.modal.plane]) + "\n";
        }
    }
    void leaveAbsolute() { m_out.text += m_restore; }

    const gcode::Program& m_program;
    const fitting::FittedPath& m_path;
    const GcodeWriteOptions& m_opt;
    int m_ownDecimals; // positions keep up to this many of their own decimals (ownDecimals())
    std::uint8_t m_known = gcode::kKnownAll; // the axes axes() writes (knownAt())
    bool m_absoluteHeld = false; // a G90 of holdAbsolute() is in force in incremental code
    GcodeWriteResult m_out;
    // A motion block written, of `kind`, for the run being written (m_run).
    void counted(std::size_t& kind, std::size_t n = 1)
    {
        m_out.motionBlocks += n;
        kind += n;
        if (m_run >= 0)
            m_out.blocksOfRun[static_cast<std::size_t>(m_run)] += n;
    }

    bool m_modalLost = false;
    std::size_t m_nextEvaluated = 0; ///< into Program::evaluatedBlocks
    double m_modalFeed = -1.0; ///< the feed in force in the output [mm/s], −1: not known
    bool m_modalFeedInch = false;
    bool m_pathControlDone = false;
    std::int32_t m_run = -1;                // run being written (PathSegment::run), −1: none
    std::vector<std::int32_t> m_runOfMotion; // per motion: the run fitted from it, or −1
    std::vector<std::int32_t> m_segmentAt;   // per motion: the fitted segment it starts, or −1
    std::vector<std::uint8_t> m_fittedAt;    // per motion: 1 where a segment of a fitted run starts
    std::vector<std::int32_t> m_runAt;       // per motion: the run's first segment (one Fanuc curve), or −1
    std::vector<std::size_t> m_runLast;      // per first segment of such a run: its last
    std::size_t m_skipUntilMotion = 0;       // motions below this were written by a curve
    bool m_headerDone = false;
    std::string m_restore;
    std::vector<std::size_t> m_pending;
};

// A read spline as G1 blocks: each span cut into n equal parameter steps, where the chord
// error of a quadratic Bézier over a step of 1/n is |p0 − 2 p1 + p2| / (4 n²).
void Writer::writeAsLines(const geometry::QuadraticBSpline& sp, double feed, std::uint32_t block)
{
    const double allow = 0.5 * m_opt.tolerance;
    enterAbsolute(block, false);
    bool first = true;
    for (const auto& bz : sp.toBezier()) {
        const double d = (bz.p0 - 2.0 * bz.p1 + bz.p2).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(d / (4.0 * allow)))));
        for (int k = 1; k <= n; ++k) {
            line("G1 " + axes(bz.point(static_cast<double>(k) / n), block) +
                 (first ? feedWord(feed, block) : std::string()));
            first = false;
            counted(m_out.blocksBy.line);
        }
    }
    leaveAbsolute();
    m_modalLost = true;
    ++m_out.splinesAsLines;
}

// The block's text without its G61, G61.1 and G64 words (and G64's P and Q), outside comments.
std::string Writer::withoutPathControl(std::string_view text)
{
    std::string out;
    bool dropPQ = false;
    std::size_t i = 0;
    auto upper = [](char c) { return static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c); };
    auto skipSpaces = [&](std::size_t k) {
        while (k < text.size() && (text[k] == ' ' || text[k] == '\t'))
            ++k;
        return k;
    };
    // The end of a word's value: a number, or a bracketed expression.
    auto valueEnd = [&](std::size_t k) {
        k = skipSpaces(k);
        if (k < text.size() && text[k] == '[') {
            int depth = 0;
            for (; k < text.size(); ++k) {
                depth += text[k] == '[' ? 1 : text[k] == ']' ? -1 : 0;
                if (depth == 0)
                    return k + 1;
            }
            return k;
        }
        while (k < text.size() && (std::isdigit(static_cast<unsigned char>(text[k])) || text[k] == '.' ||
                                   text[k] == '-' || text[k] == '+' || text[k] == ' '))
            ++k;
        return k;
    };
    while (i < text.size()) {
        const char c = upper(text[i]);
        if (c == '(') {
            const std::size_t e = text.find(')', i);
            const std::size_t end = e == std::string_view::npos ? text.size() : e + 1;
            out.append(text.substr(i, end - i));
            i = end;
            continue;
        }
        if (c == ';') {
            out.append(text.substr(i));
            break;
        }
        if (c == 'G') {
            const std::size_t e = valueEnd(i + 1);
            std::string v;
            for (std::size_t k = i + 1; k < e; ++k)
                if (text[k] != ' ')
                    v += text[k];
            const double g = std::atof(v.c_str());
            const int code = static_cast<int>(std::lround(g * 10.0));
            if (code == 610 || code == 611 || code == 640) {
                dropPQ = dropPQ || code == 640;
                i = e;
                continue;
            }
            out.append(text.substr(i, e - i));
            i = e;
            continue;
        }
        if (dropPQ && (c == 'P' || c == 'Q')) {
            i = valueEnd(i + 1);
            continue;
        }
        out += text[i++];
    }
    return out;
}

// How many G1 chords a span is written as instead of a G5.1 (0: a G5.1). LinuxCNC runs a G5.1
// as two arcs (a biarc) between the span's end tangents; where the tangents as written are
// parallel the biarc's equation has no solution (0/0): LinuxCNC then drops the move, or stops
// with "Circular move would exceed ... limit", or its planner stalls. So:
// - a span whose control point is within half a last digit of the line through its ends is
//   straight: one G1, which deviates from it by at most a quarter of a last digit (kept free in
//   the fit, see pipeline::exportAllowance); where it runs out along that line and back (its
//   control point beyond an end, or its ends together), two: to where it turns back
//   (`reversal`, its parameter there), then to its end;
// - a span whose written tangents turn by less than kMinG51Turn is written as chords, as many
//   as keep each within a quarter of a last digit of it.
int Writer::g51Chords(const geometry::QuadraticBezier& bz, bool inch, const Vec3& off, double& reversal) const
{
    reversal = 0.0;
    const double digit = lastDigitMm(inch);
    const Vec3 chord = bz.p2 - bz.p0;
    const double len = std::hypot(chord.x(), chord.y());
    const Vec3 lever = bz.p1 - bz.p0;
    const double h = len > 0.5 * digit ? std::abs(chord.x() * lever.y() - chord.y() * lever.x()) / len : 0.0;
    if (h <= 0.5 * digit) {
        // Along the line the span's derivative is 2(1 − t)a + 2tb: it turns back where that is 0.
        const Vec3 out = bz.p1 - bz.p0, back = bz.p2 - bz.p1;
        const double a = out.x() * out.x() + out.y() * out.y(), b = back.x() * out.x() + back.y() * out.y();
        if (a > 0.0 && b < 0.0) {
            reversal = a / (a - b);
            return 2;
        }
        return 1;
    }
    // The tangents LinuxCNC computes from the words: I J, and the end minus the control point.
    double ws[2], we[2], ij[2];
    for (int a = 0; a < 2; ++a) {
        ws[a] = positionAsWritten(bz.p0[a] - off[a], inch);
        we[a] = positionAsWritten(bz.p2[a] - off[a], inch);
        ij[a] = asWritten(bz.p1[a] - bz.p0[a], inch);
    }
    const double t0x = ij[0], t0y = ij[1];
    const double t1x = we[0] - ws[0] - ij[0], t1y = we[1] - ws[1] - ij[1];
    const double n0 = std::hypot(t0x, t0y), n1 = std::hypot(t1x, t1y);
    const bool turns = n0 > 0.0 && n1 > 0.0 && t0x * t1x + t0y * t1y > 0.0 &&
                       std::abs(t0x * t1y - t0y * t1x) >= kMinG51Turn * n0 * n1;
    if (turns)
        return 0;
    // A chord over 1/n of a quadratic's parameter deviates |p0 − 2p1 + p2| / (4n²) from it.
    const double bend = (bz.p0 - 2.0 * bz.p1 + bz.p2).norm();
    return std::max(1, static_cast<int>(std::ceil(std::sqrt(bend / digit))));
}

bool Writer::writeSpline(const fitting::PathSegment& seg, std::uint32_t block)
{
    const auto& sp = m_path.splines[static_cast<std::size_t>(seg.spline)];
    const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
    if (m_opt.dialect == GcodeDialect::LinuxCnc) {
        // G5.1 has no Z: a spline that moves in Z keeps its original G1 blocks.
        const double zTol = 0.5 * lastDigitMm(inch);
        for (const auto& q : sp.controlPoints)
            if (std::abs(q.z() - sp.controlPoints.front().z()) > zTol)
                return false;
        enterAbsolute(block, true);
        bool first = true;
        const Vec3 off = offsetAt(block);
        for (const auto& bz : sp.toBezier()) {
            auto feed = [&]() {
                const std::string f = first ? feedWord(seg.feed, block) : std::string();
                first = false;
                return f;
            };
            double reversal = 0.0;
            const int chords = g51Chords(bz, inch, off, reversal);
            if (chords > 0) {
                for (int k = 1; k <= chords; ++k) {
                    const double t = reversal > 0.0 && k == 1 ? reversal : static_cast<double>(k) / chords;
                    line("G1 " + axes(bz.point(t), block) + feed());
                    counted(m_out.blocksBy.line);
                    ++m_out.g51AsLines;
                }
                continue;
            }
            const Vec3 ij = bz.p1 - bz.p0;
            const Vec3 e = bz.p2 - off;
            line("G5.1 X" + position(e.x(), inch) + " Y" + position(e.y(), inch) + " I" +
                 number(ij.x(), inch) + " J" + number(ij.y(), inch) + feed());
            counted(m_out.blocksBy.spline);
        }
        leaveAbsolute();
        m_modalLost = true;
        return true;
    }
    return writeNurbs(sp, seg.feed, block);
}

// Fanuc G06.2, order 3: one knot per control-point block, then three knot-only blocks.
// Knots are written at the coordinate precision; check that rounding keeps them non-decreasing
// with no value more than three times (the controller's rule).
bool Writer::writeNurbs(const geometry::QuadraticBSpline& sp, double feed, std::uint32_t block)
{
    const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
    // The knots are the spline's parameter in mm of path length, written in the program's
    // unit. A parameter change by a constant factor leaves the curve as it is, so where a
    // short span (a corner blend) would collapse at the written precision the knots are
    // stretched, up to five integer digits.
    const double unit = lastDigitMm(inch);
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < sp.knots.size(); ++i)
        if (sp.knots[i] > sp.knots[i - 1])
            shortest = std::min(shortest, sp.knots[i] - sp.knots[i - 1]);
    const double range = sp.knots.back() - sp.knots.front();
    const double maxKnot = 99999.0 * (inch ? util::kMmPerInch : 1.0);
    double scale = 1.0;
    if (shortest < 100.0 * unit && range > 0.0)
        scale = std::max(1.0, std::min(100.0 * unit / shortest, maxKnot / range));
    std::vector<std::string> knots;
    for (double k : sp.knots)
        knots.push_back(number((k - sp.knots.front()) * scale, inch));
    {
        // As written: non-decreasing, knots equal only where they are (a rounded-together pair
        // would change the curve), no value more than three times (the controller's rule).
        std::vector<double> kv;
        for (const auto& k : knots)
            kv.push_back(std::atof(k.c_str()));
        int run = 1;
        for (std::size_t i = 1; i < kv.size(); ++i) {
            if (kv[i] < kv[i - 1] || (kv[i] == kv[i - 1]) != (sp.knots[i] == sp.knots[i - 1]))
                return ++m_out.knotFallbackSplines, false;
            run = kv[i] == kv[i - 1] ? run + 1 : 1;
            if (run > 3)
                return ++m_out.knotFallbackSplines, false;
        }
    }
    enterAbsolute(block, false);
    const auto& cps = sp.controlPoints;
    line("G06.2 P3 K" + knots[0] + " " + axes(cps[0], block) + feedWord(feed, block));
    for (std::size_t i = 1; i < cps.size(); ++i)
        line("K" + knots[i] + " " + axes(cps[i], block));
    for (std::size_t i = cps.size(); i < knots.size(); ++i)
        line("K" + knots[i]);
    counted(m_out.blocksBy.spline, knots.size()); // control-point blocks and knot-only blocks
    leaveAbsolute();
    m_modalLost = true;
    return true;
}

// All elements of a G1 run, segments first … last, as one quadratic B-spline: each element is
// a clamped curve (a line is the straight span start, midpoint, end), and neighbours are joined
// with a double knot, which allows a corner (C0). Fanuc accepts up to P = 3 equal knots, so one
// G06.2 curve carries the whole run: its cost is the control points plus three closing blocks,
// instead of that (control points and closing knots) for every element.
geometry::QuadraticBSpline Writer::runCurve(std::size_t first, std::size_t last) const
{
    geometry::QuadraticBSpline out;
    for (std::size_t si = first; si <= last; ++si) {
        const auto& seg = m_path.segments[si];
        geometry::QuadraticBSpline e;
        if (seg.type == fitting::SegmentType::BSpline) {
            e = m_path.splines[static_cast<std::size_t>(seg.spline)];
        } else {
            const double len = (seg.end - seg.start).norm();
            e.knots = {0.0, 0.0, 0.0, len, len, len};
            e.controlPoints = {seg.start, 0.5 * (seg.start + seg.end), seg.end};
        }
        if (out.controlPoints.empty()) {
            out = e;
            continue;
        }
        out.knots.pop_back();
        const double shift = out.knots.back() - e.knots.front();
        for (std::size_t k = 3; k < e.knots.size(); ++k)
            out.knots.push_back(e.knots[k] + shift);
        out.controlPoints.insert(out.controlPoints.end(), e.controlPoints.begin() + 1,
                                 e.controlPoints.end());
    }
    return out;
}

Writer::SegmentCost Writer::segmentCost(const fitting::PathSegment& s) const
{
    SegmentCost c;
    c.lines = s.lastMotion - s.firstMotion + 1;
    if (s.type != fitting::SegmentType::BSpline) {
        c.curve = 1;
        c.curveWins = true;
        return c;
    }
    const auto& spline = m_path.splines[static_cast<std::size_t>(s.spline)];
    if (m_opt.dialect == GcodeDialect::Fanuc) {
        c.curve = spline.controlPoints.size() + 3; // control points, three closing knots
        c.curveWins = c.curve < c.lines;
    } else {
        c.curve = spline.spanCount(); // one G5.1 per span
        c.curveWins = c.curve <= c.lines;
    }
    return c;
}

void Writer::planSegments()
{
    m_runOfMotion.assign(m_program.motions.size(), -1);
    std::size_t runs = 0;
    for (const auto& s : m_path.segments)
        if (s.run >= 0) {
            for (std::uint32_t mi = s.firstMotion; mi <= s.lastMotion && mi < m_runOfMotion.size(); ++mi)
                m_runOfMotion[mi] = s.run;
            runs = std::max(runs, static_cast<std::size_t>(s.run) + 1);
        }
    m_out.blocksOfRun.assign(runs, 0);
    // Which motions start a fitted segment (a spline or a merged line of a G1 run).
    m_segmentAt.assign(m_program.motions.size(), -1);
    for (std::size_t si = 0; si < m_path.segments.size(); ++si) {
        const auto& s = m_path.segments[si];
        const auto& m = m_program.motions[s.firstMotion];
        const bool fitted = s.type == fitting::SegmentType::BSpline ||
                            (s.type == fitting::SegmentType::Arc && s.run >= 0) ||
                            (s.type == fitting::SegmentType::Line && !s.rapid &&
                             m.type == MotionType::Linear && s.lastMotion > s.firstMotion);
        // Where a Fanuc curve costs more than the G1 blocks it replaces, the G1 blocks stay (the
        // output is never longer). LinuxCNC's spans are weighed where they are written.
        const bool worthIt = m_opt.dialect != GcodeDialect::Fanuc || segmentCost(s).curveWins;
        // A spline read from the program is written in the dialect asked for, whatever its
        // length: as it is read, a G06.2 curve or G5.x block is another controller's code.
        const bool readSpline = s.type == fitting::SegmentType::BSpline && s.run < 0 &&
                                m_program.onKnownAxes(s.firstMotion);
        if (readSpline || (fitted && worthIt && m_opt.dialect != GcodeDialect::G01))
            m_segmentAt[s.firstMotion] = static_cast<std::int32_t>(si);
    }
    m_fittedAt.assign(m_program.motions.size(), 0);
    for (const auto& seg : m_path.segments)
        if (seg.run >= 0 && seg.firstMotion < m_fittedAt.size())
            m_fittedAt[seg.firstMotion] = 1;
    m_runAt.assign(m_program.motions.size(), -1);
    m_runLast.assign(m_path.segments.size(), 0);
    if (m_opt.dialect == GcodeDialect::Fanuc)
        planWholeRunCurves();
}

// Fanuc: the first segment of each run, when one curve for the whole run costs fewer blocks
// than its elements written one by one.
void Writer::planWholeRunCurves()
{
    for (std::size_t si = 0; si < m_path.segments.size();) {
        const auto& s0 = m_path.segments[si];
        std::size_t sj = si;
        while (s0.run >= 0 && sj + 1 < m_path.segments.size() && m_path.segments[sj + 1].run == s0.run)
            ++sj;
        bool arcs = false; // a run with fitted arcs keeps them (one curve has no arcs)
        for (std::size_t k = si; k <= sj; ++k)
            arcs = arcs || m_path.segments[k].type == fitting::SegmentType::Arc;
        if (s0.run >= 0 && !arcs) {
            std::size_t single = 0, combined = 1 + 3; // start point, closing knots
            for (std::size_t k = si; k <= sj; ++k) {
                const auto& sg = m_path.segments[k];
                const SegmentCost c = segmentCost(sg);
                single += std::min(c.curve, c.lines);
                // In one curve a spline adds its control points but the first, a line two.
                combined += sg.type == fitting::SegmentType::BSpline ? c.curve - 3 - 1 : 2;
            }
            if (combined < single) {
                m_runAt[s0.firstMotion] = static_cast<std::int32_t>(si);
                m_runLast[si] = sj;
            }
        }
        si = sj + 1;
    }
}

bool Writer::writeSegment(const fitting::PathSegment& seg, std::uint32_t b)
{
    m_run = seg.run;
    if (seg.type == fitting::SegmentType::BSpline && seg.run < 0) {
        // Read from the program: G06.2 in Fanuc, G5.1 in LinuxCNC where it is flat, G1 blocks
        // otherwise.
        if (m_opt.dialect == GcodeDialect::G01 || !writeSpline(seg, b))
            writeAsLines(m_path.splines[static_cast<std::size_t>(seg.spline)], seg.feed, b);
        return true;
    }
    if (seg.type == fitting::SegmentType::BSpline) {
        // One G5.1 per span: where that is more blocks than the G1 it replaces (blended corners
        // cost a span each), the G1 blocks stay.
        const bool longer = m_opt.dialect == GcodeDialect::LinuxCnc && !segmentCost(seg).curveWins;
        const bool written = !longer && writeSpline(seg, b);
        if (!written && !longer && m_opt.dialect == GcodeDialect::LinuxCnc)
            ++m_out.zFallbackSplines;
        return written;
    }
    if (seg.type == fitting::SegmentType::Arc)
        writeArc(seg, b);
    else
        writeLine(seg, b);
    return true;
}

bool Writer::writeFitted(std::size_t mi, std::uint32_t b)
{
    knownAt(mi);
    const std::size_t at = m_out.text.size();
    if (m_runAt[mi] >= 0) {
        const std::size_t r0 = static_cast<std::size_t>(m_runAt[mi]);
        const std::size_t r1 = m_runLast[r0];
        m_run = m_path.segments[r0].run;
        if (writeNurbs(runCurve(r0, r1), m_path.segments[r0].feed, b)) {
            m_skipUntilMotion = m_path.segments[r1].lastMotion + 1;
            keepComments(m_path.segments[r0].firstMotion, m_path.segments[r1].lastMotion, at);
            return true;
        }
        // Knots collapsed at the precision: the elements one by one, below.
    }
    const std::int32_t si = m_segmentAt[mi];
    if (si < 0)
        return false;
    const auto& seg = m_path.segments[static_cast<std::size_t>(si)];
    if (!writeSegment(seg, b))
        return false;
    m_skipUntilMotion = seg.lastMotion + 1;
    keepComments(seg.firstMotion, seg.lastMotion, at);
    return true;
}

// The comments of the blocks of motions first … last, which a fitted element written from `at`
// on replaces: each block's on a line of its own, in order, before the element.
void Writer::keepComments(std::uint32_t first, std::uint32_t last, std::size_t at)
{
    std::string kept;
    std::uint32_t previous = static_cast<std::uint32_t>(-1);
    for (std::uint32_t mi = first; mi <= last; ++mi) {
        const std::uint32_t b = m_program.motions[mi].block;
        if (b == previous || !(m_program.blocks[b].flags & gcode::kHasComment))
            continue;
        previous = b;
        kept += commentsOf(m_program.blockText(b));
        kept += '\n';
    }
    if (!kept.empty())
        m_out.text.insert(at, kept); // only the element's few lines follow `at`
}

void Writer::header(std::size_t b)
{
    if (m_headerDone)
        return;
    // The header comment goes after a leading % and O number, before anything else.
    if (b != kEnd) {
        const std::string_view t = m_program.blockText(b);
        const bool lead = m_program.blocks[b].kind == BlockKind::Other && b < 2 &&
                          (t.find('%') != std::string_view::npos || (!t.empty() && (t[0] == 'O' || t[0] == 'o')));
        if (lead)
            return;
    }
    // Nothing in it may end the comment or the block: `)`, and `;`, the end of a block on Fanuc
    // controls (some DNC converters split there) and a comment's start on printers.
    std::string text = m_opt.headerComment;
    for (char& c : text)
        c = c == ';' ? ',' : c == '(' ? '[' : c == ')' ? ']' : c;
    line("(" + text + ")");
    m_headerDone = true;
}

GcodeWriteResult Writer::run()
{
    planSegments();
    const auto& blocks = m_program.blocks;
    m_headerDone = m_opt.headerComment.empty();
    bool skipping = false; // inside what a fitted curve wrote (motions below m_skipUntilMotion)
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const Block& blk = blocks[b];
        header(b);
        if (blk.kind == BlockKind::Motion) {
            pathControl(b);
            if (blk.motion < 0) {
                m_pending.push_back(b);
                continue;
            }
            const std::size_t mi = static_cast<std::size_t>(blk.motion);
            if (skipping && mi < m_skipUntilMotion) {
                flushPending(false);
                continue;
            }
            skipping = false;
            if (writeFitted(mi, static_cast<std::uint32_t>(b))) {
                flushPending(false);
                skipping = true;
                continue;
            }
            if (m_fittedAt[mi])
                m_out.fittedAsProgram.push_back(static_cast<std::uint32_t>(mi));
            if (normalisedG01(mi)) {
                const auto& m = m_program.motions[mi];
                knownAt(mi);
                holdAbsolute(static_cast<std::uint32_t>(b));
                const std::string comments =
                    (blk.flags & gcode::kHasComment) ? " " + commentsOf(m_program.blockText(b)) : std::string();
                line("G1 " + axes(m.end, static_cast<std::uint32_t>(b)) +
                     feedWord(m.feed, static_cast<std::uint32_t>(b)) + comments);
                m_run = m_runOfMotion[mi];
                if (movesAtFeed(mi))
                    counted(m_out.blocksBy.passthrough);
                continue;
            }
        } else if (!m_pending.empty()) {
            m_pending.push_back(b); // inside a curve
            continue;
        } else if (skipping && blk.kind == BlockKind::Empty) {
            continue; // blank lines inside a fitted run carry nothing
        }
        flushPending(true);
        writeOriginal(b);
    }
    flushPending(true);
    releaseAbsolute(true);
    header(kEnd);
    return std::move(m_out);
}

} // namespace

GcodeWriteResult writeGcode(const gcode::Program& program, const fitting::FittedPath& path,
                            const GcodeWriteOptions& options)
{
    Writer w(program, path, options);
    return w.run();
}

int ownDecimals(const gcode::Program& program)
{
    int most = 0;
    std::size_t change = 0;
    Vec3 off = Vec3::Zero();
    for (const gcode::Motion& m : program.motions) {
        while (change < program.offsetChanges.size() && program.offsetChanges[change].block <= m.block)
            off = program.offsetChanges[change++].offset;
        const bool inch = program.blocks[m.block].flags & gcode::kInchUnits;
        for (int a = 0; a < 3; ++a)
            most = std::max(most, exactDecimals((m.end[a] - off[a]) / (inch ? util::kMmPerInch : 1.0), most,
                                                util::kMaxOwnDecimals));
        if (most == util::kMaxOwnDecimals)
            break;
    }
    return most;
}

Vec3 asWritten(const gcode::Program& program, std::uint32_t block, const Vec3& p, int precision, int own)
{
    const bool inch = program.blocks[block].flags & gcode::kInchUnits;
    const int d = precision >= 0 ? precision : util::defaultDecimals(inch);
    const Vec3 off = program.offsetAt(block);
    Vec3 q;
    for (int a = 0; a < 3; ++a)
        q[a] = writtenPosition(p[a] - off[a], inch, d, precision < 0 ? own : 0) + off[a];
    return q;
}

} // namespace sp::exporting
