#pragma once
/// @file The writer's class, shared by the files that write for each controller (private to
/// core/export): gcode_writer.cpp walks the program and writes what every dialect writes alike,
/// fanuc.cpp and linuxcnc.cpp their curve blocks and mode words.

#include "core/export/dialect.h"
#include "core/export/gcode_writer.h"
#include "core/util/defaults.h"
#include "core/util/number_text.h"
#include "core/util/tolerances.h"

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace sp::exporting::detail {

using geometry::Vec3;
using gcode::Block;
using gcode::BlockKind;
using gcode::MotionType;

// A program coordinate [mm] written with `decimals` in inch or mm and read back [mm].
inline double writtenCoordinate(double mm, bool inch, int decimals)
{
    const double unit = inch ? util::kMmPerInch : 1.0;
    const double scale = util::powerOfTen(decimals);
    return std::round(mm / unit * scale) / scale * unit;
}

// The fewest decimals, from `from` to `upTo`, that write `v` [units] exactly (to 1e-10 of a
// unit: a number a program wrote, read back as a double), else `from`.
inline int exactDecimals(double v, int from, int upTo)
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
inline double writtenPosition(double mm, bool inch, int decimals, int own)
{
    const double unit = inch ? util::kMmPerInch : 1.0;
    return writtenCoordinate(mm, inch, exactDecimals(mm / unit, decimals, own));
}

// The comments of a block's text, as written ((…) and ; to the end of the line), joined by a
// space: what a block written anew for it keeps of it.
std::string commentsOf(std::string_view text);

class Writer {
public:
    Writer(const gcode::Program& program, const fitting::FittedPath& path,
           const GcodeWriteOptions& options)
        : m_program(program), m_path(path), m_opt(options), m_d(dialect(options.dialect)),
          m_ownDecimals(options.precision < 0 && !m_d.atIncrement ? ownDecimals(program) : 0)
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
    bool writtenAnew(const fitting::PathSegment& s) const;
    void planSegments();
    void planWholeRunCurves();
    bool writeFitted(std::size_t mi, std::uint32_t b);
    void keepComments(std::uint32_t first, std::uint32_t last, std::size_t at);
    bool writeSegment(const fitting::PathSegment& seg, std::uint32_t b);
    static constexpr std::size_t kEnd = static_cast<std::size_t>(-1);
    void header(std::size_t b); ///< the header comment, before block b (kEnd: at the end)
    // Decimals written in the program's units, and what their last digit is worth [mm].
    int decimals(bool inch) const { return dialectDecimals(m_d, m_opt.dialectOptions, m_opt.precision, inch); }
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
        return m_d.setsPathControl && (m_opt.cornerTolerance > 0.0 || m_opt.exactStop);
    }
    // Before the first motion, in the units in force there: G64 P<corner tolerance> Q0.
    // Before the first motion, the dialect's path control: LinuxCNC G64 P<corner tolerance> Q0
    // (or G61), Sinumerik G642 (or G60).
    void pathControl(std::size_t b);
    static std::string withoutPathControl(std::string_view text);
    void line(const std::string& s)
    {
        if (m_opt.countOnly)
            return;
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
    // A block of the program as it is written: its text, or the words it ran with where the
    // reader wrote it anew (Program::evaluatedBlocks: a flattened program's lines that depend on
    // parameters, the blocks of a compensated path); statements are not written. `anew`: the
    // text is the reader's.
    std::string_view originalText(std::size_t b, bool& anew)
    {
        anew = false;
        const auto& ev = m_program.evaluatedBlocks;
        while (m_nextEvaluated < ev.size() && ev[m_nextEvaluated].first < b)
            ++m_nextEvaluated;
        if (m_nextEvaluated < ev.size() && ev[m_nextEvaluated].first == b) {
            anew = true;
            return ev[m_nextEvaluated].second;
        }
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
        bool anew = false;
        const std::string_view text = originalText(b, anew);
        if ((anew || m_program.flattened) && text.empty())
            return; // parameter assignments only (their values are in the words after them), or G40 alone
        if (controlsPath() && (blk.flags & gcode::kPathControl)) {
            const std::string kept = withoutPathControl(text);
            if (kept.find_first_not_of(" \t") != std::string::npos)
                line(prefix + kept);
        } else if (m_d.atIncrement) {
            line(prefix + atIncrement(text, blk));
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
        return !m_d.writesFit && m.type == MotionType::Linear && m.axisWords &&
               !(m_program.blocks[m.block].flags & gcode::kExtraWords) && m_program.onKnownAxes(mi);
    }
    // A spline in the dialect's curve block (false: it cannot carry it there).
    bool writeCurve(const fitting::PathSegment& seg, std::uint32_t block);
    bool writeG51(const fitting::PathSegment& seg, std::uint32_t block); // linuxcnc.cpp
    bool writePoly(const fitting::PathSegment& seg, std::uint32_t block); // siemens.cpp
    // A coordinate as the controller reads it back: rounded to the written decimals [mm].
    double asWritten(double mm, bool inch) const { return writtenCoordinate(mm, inch, decimals(inch)); }
    double positionAsWritten(double mm, bool inch) const
    {
        return writtenPosition(mm, inch, decimals(inch), m_ownDecimals);
    }
    int g51Chords(const geometry::QuadraticBezier& bz, bool inch, const Vec3& off, double& reversal) const;
    bool writeNurbs(const geometry::QuadraticBSpline& sp, double feed, std::uint32_t block); // fanuc.cpp
    // Fanuc: a block of the program with its position, I J K and R words at the increment's
    // decimals (a control takes no more); in G91 the rounding is carried to the next word of
    // the axis, so that the increments add up to the program's position (fanuc.cpp).
    std::string atIncrement(std::string_view text, const Block& blk);
    double m_carry[3] = {0.0, 0.0, 0.0};
    // Fanuc: the smoothing mode's words around the curves (FanucMode), fanuc.cpp.
    void curveModeOn();
    void curveModeOff();
    void closeCurveMode();
    std::size_t m_modeOffAt = 0; // where the mode ends (after the last curve) in m_out.text
    bool m_modeOn = false;
    // Whether an arc of the fit may be written in this dialect at block `block` (printers: in
    // G90 only where the firmware takes no other, chords within the tolerance).
    bool arcWritable(const fitting::PathSegment& seg, std::uint32_t block) const;
    geometry::QuadraticBSpline runCurve(std::size_t first, std::size_t last) const;
    // A fitted arc, in its plane (G17 I J, G18 I K, G19 J K): the centre from the start as
    // written, so that the controller's centre has only the rounding of those words in it.
    void writeArc(const fitting::PathSegment& seg, std::uint32_t block)
    {
        const auto& arc = m_path.arcs[static_cast<std::size_t>(seg.arc)];
        const Block& b = m_program.blocks[block];
        const bool inch = b.flags & gcode::kInchUnits;
        const int plane = static_cast<int>(arc.plane);
        enterAbsolute(block, plane);
        if ((b.flags & gcode::kArcCentersAbsolute) && m_d.arcCentreModes) {
            line("G91.1");
            m_restore += "G90.1\n";
        }
        const Vec3 off = offsetAt(block);
        Vec3 start = seg.start - off;
        for (int a = 0; a < 3; ++a)
            start[a] = positionAsWritten(start[a], inch);
        const Vec3 ij = arc.center - off - start;
        static const char* kWords[3][2] = {{" I", " J"}, {" I", " K"}, {" J", " K"}};
        static const int kAxes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
        line(std::string(seg.clockwise ? "G2 " : "G3 ") + axes(seg.end, block) + kWords[plane][0] +
             number(ij[kAxes[plane][0]], inch) + kWords[plane][1] + number(ij[kAxes[plane][1]], inch) +
             extrusionWord(seg) + feedWord(seg.feed, block));
        counted(m_out.blocksBy.arc);
        leaveAbsolute();
        m_modalLost = true;
    }
    // The E word of an element that replaces a printer's extruding moves: in M83 the filament
    // they move together, in M82 the position the last reaches; at the program's E decimals, so
    // that what is extruded adds up to the program's. Nothing for moves without E.
    std::string extrusionWord(const fitting::PathSegment& seg) const
    {
        const gcode::Extrusion* last = m_program.extrusionOf(seg.lastMotion);
        if (!m_d.carriesE || last == nullptr)
            return {};
        double e = last->word;
        if (last->relative) {
            e = 0.0;
            for (std::uint32_t mi = seg.firstMotion; mi <= seg.lastMotion; ++mi)
                if (const gcode::Extrusion* x = m_program.extrusionOf(mi))
                    e += x->delta;
        }
        return " E" + util::fixedDecimals(e, std::max(1, m_program.extrusionDecimals), false);
    }
    void writeLine(const fitting::PathSegment& seg, std::uint32_t block)
    {
        holdAbsolute(block);
        line("G1 " + axes(seg.end, block) + extrusionWord(seg) + feedWord(seg.feed, block));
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
    // Wrap an inserted block so it is read in absolute coordinates, as written, and in
    // `plane` (G17, G18, G19) where it needs one.
    void enterAbsolute(std::uint32_t block, bool needXY) { enterAbsolute(block, needXY ? 0 : -1); }
    void enterAbsolute(std::uint32_t block, int plane)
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
        static const char* kPlanes[] = {"G17", "G18", "G19"};
        if (plane >= 0 && b.modal.plane != plane) {
            line(kPlanes[plane]);
            m_restore += std::string(kPlanes[b.modal.plane]) + "\n";
        }
    }
    void leaveAbsolute() { m_out.text += m_restore; }

    const gcode::Program& m_program;
    const fitting::FittedPath& m_path;
    const GcodeWriteOptions& m_opt;
    const Dialect& m_d;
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

} // namespace sp::exporting::detail
