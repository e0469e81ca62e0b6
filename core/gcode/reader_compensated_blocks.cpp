// The blocks of a compensated path as the export writes them: no curve block runs under G41/G42
// (LinuxCNC refuses G5.x there, Fanuc raises PS1006), so the export writes the path the reader
// computed, without G40–G42 and D: each block's other words, then its motions (an outside
// corner's arc, then the move) as G0–G3 in absolute coordinates of the program's frame and units.
#include "core/gcode/reader_private.h"

namespace sp::gcode::detail {

// Motion `mi` as a block of its own: its code, the axes the program has set, and an arc's centre
// (incremental from its start, or absolute under G90.1). `machine`: a G53 move, in machine
// coordinates (the offsets left out).
std::string Reader::compensatedMotionText(std::size_t mi, bool machine) const
{
    static const char* kCodes[] = {"G0", "G1", "G2", "G3"};
    const Motion& m = m_program.motions[mi];
    const Block& blk = m_program.blocks[m.block];
    const double u = (blk.flags & kInchUnits) ? util::kMmPerInch : 1.0;
    const Vec3 off = machine ? Vec3::Zero() : m_program.offsetAt(m.block);
    // With the point of a whole number ("5."): a Fanuc control reads "5" as 5 least increments.
    auto number = [&](double mm) { return util::fixedDecimals(mm / u, 6, true); };
    std::string s = std::string(machine ? "G53 " : "") + kCodes[std::min(static_cast<int>(m.type), 3)];
    // A G53 move leaves its axes unknown in the program's frame; in the machine's they are where
    // it goes: those the program had set before it, and those it moves.
    const Vec3& start = m_program.motionStart(mi);
    const std::uint8_t axes = machine ? static_cast<std::uint8_t>(m.knownBefore | m.known) : m.known;
    for (int a = 0; a < 3; ++a)
        if ((axes & (1u << a)) || (machine && m.end[a] != start[a]))
            s += std::string(" ") + "XYZ"[a] + number(m.end[a] - off[a]);
    if (m.type == MotionType::ArcCW || m.type == MotionType::ArcCCW) {
        const ArcData& arc = m_program.arcs[static_cast<std::size_t>(m.arc)];
        int a0, a1, an;
        planeAxes(arc.plane, a0, a1, an);
        const bool absolute = blk.flags & kArcCentersAbsolute;
        for (int a = 0; a < 3; ++a)
            if (a == a0 || a == a1)
                s += std::string(" ") + "IJK"[a] + number(arc.center[a] - (absolute ? off[a] : start[a]));
    }
    return s;
}

// Program::evaluatedBlocks for the blocks the compensation touched: their words and their
// motions, merged with the flattened program's own (one entry per block, ascending).
void Reader::writeCompensatedBlocks()
{
    if (m_comp.blocks.empty())
        return;
    std::vector<std::pair<std::uint32_t, std::string>> texts;
    texts.reserve(m_comp.blocks.size());
    for (const CutterComp::Rewritten& r : m_comp.blocks) {
        Block& blk = m_program.blocks[r.block];
        std::string moves;
        std::size_t count = 0;
        if (blk.motion >= 0)
            for (std::size_t mi = static_cast<std::size_t>(blk.motion);
                 mi < m_program.motions.size() && m_program.motions[mi].block == r.block; ++mi, ++count)
                moves += (moves.empty() ? "" : "\n") + compensatedMotionText(mi, r.machine);
        if (count > 1)
            blk.flags |= kExtraWords; // a corner's arc and the move: written as they are here
        if (!moves.empty() && (blk.flags & kIncremental))
            moves = "G90 " + moves + "\nG91";
        std::string text = r.wordsAfter ? moves : r.words;
        const std::string& second = r.wordsAfter ? r.words : moves;
        if (!second.empty())
            text += (text.empty() ? "" : "\n") + second;
        texts.emplace_back(r.block, std::move(text));
    }
    auto& ev = m_program.evaluatedBlocks;
    std::vector<std::pair<std::uint32_t, std::string>> merged;
    merged.reserve(ev.size() + texts.size());
    std::size_t i = 0;
    for (auto& t : texts) {
        while (i < ev.size() && ev[i].first < t.first)
            merged.push_back(std::move(ev[i++]));
        if (i < ev.size() && ev[i].first == t.first)
            ++i; // the compensated words replace the evaluated ones
        merged.push_back(std::move(t));
    }
    while (i < ev.size())
        merged.push_back(std::move(ev[i++]));
    ev = std::move(merged);
}

} // namespace sp::gcode::detail
