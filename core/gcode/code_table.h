#pragma once
/// @file The G and M codes the reader knows, in one table: each code's modal group (as
/// LinuxCNC numbers them) and what the reader does with it. The conflicts of a line (two codes
/// of one group), the "not supported" refusals and the split into motion, non-modal and
/// modal codes all come from here.

#include <string>

namespace sp::gcode {

enum class GRole : unsigned char {
    Motion,   ///< group 1: the line's motion (G0–G3, splines, canned cycles, threading)
    NonModal, ///< group 0: takes the line's axis words for itself (G4 G10 G28 G30 G53 G92 ...)
    Setting,  ///< a modal setting, in force from its line on (plane, units, distance mode, ...)
    Refused,  ///< what SplinePost cannot model: `what` says why
};

struct GCodeInfo {
    int code;         ///< the number × 10: G38.2 is 382
    int group;        ///< the modal group; −1: no LinuxCNC code, no conflict check
    GRole role;
    const char* what; ///< what the code does (for a refused code, the reason)
    bool cycle = false; ///< a canned cycle the reader expands into its moves (G73, G74, G81–G89)
};

/// The code's entry (code × 10), or null when the reader does not know it.
const GCodeInfo* findGCode(int code);

/// Whether `code` (× 10) is a canned cycle the reader expands.
bool isCannedCycle(int code);

/// "G38.2" for 382.
std::string gCodeName(int code);

/// The modal group of an M code as LinuxCNC has them, or −1 for codes LinuxCNC does not know
/// (printer firmware's M201 and the like, passed through without a check).
int mCodeGroup(int code);

} // namespace sp::gcode
