#pragma once
/// @file What LinuxCNC 2.9's planner does with the blocks it is given, as far as the choice of
/// what to write depends on it: the least time of a block, and the merge it makes of G1 runs
/// under G64 P Q. Measured with its own planner and motion controller (docs/linuxcnc.md).

#include "core/geometry/vec3.h"

#include <cstddef>
#include <vector>

namespace sp::exporting {

/// LinuxCNC 2.9's least time for a G5.1, in servo periods: it runs one as about a dozen
/// internal moves of two periods each, whatever its length (measured with its own planner and
/// motion controller on 0.08 mm to 1.3 mm spans: 24–25 periods each; docs/linuxcnc.md).
inline constexpr double kLinuxCncG51Periods = 24.0;
/// The least time of any other move, in servo periods (LinuxCNC: at least 1.02, so two).
inline constexpr double kLinuxCncMovePeriods = 2.0;

/// A lower bound of the time LinuxCNC takes for moves of these lengths at `feed` [s]: each at
/// the feed, but no shorter than its least time (kLinuxCncG51Periods for a G5.1, else
/// kLinuxCncMovePeriods).
double linuxCncSeconds(double length, bool g51, double feed, double servoPeriod);

/// The polyline LinuxCNC 2.9 itself makes of a run of G1 moves in G64 P… Q mode (its
/// "naive CAM" merge in the canonical interface, emccanon.cc), with Q = `tolerance`, as indices
/// of the points kept. Greedy, one chain at a time: a point joins the chain when every point of
/// the chain, itself included, lies within Q of the segment from the chain's start to it (the
/// nearest point of the segment), and a chain holds at most 101 points; otherwise the chain is
/// one line from its start to its last point, and the next begins there. On points sampled
/// evenly along a curve it keeps fewer than Douglas–Peucker, whose splits at the farthest point
/// leave pieces of every size. Written with Q0, it is the motion LinuxCNC makes of the original
/// program under G64 P Q (a zero-length move, which ends LinuxCNC's chain, is not among the
/// run's points). With `rounding` (per point, how far the export's rounding moves it [mm]) each
/// line must stay within `tolerance` less the larger rounding of its ends, so that the line as
/// written is within `tolerance` of the points; where the program's own digits are written
/// (rounding 0) the merge is LinuxCNC's.
std::vector<std::size_t> linuxCncMergedPolyline(const std::vector<geometry::Vec3>& points, double tolerance,
                                                const std::vector<double>* rounding = nullptr);

} // namespace sp::exporting
