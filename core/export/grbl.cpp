#include "core/export/dialect.h"

namespace sp::exporting {

// grbl 1.1 and grblHAL: G1 and G2/G3 (grblHAL interpolates arcs within 0.002 mm); no spline
// block (grblHAL's G5 is flattened at 0.1 mm, ten times the tolerance), so a spline of the fit
// is written as the G1 blocks it replaces, or as the run's polyline where that is shorter.
const Dialect& grblDialect()
{
    static const Dialect d = [] {
        Dialect g = namedDialect(GcodeDialect::Grbl, "grbl", "grbl / grblHAL G2/G3", "G1 and G2/G3", ".grbl.nc");
        g.arcCentreModes = true;
        return g;
    }();
    return d;
}

} // namespace sp::exporting
