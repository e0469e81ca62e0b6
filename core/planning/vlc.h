#pragma once
/// @file The velocity limit curve (paper §4.1, eqs. (7)–(8)) and the other speed bounds.

#include "core/geometry/vec3.h"
#include "core/util/defaults.h"

namespace sp::planning {

using geometry::Vec3;

/// Everything that caps the tangential speed at a point of the path.
struct SpeedBounds {
    Vec3 acceleration{util::kDefaultAccelerationXY, util::kDefaultAccelerationXY, util::kDefaultAccelerationZ}; ///< axis bounds A_i [mm/s²]
    Vec3 velocity{1e9, 1e9, 1e9};        ///< axis bounds V_i [mm/s]
    double feed = 1e9;                   ///< tangential bound F [mm/s]
    double period = util::kDefaultPeriod; ///< interpolation period T [s]
    double chordError = 0.0;             ///< interpolation chord tolerance δ [mm]; 0 = off
};

/// Largest x = u̇² at which some ü keeps every axis acceleration P_i''·x + P_i'·ü within ±A_i
/// (the acceleration part of the VLC), given d1 = P'(u) and d2 = P''(u); +inf when the
/// accelerations do not bound the speed (a straight line).
///
/// eqs. (7)–(8): the w-intervals of all axes intersect iff every pair (i, j) does, which gives
/// x ≤ (A_i|P_j'| + A_j|P_i'|) / |P_i''P_j' − P_j''P_i'|; the VLC is the least of these. The
/// paper writes the pair bound with signs α = ±1 chosen per case; taking absolute values picks
/// the binding sign combination directly. An axis with P_i' = 0 is the limit case
/// x ≤ A_i/|P_i''|, which the same formula gives.
double accelerationLimitX(const Vec3& d1, const Vec3& d2, const Vec3& acceleration);

/// The tangential speed limit v_lim [mm/s] at a point with derivatives d1, d2: the least of the
/// acceleration VLC, the feed, the axis velocity bounds (|P_i'| u̇ ≤ V_i) and the chord-error
/// bound of the interpolator v ≤ (2/T)·sqrt(2ρδ − δ²), ρ the radius of curvature (§4.2).
double speedLimit(const Vec3& d1, const Vec3& d2, const SpeedBounds& bounds);

} // namespace sp::planning
