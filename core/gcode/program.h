#pragma once
/// @file The program model: every source line as a block (with its text), and the tool motion
/// as absolute positions in mm.

#include "core/geometry/quadratic_bspline.h"
#include "core/geometry/vec3.h"
#include "core/util/error.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sp::gcode {

using geometry::Vec3;

/// Spline motions read back from spline programs: Quadratic is LinuxCNC's G5.1 (one quadratic
/// Bézier span), Nurbs a Fanuc G06.2 curve (read when it is quadratic and non-rational).
enum class MotionType : std::uint8_t { Rapid, Linear, ArcCW, ArcCCW, Quadratic, Nurbs };

/// A quadratic B-spline read from a program: clamped knots and control points [mm].
using SplineData = geometry::QuadraticBSpline;

/// Arc plane. Viewing conventions (right-handed, as LinuxCNC and Fanuc): XY seen from +Z,
/// ZX (G18) seen from +Y, YZ (G19) seen from +X; G2 is clockwise as seen so.
enum class Plane : std::uint8_t { XY, ZX, YZ };

enum class Units : std::uint8_t { Millimetre, Inch };

enum class BlockKind : std::uint8_t {
    Empty,   ///< blank line
    Comment, ///< comments only
    Motion,  ///< a block that moves the tool (see Program::motions)
    Other,   ///< anything else (modal codes, M/S/T words, dwell, %, O number, ...): passthrough
    Control, ///< an O-word statement (sub, call, if, while, ...): what ran is in the blocks
};

/// Block flags.
enum BlockFlag : std::uint8_t {
    kBlockDelete = 1u << 0, ///< starts with `/`; executed (the switch is off by default)
    kExtraWords = 1u << 1,  ///< a motion block that carries words other than G0-G3, axes, IJKR, F, N,
                            ///< or a comment the controller acts on (NormalizedLine::executedComment)
    kHasComment = 1u << 2,  ///< the line carries a comment
    kInchUnits = 1u << 3,   ///< G20 in force after this block
    kIncremental = 1u << 4, ///< G91 in force after this block
    kExplicitMotion = 1u << 5, ///< the block writes its motion G code (G0/G1/G2/G3) itself
    kArcCentersAbsolute = 1u << 6, ///< G90.1 in force after this block (I J K absolute)
    kPathControl = 1u << 7,  ///< the block sets the path control mode (G61, G61.1, G64)
};

/// Modal state after a block, for writers that insert blocks of their own (two bytes, so that a
/// Block stays 24).
struct BlockModal {
    BlockModal() : plane(0), motion(0), noCurves(0) {}
    std::uint8_t plane;       ///< Plane as integer
    std::uint8_t motion : 7;  ///< 0 none, 1 G0, 2 G1, 3 G2, 4 G3
    /// Cutter radius compensation (G41/G42), inverse-time feed (G93) or feed per revolution
    /// (G95) in force: no curve block may be written here (Fanuc raises PS1006 for G06.2,
    /// LinuxCNC refuses G5.x under compensation), only G1/G2/G3.
    std::uint8_t noCurves : 1;
};

/// One source line.
struct Block {
    std::uint64_t textOffset = 0; ///< into Program::text
    std::uint32_t textLength = 0; ///< without the line terminator
    std::uint32_t line = 0;       ///< 1-based source line
    std::int32_t motion = -1;     ///< index into Program::motions, or −1
    BlockKind kind = BlockKind::Empty;
    std::uint8_t flags = 0; ///< BlockFlag bits
    BlockModal modal;       ///< plane and motion mode in force after the block
};
static_assert(sizeof(Block) == 24, "a Block per source line: keep it small");

/// Arc geometry of a G2/G3 motion.
struct ArcData {
    Vec3 center;         ///< [mm]; the coordinate along the plane normal is the start's
    Plane plane = Plane::XY;
    std::uint32_t extraTurns = 0; ///< full turns beyond the first (P word − 1)
};

