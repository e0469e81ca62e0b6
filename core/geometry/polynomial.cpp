#include "core/geometry/polynomial.h"

#include <algorithm>
#include <cmath>

namespace sp::geometry {

int solveQuadratic(double a, double b, double c, std::array<double, 3>& roots)
{
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0)
        return 0;
    if (std::abs(a) <= 1e-14 * scale) {
        if (std::abs(b) <= 1e-14 * scale)
            return 0;
        roots[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    // Numerically stable form: avoid cancellation between -b and sqrt(disc).
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    roots[0] = q / a;
    if (q != 0.0) {
        roots[1] = c / q;
        return 2;
    }
    return 1;
}

int solveCubic(double a, double b, double c, double d, std::array<double, 3>& roots)
{
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
    if (scale == 0.0)
        return 0;
    if (std::abs(a) <= 1e-12 * scale)
        return solveQuadratic(b, c, d, roots);
    // Normalise to x³ + A x² + B x + C and depress with x = t − A/3.
    const double A = b / a, B = c / a, C = d / a;
    const double Q = (A * A - 3.0 * B) / 9.0;
    const double R = (2.0 * A * A * A - 9.0 * A * B + 27.0 * C) / 54.0;
    const double Q3 = Q * Q * Q;
    int n = 0;
    if (R * R < Q3) {
        const double theta = std::acos(std::clamp(R / std::sqrt(Q3), -1.0, 1.0));
        const double m = -2.0 * std::sqrt(Q);
        constexpr double kTwoPi = 6.283185307179586476925;
        roots[0] = m * std::cos(theta / 3.0) - A / 3.0;
        roots[1] = m * std::cos((theta + kTwoPi) / 3.0) - A / 3.0;
        roots[2] = m * std::cos((theta - kTwoPi) / 3.0) - A / 3.0;
        n = 3;
    } else {
        const double S = -std::copysign(std::cbrt(std::abs(R) + std::sqrt(R * R - Q3)), R);
        const double T = S == 0.0 ? 0.0 : Q / S;
        roots[0] = (S + T) - A / 3.0;
        n = 1;
    }
    // One Newton polish per root against the original coefficients.
    for (int i = 0; i < n; ++i) {
        double x = roots[i];
        const double f = ((a * x + b) * x + c) * x + d;
        const double df = (3.0 * a * x + 2.0 * b) * x + c;
        if (df != 0.0) {
            const double x1 = x - f / df;
            if (std::isfinite(x1) && std::abs(((a * x1 + b) * x1 + c) * x1 + d) <= std::abs(f))
                roots[i] = x1;
        }
    }
    return n;
}

bool cubicRootFreeOn(double a, double b, double c, double d, double lo, double hi)
{
    // p(lo + h·s) = e0 + e1 s + e2 s² + e3 s³ on s ∈ [0, 1] (Taylor at lo), then to Bernstein.
    const double h = hi - lo;
    const double e0 = ((a * lo + b) * lo + c) * lo + d;
    const double e1 = ((3.0 * a * lo + 2.0 * b) * lo + c) * h;
    const double e2 = (3.0 * a * lo + b) * h * h;
    const double e3 = a * h * h * h;
    const double b0 = e0, b1 = e0 + e1 / 3.0, b2 = e0 + (2.0 * e1 + e2) / 3.0, b3 = e0 + e1 + e2 + e3;
    // What rounding can make of each: a small multiple of the magnitude of the terms summed.
    const double m = std::max({1.0, std::abs(lo), std::abs(hi)});
    const double clear = 1e-9 * (((std::abs(a) * m + std::abs(b)) * m + std::abs(c)) * m + std::abs(d));
    if (b0 > clear)
        return b1 > clear && b2 > clear && b3 > clear;
    if (b0 < -clear)
        return b1 < -clear && b2 < -clear && b3 < -clear;
    return false;
}

} // namespace sp::geometry
