#include "core/planning/profile_arc.h"

namespace sp::planning {

IntegrationCurve curveOf(const SpeedBounds& bounds, const ProfileArc& arc)
{
    IntegrationCurve c;
    c.axis = arc.axis;
    c.sign = arc.sign;
    c.accel = bounds.acceleration[arc.axis];
    c.uRef = arc.uRef;
    c.h2Ref = arc.h2Ref;
    c.singular = arc.singular;
    return c;
}

double arcXOn(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u)
{
    const PathPiece& p = pieces[arc.piece];
    return arc.axis < 0 ? capX(p, u, bounds) : curveX(p, curveOf(bounds, arc), u);
}

} // namespace sp::planning
