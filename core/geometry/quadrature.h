#pragma once
/// @file Numerical integration over an interval.

namespace sp::geometry {

/// ∫ f over [ua, ub] by 8-point Gauss–Legendre: exact for polynomials up to degree 15, and
/// accurate for the smooth integrands of one piece (|P'|, 1/√x on a speed cap).
template <typename F>
double gaussLegendre8(F f, double ua, double ub)
{
    static constexpr double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                     0.9602898564975363};
    static constexpr double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};
    const double m = 0.5 * (ua + ub), h = 0.5 * (ub - ua);
    double sum = 0.0;
    for (int i = 0; i < 4; ++i)
        sum += wg[i] * (f(m + h * xg[i]) + f(m - h * xg[i]));
    return h * sum;
}

} // namespace sp::geometry
