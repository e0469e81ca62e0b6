#include "core/export/dialect.h"

namespace sp::exporting {

// The program itself, every G1 on known axes written anew with absolute words (the writer's
// normalisedG01()), the rest as written: a fit's reference, and a program any controller runs.
const Dialect& g01Dialect()
{
    static const Dialect d = [] {
        Dialect g = namedDialect(GcodeDialect::G01, "g01", "G01 (normalised)", "normalised G01", ".g01.ngc");
        g.writesFit = false;
        g.arcs = false;
        g.arcPlanes = 1; // the fit it reports on, as before arcs in G18/G19 were fitted
        return g;
    }();
    return d;
}

} // namespace sp::exporting
