#pragma once
/// @file The built-in machine (a 3-axis mill) and fitting defaults, declared once: the machine
/// profile, the fitting and planning options and the G-code writer start from them, and the
/// option table shows them as the defaults.

namespace sp::util {

inline constexpr double kDefaultAccelerationXY = 3000.0; ///< X and Y axis bounds [mm/s²]
inline constexpr double kDefaultAccelerationZ = 1000.0;  ///< Z axis bound [mm/s²]
inline constexpr double kDefaultMaxFeed = 100.0;         ///< cutting feed limit [mm/s] (6000 mm/min)
inline constexpr double kDefaultRapidFeed = 250.0;       ///< G0 feed [mm/s] (15000 mm/min)
inline constexpr double kDefaultPeriod = 0.001;          ///< interpolation sampling period [s]
inline constexpr double kDefaultAlpha = 4.0;             ///< eq. (2) coefficient [1]
inline constexpr double kDefaultBreakLength = 5.0;       ///< G01 longer than this stay lines [mm]
inline constexpr double kDefaultTolerance = 0.01;        ///< two-sided fitting tolerance [mm]

/// Decimals of G-code output when none is asked for: 4 in mm programs (0.1 µm), 5 in inch
/// (0.25 µm).
inline constexpr int defaultDecimals(bool inch) { return inch ? 5 : 4; }
/// Where no precision is asked for, a position that the program wrote with more decimals than
/// defaultDecimals() (its own point, read back exactly) is written with them, up to this many:
/// a line through the program's own points is then the program's own line on the controller.
inline constexpr int kMaxOwnDecimals = 6;


} // namespace sp::util
