// The reader's spline blocks: LinuxCNC's G5.1 and G5.2/G5.3, Fanuc's G06.2 NURBS and
// Sinumerik's POLY.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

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
    if (code == G_5_3) {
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
    if (code == G_5_2) {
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
        if (code != G_5_2 && !hasP)
            return fail('X', "a G5.2 control point needs its weight P");
        m_g52.cps.push_back(axisTarget(m_state.absolute));
        m_g52.axes |= axesSetByWords(m_state.absolute);
        m_g52.weights.push_back(w);
    } else if (hasP) {
        if (code != G_5_2)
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

} // namespace sp::gcode::detail
