#pragma once
/// @file The G and M codes the reader knows, in one table: each code's modal group (as
/// LinuxCNC numbers them) and what the reader does with it. The conflicts of a line (two codes
/// of one group), the "not supported" refusals and the split into motion, non-modal and
/// modal codes all come from here.

#include <string>

namespace sp::gcode {

/// The G codes by name, in the table's encoding (the number × 10: G38.2 is G_38_2 = 382), as
/// LinuxCNC names them in its enum GCodes.
enum GCode : int {
    G_0 = 0, G_1 = 10, G_2 = 20, G_3 = 30, G_4 = 40, G_5 = 50, G_5_1 = 51, G_5_2 = 52, G_5_3 = 53,
    G_6_2 = 62, G_7 = 70, G_8 = 80, G_10 = 100, G_11 = 110, G_15 = 150, G_16 = 160, G_17 = 170,
    G_18 = 180, G_19 = 190, G_20 = 200, G_21 = 210, G_28 = 280, G_28_1 = 281, G_29 = 290,
    G_30 = 300, G_30_1 = 301, G_33 = 330, G_33_1 = 331, G_38_2 = 382, G_38_3 = 383, G_38_4 = 384,
    G_38_5 = 385, G_40 = 400, G_41 = 410, G_41_1 = 411, G_42 = 420, G_42_1 = 421, G_43 = 430,
    G_43_1 = 431, G_43_2 = 432, G_49 = 490, G_52 = 520, G_53 = 530, G_54 = 540, G_55 = 550,
    G_56 = 560, G_57 = 570, G_58 = 580, G_59 = 590, G_59_1 = 591, G_59_2 = 592, G_59_3 = 593,
    G_60 = 600, G_61 = 610, G_61_1 = 611, G_64 = 640, G_68 = 680, G_69 = 690, G_70 = 700,
    G_71 = 710, G_71_1 = 711, G_71_2 = 712, G_72 = 720, G_72_1 = 721, G_72_2 = 722, G_73 = 730,
    G_74 = 740, G_76 = 760, G_80 = 800, G_81 = 810, G_82 = 820, G_83 = 830, G_84 = 840, G_85 = 850,
    G_86 = 860, G_87 = 870, G_88 = 880, G_89 = 890, G_90 = 900, G_90_1 = 901, G_91 = 910,
    G_91_1 = 911, G_92 = 920, G_92_1 = 921, G_92_2 = 922, G_92_3 = 923, G_93 = 930, G_94 = 940,
    G_95 = 950, G_96 = 960, G_97 = 970, G_98 = 980, G_99 = 990, G_642 = 6420,
};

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
