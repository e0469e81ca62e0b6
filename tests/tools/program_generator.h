#pragma once
/// @file Generators of G-code programs for the bundled sample, tests and benchmarks.

#include <cstddef>
#include <string>

namespace sp::testgen {

/// The bundled sample: the upper half of a vase (a surface of revolution about Y, radius
/// r(y) = 20 + 6 sin(2πy/60) + 3 cos(2πy/25) mm) finished by ball-nose passes in the parallel
/// planes x = −10 … 10 mm (1 mm step-over), y sampled every 0.2 mm, zig-zag, 3 decimals: the
/// "cutting plane method" of the paper's §4.3.
std::string makeVaseProgram();

/// A smooth 3D raster of `segments` G01 moves (z = 3 sin(x/7) cos(y/11) on a 0.5 mm grid,
/// 0.5 mm step-over, zig-zag passes of 2000 segments), for throughput benchmarks.
std::string makeRasterProgram(std::size_t segments);

/// A 2D engraving of `segments` G1 moves: rounded rectangles and wavy closed curves at
/// constant Z, each plunged into, followed and retracted from (what arcs are for).
std::string makeEngravingProgram(std::size_t segments);

/// A small program with one of each element the fit makes and the views tell apart: a long
/// G1 line (kept as a line), a half circle of 120 G1 moves at constant Z (an arc), a 3D
/// wave with a 90° corner (splines with a blend), a G2 arc (passed through), and rapids.
std::string makeMixedElementsProgram();

/// A random LinuxCNC program from `seed` (the same seed, the same program): nested
/// subroutines with arguments, local and global named parameters and return values; if,
/// while, do-while, repeat, break and continue; G0/G1 moves with expressions, absolute and
/// incremental, or from #<_x> #<_z> #5421; semicircles and full circles (helical too) in G17–G19; canned cycles G73,
/// G81–G83, G85 and G87 in G17–G19 with G98/G99, L repeats and G91; inch or mm. Every program ends with M2 and
/// is one LinuxCNC's interpreter accepts.
std::string makeControlFlowProgram(unsigned seed);

/// A random LinuxCNC program from `seed` that moves through coordinate systems: G10 L2 and L20
/// on every system (P0–P9), G54–G59.3, G52, G92, G92.1–G92.3, G53 G0/G1, G28/G30 with and
/// without axis words, G28.1/G30.1, between G0/G1 moves and incremental arcs; inch or mm.
std::string makeOffsetProgram(unsigned seed);

/// A random program of Fanuc-style subprograms from `seed`, as LinuxCNC 2.9 runs them: `M98 P…`
/// with and without `L` (L0 too) from the main program and from subprograms, `O…` subprograms
/// after M30 ending in M99, incremental moves and arcs, a parameter counted up across calls.
std::string makeSubprogramProgram(unsigned seed);

/// A random LinuxCNC program from `seed` that cuts contours under cutter radius compensation:
/// G41/G42 with a tool number (1–3, sp::testing::compensationTools()) or G41.1/G42.1
/// with a diameter, entry lines and arcs, contours of lines and arcs both ways, plunges, G91
/// moves, G40 exits, in G17 or G18, inch or mm. Some gouge, and LinuxCNC refuses them.
std::string makeCompensationProgram(unsigned seed);

/// A program that runs `passes` passes of a loop of 10 moves (a subroutine call inside a while
/// loop): what the reader's executed-blocks speed is measured on.
std::string makeLoopProgram(std::size_t passes);

} // namespace sp::testgen
