#include "core/planning/integration_curve.h"

namespace sp::planning {

IntegrationCurve IntegrationCurve::through(const geometry::QuadraticBezier& path, int axis,
                                           double sign, double accel, double u, double v)
{
    IntegrationCurve c;
    c.axis = axis;
    c.sign = sign;
    c.accel = accel;
    const geometry::Vec3 d1 = path.derivative(u);
    const double hdot = d1[axis] * v / d1.norm(); // axis speed
    c.n = hdot * hdot - 2.0 * sign * accel * path.point(u)[axis];
    return c;
}

double IntegrationCurve::speedSquared(const geometry::QuadraticBezier& path, double u) const
{
    const geometry::Vec3 d1 = path.derivative(u);
    const double hp = d1[axis];
    const double hdot2 = n + 2.0 * sign * accel * path.point(u)[axis];
    return d1.squaredNorm() / (hp * hp) * hdot2;
}

} // namespace sp::planning
