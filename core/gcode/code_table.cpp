#include "core/gcode/code_table.h"

#include <array>

namespace sp::gcode {

namespace {

using R = GRole;

// Groups as in LinuxCNC: 0 non-modal, 1 motion, 2 plane, 3 distance, 4 arc distance, 5 feed
// mode, 6 units, 7 cutter compensation, 8 tool length, 10 canned-cycle return, 12 coordinate
// system, 13 path control, 14 spindle speed mode, 15 lathe diameter/radius.
constexpr GCodeInfo kGCodes[] = {
    {G_0, 1, R::Motion, "rapid"},
    {G_1, 1, R::Motion, "linear feed"},
    {G_2, 1, R::Motion, "clockwise arc"},
    {G_3, 1, R::Motion, "counter-clockwise arc"},
    {G_5, 1, R::Refused, "cubic spline G5"},
    {G_5_1, 1, R::Motion, "quadratic B-spline"},
    {G_5_2, 1, R::Motion, "NURBS"},
    {G_5_3, 1, R::Motion, "end of NURBS"},
    {G_6_2, 1, R::Motion, "Fanuc NURBS"},
    {G_33, 1, R::Motion, "spindle-synchronised motion"},
    {G_33_1, 1, R::Motion, "rigid tapping"},
    {G_38_2, 1, R::Refused, "probing"},
    {G_38_3, 1, R::Refused, "probing"},
    {G_38_4, 1, R::Refused, "probing"},
    {G_38_5, 1, R::Refused, "probing"},
    {G_70, 1, R::Refused, "lathe canned cycle"},
    {G_71, 1, R::Refused, "lathe canned cycle"},
    {G_71_1, 1, R::Refused, "lathe canned cycle"},
    {G_71_2, 1, R::Refused, "lathe canned cycle"},
    {G_72, 1, R::Refused, "lathe canned cycle"},
    {G_72_1, 1, R::Refused, "lathe canned cycle"},
    {G_72_2, 1, R::Refused, "lathe canned cycle"},
    {G_73, 1, R::Motion, "chip-breaking drilling cycle", true},
    {G_74, 1, R::Motion, "left-hand tapping cycle", true},
    {G_76, 1, R::Motion, "threading cycle"},
    {G_80, 1, R::Setting, "cancel canned cycle"},
    {G_81, 1, R::Motion, "drilling cycle", true},
    {G_82, 1, R::Motion, "drilling cycle with dwell", true},
    {G_83, 1, R::Motion, "peck drilling cycle", true},
    {G_84, 1, R::Motion, "right-hand tapping cycle", true},
    {G_85, 1, R::Motion, "boring cycle, feed out", true},
    {G_86, 1, R::Motion, "boring cycle, spindle stop, rapid out", true},
    {G_87, 1, R::Motion, "back-boring cycle", true},
    {G_88, 1, R::Refused, "manual-retract boring cycle G88: the operator moves the tool"},
    {G_89, 1, R::Motion, "boring cycle, dwell, feed out", true},
    {G_4, 0, R::NonModal, "dwell"},
    {G_10, 0, R::NonModal, "set offsets and tool data"},
    {G_28, 0, R::NonModal, "go to the home position"},
    {G_11, -1, R::Setting, "firmware unretraction (printer firmware)"},
    {G_29, -1, R::Setting, "bed levelling (printer firmware)"},
    {G_60, -1, R::Setting, "exact stop (Sinumerik)"},
    {G_642, -1, R::Setting, "continuous path within the axis tolerances (Sinumerik)"},
    {G_28_1, 0, R::NonModal, "store the home position"},
    {G_30, 0, R::NonModal, "go to the second home position"},
    {G_30_1, 0, R::NonModal, "store the second home position"},
    {G_52, 0, R::NonModal, "local coordinate system offset"},
    {G_53, 0, R::NonModal, "move in machine coordinates"},
    {G_92, 0, R::NonModal, "coordinate system offset"},
    {G_92_1, 0, R::NonModal, "reset the offset"},
    {G_92_2, 0, R::NonModal, "reset the offset, keep its parameters"},
    {G_92_3, 0, R::NonModal, "restore the offset"},
    {G_17, 2, R::Setting, "XY plane"},
    {G_18, 2, R::Setting, "ZX plane"},
    {G_19, 2, R::Setting, "YZ plane"},
    {G_90, 3, R::Setting, "absolute distances"},
    {G_91, 3, R::Setting, "incremental distances"},
    {G_90_1, 4, R::Setting, "absolute arc centres"},
    {G_91_1, 4, R::Setting, "incremental arc centres"},
    {G_93, 5, R::Setting, "inverse-time feed"},
    {G_94, 5, R::Setting, "feed per minute"},
    {G_95, 5, R::Setting, "feed per revolution"},
    {G_20, 6, R::Setting, "inch"},
    {G_21, 6, R::Setting, "mm"},
    {G_40, 7, R::Setting, "cutter compensation off"},
    {G_41, 7, R::Setting, "cutter compensation left"},
    {G_41_1, 7, R::Setting, "dynamic cutter compensation left"},
    {G_42, 7, R::Setting, "cutter compensation right"},
    {G_42_1, 7, R::Setting, "dynamic cutter compensation right"},
    {G_43, 8, R::Setting, "tool length offset"},
    {G_43_1, 8, R::Setting, "dynamic tool length offset"},
    {G_43_2, 8, R::Setting, "additional tool length offset"},
    {G_49, 8, R::Setting, "tool length offset off"},
    {G_98, 10, R::Setting, "canned cycles return to the start level"},
    {G_99, 10, R::Setting, "canned cycles return to R"},
    {G_54, 12, R::Setting, "coordinate system 1"},
    {G_55, 12, R::Setting, "coordinate system 2"},
    {G_56, 12, R::Setting, "coordinate system 3"},
    {G_57, 12, R::Setting, "coordinate system 4"},
    {G_58, 12, R::Setting, "coordinate system 5"},
    {G_59, 12, R::Setting, "coordinate system 6"},
    {G_59_1, 12, R::Setting, "coordinate system 7"},
    {G_59_2, 12, R::Setting, "coordinate system 8"},
    {G_59_3, 12, R::Setting, "coordinate system 9"},
    {G_61, 13, R::Setting, "exact path"},
    {G_61_1, 13, R::Setting, "exact stop"},
    {G_64, 13, R::Setting, "path blending"},
    {G_96, 14, R::Setting, "constant surface speed"},
    {G_97, 14, R::Setting, "spindle speed in rev/min"},
    {G_7, 15, R::Refused, "lathe diameter mode: X words would be diameters"},
    {G_8, 15, R::Setting, "lathe radius mode"},
    // Other controllers' modes (polar programming, rotation): no LinuxCNC code.
    {G_15, -1, R::Refused, "mode"},
    {G_16, -1, R::Refused, "mode"},
    {G_68, -1, R::Refused, "mode"},
    {G_69, -1, R::Refused, "mode"},
};

constexpr int kMaxCode = 6430; // G642 (Sinumerik), above G99.9

/// Where each code is in kGCodes (+1; 0: not there), for a lookup in one step.
std::array<unsigned char, kMaxCode> makeIndex()
{
    std::array<unsigned char, kMaxCode> index{};
    for (std::size_t i = 0; i < std::size(kGCodes); ++i)
        index[static_cast<std::size_t>(kGCodes[i].code)] = static_cast<unsigned char>(i + 1);
    return index;
}

} // namespace

const GCodeInfo* findGCode(int code)
{
    static const std::array<unsigned char, kMaxCode> index = makeIndex();
    if (code < 0 || code >= kMaxCode || index[static_cast<std::size_t>(code)] == 0)
        return nullptr;
    return &kGCodes[index[static_cast<std::size_t>(code)] - 1];
}

bool isCannedCycle(int code)
{
    const GCodeInfo* info = findGCode(code);
    return info != nullptr && info->cycle;
}

std::string gCodeName(int code)
{
    return "G" + std::to_string(code / 10) + (code % 10 ? "." + std::to_string(code % 10) : "");
}

int mCodeGroup(int code)
{
    switch (code) {
    case 0: case 1: case 2: case 30: case 60: return 4;   // stopping
    case 62: case 63: case 64: case 65: case 66: case 67: case 68: return 5; // digital and analog I/O
    case 6: case 61: return 6;                            // tool change
    case 3: case 4: case 5: case 19: return 7;            // spindle
    case 7: case 8: case 9: return 8;                     // coolant
    case 48: case 49: case 50: case 51: case 52: case 53: return 9; // overrides
    case 70: case 71: case 72: case 73: return 10;        // modal state
    default: return code >= 100 && code <= 199 ? 10 : -1; // user M codes
    }
}

} // namespace sp::gcode
