#include "core/export/dialect.h"

namespace sp::exporting {

// Printer firmware: the program's own lines and order, comments of their own with `;` (Marlin
// reads `(` only when built with PAREN_COMMENTS), no machine header words, arcs as G2/G3 in
// G17. Moves that extrude (E) are written as they are; the travel moves are fitted.
namespace {
Dialect printer(GcodeDialect id, const char* name, const char* label, const char* help, const char* suffix)
{
    Dialect p = namedDialect(id, name, label, help, suffix);
    p.semicolonComments = true;
    p.carriesE = true;
    p.arcPlanes = 1; // G17 only: Marlin takes G18/G19 only when built with CNC_WORKSPACE_PLANES
    return p;
}
} // namespace

// Marlin 2: cuts an arc into chords of MM_PER_ARC_SEGMENT (--arc-segment-mm) and moves E
// linearly along them.
const Dialect& marlinDialect()
{
    static const Dialect d = [] {
        Dialect p = printer(GcodeDialect::Marlin, "marlin", "Marlin G2/G3", "printer, G2/G3 with E", ".marlin.gcode");
        p.arcSegmentFromOptions = true;
        return p;
    }();
    return d;
}

// RepRapFirmware 3: interpolates arcs itself within its own tolerance.
const Dialect& repRapFirmwareDialect()
{
    static const Dialect d =
        printer(GcodeDialect::RepRapFirmware, "reprapfirmware", "RepRapFirmware G2/G3", "printer, G2/G3 with E",
                ".reprapfirmware.gcode");
    return d;
}

// Klipper: takes G2/G3 in G90 only, and cuts them into 1 mm chords (within 0.01 mm only for
// radii of 12.5 mm and more).
const Dialect& klipperDialect()
{
    static const Dialect d = [] {
        Dialect p = printer(GcodeDialect::Klipper, "klipper", "Klipper G2/G3", "printer, G2/G3 in G90", ".klipper.gcode");
        p.arcChordMm = 1.0;
        p.arcsAbsoluteOnly = true;
        return p;
    }();
    return d;
}

} // namespace sp::exporting
