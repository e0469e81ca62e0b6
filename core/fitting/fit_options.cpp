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

} // namespace sp::fitting
