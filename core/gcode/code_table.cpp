#include "core/gcode/code_table.h"

#include <array>

namespace sp::gcode {

namespace {

using R = GRole;

// Groups as in LinuxCNC: 0 non-modal, 1 motion, 2 plane, 3 distance, 4 arc distance, 5 feed
// mode, 6 units, 7 cutter compensation, 8 tool length, 10 canned-cycle return, 12 coordinate
// system, 13 path control, 14 spindle speed mode, 15 lathe diameter/radius.
constexpr GCodeInfo kGCodes[] = {
    {0, 1, R::Motion, "rapid"},
    {10, 1, R::Motion, "linear feed"},
    {20, 1, R::Motion, "clockwise arc"},
    {30, 1, R::Motion, "counter-clockwise arc"},
    {50, 1, R::Refused, "cubic spline G5"},
    {51, 1, R::Motion, "quadratic B-spline"},
    {52, 1, R::Motion, "NURBS"},
    {53, 1, R::Motion, "end of NURBS"},
    {62, 1, R::Motion, "Fanuc NURBS"},
    {330, 1, R::Motion, "spindle-synchronised motion"},
    {331, 1, R::Motion, "rigid tapping"},
    {382, 1, R::Refused, "probing"},
    {383, 1, R::Refused, "probing"},
    {384, 1, R::Refused, "probing"},
    {385, 1, R::Refused, "probing"},
    {700, 1, R::Refused, "lathe canned cycle"},
    {710, 1, R::Refused, "lathe canned cycle"},
    {711, 1, R::Refused, "lathe canned cycle"},
    {712, 1, R::Refused, "lathe canned cycle"},
    {720, 1, R::Refused, "lathe canned cycle"},
    {721, 1, R::Refused, "lathe canned cycle"},
    {722, 1, R::Refused, "lathe canned cycle"},
    {730, 1, R::Motion, "chip-breaking drilling cycle", true},
    {740, 1, R::Motion, "left-hand tapping cycle", true},
    {760, 1, R::Motion, "threading cycle"},
    {800, 1, R::Setting, "cancel canned cycle"},
    {810, 1, R::Motion, "drilling cycle", true},
    {820, 1, R::Motion, "drilling cycle with dwell", true},
    {830, 1, R::Motion, "peck drilling cycle", true},
    {840, 1, R::Motion, "right-hand tapping cycle", true},
    {850, 1, R::Motion, "boring cycle, feed out", true},
    {860, 1, R::Motion, "boring cycle, spindle stop, rapid out", true},
    {870, 1, R::Motion, "back-boring cycle", true},
    {880, 1, R::Refused, "manual-retract boring cycle G88: the operator moves the tool"},
    {890, 1, R::Motion, "boring cycle, dwell, feed out", true},
    {40, 0, R::NonModal, "dwell"},
    {100, 0, R::NonModal, "set offsets and tool data"},
    {280, 0, R::NonModal, "go to the home position"},
    {290, -1, R::Setting, "bed levelling (printer firmware)"},
    {600, -1, R::Setting, "exact stop (Sinumerik)"},
    {6420, -1, R::Setting, "continuous path within the axis tolerances (Sinumerik)"},
    {281, 0, R::NonModal, "store the home position"},
    {300, 0, R::NonModal, "go to the second home position"},
    {301, 0, R::NonModal, "store the second home position"},
    {530, 0, R::NonModal, "move in machine coordinates"},
    {920, 0, R::NonModal, "coordinate system offset"},
    {921, 0, R::NonModal, "reset the offset"},
    {922, 0, R::NonModal, "reset the offset, keep its parameters"},
    {923, 0, R::NonModal, "restore the offset"},
    {170, 2, R::Setting, "XY plane"},
    {180, 2, R::Setting, "ZX plane"},
    {190, 2, R::Setting, "YZ plane"},
    {900, 3, R::Setting, "absolute distances"},
    {910, 3, R::Setting, "incremental distances"},
    {901, 4, R::Setting, "absolute arc centres"},
    {911, 4, R::Setting, "incremental arc centres"},
    {930, 5, R::Setting, "inverse-time feed"},
    {940, 5, R::Setting, "feed per minute"},
    {950, 5, R::Setting, "feed per revolution"},
    {200, 6, R::Setting, "inch"},
    {210, 6, R::Setting, "mm"},
    {400, 7, R::Setting, "cutter compensation off"},
    {410, 7, R::Setting, "cutter compensation left"},
    {411, 7, R::Setting, "dynamic cutter compensation left"},
    {420, 7, R::Setting, "cutter compensation right"},
    {421, 7, R::Setting, "dynamic cutter compensation right"},
    {430, 8, R::Setting, "tool length offset"},
    {431, 8, R::Setting, "dynamic tool length offset"},
    {432, 8, R::Setting, "additional tool length offset"},
    {490, 8, R::Setting, "tool length offset off"},
    {980, 10, R::Setting, "canned cycles return to the start level"},
    {990, 10, R::Setting, "canned cycles return to R"},
    {540, 12, R::Setting, "coordinate system 1"},
    {550, 12, R::Setting, "coordinate system 2"},
    {560, 12, R::Setting, "coordinate system 3"},
    {570, 12, R::Setting, "coordinate system 4"},
    {580, 12, R::Setting, "coordinate system 5"},
    {590, 12, R::Setting, "coordinate system 6"},
    {591, 12, R::Setting, "coordinate system 7"},
    {592, 12, R::Setting, "coordinate system 8"},
    {593, 12, R::Setting, "coordinate system 9"},
    {610, 13, R::Setting, "exact path"},
    {611, 13, R::Setting, "exact stop"},
    {640, 13, R::Setting, "path blending"},
    {960, 14, R::Setting, "constant surface speed"},
    {970, 14, R::Setting, "spindle speed in rev/min"},
    {70, 15, R::Refused, "lathe diameter mode: X words would be diameters"},
    {80, 15, R::Setting, "lathe radius mode"},
    // Other controllers' modes (polar programming, rotation): no LinuxCNC code.
    {150, -1, R::Refused, "mode"},
    {160, -1, R::Refused, "mode"},
    {680, -1, R::Refused, "mode"},
    {690, -1, R::Refused, "mode"},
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
