#pragma once
/// @file Named numeric epsilons and unit factors. No bare epsilon, 25.4 or 60 anywhere else.

namespace sp::util {

/// Two points closer than this are the same point [mm]. G-code is written with at most about
/// 6 decimals, so 1e-9 mm is far below any programmed resolution.
inline constexpr double kSamePointMm = 1e-9;

/// Relative tolerance for comparing parameters and knots [1].
inline constexpr double kRelativeEps = 1e-12;

/// Millimetres per inch (exact by definition) [mm/in].
inline constexpr double kMmPerInch = 25.4;

/// Seconds per minute, for feeds written per minute [s/min].
inline constexpr double kSecondsPerMinute = 60.0;

/// A G2/G3 whose start and end radius differ by more than this is an error [mm]; LinuxCNC's
/// interpreter uses the same absolute limit (together with a relative one, below).
inline constexpr double kArcRadiusMismatchMm = 0.002;
/// ... and by more than this fraction of the radius [1].
inline constexpr double kArcRadiusMismatchRel = 0.001;

/// Where the direction of the path turns by more than this between two pieces, the planner
/// stops the tool there (a tangent discontinuity needs an infinite acceleration at any speed);
/// the fitter counts such joins as corners with the same threshold [rad].
inline constexpr double kCornerAngleRad = 1e-6;

/// A spline read from a program that is not a non-rational quadratic (a G06.2 curve of another
/// order or with weights, a LinuxCNC G5.2 NURBS) is converted to quadratic spans within this
/// of the programmed curve [mm]: a fifth of the last digit of a 4-decimal mm program, so the
/// conversion is far below what the program itself resolves.
inline constexpr double kSplineReadApproxMm = 2e-5;

} // namespace sp::util
