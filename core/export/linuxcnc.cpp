#include "core/export/linuxcnc.h"
#include "core/export/writer.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace sp::exporting {

const Dialect& linuxCncDialect()
{
    static const Dialect d = [] {
        Dialect l = namedDialect(GcodeDialect::LinuxCnc, "linuxcnc", "LinuxCNC G5.1", "G5.1", ".linuxcnc.ngc", "G5.1");
        l.curve = CurveBlock::G51;
        l.curveOnTie = true;
        l.setsPathControl = true;
        l.blendWord = "G64 P%s Q0";
        l.exactStopWord = "G61";
        l.arcCentreModes = true;
        // Arcs in G17 only, as before arcs in G18/G19 were fitted: whether LinuxCNC's motion
        // controller runs raster passes as arcs no slower than as lines is not measured yet.
        l.arcPlanes = 1;
        l.curvePeriods = kLinuxCncG51Periods;
        l.movePeriods = kLinuxCncMovePeriods;
        l.mergesLines = true;
        return l;
    }();
    return d;
}

using geometry::Vec3;

double linuxCncSeconds(double length, bool g51, double feed, double servoPeriod)
{
    return std::max(length / feed, (g51 ? kLinuxCncG51Periods : kLinuxCncMovePeriods) * servoPeriod);
}

std::vector<std::size_t> linuxCncMergedPolyline(const std::vector<Vec3>& points, double tolerance,
                                                const std::vector<double>* rounding)
{
    // The chain is points (start, k]; LinuxCNC checks the whole chain against each new end.
    constexpr std::size_t kMaxChain = 101;
    std::vector<std::size_t> keep;
    if (points.empty())
        return keep;
    keep.push_back(0);
    std::size_t start = 0;
    auto linkable = [&](std::size_t end) {
        if (end - start > kMaxChain)
            return false;
        const Vec3& a = points[start];
        const Vec3 m = points[end] - a;
        const double mm = m.squaredNorm();
        if (!(mm > 0.0))
            return false;
        // The line as written moves by at most the larger rounding of its ends.
        const double within =
            rounding != nullptr ? tolerance - std::max((*rounding)[start], (*rounding)[end]) : tolerance;
        // As LinuxCNC computes it, so that a point at the tolerance exactly (programs written
        // to two decimals have them) is decided the same way.
        for (std::size_t i = start + 1; i < end; ++i) {
            const double t = std::clamp(m.dot(points[i] - a) / mm, 0.0, 1.0);
            if ((points[i] - (a + t * m)).norm() > within)
                return false;
        }
        return true;
    };
    for (std::size_t k = 2; k < points.size(); ++k)
        if (!linkable(k)) {
            start = k - 1;
            keep.push_back(start);
        }
    if (points.size() > 1)
        keep.push_back(points.size() - 1);
    return keep;
}

namespace detail {

// The least turn [rad] between the end tangents of a G5.1 as written for which LinuxCNC's biarc
// is well conditioned (its quadratic's leading coefficient is 2(cos θ − 1) ≈ −θ²; spans turning
// 1e-5 rad ran on LinuxCNC 2.9, parallel tangents did not).
constexpr double kMinG51Turn = 1e-4;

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

// G5.1: one block per span, in XY; false for a spline that moves in Z.
bool Writer::writeG51(const fitting::PathSegment& seg, std::uint32_t block)
{
    const auto& sp = m_path.splines[static_cast<std::size_t>(seg.spline)];
    const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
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

} // namespace detail
} // namespace sp::exporting
