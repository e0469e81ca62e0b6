#include "core/export/writer.h"

#include <cmath>

namespace sp::exporting {

// Sinumerik 840D: a quadratic span is one POLY block, exactly (its polynomial interpolation
// takes a0 + a1 p + a2 p² per axis, p from 0 to PL = 1); arcs G2/G3 with incremental I J, lines
// G1; continuous-path mode G642 (the corner tolerance is the control's axis tolerance
// setting), or G60 where the plan stops at every corner; `;` comments.
const Dialect& siemensDialect()
{
    static const Dialect d = [] {
        Dialect s = namedDialect(GcodeDialect::Siemens, "siemens", "Siemens Sinumerik POLY", "Sinumerik POLY spans", ".siemens.mpf", "POLY");
        s.curve = CurveBlock::Poly;
        s.curveOnTie = true;
        s.setsPathControl = true;
        s.blendWord = "G642";
        s.exactStopWord = "G60";
        s.semicolonComments = true;
        return s;
    }();
    return d;
}

namespace detail {

// One POLY block per span: PO[axis]=(end, p0 − 2 p1 + p2) for each known axis that moves along
// it; in a Bézier p0 + 2(p1 − p0) t + (p0 − 2 p1 + p2) t² that is the t² coefficient, and the
// control derives a1 from the end.
bool Writer::writePoly(const fitting::PathSegment& seg, std::uint32_t block)
{
    const auto& sp = m_path.splines[static_cast<std::size_t>(seg.spline)];
    const bool inch = m_program.blocks[block].flags & gcode::kInchUnits;
    const double still = 0.5 * lastDigitMm(inch);
    enterAbsolute(block, false);
    const Vec3 off = offsetAt(block);
    bool first = true;
    for (const auto& bz : sp.toBezier()) {
        const Vec3 a2 = bz.p0 - 2.0 * bz.p1 + bz.p2;
        const Vec3 e = bz.p2 - off;
        std::string text = "POLY";
        for (int a = 0; a < 3; ++a) {
            if (!(m_known & (1u << a)))
                continue;
            // Written where its end as written moves, or it bends: an axis creeping by less than
            // a digit per span still reaches its end.
            const bool moves = position(e[a], inch) != position(bz.p0[a] - off[a], inch) || std::abs(a2[a]) > still;
            if (moves)
                text += std::string(" PO[") + "XYZ"[a] + "]=(" + position(e[a], inch) + "," + number(a2[a], inch) + ")";
        }
        if (first)
            text += feedWord(seg.feed, block);
        first = false;
        line(text);
        counted(m_out.blocksBy.spline);
    }
    leaveAbsolute();
    m_modalLost = true;
    return true;
}

} // namespace detail
} // namespace sp::exporting