/// One motion. It starts where the previous one ended (Program::start for the first).
struct Motion {
    Vec3 end;               ///< [mm], absolute, in the frame in force at program start
    double feed = 0.0;      ///< programmed feed [mm/s]; 0 when none was set (machine maximum)
    std::uint32_t block = 0; ///< index into Program::blocks
    std::int32_t arc = -1;   ///< index into Program::arcs for G2/G3, into Program::splines for
                             ///< Quadratic and Nurbs
    MotionType type = MotionType::Rapid;
    /// The axes whose position the program has set at the motion's start and at its end (bits
    /// kKnownX, kKnownY, kKnownZ). An axis is known once a block sets it in absolute
    /// coordinates (or G92 names it), and no longer after a move to a position the program's
    /// frame does not tell (G28, G30, G53). The position of an unknown axis is Program::start's,
    /// an assumption: no export writes it.
    std::uint8_t knownBefore = 0;
    std::uint8_t known = 0;
    bool axisWords = false; ///< the block names an axis (a G1 alone, as `G1 F600`, names none)
};

/// The E word of a printer's G1 (Program::extrusions): the filament it moves along the motion.
struct Extrusion {
    bool hasE = false;
    /// The block's only word beyond a plain G1's (G, N, X Y Z, F) is E: in a dialect that
    /// carries E it may be fitted like a plain G1, its E given to the element that replaces it.
    bool onlyE = false;
    bool relative = false; ///< M83 (or G91) in force: E is the filament moved, else its position
    double word = 0.0;     ///< E as written [the program's units]
    double delta = 0.0;    ///< the filament moved along the motion [the program's units]
};

enum KnownAxis : std::uint8_t { kKnownX = 1u << 0, kKnownY = 1u << 1, kKnownZ = 1u << 2, kKnownAll = 7 };

/// A G4 dwell: the machine stands still for `seconds` at block `block`.
struct Dwell {
    std::uint32_t block = 0;
    double seconds = 0.0;
};

/// A G92 offset change: from block `block` on, program coordinates = positions − offset.
struct OffsetChange {
    std::uint32_t block = 0;
    Vec3 offset;
};

struct Program {
    std::string path;                 ///< file name used in diagnostics
    std::string text;                 ///< the whole source
    std::vector<Block> blocks;        ///< one per source line, in order
    std::vector<Motion> motions;
    /// Per motion, its E word (printer programs; empty where the program has none, shorter than
    /// `motions` where its last motions have none): extrusionOf().
    std::vector<Extrusion> extrusions;
    /// The most decimals of the program's E words (written back with as many).
    int extrusionDecimals = 0;
    const Extrusion* extrusionOf(std::size_t motion) const
    {
        return motion < extrusions.size() && extrusions[motion].hasE ? &extrusions[motion] : nullptr;
    }      ///< in order
    std::vector<ArcData> arcs;
    std::vector<SplineData> splines; ///< G5.1 spans and G06.2 curves
    std::vector<OffsetChange> offsetChanges;
    std::vector<Dwell> dwells;        ///< G4, in program order
    std::vector<util::Diagnostic> warnings; ///< at most ReadOptions::maxWarnings kept
    std::size_t warningCount = 0;           ///< all warnings, including those not kept
    Vec3 start = Vec3::Zero();        ///< position before the first motion [mm]
    Units units = Units::Millimetre;  ///< units of the first G20/G21 (or mm)
    bool unitsChanged = false;        ///< both G20 and G21 occur
    /// The program has O-word subroutines or control flow: `blocks` are the lines in the order
    /// they ran (a loop's body once per pass), not the text's lines. An export writes them so,
    /// flattened, without the statements.
    bool flattened = false;
    /// Moves read while cutter radius compensation (G41/G42, G41.1/G42.1) was on: the
    /// compensated path, as LinuxCNC computes it, where the reader had the tool's radius;
    /// else kept as written, never fitted, their path the programmed one (the offset is the
    /// controller's).
    std::size_t compensatedMoves = 0;
    /// Feed moves that start where the program has not set an axis they set or move (the
    /// tool's position before the program's first positioning moves is not known): written
    /// as they are, never fitted (Motion::known).
    std::size_t unknownStartMoves = 0;
    /// Blocks the export writes as the reader wrote them (ascending index): in a flattened
    /// program those whose words depend on parameters, as they ran (their G, M and letter words
    /// with the values they had, and their comments); where the reader computed cutter radius
    /// compensation, the blocks of the compensated path (their other words, then their motions
    /// as G0–G3 in absolute coordinates, without G40–G42 and D).
    std::vector<std::pair<std::uint32_t, std::string>> evaluatedBlocks;

