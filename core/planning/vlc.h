#pragma once
/// @file The velocity limit curve (paper §4.1, eqs. (7)–(8)) and the other speed bounds.

#include "core/geometry/vec3.h"
#include "core/planning/path_piece.h"
#include "core/util/defaults.h"

#include <algorithm>
#include <cmath>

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

/// The machine's bounds as the planner uses them: its axis accelerations and velocities, its
/// sampling period and chord error (the feed is set per piece).
inline SpeedBounds speedBounds(const machine::MachineProfile& machine)
{
    SpeedBounds b;
    b.acceleration = machine.acceleration;
    b.velocity = machine.velocity;
    b.period = machine.period;
    b.chordError = machine.chordError;
    return b;
}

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

/// The interpolator's chord-error bound of §4.2 as v²·T² at radius of curvature ρ [mm]:
/// v ≤ (2/T)·sqrt(2ρδ − δ²) with δ = min(δ_max, ρ), so this is 4(2ρδ − δ²) [mm²].
inline double chordErrorBoundT2(double rho, double chordError)
{
    const double delta = std::min(chordError, rho);
    return 4.0 * (2.0 * rho * delta - delta * delta);
}

/// x = u̇² of the velocity caps only (the feed `feed` [mm/s], axis velocity, chord error), not the
/// VLC, from the derivatives at u: capX() without the acceleration term. Defined once here;
/// speedLimit() is its square root times σ with the VLC.
inline double velocityCapX(double feed, const Vec3& d1, const Vec3& d2, const SpeedBounds& bounds)
{
    const double s2 = d1.squaredNorm();
    if (!(s2 > 0.0))
        return 0.0;
    // Evaluated at every sample of the envelope and of the node scan: each bound is divided out
    // only where it is the lowest so far.
    double x = feed * feed / s2;
    for (int i = 0; i < 3; ++i) {
        const double d = d1[i] * d1[i], v2 = bounds.velocity[i] * bounds.velocity[i];
        if (d != 0.0 && v2 < x * d)
            x = v2 / d;
    }
    if (bounds.chordError > 0.0) {
        const double cross = d1.cross(d2).norm();
        if (cross > 0.0) {
            const double rho = s2 * std::sqrt(s2) / cross;
            const double c = chordErrorBoundT2(rho, bounds.chordError); // x·T²·s2 on the cap
            const double t2s2 = bounds.period * bounds.period * s2;
            if (c < x * t2s2)
                x = c / t2s2;
        }
    }
    return x;
}

/// Whether no axis velocity bound V_i can bind at tangential speeds up to F on a quadratic
/// stretch whose P' is d1a at its start and d1b at its end and whose least σ² is s2min (closed
/// form, sufficient): P' is linear there, so each |P_i'| is largest at an end, and the axis speed
/// F·|P_i'|/σ is at most F·max|P_i'|/σmin. A bound below the feed binds only on axes that move
/// fast enough: a Z bound of 100 mm/s does not bind on an XY move at 166 mm/s.
inline bool axisVelocitiesWithinFeed(const Vec3& d1a, const Vec3& d1b, double s2min, double F, const Vec3& V)
{
    const double smin = std::sqrt(s2min);
    for (int i = 0; i < 3; ++i)
        if (F * std::max(std::abs(d1a[i]), std::abs(d1b[i])) > V[i] * smin * (1.0 - 1e-12))
            return false;
    return true;
}

/// The one speed v_c [mm/s] that the caps (feed, axis velocity, chord error and the VLC) hold
/// [u0, u1] of a quadratic span to, in closed form (a sufficient test); 0 where the test does not
/// show it, and on arcs. The feed's x = F²/σ² is largest where σ is least; an axis velocity bound
/// binds nowhere where the axis's speed stays under it at the feed (axisVelocitiesWithinFeed()),
/// and on a straight span, where P'/σ is one direction, it caps the speed at one value
/// V_i·σ/|P_i'|; the acceleration VLC is piecewise linear in x between the zeros of the P_i'
/// (eq. (7): the pair bounds are linear on a span), so its least value is at an end or at such a
/// zero, and it must stay above v_c there; the chord-error cap is least where the curvature is
/// largest, which on a span is where σ is least (|P' × P''| is constant). Where given,
/// `maxCurvature` receives that largest curvature [1/mm] (0 on a straight span).
double constantCapOn(const PathPiece& p, const SpeedBounds& b, double u0, double u1, double* maxCurvature = nullptr);

/// The speed cap of a piece as x = u̇² at u: the VLC of eqs. (7)–(8) together with the feed,
/// axis-velocity and chord-error bounds (speedLimit() squared over σ²), from the derivatives
/// d1 = P'(u), d2 = P''(u) of the piece at u.
inline double capXAt(const PathPiece& piece, const Vec3& d1, const Vec3& d2, const SpeedBounds& bounds)
{
    // Formed directly in x = u̇²: it is evaluated for every sample of the envelope and of the
    // interpolator, so without square roots.
    if (!(d1.squaredNorm() > 0.0))
        return 0.0;
    return std::min(velocityCapX(piece.feedCap, d1, d2, bounds), accelerationLimitX(d1, d2, bounds.acceleration));
}

/// The same at parameter u of the piece.
inline double capX(const PathPiece& piece, double u, const SpeedBounds& bounds)
{
    Vec3 d1, d2;
    piece.derivatives(u, d1, d2);
    return capXAt(piece, d1, d2, bounds);
}

/// Whether the planned speed may follow the cap at u (the ü it needs is admissible there).
bool capFollowable(const PathPiece& p, double u, const SpeedBounds& bounds);

/// Time along the cap from ua to ub: ∫ du/√x by 8-point Gauss–Legendre [s].
double capTime(const PathPiece& p, const SpeedBounds& b, double ua, double ub);

/// Time at constant speed v [mm/s] from ua to ub: its arc length over v [s].
double timeAtSpeed(const PathPiece& p, double ua, double ub, double v);

} // namespace sp::planning
