#include "core/export/setpoints_csv.h"

#include "core/interpolation/interpolator.h"

#include <cstdio>

namespace sp::exporting {

std::string setpointsToCsv(const planning::Plan& plan, double period)
{
    std::string out = "t,x,y,z,speed,ax,ay,az\n";
    out.reserve(static_cast<std::size_t>(plan.time / period + 2) * 72);
    char buf[256];
    interpolation::interpolate(plan, period, [&](const interpolation::Setpoint& s) {
        const int n = std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.6f,%.4f,%.2f,%.2f,%.2f\n", s.t,
                                    s.position.x(), s.position.y(), s.position.z(), s.speed,
                                    s.acceleration.x(), s.acceleration.y(), s.acceleration.z());
        out.append(buf, static_cast<std::size_t>(n));
    });
    return out;
}

} // namespace sp::exporting
