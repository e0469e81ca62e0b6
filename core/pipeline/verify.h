#pragma once
/// @file Two-sided distance between the tool paths of two programs (`splinepost --cli --verify`).

#include "core/gcode/program.h"

#include <string>

namespace sp::pipeline {

struct VerifyResult {
    double aToB = 0.0;     ///< largest distance from a point of path A to path B [mm]
    double bToA = 0.0;     ///< and from B to A [mm]
    bool capped = false;   ///< some point is farther than the search radius: the value is a floor
    std::size_t samples = 0;
    /// Where each direction's largest distance was found: the source line of the motion in
    /// that program, and the point [mm].
    struct Farthest {
        std::uint32_t line = 0;
        geometry::Vec3 point = geometry::Vec3::Zero();
    };
    Farthest farthestAtoB, farthestBtoA;
    /// Where the second program sets an axis the first has not set there (empty: nowhere): an
    /// axis written before the program sets it, to another value, or one it never sets.
    std::string axisProblem;
    double maxDistance() const { return aToB > bToA ? aToB : bToA; }
    /// Whether both distances are within `tolerance`, up to the rounding of distances computed
    /// from coordinates of a few hundred millimetres (1e-9 of the tolerance): a point exactly at
    /// the tolerance, as programs written to two decimals have, measures some 1e-15 mm over.
    bool distancesWithin(double tolerance) const { return !(maxDistance() > tolerance * (1.0 + 1e-9)); }
    /// Both distances within, and no axis set where the original does not set it.
    bool within(double tolerance) const { return axisProblem.empty() && distancesWithin(tolerance); }
};

/// Compares the whole tool motion of `a` and `b` (every motion, rapids included): lines and
/// spline spans exactly, arcs as chords within tolerance/1000. Each path is sampled adaptively
/// against the other (1-Lipschitz bound, as the fitter's certificate), so "within" is certified
/// up to tolerance/1000; the reported figures are the largest sampled distances. Distances
/// beyond 8 × tolerance are reported as that radius, with `capped` set. Each axis must be set
/// by `b` first where `a` sets it first (the same value, after the same path length, within
/// `tolerance`), and not at all where `a` never sets it (VerifyResult::axisProblem).
VerifyResult comparePaths(const gcode::Program& a, const gcode::Program& b, double tolerance);

} // namespace sp::pipeline
