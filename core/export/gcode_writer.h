#pragma once
/// @file The whole program rewritten for a controller: fitted G1 runs replaced by their splines,
/// every other block kept in its original order and text.

#include "core/export/dialect.h"
#include "core/fitting/fitted_path.h"
#include "core/util/defaults.h"
#include "core/gcode/program.h"

#include <string>

namespace sp::exporting {


struct GcodeWriteOptions {
    GcodeDialect dialect = GcodeDialect::Fanuc;
    DialectOptions dialectOptions; ///< the dialect's own rules (Fanuc's mode and increment, …)
    /// Decimals; −1: the dialect's (dialectDecimals(): Fanuc its increment's, the others 4 in
    /// mm, 5 in inch programs, and a position that has the decimals the program writes
    /// (ownDecimals()) keeps them: the program's own points stay exact).
    int precision = -1;
    /// Count the blocks only (GcodeWriteResult's counts), without the text: what the choice of
    /// representation asks.
    bool countOnly = false;
    /// Text of the comment recording version, tolerance, machine; written with `;`, `(` and `)`
    /// as `,`, `[` and `]`, so that it neither ends the block nor the comment.
    std::string headerComment;
    /// A spline read from the program that the dialect cannot carry (a curve with Z in
    /// LinuxCNC, any curve in G01) is written as G1 blocks within half of this [mm].
    double tolerance = util::kDefaultTolerance;
    /// The deviation the plan lets the controller take at a corner it blends [mm]. LinuxCNC
    /// output asks for it with `G64 P<this> Q0` before the first motion (Q0: LinuxCNC merges no
    /// segments on its own), and the program's own G61/G61.1/G64 words are dropped; 0 writes
    /// no path control.
    double cornerTolerance = 0.0;
    /// The plan stops at every corner (no blends): LinuxCNC output asks for G61 instead.
    bool exactStop = false;
};

/// Motion blocks written, by what they are.
struct BlocksBy {
    std::size_t spline = 0;      ///< G06.2 blocks (every block of a curve), G5.1
    std::size_t arc = 0;         ///< G2/G3 of the fit
    std::size_t line = 0;        ///< G1 of the fit (lines, straight spans, polylines)
    std::size_t passthrough = 0; ///< blocks of the program written as they were
};

struct GcodeWriteResult {
    std::string text;
    std::size_t motionBlocks = 0;    ///< motion blocks written (every block of a G06.2 curve)
    BlocksBy blocksBy;
    /// Motion blocks written for each G1 run of the fit (PathSegment::run), in run order: what
    /// a run costs as it is represented.
    std::vector<std::size_t> blocksOfRun;
    /// The first motions of fitted segments (PathSegment::run ≥ 0) written as the program's own
    /// blocks (their curve would cost more, or the dialect cannot carry it), ascending: what a
    /// plan of the written program plans there is the program's lines.
    std::vector<std::uint32_t> fittedAsProgram;
    std::size_t zFallbackSplines = 0; ///< LinuxCNC: splines with Z motion written as their G1s
    std::size_t knotFallbackSplines = 0; ///< Fanuc: splines whose knots collapse at the precision
    std::size_t splinesAsLines = 0;      ///< splines read from the program written as G1 blocks
    /// LinuxCNC: spans written as G1 chords because they are (nearly) straight; a G5.1 there is
    /// a degenerate biarc on the controller.
    std::size_t g51AsLines = 0;
};

/// Rewrites `program` with the fitted `path` in `dialect`. Output units follow the input's
/// (inch programs are written in inch). Blocks that were not fitted are written as they were.
GcodeWriteResult writeGcode(const gcode::Program& program, const fitting::FittedPath& path,
                            const GcodeWriteOptions& options);

/// A position [mm] as the writer writes it at block `block` with `precision` decimals
/// (GcodeWriteOptions::precision) and the controller reads it back: each program coordinate
/// (the position less the G92 offset in force there, in the block's units) rounded [mm], a
/// coordinate with up to `own` decimals of its own kept where `precision` is −1
/// (GcodeWriteOptions::precision; `own` from ownDecimals()).
geometry::Vec3 asWritten(const gcode::Program& program, std::uint32_t block, const geometry::Vec3& p, int precision,
                         int own);

/// The same as the dialect writes it (dialectDecimals(), and own decimals only where it keeps them).
geometry::Vec3 asWritten(const gcode::Program& program, std::uint32_t block, const geometry::Vec3& p, const Dialect& d,
                         const DialectOptions& o, int precision, int own);

/// The most decimals, up to util::kMaxOwnDecimals, with which the program writes the end of a
/// motion (in its units, less its G92 offsets): 6 for a program written to the micrometre's
/// thousandth, 3 for one to the micrometre. Where no precision is asked for, a position written
/// exactly with that many keeps them (a line through the program's own points is the
/// program's own line); any other is rounded to the default decimals.
int ownDecimals(const gcode::Program& program);

} // namespace sp::exporting
