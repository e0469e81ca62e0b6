#include "core/export/setpoints_csv.h"

#include "core/interpolation/interpolator.h"

#include <cmath>
#include <cstdio>

namespace sp::exporting {

namespace {
// Rounded to the printed decimals, without a "-0.00" for values that round to zero (so the same
// motion always prints the same text).
double tidy(double v, double scale)
{
    const double r = std::round(v * scale) / scale;
    return r == 0.0 ? 0.0 : r;
}
} // namespace

std::string setpointsToCsv(const planning::Plan& plan, double period)
{
    std::string out = "t,x,y,z,speed,ax,ay,az\n";
    out.reserve(static_cast<std::size_t>(plan.time / period + 2) * 72);
    char buf[256];
    interpolation::interpolate(plan, period, [&](const interpolation::Setpoint& s) {
        const int n = std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.6f,%.4f,%.2f,%.2f,%.2f\n",
                                    tidy(s.t, 1e6), tidy(s.position.x(), 1e6), tidy(s.position.y(), 1e6),
                                    tidy(s.position.z(), 1e6), tidy(s.speed, 1e4),
                                    tidy(s.acceleration.x(), 1e2), tidy(s.acceleration.y(), 1e2),
                                    tidy(s.acceleration.z(), 1e2));
        out.append(buf, static_cast<std::size_t>(n));
    });
    return out;
}

} // namespace sp::exporting
