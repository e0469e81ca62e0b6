#pragma once
/// @file A numerical time-optimal planner by reachability analysis on a fine parameter grid.
///
/// The reference the closed-form planner of the paper (§4, Algorithm 3) is tested against: it
/// needs no switching points or control axes, only the path's derivatives, and its time
/// converges to the optimum from above as the grid is refined (each step's motion is a
/// feasible one, and a finer grid allows more of them).
///
/// Model: x = u̇² (squared parametric speed) and a piecewise-constant ü = w on each step, so
/// x_{i+1} = x_i + 2 w Δu. The axis accelerations P''(u) x + P'(u) w are bounded at both ends of
/// every step; velocity bounds (feed, per-axis) cap x at the grid points. Backward pass: the
/// interval of x at each grid point from which the end speed is still reachable; forward pass:
/// the greatest admissible w at each step.

#include "core/geometry/vec3.h"
#include "core/util/defaults.h"
#include "core/util/expected.h"

#include <functional>
#include <vector>

namespace sp::planning {

using geometry::Vec3;

struct ReachabilityProblem {
    /// First and second derivative of the path with respect to its parameter at u.
    std::function<void(double u, Vec3& d1, Vec3& d2)> derivatives;
    /// Interior parameters where the second derivative jumps (the knots of a spline): grid
    /// points are placed on them, and `sidedDerivatives` (when set) gives the one-sided limits
    /// there (side −1 from the left, +1 from the right), so the bounds hold on both sides.
    std::vector<double> breaks;
    std::function<void(double u, int side, Vec3& d1, Vec3& d2)> sidedDerivatives;
    double u0 = 0.0, u1 = 1.0;       ///< parameter range
    std::size_t steps = 1000;        ///< grid steps
    Vec3 acceleration{util::kDefaultAccelerationXY, util::kDefaultAccelerationXY, util::kDefaultAccelerationZ}; ///< axis bounds [mm/s²]
    Vec3 velocity{1e9, 1e9, 1e9};    ///< axis velocity bounds [mm/s]
    double feed = 1e9;               ///< tangential speed bound [mm/s]
    double v0 = 0.0, ve = 0.0;       ///< tangential speed at the ends [mm/s]
};

struct ReachabilityProfile {
    std::vector<double> u;     ///< grid
    std::vector<double> speed; ///< tangential speed at the grid points [mm/s]
    double time = 0.0;         ///< traversal time [s]
};

/// Errors: InvalidOptions (bad problem), BadInput (no admissible motion, e.g. v0 too high).
util::Expected<ReachabilityProfile> planByReachability(const ReachabilityProblem& problem);

} // namespace sp::planning
