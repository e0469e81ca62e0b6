#include "core/export/writer.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>

namespace sp::exporting {

const Dialect& fanucDialect()
{
    static const Dialect d = [] {
        Dialect f = namedDialect(GcodeDialect::Fanuc, "fanuc", "Fanuc G06.2 NURBS", "G06.2 NURBS", ".fanuc.nc", "G06.2 blocks");
        f.curve = CurveBlock::Nurbs;
        f.wholeRunCurves = true;
        f.atIncrement = true;
        f.arcCentreModes = true;
        return f;
    }();
    return d;
}

namespace detail {

namespace {
// The words that turn the smoothing mode on and off, or null (FanucMode::None).
const char* modeWord(FanucMode m, bool on)
{
    switch (m) {
    case FanucMode::Hpcc: return on ? "G05 P10000" : "G05 P0";
    case FanucMode::Aicc: return on ? "G05.1 Q1" : "G05.1 Q0";
    case FanucMode::None: break;
    }
    return nullptr;
}
} // namespace

std::string Writer::atIncrement(std::string_view text, const Block& blk)
{
    const bool inch = blk.flags & gcode::kInchUnits;
    const bool incremental = blk.flags & gcode::kIncremental;
    const int d = decimals(inch);
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '(' || c == ';') {
            const std::size_t e = c == ';' ? std::string_view::npos : text.find(')', i);
            const std::size_t end = e == std::string_view::npos ? text.size() : e + 1;
            out.append(text.substr(i, end - i));
            i = end;
            continue;
        }
        const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        out += c;
        ++i;
        if (std::string_view("XYZIJKR").find(u) == std::string_view::npos || (i > 1 && std::isalpha(static_cast<unsigned char>(text[i - 2]))))
            continue;
        // A plain number (spaces before it, as some CAM writes): sign, digits, point, digits.
        while (i < text.size() && text[i] == ' ')
            out += text[i++];
        std::size_t j = i;
        if (j < text.size() && (text[j] == '+' || text[j] == '-'))
            ++j;
        const std::size_t digits = j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])))
            ++j;
        std::size_t decimalsWritten = 0;
        if (j < text.size() && text[j] == '.') {
            ++j;
            while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])))
                ++j, ++decimalsWritten;
        }
        if (j == digits || static_cast<int>(decimalsWritten) <= d) {
            continue; // not a number, or few enough decimals
        }
        double v = std::strtod(std::string(text.substr(i, j - i)).c_str(), nullptr);
        const int axis = u == 'X' ? 0 : u == 'Y' ? 1 : u == 'Z' ? 2 : -1;
        const double scale = util::powerOfTen(d);
        if (incremental && axis >= 0) {
            const double want = v + m_carry[axis];
            v = std::round(want * scale) / scale;
            m_carry[axis] = want - v;
        }
        out += util::fixedDecimals(v, d, true);
        i = j;
    }
    return out;
}

// The mode is turned on before the first curve and off after the last: the blocks between
// run in it too (the control takes G0, G1, G2/G3 and M codes there).
void Writer::curveModeOn()
{
    const char* on = modeWord(m_opt.dialectOptions.fanucMode, true);
    if (m_d.curve != CurveBlock::Nurbs || on == nullptr || m_modeOn)
        return;
    line(on);
    m_modeOn = true;
}

void Writer::curveModeOff()
{
    m_modeOffAt = m_out.text.size();
}

void Writer::closeCurveMode()
{
    if (!m_modeOn || m_opt.countOnly)
        return;
    m_out.text.insert(m_modeOffAt, std::string(modeWord(m_opt.dialectOptions.fanucMode, false)) + "\n");
    m_modeOn = false;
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
    curveModeOn();
    const auto& cps = sp.controlPoints;
    line("G06.2 P3 K" + knots[0] + " " + axes(cps[0], block) + feedWord(feed, block));
    for (std::size_t i = 1; i < cps.size(); ++i)
        line("K" + knots[i] + " " + axes(cps[i], block));
    for (std::size_t i = cps.size(); i < knots.size(); ++i)
        line("K" + knots[i]);
    counted(m_out.blocksBy.spline, knots.size()); // control-point blocks and knot-only blocks
    curveModeOff();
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

// Fanuc: the first segment of each run, when one curve for the whole run costs fewer blocks
// than its elements written one by one.
void Writer::planWholeRunCurves()
{
    for (std::size_t si = 0; si < m_path.segments.size();) {
        const auto& s0 = m_path.segments[si];
        std::size_t sj = si;
        while (s0.run >= 0 && sj + 1 < m_path.segments.size() && m_path.segments[sj + 1].run == s0.run)
            ++sj;
        // A run with fitted arcs keeps them (one curve has no arcs); one under compensation or
        // inverse time keeps its blocks.
        bool arcs = false;
        for (std::size_t k = si; k <= sj; ++k)
            arcs = arcs || m_path.segments[k].type == fitting::SegmentType::Arc ||
                   m_program.blocks[m_program.motions[m_path.segments[k].firstMotion].block].modal.noCurves;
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

} // namespace detail
} // namespace sp::exporting
