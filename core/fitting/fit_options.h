#pragma once
/// @file Options of the fitting stage (paper §3).

#include "core/geometry/vec3.h"
#include "core/machine/machine_profile.h"
#include "core/util/defaults.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace sp::fitting {

/// How a group between breaking points becomes splines.
enum class FitMethod {
    /// Greedy least-squares chain of tangent-continuous quadratic spans (span_chain.h):
    /// fewer spans for the same two-sided tolerance. The default.
    Approximate,
    /// The paper as written: Algorithm 1 feature points, then B-spline interpolation (§3.3),
    /// with feature points added (or the group split) until the two-sided tolerance holds.
    Paper,
};

/// The corner tolerance in force [mm]: `cornerTolerance` where one is given (above 0), at most
/// the fitting tolerance `tolerance`; else the fitting tolerance.
inline double effectiveCornerTolerance(double cornerTolerance, double tolerance)
{
    return cornerTolerance > 0.0 ? std::min(cornerTolerance, tolerance) : tolerance;
}

struct FitOptions {
    FitMethod method = FitMethod::Approximate;
    double tolerance = util::kDefaultTolerance; ///< two-sided fitting tolerance [mm]
    /// Arc-length window of the discrete curvature estimator [mm]; 0 = 10 × tolerance.
    double curvatureWindow = 0.0;
    /// Blend corners (corner_blend.h): where fitted elements meet at an angle, a tangent blend
    /// within `cornerTolerance` replaces the corner, so the tool need not stop there. Off: the
    /// paper's behaviour, a stop at every breaking point.
    bool cornerBlend = true;
    /// Largest deviation a blend may add at a corner [mm]; 0 = the fitting tolerance. Never
    /// more than the fitting tolerance: the fitted path stays within it everywhere.
    double cornerTolerance = 0.0;
    /// Runs at constant Z are also fitted by circular arcs and lines (arc_chain.h); the arcs
    /// are kept where they make fewer elements than the splines (G2/G3 in the XY plane).
    bool arcs = true;
    /// The planes arcs may lie in (bits: 1 XY, 2 ZX, 4 YZ): a run whose segments all lie in
    /// one of them or run along its normal (a raster pass and its step-overs) is fitted by
    /// arcs in that plane too; XY is tried first. XY alone by default, as the pipeline asks
    /// (PipelineOptions::fitOptions(): ZX and YZ only with a larger arcStopBudget, and only
    /// those of the dialect, exporting::Dialect::arcPlanes): trying them takes the fit of a
    /// raster program about three times as long.
    std::uint8_t arcPlanes = 1;
    /// The arcs of a stretch may make the tool stop where the splines would not (arcs are not
    /// blended): they are kept only when those extra stops cost at most this fraction of the
    /// stretch's machining time, estimated at its feed (a stop from speed v and back costs v/A
    /// more than passing at v). Infinite: arcs wherever they make fewer elements.
    double arcStopBudget = kDefaultArcStopBudget;
    /// A printer's G1 moves that extrude (E, and no other extra word) are fitted too, in runs
    /// that neither mix them with travel moves nor change the extrusion per mm by more than
    /// kExtrusionRatioSpread either way; each element written carries the E of the moves it
    /// replaces (the dialect writes E: exporting::Dialect::carriesE).
    bool extrusion = false;
    /// The dialect writes splines (G06.2, G5.1, POLY); false: only arcs and lines, so a stretch
    /// is weighed against its G1 segments, which its splines would be written as.
    bool splineBlocks = true;
    static constexpr double kExtrusionRatioSpread = 0.0045;
    static constexpr double kDefaultArcStopBudget = 0.05;
    /// Also count what a Douglas–Peucker simplifier keeps (FitStats::douglasPeuckerSegments),
    /// the baseline the report compares with. Costs about a quarter of the fitting time.
    bool douglasPeuckerBaseline = true;

    double blendTolerance() const { return effectiveCornerTolerance(cornerTolerance, tolerance); }
    double window() const { return curvatureWindow > 0.0 ? curvatureWindow : 10.0 * tolerance; }

    /// Empty when valid, else one message per problem, naming the option.
    std::string validate() const;
};

/// eq. (2): κmax = α·amax/F², with amax the combined acceleration of all axes, read as the
/// Euclidean norm of the axis bounds [1/mm].
inline double kappaMax(const machine::MachineProfile& m)
{
    return m.alpha * m.acceleration.norm() / (m.maxFeed * m.maxFeed);
}

} // namespace sp::fitting