    std::string_view blockText(std::size_t i) const
    {
        const Block& b = blocks[i];
        return std::string_view(text).substr(b.textOffset, b.textLength);
    }
    /// Start point of motion i [mm].
    const Vec3& motionStart(std::size_t i) const { return i == 0 ? start : motions[i - 1].end; }
    std::uint32_t motionLine(std::size_t i) const { return blocks[motions[i].block].line; }
    /// Whether motion i runs where the program has set every axis it moves: it makes no axis
    /// known that was not, and moves none that stays unknown. Only such motions are fitted or
    /// written anew; the others are written as they are.
    bool onKnownAxes(std::size_t i) const
    {
        const Motion& m = motions[i];
        if (m.knownBefore != m.known)
            return false;
        const Vec3& s = motionStart(i);
        for (int a = 0; a < 3; ++a)
            if (!(m.known & (1u << a)) && m.end[a] != s[a])
                return false;
        return true;
    }
    /// The G92 offset in force at block `block` [mm]: program coordinates = positions − it.
    Vec3 offsetAt(std::uint32_t block) const
    {
        Vec3 off = Vec3::Zero();
        for (const OffsetChange& c : offsetChanges)
            if (c.block <= block)
                off = c.offset;
        return off;
    }
};

/// The geometry of a G2/G3 in its plane: axis indices (first, second, normal), start and end
/// radius [mm], start angle and signed sweep [rad] (counter-clockwise seen from +normal is
/// positive; a full circle, start == end, is one turn, plus its extra turns).
struct ArcGeometry {
    int a0 = 0, a1 = 1, an = 2;
    double r0 = 0.0, r1 = 0.0, theta0 = 0.0, sweep = 0.0;
};
/// The plane's axis indices: XY → (0, 1, 2), ZX → (2, 0, 1), YZ → (1, 2, 0).
void planeAxes(Plane plane, int& a0, int& a1, int& an);
ArcGeometry arcGeometry(const ArcData& arc, const Vec3& start, const Vec3& end, bool clockwise);
/// The point at fraction t ∈ [0, 1] of the arc's sweep: the radius blended from r0 to r1, the
/// coordinate along the plane normal linear from start to end (helix).
Vec3 arcPoint(const ArcData& arc, const ArcGeometry& g, const Vec3& start, const Vec3& end, double t);

/// Counts the CLI report needs.
struct ProgramStats {
    std::size_t lines = 0;          ///< source lines
    std::size_t motionBlocks = 0;   ///< G1/G2/G3 blocks that move
    std::size_t g01Segments = 0;    ///< G1 blocks that move
    std::size_t zeroLengthG01 = 0;  ///< G1 blocks that do not move
    std::size_t rapids = 0;         ///< G0 blocks
    std::size_t arcs = 0;           ///< G2/G3 blocks
    std::size_t splineBlocks = 0;   ///< G5.1 blocks and every block of a G06.2 curve
    double dwellSeconds = 0.0;      ///< sum of the G4 dwells
    std::size_t compensatedMoves = 0; ///< Program::compensatedMoves
    std::size_t unknownStartMoves = 0; ///< Program::unknownStartMoves
};
ProgramStats computeStats(const Program& program);

} // namespace sp::gcode
