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

/// LinuxCNC's rule for a centre-format G2/G3 whose start and end radius differ (the arc is then
/// a spiral, its radius changing linearly with the angle): it is refused where the difference
/// exceeds 100 times the spiral tolerance, or both the spiral tolerance and this fraction of
/// the larger radius [1].
inline constexpr double kArcSpiralRelative = 0.001;
/// LinuxCNC's default spiral tolerances ([RS274NGC]CENTER_ARC_RADIUS_TOLERANCE_INCH / _MM):
/// any arc whose end or centre was rounded to 0.001 in (0.01 mm) reads. In program units.
inline constexpr double kArcSpiralToleranceInch = 2.0 * 0.001 * 1.4142135623730951;
inline constexpr double kArcSpiralToleranceMm = 2.0 * 0.01 * 1.4142135623730951;
/// A centre-format arc with a radius below this is a zero-radius arc (LinuxCNC's
/// RADIUS_TOLERANCE_INCH, 0.00005 in) [mm].
inline constexpr double kArcZeroRadiusMm = 0.00005 * kMmPerInch;
/// An R-format arc whose half chord exceeds |R| by more than this cannot reach its end
/// (LinuxCNC's TOLERANCE_INCH / TOLERANCE_MM), in program units.
inline constexpr double kArcReachToleranceInch = 0.0005;
inline constexpr double kArcReachToleranceMm = 0.005;

/// Where the direction of the path turns by more than this between two pieces, the planner
/// stops the tool there (a tangent discontinuity needs an infinite acceleration at any speed);
/// the fitter counts such joins as corners with the same threshold [rad].
inline constexpr double kCornerAngleRad = 1e-6;

/// A spline read from a program that is not a non-rational quadratic (a G06.2 curve of another
/// order or with weights, a LinuxCNC G5.2 NURBS) is converted to quadratic spans within this
/// of the programmed curve [mm]: a fifth of the last digit of a 4-decimal mm program, so the
/// conversion is far below what the program itself resolves.
inline constexpr double kSplineReadApproxMm = 2e-5;

/// The largest coordinate (X Y Z, arc centres and radii, the extra axes, polar distances) and
/// the largest feed a program may write, in its units: a metre of travel is 1000 mm, so no
/// machine's numbers come near; beyond, a length or a time would lose its digits, or overflow.
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr double kMaxFeed = 1e7; ///< per minute (or moves per minute under G93)

} // namespace sp::util
