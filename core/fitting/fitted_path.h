#pragma once
/// @file The fitted tool path: every motion of the program, in order, as lines, quadratic
/// B-splines and arcs.

#include "core/geometry/quadratic_bspline.h"
#include "core/gcode/program.h"

#include <cstdint>
#include <vector>

namespace sp::fitting {

using geometry::Vec3;

enum class SegmentType : std::uint8_t { Line, BSpline, Arc };

struct PathSegment {
    SegmentType type = SegmentType::Line;
    bool rapid = false;            ///< a G0 (or home) move
    Vec3 start, end;               ///< [mm]
    double feed = 0.0;             ///< programmed feed [mm/s]; 0 = machine maximum
    std::int32_t spline = -1;      ///< index into FittedPath::splines for BSpline
    std::int32_t arc = -1;         ///< index into FittedPath::arcs for Arc
    bool clockwise = false;        ///< for Arc
    std::uint32_t firstMotion = 0; ///< motions covered, inclusive
    std::uint32_t lastMotion = 0;
    std::uint32_t firstLine = 0;   ///< source lines covered, inclusive
    std::uint32_t lastLine = 0;
    std::int32_t run = -1;         ///< the G1 run (§3.1 group) it was fitted from; −1: not fitted
    /// A line whose join with the line before it the controller blends (G64 P: a run written as
    /// its polyline, pipeline/representation.h): written as the corner, planned as a blend
    /// within the corner tolerance (planning::PlanOptions::controllerBlend).
    bool blendIn = false;
};

/// Per spline: how many G01 points it stands for and its feature points.
struct SplineInfo {
    std::uint32_t featurePoints = 0;
    /// The spans (in order, counting spans of non-zero parameter length) that blend a corner
    /// (corner_blend.h), for inspection.
    std::vector<std::uint32_t> blendSpans;
};

struct FitStats {
    std::size_t points = 0;         ///< G01 points in fitted runs (run starts included)
    std::size_t runs = 0;           ///< G1 runs (paper §3.1 groups before breaking)
    std::size_t splines = 0;
    std::size_t pieces = 0;         ///< quadratic spans of all splines
    std::size_t lines = 0;          ///< elements kept as lines: long or merged collinear G1
                                    ///< segments, and G1 blocks passed through (unfittedG01)
    std::size_t unfittedG01 = 0;    ///< moving G1 blocks not fitted because they carry other
                                    ///< words (E, M, S, A, ..., block delete)
    std::size_t breakingPoints = 0; ///< interior points where a run is split (distance,
                                    ///< curvature, or the tolerance guarantee)
    std::size_t curvatureBreaks = 0;
    std::size_t distanceBreaks = 0;
    std::size_t guaranteeBreaks = 0; ///< splits made because no feature point could be added
    std::size_t featurePoints = 0;
    /// Joins between consecutive elements of a run: tangent continuous (within kC1Angle),
    /// replaced by a blend, or left as a corner where the tool stops.
    std::size_t c1Joins = 0;
    std::size_t blendedCorners = 0;
    /// The joins left as corners, by why: blending off, a reversal (turn > 175°), a plunge or
    /// retract (a line along Z only), or no blend within the corner tolerance.
    std::size_t c0Unblended = 0, c0Reversals = 0, c0Plunges = 0, c0NoBlend = 0;
    /// Joins between arc-chain elements where the direction turns (arcs are not blended).
    std::size_t c0ArcCorners = 0;
    std::size_t c0Joins() const
    {
        return c0Unblended + c0Reversals + c0Plunges + c0NoBlend + c0ArcCorners;
    }
    std::size_t arcs = 0;      ///< circular arcs fitted to planar runs (arc_chain.h)
    std::size_t arcRuns = 0;   ///< runs, or constant-Z stretches of 2.5D runs, written as arcs and lines
    double maxDeviation = 0.0;       ///< measured two-sided maximum [mm]
    /// Baseline: segments a 3D Douglas–Peucker simplification of the same runs keeps at the
    /// same tolerance (unfitted G1 blocks count one each, as in `lines`).
    std::size_t douglasPeuckerSegments = 0;
};

struct FittedPath {
    std::vector<PathSegment> segments;
    std::vector<geometry::QuadraticBSpline> splines;
    /// Arcs of the path: the program's G2/G3 passed through and the fitted ones.
    std::vector<gcode::ArcData> arcs;
    std::vector<SplineInfo> splineInfo;
    /// Where the fit broke the runs (§3.1 distance and curvature breaks, tolerance splits) and
    /// the points its splines pass through, for inspection [mm]. One entry per counted point.
    std::vector<Vec3> breakingPoints;
    std::vector<Vec3> featurePoints;
    FitStats stats;
    /// The Douglas–Peucker polyline of each run, when the fit counted it
    /// (FitOptions::douglasPeuckerBaseline): run r keeps its points
    /// polylineKeep[polylineStart[r] .. polylineStart[r + 1]) (indices into the run's start and
    /// the ends of its motions that move). The choice of representation uses it instead of
    /// simplifying every run a second time; on a long raster that simplification is most of
    /// the run time. Empty where not counted.
    std::vector<std::uint32_t> polylineKeep;
    std::vector<std::size_t> polylineStart;

    /// What a fit appended so far, to take a run's splines back (fitter.cpp: a run written as
    /// arcs instead).
    struct Mark {
        std::size_t splines = 0, breakingPoints = 0, featurePoints = 0;
        FitStats stats;
    };
    Mark mark() const { return {splines.size(), breakingPoints.size(), featurePoints.size(), stats}; }
    void rollBack(const Mark& m)
    {
        splines.resize(m.splines);
        splineInfo.resize(m.splines);
        breakingPoints.resize(m.breakingPoints);
        featurePoints.resize(m.featurePoints);
        stats = m.stats;
    }
};

} // namespace sp::fitting
