#pragma once
/// @file What the inspector shows, computed from a pipeline result without Qt: the original
/// tool path and the fitted one as polylines with their source lines, the velocity profile
/// along the path (paper Fig. 5) and the setpoint stream with per-axis accelerations (Figs. 6–7).

#include "core/pipeline/pipeline.h"
#include "core/util/defaults.h"

#include <cstdint>
#include <vector>

namespace sp::pipeline {

using geometry::Vec3;

/// What a piece of the fitted path is (ToolpathSamples::element).
enum class ElementKind : std::uint8_t {
    Spline,        ///< a span of a fitted quadratic B-spline
    Arc,           ///< a fitted arc
    Line,          ///< a fitted line (long or collinear G1, or a run written as its polyline)
    Blend,         ///< a corner blend (a spline's blend span, or the controller's blend of two lines)
    PassedThrough, ///< a move of the program kept as written (G2/G3, G5.x, G1 with other words)
    Rapid,
};

/// Planned speeds at or below this count as a stop [mm/s].
constexpr float kStoppedSpeed = 1e-3f;

/// A polyline in strips. Vertex i ends the move from vertex i − 1, except where a strip starts.
struct ToolpathSamples {
    enum Kind : std::uint8_t { StripStart = 0, Feed = 1, Rapid = 2 };
    std::vector<Vec3> points;            ///< [mm]
    std::vector<std::uint8_t> kind;      ///< per vertex: how the move ending there is made
    /// per vertex: 1-based source line of that move (on the fitted path, of the program's G1
    /// move nearest the vertex)
    std::vector<std::uint32_t> line;
    // Per vertex of the fitted path only:
    std::vector<float> speed;            ///< planned speed [mm/s]
    std::vector<double> s;               ///< arc length from the start [mm]
    std::vector<double> t;               ///< planned time [s]
    std::vector<std::uint8_t> element;   ///< ElementKind of the piece it lies on
    std::vector<float> deviation;        ///< distance to the program's G1 moves it stands for [mm]
};

/// Along the path, per sample: arc length s [mm], the acceleration VLC of eqs. (7)–(8) [mm/s]
/// (+inf where the accelerations do not bound the speed), the whole speed cap (VLC with the
/// feed, axis-velocity and chord-error bounds) and the planned speed [mm/s].
struct VelocityProfile {
    std::vector<double> s, vlc, cap, v;
};

/// The setpoint stream: time [s], arc length travelled (sum of chords) [mm], speed realised
/// between setpoints (chord / T) [mm/s], per-axis acceleration (second differences) [mm/s²]
/// and position [mm]. Up to kMaxSetpointRows rows one per setpoint (stride 1); a longer stream
/// is kept as two rows per group of `stride` setpoints, the group's minima and its maxima of
/// every column (at the group's first time, arc length and position), so plots keep every peak
/// in bounded memory.
constexpr std::size_t kMaxSetpointRows = 2000000;
struct SetpointSeries {
    std::size_t stride = 1;
    std::size_t count = 0; ///< setpoints in the stream
    double period = util::kDefaultPeriod;
    Vec3 bounds = Vec3::Zero(); ///< axis acceleration bounds [mm/s²]
    std::vector<double> t, s, v, ax, ay, az;
    std::vector<Vec3> position;
};

struct Inspection {
    ToolpathSamples original; ///< the program as read (arcs and splines sampled)
    ToolpathSamples fitted;   ///< the fitted path as planned, coloured by planned speed
    VelocityProfile profile;
    /// The program as written, planned blended (PipelineResult::original): its planned speed
    /// (s and v only) at the fitted path's arc length of the same moves. Empty without it.
    VelocityProfile originalProfile;
    SetpointSeries setpoints;
    float maxSpeed = 0.0f;    ///< highest planned speed of the cutting moves [mm/s]
    float minSpeed = 0.0f;    ///< lowest (0 where the tool stops) [mm/s]
    float maxDeviation = 0.0f; ///< largest ToolpathSamples::deviation [mm]
    /// Vertices of the fitted path (indices) where the tool stops (Plan::stops, in order), where
    /// a cutting run starts (after a rapid, or where the fitted G1 run changes), and the slowest
    /// place that is not a stop: the lowest dip of the speed below the feed (npos: none).
    std::vector<std::size_t> stops, runStarts;
    std::size_t slowest = static_cast<std::size_t>(-1);
    /// Per motion of the program, the fitted path's arc length where it ends (the farthest
    /// vertex nearest it; a motion with none: the one before), non-decreasing [mm].
    std::vector<double> motionEndS;
};

/// Samples every piece of the plan and the whole setpoint stream (interpolates again).
/// Cancelled returns an empty Inspection.
Inspection inspect(const PipelineResult& result, const PipelineOptions& options,
                   const util::CancelToken* cancel = nullptr);

/// The original program's blended plan (PipelineResult::original, or planOriginalProgram) as
/// Inspection::originalProfile samples it, for a run inspected without it. Cancelled: empty.
VelocityProfile originalProfile(const OriginalPlans& original, const Inspection& inspection,
                                const util::CancelToken* cancel = nullptr);

/// Index of the vertex of `samples` with arc length nearest `s`, or time nearest `t` (fitted
/// samples).
std::size_t nearestByArcLength(const ToolpathSamples& samples, double s);
std::size_t nearestByTime(const ToolpathSamples& samples, double t);

} // namespace sp::pipeline
