#include "core/fitting/fit_options.h"

#include <cmath>

namespace sp::fitting {

std::string FitOptions::validate() const
{
    std::string out;
    auto bad = [&out](const std::string& m) { out += (out.empty() ? "" : "; ") + m; };
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        bad("tolerance must be a positive number of mm");
    else if (tolerance < 1e-6)
        bad("tolerance below 1e-6 mm is beneath any machine's resolution");
    if (curvatureWindow < 0.0 || !std::isfinite(curvatureWindow))
        bad("curvature window must not be negative");
    if (cornerTolerance < 0.0 || !std::isfinite(cornerTolerance))
        bad("corner tolerance must not be negative");
    else if (cornerTolerance > tolerance * (1.0 + 1e-12) && tolerance > 0.0)
        bad("corner tolerance must not exceed the fitting tolerance");
    return out;
}

std::string machineProblemsForFit(const machine::MachineProfile& m)
{
    std::string out;
    auto bad = [&out](const std::string& msg) { out += (out.empty() ? "" : "; ") + msg; };
    if (!(m.alpha > 0.0) || !std::isfinite(m.alpha))
        bad("alpha must be positive");
    for (int i = 0; i < 3; ++i)
        if (!(m.acceleration[i] > 0.0) || !std::isfinite(m.acceleration[i]))
            bad(std::string("acceleration of axis ") + "XYZ"[i] + " must be positive");
    if (!(m.maxFeed > 0.0) || !std::isfinite(m.maxFeed))
        bad("max feed must be positive");
    if (!(m.breakLength > 0.0) || !std::isfinite(m.breakLength))
        bad("break length must be positive");
    return out;
}

} // namespace sp::fitting
