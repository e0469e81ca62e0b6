#include "core/export/writer.h"

#include <cstdlib>
#include <limits>
#include <vector>

namespace sp::exporting {

using geometry::Vec3;
namespace detail {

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
    if (first && !sp.controlPoints.empty()) {
        // A curve of no span (its knots all equal, `POLY F300`): a move to where it ends, so
        // that its block and its feed are not lost.
        const std::string words = axes(sp.controlPoints.back(), block);
        line("G1" + (words.empty() ? "" : " " + words) + feedWord(feed, block));
        counted(m_out.blocksBy.line);
    }
    leaveAbsolute();
    m_modalLost = true;
    ++m_out.splinesAsLines;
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
    switch (m_d.curve) {
    case CurveBlock::Nurbs: c.curve = spline.controlPoints.size() + 3; break; // control points, three closing knots
    case CurveBlock::G51:                                                      // one G5.1 per span
    case CurveBlock::Poly: c.curve = spline.spanCount(); break;               // one POLY per span
    case CurveBlock::None: c.curve = c.lines + 1; return c;                  // not written as a curve
    }
    c.curveWins = m_d.curveOnTie ? c.curve <= c.lines : c.curve < c.lines;
    return c;
}

// Whether a fitted segment is written anew, as decided before writing: a spline where the
// dialect has a curve block and (where it is weighed here, curveOnTie unset) it costs fewer
// blocks, an arc where the dialect takes it, a line of several motions; never where no curve
// may be written (compensation, inverse time: BlockModal::noCurves), whose blocks stay as the
// program writes them, feed words and all.
bool Writer::writtenAnew(const fitting::PathSegment& s) const
{
    const auto& m = m_program.motions[s.firstMotion];
    if (m_program.blocks[m.block].modal.noCurves || !m_d.writesFit)
        return false;
    switch (s.type) {
    case fitting::SegmentType::BSpline: return m_d.curve != CurveBlock::None && (m_d.curveOnTie || segmentCost(s).curveWins);
    case fitting::SegmentType::Arc: return s.run >= 0 && arcWritable(s, m.block);
    default: return !s.rapid && m.type == MotionType::Linear && s.lastMotion > s.firstMotion;
    }
}

bool Writer::arcWritable(const fitting::PathSegment& seg, std::uint32_t block) const
{
    const auto& arc = m_path.arcs[static_cast<std::size_t>(seg.arc)];
    if (!m_d.arcs || !(m_d.arcPlanes & (1u << static_cast<unsigned>(arc.plane))) ||
        (m_d.arcsAbsoluteOnly && (m_program.blocks[block].flags & gcode::kIncremental)))
        return false;
    const double chord = m_d.arcSegmentFromOptions ? m_opt.dialectOptions.arcSegmentMm : m_d.arcChordMm;
    if (!(chord > 0.0))
        return true;
    // The firmware cuts the arc into max(1, ⌊length / chord⌋) equal chords (Marlin's and
    // Klipper's rule); each may leave the arc by its sagitta, which must stay within half the
    // tolerance, as a spline written as lines does. (The fit's two-sided bound is for the arc:
    // the chords are checked one way, against the program's points.)
    const gcode::ArcGeometry g = gcode::arcGeometry(arc, seg.start, seg.end, seg.clockwise);
    const double r = g.r0, sweep = std::abs(g.sweep);
    const double chords = std::max(1.0, std::floor(r * sweep / chord));
    const double sagitta = r * (1.0 - std::cos(0.5 * sweep / chords));
    if (sagitta > 0.5 * m_opt.tolerance)
        return false;
    // And the program's points, within the arc's own deviation of it, stay within the tolerance
    // of the chords (less a last digit for the rounding).
    double dev = 0.0;
    for (std::uint32_t mi = seg.firstMotion; mi <= seg.lastMotion; ++mi) {
        const Vec3 q = m_program.motions[mi].end - arc.center;
        dev = std::max(dev, std::abs(std::hypot(q[g.a0], q[g.a1]) - r));
    }
    const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
    return dev + sagitta + lastDigitMm(inch) <= m_opt.tolerance;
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
    // Which motions start a fitted segment written anew (a spline, an arc or a merged line of
    // a G1 run). Where a curve costs more than the G1 blocks it replaces, those stay (the
    // output is never longer); where ties write the curve (LinuxCNC) its spans are weighed
    // where they are written.
    m_segmentAt.assign(m_program.motions.size(), -1);
    for (std::size_t si = 0; si < m_path.segments.size(); ++si) {
        const auto& s = m_path.segments[si];
        // A spline read from the program is written in the dialect asked for, whatever its
        // length: as it is read, a G06.2 curve or G5.x block is another controller's code.
        const bool readSpline = s.type == fitting::SegmentType::BSpline && s.run < 0 &&
                                m_program.onKnownAxes(s.firstMotion);
        if (readSpline || writtenAnew(s))
            m_segmentAt[s.firstMotion] = static_cast<std::int32_t>(si);
    }
    m_fittedAt.assign(m_program.motions.size(), 0);
    for (const auto& seg : m_path.segments)
        if (seg.run >= 0 && seg.firstMotion < m_fittedAt.size())
            m_fittedAt[seg.firstMotion] = 1;
    m_runAt.assign(m_program.motions.size(), -1);
    m_runLast.assign(m_path.segments.size(), 0);
    if (m_d.wholeRunCurves)
        planWholeRunCurves();
}

void Writer::pathControl(std::size_t b)
{
    if (m_pathControlDone || !controlsPath() || m_program.blocks[b].kind != BlockKind::Motion)
        return;
    m_pathControlDone = true;
    const bool inch = m_program.blocks[b].flags & gcode::kInchUnits;
    if (m_opt.exactStop) {
        line(m_d.exactStopWord);
        return;
    }
    // The corner tolerance, in the units in force there, where the word takes it.
    std::string word = m_d.blendWord;
    const std::size_t at = word.find("%s");
    if (at != std::string::npos)
        word.replace(at, 2, util::fixedDecimals(m_opt.cornerTolerance / (inch ? util::kMmPerInch : 1.0),
                                                decimals(inch) + 1, false));
    line(word);
}

bool Writer::writeCurve(const fitting::PathSegment& seg, std::uint32_t block)
{
    if (m_program.blocks[block].modal.noCurves)
        return false;
    switch (m_d.curve) {
    case CurveBlock::Nurbs: return writeNurbs(m_path.splines[static_cast<std::size_t>(seg.spline)], seg.feed, block);
    case CurveBlock::G51: return writeG51(seg, block);
    case CurveBlock::Poly: return writePoly(seg, block);
    case CurveBlock::None: break;
    }
    return false;
}

bool Writer::writeSegment(const fitting::PathSegment& seg, std::uint32_t b)
{
    m_run = seg.run;
    if (seg.type == fitting::SegmentType::BSpline && seg.run < 0) {
        // Read from the program: in the dialect's curve block where it takes it there (G5.1
        // only where it is flat), G1 blocks otherwise.
        const auto& sp = m_path.splines[static_cast<std::size_t>(seg.spline)];
        if (!m_d.writesFit || sp.spanCount() == 0 || !writeCurve(seg, b))
            writeAsLines(sp, seg.feed, b);
        return true;
    }
    if (seg.type == fitting::SegmentType::BSpline) {
        // Where the curve is more blocks than the G1 it replaces (LinuxCNC: blended corners
        // cost a span each), the G1 blocks stay.
        const bool longer = m_d.curveOnTie && !segmentCost(seg).curveWins;
        const bool written = !longer && writeCurve(seg, b);
        if (!written && !longer && m_d.curve == CurveBlock::G51)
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
    if (kept.empty() || m_opt.countOnly)
        return;
    m_out.text.insert(at, kept); // only the element's few lines follow `at`
    if (m_modeOn && m_modeOffAt >= at)
        m_modeOffAt += kept.size();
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
    line(m_d.semicolonComments ? "; " + text : "(" + text + ")");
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
    closeCurveMode();
    return std::move(m_out);
}

} // namespace detail

GcodeWriteResult writeGcode(const gcode::Program& program, const fitting::FittedPath& path,
                            const GcodeWriteOptions& options)
{
    detail::Writer w(program, path, options);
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
            most = std::max(most, detail::exactDecimals((m.end[a] - off[a]) / (inch ? util::kMmPerInch : 1.0), most,
                                                util::kMaxOwnDecimals));
        if (most == util::kMaxOwnDecimals)
            break;
    }
    return most;
}

Vec3 asWritten(const gcode::Program& program, std::uint32_t block, const Vec3& p, int precision, int own)
{
    return asWritten(program, block, p, g01Dialect(), DialectOptions{}, precision, own);
}

Vec3 asWritten(const gcode::Program& program, std::uint32_t block, const Vec3& p, const Dialect& dl,
               const DialectOptions& o, int precision, int own)
{
    const bool inch = program.blocks[block].flags & gcode::kInchUnits;
    const int d = dialectDecimals(dl, o, precision, inch);
    const bool keepOwn = precision < 0 && !dl.atIncrement;
    const Vec3 off = program.offsetAt(block);
    Vec3 q;
    for (int a = 0; a < 3; ++a)
        q[a] = detail::writtenPosition(p[a] - off[a], inch, d, keepOwn ? own : 0) + off[a];
    return q;
}

} // namespace sp::exporting
