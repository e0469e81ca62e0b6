#pragma once
// Sample paths and fitting options the fitting tests share: circles, helices, sine waves and
// random walks rounded as CAM output is.

#include "core/fitting/fit_options.h"
#include "core/geometry/vec3.h"

#include <cmath>
#include <random>
#include <vector>

namespace sp::testing {

using geometry::Vec3;

inline constexpr double kPi = 3.14159265358979323846;

inline std::vector<Vec3> circle(double r, int n, double turns = 1.0)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= n; ++i) {
        const double a = turns * 2 * kPi * i / n;
        p.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
    return p;
}

inline std::vector<Vec3> helix(double r, double pitch, int n, double turns)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= n; ++i) {
        const double a = turns * 2 * kPi * i / n;
        p.emplace_back(r * std::cos(a), r * std::sin(a), pitch * a / (2 * kPi));
    }
    return p;
}

inline std::vector<Vec3> sine(double amplitude, double wavelength, double length, double step)
{
    std::vector<Vec3> p;
    for (double x = 0; x <= length + 1e-9; x += step)
        p.emplace_back(x, amplitude * std::sin(2 * kPi * x / wavelength), 0.3 * std::cos(x / 7));
    return p;
}

// A smooth random walk with rounded coordinates, like CAM output written with 3 decimals.
inline std::vector<Vec3> randomPath(std::mt19937& rng, int n)
{
    std::normal_distribution<double> turn(0.0, 0.08);
    std::uniform_real_distribution<double> step(0.1, 0.6);
    std::vector<Vec3> p{Vec3::Zero()};
    double heading = 0, climb = 0;
    for (int i = 0; i < n; ++i) {
        heading += turn(rng);
        climb = 0.9 * climb + 0.5 * turn(rng);
        const double h = step(rng);
        Vec3 q = p.back() + h * Vec3(std::cos(heading), std::sin(heading), climb);
        for (int a = 0; a < 3; ++a)
            q[a] = std::round(q[a] * 1000.0) / 1000.0;
        if ((q - p.back()).norm() > 1e-9)
            p.push_back(q);
    }
    return p;
}

/// The default machine the fitting tests fit for (κmax, the break length, the feed).
inline const machine::MachineProfile kMachine{};

inline fitting::FitOptions options(double tol = 0.01)
{
    fitting::FitOptions o;
    o.tolerance = tol;
    return o;
}

} // namespace sp::testing
