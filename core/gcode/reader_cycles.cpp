// The reader's canned cycles (G73, G74, G81–G89) expanded into their moves, G76 threading and
// G33/G33.1 spindle-synchronised motion.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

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
    // In G18 and G19 the cycle's axis is Y or X, its depth that axis's word, and G87's offsets
    // and top the I J K letters of the plane's axes and of that axis (interp_cycles.cc).
    int a0 = 0, a1 = 1, an = 2;
    planeAxes(s.plane, a0, a1, an);
    const char depth = "XYZ"[an];
    for (const char rotary : {'A', 'B', 'C'})
        if (m_words.has(rotary)) {
            error(m_words.col(rotary), std::string("Cannot put ") + (rotary == 'A' ? "an " : "a ") +
                                           static_cast<char>(rotary - 'A' + 'a') + " in canned cycle");
            return false;
        }
    if (modeChanged && !m_words.has(depth))
        return fail(s.plane == Plane::XY   ? "a canned cycle needs Z the first time"
                    : s.plane == Plane::ZX ? "a canned cycle in G18 needs Y the first time"
                                           : "a canned cycle in G19 needs X the first time");
    if (modeChanged && !m_words.has('R'))
        return fail("a canned cycle needs R the first time");
    if (code == G_87) {
        if (modeChanged && !(m_words.has('I') && m_words.has('J') && m_words.has('K')))
            return fail("the back-boring cycle G87 needs I, J and K the first time");
        if (!s.spindleTurning)
            return fail("spindle not turning in G87 (it needs M3 or M4)");
    }
    if ((code == G_82 || code == G_86 || code == G_89) && modeChanged && !m_words.has('P'))
        return fail("this canned cycle needs its dwell P");
    if ((code == G_73 || code == G_83) && modeChanged && !m_words.has('Q'))
        return fail("a peck-drilling cycle needs its peck depth Q");
    // cycleI, cycleJ: G87's offsets along the plane's first and second axes; cycleK its top.
    const std::pair<char, double*> sticky[] = {{depth, &s.cycleZ},     {'R', &s.cycleR},       {'P', &s.cycleP},
                                               {'Q', &s.cycleQ},       {"IJK"[a0], &s.cycleI}, {"IJK"[a1], &s.cycleJ},
                                               {"IJK"[an], &s.cycleK}};
    for (const auto& [letter, value] : sticky)
        if (m_words.has(letter) && (code == G_87 || (letter != 'I' && letter != 'J' && letter != 'K')))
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

// The point of coordinates (x, y) in the plane and z along its normal.
Vec3 Reader::inPlane(double x, double y, double z) const
{
    int a0 = 0, a1 = 1, an = 2;
    planeAxes(m_state.plane, a0, a1, an);
    Vec3 p;
    p[a0] = x;
    p[a1] = y;
    p[an] = z;
    return p;
}

// One hole of a cycle at (x, y) of the plane, from R down along the plane's normal and back to
// the clearance height.
bool Reader::cycleHole(Block& block, int code, double x, double y, const CycleLevels& h)
{
    auto traverse = [&](double z) { return addMotion(block, MotionType::Rapid, inPlane(x, y, z), -1); };
    auto offsetTraverse = [&](double z) {
        return addMotion(block, MotionType::Rapid, inPlane(x + h.offsetX, y + h.offsetY, z), -1);
    };
    auto feed = [&](double z) { return addMotion(block, MotionType::Linear, inPlane(x, y, z), -1); };
    auto dwell = [&](double seconds) {
        if (seconds > 0.0)
            m_program.dwells.push_back({static_cast<std::uint32_t>(m_program.blocks.size()), seconds});
        return true;
    };
    const double p = m_state.cycleP;
    switch (code) {
    case G_81: return feed(h.bottom) && traverse(h.clear);
    case G_82: return feed(h.bottom) && dwell(p) && traverse(h.clear);
    case G_73: case G_83: {
        bool ok = true;
        for (double depth = h.r - h.peck; ok && depth > h.bottom; depth -= h.peck)
            ok = feed(depth) && (code == G_73 || traverse(h.r)) && traverse(depth + h.peckClearance);
        return ok && feed(h.bottom) && traverse(h.clear);
    }
    case G_74: case G_84: return feed(h.bottom) && dwell(p) && feed(h.clear);
    case G_85: return feed(h.bottom) && feed(h.r) && traverse(h.clear);
    case G_86: return feed(h.bottom) && dwell(p) && traverse(h.clear);
    case G_87: // back boring: in beside the hole, under it, up to K and back, out the same way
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
    // x, y: the hole's coordinates in the plane; z along its normal (Z in G17, Y in G18, X in G19).
    int a0 = 0, a1 = 1, an = 2;
    planeAxes(s.plane, a0, a1, an);
    const double oz = s.offset[an];
    if (!s.cycleLevelSet) {
        s.cycleLevel = s.position[an];
        s.cycleLevelSet = true;
    }
    double oldZ = s.cycleLevel;
    CycleLevels h;
    double x = s.position[a0], y = s.position[a1], dx = 0.0, dy = 0.0, dr = 0.0, dth = 0.0;
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    if (s.absolute) {
        h.r = s.cycleR * u + oz;
        h.bottom = s.cycleZ * u + oz;
        const Vec3 t = axisTarget(true);
        x = t[a0];
        y = t[a1];
    } else {
        dx = m_words.has("XYZ"[a0]) ? m_words.get("XYZ"[a0]) * u : 0.0;
        dy = m_words.has("XYZ"[a1]) ? m_words.get("XYZ"[a1]) * u : 0.0;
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
    double currentZ = s.position[an];
    if (oldZ < h.r) {
        if (!addMotion(block, MotionType::Rapid, inPlane(s.position[a0], s.position[a1], h.r), -1))
            return false;
        oldZ = h.r;
        currentZ = h.r;
    }
    h.clear = s.retractToR ? h.r : oldZ;
    h.peck = s.cycleQ * u;
    if ((code == G_73 || code == G_83) && !(h.peck > 0.0)) {
        error(m_words.has('Q') ? m_words.col('Q') : col, "peck depth Q must be positive");
        return false;
    }
    // A peck depth far below the hole's depth would make the cycle's moves without end (and a
    // depth below the rounding of Z, a loop that never moves): bounded like G76's passes.
    constexpr double kMaxPecks = 1e6;
    if ((code == G_73 || code == G_83) && (h.r - h.bottom) / h.peck * repeats > kMaxPecks) {
        error(m_words.has('Q') ? m_words.col('Q') : col, "peck depth Q would make more than 1000000 pecks");
        return false;
    }
    const double peckClearance = 0.010 * util::kMmPerInch; // LinuxCNC's, in either unit [mm]
    h.peckClearance = m_words.has('P') && (code == G_73 || code == G_83) ? m_words.get('P') * u : peckClearance;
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
        if (!addMotion(block, MotionType::Rapid, inPlane(x, y, across), -1) ||
            (across > h.r && !addMotion(block, MotionType::Rapid, inPlane(x, y, h.r), -1)))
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
    const char* name = code == G_33 ? "G33" : "G33.1";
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
    if (ok && code == G_33_1)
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

} // namespace sp::gcode::detail
